#include "core/busy_processes.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/error.h"

namespace hairlod {

BusyProcesses::BusyProcesses(int n) {
  const pid_t parent = getpid();
  for (int i = 0; i < n; ++i) {
    const pid_t pid = fork();
    if (pid < 0) {
      const std::string why = std::strerror(errno);
      stop();
      throw Error("--contend: could not start busy process " + std::to_string(i + 1) + " of " + std::to_string(n) + ": " + why);
    }
    if (pid == 0) {
      // The child (of a process that may run threads: it only spins, so touches nothing of
      // theirs): dies with the parent, else spins until killed.
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (getppid() != parent) _exit(0);
      volatile unsigned long spin = 0;
      for (;;) spin = spin + 1;
    }
    children_.push_back(pid);
  }
}

BusyProcesses::~BusyProcesses() { stop(); }

void BusyProcesses::stop() {
  for (const pid_t pid : children_) kill(pid, SIGKILL);
  for (const pid_t pid : children_) waitpid(pid, nullptr, 0);
  children_.clear();
}

}  // namespace hairlod
