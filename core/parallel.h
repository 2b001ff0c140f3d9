// The one parallel loop of the project (TBB underneath). Bodies get a half-open row range.
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace wc {

// Calls body(begin, end) over disjoint chunks of [begin, end), in parallel.
template <typename Body>
void parallel_for(int begin, int end, const Body& body, int grain = 8) {
  if (end <= begin) return;
  tbb::parallel_for(tbb::blocked_range<int>(begin, end, grain),
                    [&](const tbb::blocked_range<int>& r) { body(r.begin(), r.end()); });
}

// Limits the worker threads for the rest of the process (0 = all cores).
void set_thread_count(int n);
int thread_count();

}  // namespace wc
