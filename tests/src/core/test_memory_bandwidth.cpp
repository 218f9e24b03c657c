// The STREAM-like probe: finite figures for what was asked, held between two
// bounds that do not depend on the machine. Each kernel runs at least once
// inside the call, so its best time is at most the call's wall time: the
// figure is at least the bytes STREAM counts (2 arrays for a copy, 3 for a
// triad) over that wall time. And no CPU's memory reaches 5 TB/s, so a
// figure above that is a wrong byte count or unit. (An earlier version held
// the triad above half the copy; on CI's machine the copy ran at 2.4x the
// triad, so that was a guess about one machine, not a property of the probe.)
#include "core/memory_bandwidth.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

using namespace hairlod;

TEST(MemoryBandwidth, ReportsWhatItMeasured) {
  for (const int threads : {1, 2}) {
    const size_t bytes = size_t(32) << 20;
    const auto t0 = std::chrono::steady_clock::now();
    const MemoryBandwidth m = measure_memory_bandwidth(threads, bytes, 2);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(m.threads, threads);
    EXPECT_EQ(m.array_bytes, bytes);
    EXPECT_TRUE(std::isfinite(m.copy_gb_per_s) && std::isfinite(m.triad_gb_per_s));
    EXPECT_GE(m.copy_gb_per_s, 2.0 * double(bytes) / wall_s / 1e9);
    EXPECT_GE(m.triad_gb_per_s, 3.0 * double(bytes) / wall_s / 1e9);
    EXPECT_LT(m.copy_gb_per_s, 5000.0);
    EXPECT_LT(m.triad_gb_per_s, 5000.0);
    std::printf("%d thread(s), 3 x 32 MiB: copy %.1f GB/s, triad %.1f GB/s (call %.3f s)\n", threads, m.copy_gb_per_s,
                m.triad_gb_per_s, wall_s);
  }
}
