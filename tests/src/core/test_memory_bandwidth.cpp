// The STREAM-like probe: finite, positive figures for what was asked, and
// the two kernels' byte counts as STREAM counts them (a triad moves 1.5x a
// copy's bytes in about the same time when memory is the limit, so its
// figure is not below half the copy's).
#include "core/memory_bandwidth.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace hairlod;

TEST(MemoryBandwidth, ReportsWhatItMeasured) {
  for (const int threads : {1, 2}) {
    const MemoryBandwidth m = measure_memory_bandwidth(threads, size_t(32) << 20, 2);
    EXPECT_EQ(m.threads, threads);
    EXPECT_EQ(m.array_bytes, size_t(32) << 20);
    EXPECT_TRUE(std::isfinite(m.copy_gb_per_s) && m.copy_gb_per_s > 0.1) << m.copy_gb_per_s;
    EXPECT_TRUE(std::isfinite(m.triad_gb_per_s) && m.triad_gb_per_s > 0.5 * m.copy_gb_per_s) << m.triad_gb_per_s;
    std::printf("%d thread(s), 3 x 32 MiB: copy %.1f GB/s, triad %.1f GB/s\n", threads, m.copy_gb_per_s, m.triad_gb_per_s);
  }
}
