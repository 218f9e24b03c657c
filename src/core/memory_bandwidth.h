#pragma once
// A STREAM-like probe of the machine's memory bandwidth (McCalpin's STREAM
// kernels): copy a[i] = b[i] and triad a[i] = b[i] + s c[i] over arrays of
// doubles far larger than the caches, split over `threads` (the pool of
// parallel_for.h), best of `repeats` timed passes after one untimed. Bytes
// are counted as STREAM counts them: 2 arrays a pass for copy, 3 for triad
// (the write-allocate read of a is not counted).
#include <cstddef>

namespace hairlod {

struct MemoryBandwidth {
  int threads = 1;
  size_t array_bytes = 0;
  double copy_gb_per_s = 0, triad_gb_per_s = 0;  // 1e9 bytes a second
};

MemoryBandwidth measure_memory_bandwidth(int threads, size_t array_bytes = size_t(256) << 20, int repeats = 5);

}  // namespace hairlod
