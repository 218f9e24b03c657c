#pragma once
// parallel_for(threads, n, body): body(i) for every i in [0, n), on the
// calling thread and up to threads - 1 workers of one process-wide pool.
//
// Why not an OpenMP region: its end is a barrier that every thread of the
// team must reach, so on a machine where another program keeps a core busy
// the region waits for the worker that core runs only part of the time
// (Table 1's 100 clusters with scalp contact: 5.3 ms a frame on 2 threads
// against 2.7 on one, with a busy loop beside it). Here the items are
// claimed one at a time from one atomic word, by the caller too (from the
// front; workers from the back, so each thread meets much the same items
// from call to call), and the call returns when every item is done, not
// when every worker has come: a worker that wakes late finds nothing left,
// and the caller has done its share. Only an item a worker holds while it
// is descheduled is waited for. Workers spin for 1 ms after their last item
// (a substep's loops follow each other closer than that), then sleep on a
// condition variable, so an idle pool takes no core's time. On its own this
// still loses to one thread beside a busy process on some rows: the
// stepper's choice of threads per frame (sim/scene/thread_choice.h) is the
// other half.
//
// Items may run in any order and on any thread; a body writes only what its
// item owns, so results do not depend on the threads. A call from inside a
// body, or while another thread's call runs, runs serially. An exception
// from a body is rethrown on the caller once every item has ended.
#include <algorithm>
#include <type_traits>

namespace hairlod {

// The body as a pointer and a call, not a std::function: no allocation per call.
struct ItemBody {
  void* object;
  void (*call)(void* object, int item);
  void operator()(int item) const { call(object, item); }
};

void parallel_items(int threads, int n, ItemBody body);

template <class F>
void parallel_for(int threads, int n, F&& body) {
  using Body = std::remove_reference_t<F>;
  if (threads <= 1 || n <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  parallel_items(threads, n, {const_cast<void*>(static_cast<const void*>(&body)),
                              [](void* o, int i) { (*static_cast<Body*>(o))(i); }});
}

// [0, n) cut into up to kPiecesPerThread x threads ranges of about equal length, none shorter
// than `grain` (so a small n runs serially, on the caller: waking a worker costs more than a few
// items): body(begin, end) for each. Many small pieces, so that the piece a late worker holds is
// a small part of the whole.
constexpr int kPiecesPerThread = 8;
template <class F>
void parallel_ranges(int threads, int n, int grain, F&& body) {
  const int pieces = threads <= 1 ? 1 : std::min(n / std::max(grain, 1), kPiecesPerThread * threads);
  if (pieces <= 1) {
    if (n > 0) body(0, n);
    return;
  }
  parallel_for(threads, pieces, [&](int k) { body(int((long long)n * k / pieces), int((long long)n * (k + 1) / pieces)); });
}

}  // namespace hairlod
