// ThreadChoice (sim/scene/thread_choice.h) on frame times given to it: it stays with the faster
// count, pays for few trials of the other, and follows a machine that becomes busy or free.
#include "sim/scene/thread_choice.h"

#include <gtest/gtest.h>

using namespace hairlod;

namespace {

// Runs `frames` frames where a frame costs many_ms on the full count and one_ms on one thread;
// returns the total time and counts the frames on one thread.
double run(ThreadChoice& c, int frames, double many_ms, double one_ms, int& on_one) {
  double total = 0;
  for (int f = 0; f < frames; ++f) {
    const double ms = c.next() == 1 ? (++on_one, one_ms) : many_ms;
    c.record(ms);
    total += ms;
  }
  return total;
}

}  // namespace

TEST(ThreadChoice, KeepsTheThreadsWhenTheyWin) {
  ThreadChoice c(2);
  int on_one = 0;
  const double total = run(c, 1000, 1.0, 1.6, on_one);
  EXPECT_LE(on_one, 12);  // trials only: after 3 frames, then 8, 16, ... 256 apart
  EXPECT_LT(total, 1.01 * 1000 * 1.0);
}

TEST(ThreadChoice, GoesToOneThreadWhenTheyLoseAndPaysLittleForTrials) {
  ThreadChoice c(2);
  int on_one = 0;
  const double total = run(c, 1000, 14.0, 1.0, on_one);  // the contended case: 14x
  EXPECT_GE(on_one, 985);
  EXPECT_LT(total, 1.2 * 1000 * 1.0);  // the bound against one thread
}

TEST(ThreadChoice, FollowsAMachineThatBecomesBusyAndThenFree) {
  ThreadChoice c(2);
  int on_one = 0;
  run(c, 300, 1.0, 1.6, on_one);  // idle
  on_one = 0;
  const double busy = run(c, 600, 3.0, 2.0, on_one);  // another program takes a core
  EXPECT_GE(on_one, 580);
  EXPECT_LT(busy, 1.1 * 600 * 2.0);
  on_one = 0;
  const double freed = run(c, 600, 1.0, 1.6, on_one);  // and leaves
  EXPECT_LE(on_one, 300);  // found again within 256 frames
  EXPECT_LT(freed, 600 * 1.6);
}

TEST(ThreadChoice, OneThreadAskedIsOneThreadGiven) {
  ThreadChoice c(1);
  for (int f = 0; f < 100; ++f) {
    EXPECT_EQ(c.next(), 1);
    c.record(1.0);
  }
}

// A slow frame now and then (a page fault, the machine's hiccup) does not make one thread look
// faster: a trial is judged against the last four frames, their slowest left out.
TEST(ThreadChoice, ASlowFrameNowAndThenDoesNotSwitch) {
  ThreadChoice c(2);
  int on_one = 0;
  for (int f = 0; f < 1000; ++f) {
    const bool one = c.next() == 1;
    on_one += one;
    c.record(one ? 1.6 : (f % 5 == 4 ? 3.0 : 1.0));
  }
  EXPECT_LE(on_one, 12);
}

// A busy core that slows every other frame on two threads (the frames alternate 1 and 4 ms, one
// thread takes 1.6) is left for one thread.
TEST(ThreadChoice, EveryOtherFrameSlowIsSlow) {
  ThreadChoice c(2);
  int on_one = 0, f = 0;
  double total = 0;
  for (; f < 1000; ++f) {
    const bool one = c.next() == 1;
    on_one += one;
    const double ms = one ? 1.6 : (f % 2 ? 4.0 : 1.0);
    c.record(ms);
    total += ms;
  }
  EXPECT_GE(on_one, 960);
  EXPECT_LT(total, 1.2 * 1000 * 1.6);
}
