// The thread pool (core/parallel_for.h): every item once, on any thread count, also with more
// threads than cores and with calls from inside a body; exceptions reach the caller; and a call
// does not wait for a worker that another program keeps off its core (core/busy_processes.h
// makes that program).
#include "core/parallel_for.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/busy_processes.h"

using namespace hairlod;

TEST(ParallelFor, EveryItemRunsOnceOnAnyThreadCount) {
  for (const int threads : {1, 2, 3, 8}) {
    for (const int n : {0, 1, 2, 7, 1000, 100000}) {
      std::vector<std::atomic<int>> runs(static_cast<size_t>(n));
      for (int call = 0; call < 3; ++call) parallel_for(threads, n, [&](int i) { ++runs[size_t(i)]; });
      for (int i = 0; i < n; ++i) ASSERT_EQ(runs[size_t(i)].load(), 3) << threads << " threads, item " << i << " of " << n;
    }
  }
}

TEST(ParallelFor, RangesCoverEveryIndexOnceAndSmallOnesStayOnTheCaller) {
  for (const int n : {1, 5, 63, 64, 1000, 12345}) {
    std::vector<std::atomic<int>> hits(static_cast<size_t>(n));
    std::atomic<int> pieces{0}, elsewhere{0};
    const auto caller = std::this_thread::get_id();
    parallel_ranges(2, n, 64, [&](int begin, int end) {
      ++pieces;
      if (std::this_thread::get_id() != caller) ++elsewhere;
      for (int i = begin; i < end; ++i) ++hits[size_t(i)];
    });
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[size_t(i)].load(), 1) << i << " of " << n;
    if (n < 128) {
      EXPECT_EQ(pieces.load(), 1) << n;  // under two grains: one piece, on the caller
      EXPECT_EQ(elsewhere.load(), 0) << n;
    } else {
      EXPECT_GT(pieces.load(), 1) << n;
    }
  }
}

TEST(ParallelFor, ACallFromABodyRunsSeriallyAndAnExceptionReachesTheCaller) {
  std::atomic<long> sum{0};
  parallel_for(2, 16, [&](int i) { parallel_for(2, 10, [&](int j) { sum += i * 10 + j; }); });
  EXPECT_EQ(sum.load(), 159L * 160 / 2);
  std::atomic<int> ran{0};
  EXPECT_THROW(parallel_for(2, 100, [&](int i) {
                 ++ran;
                 if (i == 37) throw std::runtime_error("item 37");
               }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 100);  // the other items still ran: the call ends only when all have
  sum = 0;
  parallel_for(2, 100, [&](int i) { sum += i; });  // the pool still works after it
  EXPECT_EQ(sum.load(), 99L * 100 / 2);
}

// With every core kept busy by processes of our own, many short calls on 2 threads take about as
// long as on one: no call waits for a worker to arrive (an OpenMP region's barrier does). The
// bound is loose (3x) because the machine is shared; waiting a scheduler slice (milliseconds)
// per call would be about 100x.
TEST(ParallelFor, BusyCoresDoNotHoldACallUp) {
  const int cores = int(std::thread::hardware_concurrency());
  const auto work = [](int) {
    volatile double x = 1;
    for (int k = 0; k < 200; ++k) x = x * 1.0000001 + 0.5;
  };
  const auto time_calls = [&](int threads) {
    const auto start = std::chrono::steady_clock::now();
    for (int c = 0; c < 2000; ++c) parallel_for(threads, 8, work);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const BusyProcesses busy(std::max(1, cores));
  EXPECT_EQ(busy.count(), std::max(1, cores));
  time_calls(2);  // warm up (the pool's thread starts)
  double two = 0, one = 0;
  for (int round = 0; round < 3; ++round) two += time_calls(2), one += time_calls(1);
  EXPECT_LT(two, 3 * one) << "2 threads " << two << " s, 1 thread " << one << " s, beside " << cores << " busy processes";
}

TEST(BusyProcesses, AreGoneWhenTheObjectIs) {
  {
    const BusyProcesses busy(2);
    ASSERT_EQ(busy.count(), 2);
  }
  // Nothing of ours is left spinning: a child we did not reap would be a zombie of this process.
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
}
