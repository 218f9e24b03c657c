#pragma once
// What a benchmark ran on, for its summary: the CPU's model name (from
// /proc/cpuinfo, "unknown" elsewhere) and its hardware threads.
#include <algorithm>
#include <fstream>
#include <string>
#include <thread>

namespace hairlod {

inline std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

inline int hardware_threads() { return std::max(1, int(std::thread::hardware_concurrency())); }

// A thread count as the options give it: 0 (or less) means every hardware thread.
inline int resolve_threads(int threads) { return threads > 0 ? threads : hardware_threads(); }

}  // namespace hairlod
