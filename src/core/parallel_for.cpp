#include "core/parallel_for.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define HAIRLOD_PAUSE() _mm_pause()
#else
#define HAIRLOD_PAUSE() ((void)0)
#endif

namespace hairlod {
namespace {

// The job and its claims in one word, so that a claim sees the job it claims from: bits 40-63
// the job's number, 20-39 the first unclaimed item, 0-19 one past the last unclaimed item. The
// caller claims from the front and the workers from the back, so each thread meets much the same
// items (and their memory, in its own cache) from one call to the next.
constexpr int kItemBits = 20;
constexpr uint64_t kItemMask = (uint64_t(1) << kItemBits) - 1;
constexpr int kMaxItems = int(kItemMask);
uint64_t pack(uint64_t job, uint64_t front, uint64_t back) { return job << (2 * kItemBits) | front << kItemBits | back; }
uint64_t job_of(uint64_t w) { return w >> (2 * kItemBits); }
uint64_t front_of(uint64_t w) { return (w >> kItemBits) & kItemMask; }
uint64_t back_of(uint64_t w) { return w & kItemMask; }

// How long a worker waits for the next job before it sleeps: a substep's loops follow each other
// within this (the serial work between them), and a woken worker takes tens of microseconds.
constexpr auto kSpinTime = std::chrono::microseconds(1000);
// Spins of the pause instruction the caller waits for items still held before it yields.
constexpr int kSpins = 2000;

// Set while this thread runs an item: a call from inside one runs serially.
thread_local bool in_item = false;

class Pool {
 public:
  static Pool& get() {
    static Pool pool;
    return pool;
  }

  void run(int threads, int n, ItemBody body) {
    std::unique_lock<std::mutex> lock(busy_, std::defer_lock);
    if (in_item || !lock.try_lock()) {  // a call from a body, or while another thread's runs: serial
      for (int i = 0; i < n; ++i) body(i);
      return;
    }
    grow(threads - 1);
    body_ = body;
    seats_.store(threads - 1, std::memory_order_relaxed);  // workers beyond `threads` sit this job out
    error_ = nullptr;
    done_.store(0, std::memory_order_relaxed);
    const uint64_t job = job_of(word_.load(std::memory_order_relaxed)) + 1;
    word_.store(pack(job, 0, uint64_t(n)), std::memory_order_seq_cst);
    wake();
    work(job, true);
    // Items still held by workers: wait for them (they are running, or their core is busy).
    for (int spin = 0; done_.load(std::memory_order_acquire) < n; ++spin)
      if (spin < kSpins) HAIRLOD_PAUSE();
      else std::this_thread::yield();
    if (error_) std::rethrow_exception(error_);
  }

  ~Pool() {
    stop_.store(true);
    word_.fetch_add(pack(1, 0, 0));  // a new job number: every worker sees it and stops
    wake();
    for (std::thread& t : workers_) t.join();
  }

 private:
  // Claims and runs items of `job` until none is left: from the front for the caller, else the back.
  void work(uint64_t job, bool caller) {
    uint64_t w = word_.load(std::memory_order_acquire);
    while (job_of(w) == job && front_of(w) < back_of(w)) {
      const uint64_t claimed = caller ? w + (uint64_t(1) << kItemBits) : w - 1;
      if (!word_.compare_exchange_weak(w, claimed, std::memory_order_acq_rel)) continue;
      // The claim succeeded while the job had an unclaimed item, so the caller is still inside
      // run() and body_ is this job's until this item is counted done.
      in_item = true;
      try {
        body_(int(caller ? front_of(w) : back_of(w) - 1));
      } catch (...) {
        std::lock_guard<std::mutex> g(error_lock_);
        if (!error_) error_ = std::current_exception();
      }
      in_item = false;
      done_.fetch_add(1, std::memory_order_acq_rel);
      w = word_.load(std::memory_order_acquire);
    }
  }

  void worker() {
    // No job has number 0: a worker that starts late takes the current job for a new one (it finds
    // nothing left to claim), and one that starts after the pool's end sees it.
    uint64_t seen = 0;
    for (;;) {
      uint64_t w = word_.load(std::memory_order_acquire);
      const auto until = std::chrono::steady_clock::now() + kSpinTime;
      for (int spin = 0; job_of(w) == seen; ++spin) {
        HAIRLOD_PAUSE();
        w = word_.load(std::memory_order_acquire);
        if (spin % 64 == 63 && std::chrono::steady_clock::now() > until) break;
      }
      // Asleep until a new job. Counted as a sleeper before it looks at the job again (all
      // seq_cst), so a caller that saw no sleeper had published before that look.
      if (job_of(w) == seen) {
        std::unique_lock<std::mutex> lock(sleep_);
        sleepers_.fetch_add(1, std::memory_order_seq_cst);
        while (job_of(w = word_.load(std::memory_order_seq_cst)) == seen && !stop_.load()) woken_.wait(lock);
        sleepers_.fetch_sub(1, std::memory_order_seq_cst);
      }
      if (stop_.load()) return;
      seen = job_of(w);
      if (seats_.fetch_sub(1, std::memory_order_acq_rel) > 0) work(seen, false);
    }
  }

  // After a new job is published: wakes the workers asleep (none while they spin: no system call).
  void wake() {
    if (sleepers_.load(std::memory_order_seq_cst) == 0) return;
    std::lock_guard<std::mutex> lock(sleep_);
    woken_.notify_all();
  }

  void grow(int workers) {
    while (int(workers_.size()) < workers) workers_.emplace_back([this] { worker(); });
  }

  std::mutex busy_;  // one call at a time
  std::atomic<uint64_t> word_{0};
  std::mutex sleep_;  // sleeping workers wait on woken_ under it
  std::condition_variable woken_;
  std::atomic<int> sleepers_{0};
  std::atomic<int> done_{0};
  std::atomic<bool> stop_{false};
  std::atomic<int> seats_{0};
  ItemBody body_{nullptr, nullptr};
  std::mutex error_lock_;
  std::exception_ptr error_;
  std::vector<std::thread> workers_;
};

}  // namespace

void parallel_items(int threads, int n, ItemBody body) {
  if (threads <= 1 || n <= 1 || n > kMaxItems) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  Pool::get().run(threads, n, body);
}

}  // namespace hairlod
