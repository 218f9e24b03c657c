#pragma once
// N processes that keep a core busy each (a plain loop, as `yes > /dev/null`
// does), for as long as the object lives: the shared-machine case of a
// benchmark, reproducible by anyone (`--contend N`). Each child is killed
// when the object goes, and by the kernel if this process dies first.
#include <sys/types.h>

#include <vector>

namespace hairlod {

class BusyProcesses {
 public:
  explicit BusyProcesses(int n);
  ~BusyProcesses();
  BusyProcesses(const BusyProcesses&) = delete;
  BusyProcesses& operator=(const BusyProcesses&) = delete;
  int count() const { return int(children_.size()); }

 private:
  void stop();
  std::vector<pid_t> children_;
};

}  // namespace hairlod
