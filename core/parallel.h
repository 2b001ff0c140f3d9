// The one parallel loop of the project (TBB underneath). Bodies get a half-open row range.
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <functional>

// ThreadSanitizer cannot see the synchronisation inside Debian's uninstrumented libtbb: every
// parallel_for reports races on TBB's own task objects (start_for, blocked_range), which would
// bury a real race in our bodies. Built with TSan, parallel_for therefore runs its chunks on
// plain std::threads it starts and joins (synchronisation TSan sees), so what it reports is
// about our code (docs/reliability.md, ThreadSanitizer).
#if defined(__SANITIZE_THREAD__)
#define WATERCAST_TSAN_PARALLEL 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define WATERCAST_TSAN_PARALLEL 1
#endif
#endif

namespace wc {

// The ThreadSanitizer build's parallel_for (core/parallel.cpp).
void parallel_for_threads(int begin, int end, int grain, const std::function<void(int, int)>& body);

// Calls body(begin, end) over disjoint chunks of [begin, end), in parallel.
template <typename Body>
void parallel_for(int begin, int end, const Body& body, int grain = 8) {
  if (end <= begin) return;
#ifdef WATERCAST_TSAN_PARALLEL
  parallel_for_threads(begin, end, grain, body);
#else
  tbb::parallel_for(tbb::blocked_range<int>(begin, end, grain),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
#endif
}

// Runs a() and b() in parallel and returns when both have finished; the first exception is
// rethrown. Under ThreadSanitizer the two run on this thread and one std::thread.
template <typename A, typename B>
void parallel_invoke(const A& a, const B& b) {
#ifdef WATERCAST_TSAN_PARALLEL
  parallel_for_threads(0, 2, 1, [&](int i, int) {
    if (i == 0)
      a();
    else
      b();
  });
#else
  tbb::parallel_invoke(a, b);
#endif
}

// Limits the worker threads for the rest of the process (0 = all cores).
void set_thread_count(int n);
int thread_count();

}  // namespace wc
