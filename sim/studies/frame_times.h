#pragma once
// A run's frame times as the benchmarks report them: the median (for an
// even count the upper of the two middle frames) and the largest, in ms.
#include <algorithm>
#include <vector>

namespace hairlod {

struct FrameTimes {
  double median_ms = 0, max_ms = 0;
};

inline FrameTimes frame_times(std::vector<double> ms) {
  FrameTimes t;
  if (ms.empty()) return t;
  t.max_ms = *std::max_element(ms.begin(), ms.end());
  std::nth_element(ms.begin(), ms.begin() + std::ptrdiff_t(ms.size() / 2), ms.end());
  t.median_ms = ms[ms.size() / 2];
  return t;
}

}  // namespace hairlod
