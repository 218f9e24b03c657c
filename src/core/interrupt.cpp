#include "core/interrupt.h"

#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <atomic>
#include <string>

namespace hairlod {
namespace {

std::atomic<int> g_signal{0};

void on_signal(int sig) {
  if (g_signal.exchange(sig) != 0) {  // the second: at once
    ::signal(sig, SIG_DFL);
    ::raise(sig);
  }
  static const char note[] =
      "\nstopping at the next frame, stage or write (outputs stay as they were); signal again to stop at once\n";
  [[maybe_unused]] const ssize_t n = ::write(2, note, sizeof note - 1);  // async-signal-safe
}

}  // namespace

Interrupted::Interrupted(int sig)
    : Error(std::string("interrupted by ") + (sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : ::strsignal(sig)) +
            ": stopped before finishing; every output was left as it was before this run"),
      signal_(sig) {}

void install_interrupt_handlers() {
  struct sigaction sa = {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  ::signal(SIGXFSZ, SIG_IGN);
}

int interrupt_signal() { return g_signal.load(std::memory_order_relaxed); }

void throw_if_interrupted() {
  if (const int sig = interrupt_signal()) throw Interrupted(sig);
}

}  // namespace hairlod
