#pragma once
// Elapsed wall time since a steady_clock point, for the timings every tool reports.
#include <chrono>

namespace hairlod {

using SteadyClock = std::chrono::steady_clock;

inline double seconds_since(SteadyClock::time_point t) {
  return std::chrono::duration<double>(SteadyClock::now() - t).count();
}
inline double ms_since(SteadyClock::time_point t) { return 1e3 * seconds_since(t); }

}  // namespace hairlod
