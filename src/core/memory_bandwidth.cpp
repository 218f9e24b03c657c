#include "core/memory_bandwidth.h"

#include <algorithm>
#include <chrono>
#include <memory>

#include "core/parallel_for.h"

namespace hairlod {

MemoryBandwidth measure_memory_bandwidth(int threads, size_t array_bytes, int repeats) {
  const size_t n = std::max<size_t>(array_bytes / sizeof(double), 1);
  // Uninitialised storage, first touched by the threads that use it.
  const std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  constexpr int kPieces = 64;
  const auto each = [&](auto&& kernel) {
    parallel_ranges(threads, kPieces, 1, [&](int first, int last) {
      kernel(n * size_t(first) / kPieces, n * size_t(last) / kPieces);
    });
  };
  each([&](size_t lo, size_t hi) { std::fill(a.get() + lo, a.get() + hi, 1.0), std::fill(b.get() + lo, b.get() + hi, 2.0), std::fill(c.get() + lo, c.get() + hi, 0.5); });
  const auto best_s = [&](auto&& kernel) {
    double best = 1e300;
    for (int r = 0; r <= repeats; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      each(kernel);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (r > 0) best = std::min(best, s);  // the first pass untimed
    }
    return best;
  };
  double* const pa = a.get();
  const double *const pb = b.get(), *const pc = c.get();
  const double copy_s = best_s([&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) pa[i] = pb[i];
  });
  const double triad_s = best_s([&](size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) pa[i] = pb[i] + 3.0 * pc[i];
  });
  MemoryBandwidth m;
  m.threads = threads, m.array_bytes = n * sizeof(double);
  m.copy_gb_per_s = 2.0 * double(m.array_bytes) / copy_s / 1e9;
  m.triad_gb_per_s = 3.0 * double(m.array_bytes) / triad_s / 1e9;
  return m;
}

}  // namespace hairlod
