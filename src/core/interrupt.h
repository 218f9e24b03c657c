#pragma once
// Ctrl-C and kill, handled so that nothing is left half-written. The first
// SIGINT or SIGTERM raises a flag (and says so on stderr): long work checks
// it between frames, stages and writes (throw_if_interrupted), unwinds
// (temporary files and staged folders remove themselves) and exits 128 +
// the signal; `hairsim view` closes its window. A second one ends the
// process at once (work that checks nowhere, a benchmark, stops there). SIGXFSZ (a file over RLIMIT_FSIZE) is
// ignored, so the write fails with an error naming the file instead of
// killing the process.
#include "core/error.h"

namespace hairlod {

class Interrupted : public Error {
 public:
  explicit Interrupted(int signal);
  int signal() const { return signal_; }

 private:
  int signal_;
};

void install_interrupt_handlers();
int interrupt_signal();  // 0 when none arrived
inline bool interrupted() { return interrupt_signal() != 0; }
void throw_if_interrupted();  // throws Interrupted

}  // namespace hairlod
