#pragma once
// Threads that do not lose to one thread when the machine is shared: a
// frame's thread count chosen from measured frame times.
//
// With another program busy on one of the cores, a frame on two threads can
// take longer than on one (Table 1's 100 clusters with scalp contact: 3.4
// against 2.5 ms, with a busy process beside it): one of our threads shares
// the busy core, and what it holds is waited for. On an idle machine the
// threads win (1.5 against 2.5 ms). Neither is known in advance, and it
// changes while a run goes on, so the stepper times every frame: the choice
// runs the count it believes faster, and now and then one frame with the
// other. A trial that wins switches; one that loses doubles the wait before
// the next (8 frames up to 256), so a loaded machine pays for at most one
// losing frame in 256 once settled, and a freed one is found again within
// 256 frames. Three frames in a row 30 % slower than the recent ones (a
// program started beside us) bring the next trial forward. Results do not
// depend on the count (every parallel loop's items write only what they
// own), so the choice never changes a frame.
#include <algorithm>
#include <array>

namespace hairlod {

class ThreadChoice {
 public:
  explicit ThreadChoice(int threads = 1) : max_(threads < 1 ? 1 : threads) {}

  // The threads for the next frame.
  int next() {
    trial_ = max_ > 1 && --until_trial_ <= 0;
    return (trial_ ? !many_ : many_) ? max_ : 1;
  }

  // That frame took `ms`.
  void record(double ms) {
    if (max_ == 1 || ++frames_ == 1) return;  // the first frame starts the threads and warms the caches
    if (!trial_) {
      // Frames that turn slower (another program has started) bring the next trial forward.
      slow_ = mean_ >= 0 && ms > kSlower * mean_ ? slow_ + 1 : 0;
      if (mean_ < 0) recent_ = {ms, ms, ms, ms};
      mean_ = mean_ < 0 ? ms : 0.7 * mean_ + 0.3 * ms;
      if (slow_ == 3) until_trial_ = 1, wait_ = kFirstWait, slow_ = 0, mean_ = ms, recent_ = {ms, ms, ms, ms};
      recent_[size_t(frames_ % 4)] = ms;
      return;
    }
    // The trial against the last four frames with the current count, their slowest left out: one
    // slow frame (a page fault, the machine's hiccup) does not make a trial win, two of four do
    // (a busy core slows every other frame or so).
    std::array<double, 4> r = recent_;
    std::sort(r.begin(), r.end());
    if (mean_ >= 0 && ms < kWin * r[2]) {  // the other count is faster: switch to it
      many_ = !many_, mean_ = ms, wait_ = kFirstWait, recent_ = {ms, ms, ms, ms};
    } else {
      wait_ = wait_ * 2 > kLastWait ? kLastWait : wait_ * 2;
    }
    until_trial_ = wait_;
  }

 private:
  static constexpr double kWin = 0.85;     // a trial must be this much faster to switch (frames vary)
  static constexpr double kSlower = 1.3;  // three frames this much over the recent mean: a trial soon
  static constexpr int kFirstWait = 8, kLastWait = 256;
  int max_;
  bool many_ = true;  // running max_ threads (else one)
  bool trial_ = false;
  int wait_ = kFirstWait, until_trial_ = 4;  // the first trial after 3 frames
  long frames_ = 0;
  int slow_ = 0;  // frames in a row over kSlower x the mean
  double mean_ = -1;  // recent frames' ms, with the current count
  std::array<double, 4> recent_{};  // the last four of them
};

}  // namespace hairlod
