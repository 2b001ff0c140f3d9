#include "core/parallel.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace wc {

namespace {
std::unique_ptr<tbb::global_control> g_control;
int g_threads = 0;
}  // namespace

void set_thread_count(int n) {
  g_control.reset();
  g_threads = n;
  if (n > 0)
    g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      std::size_t(n));
}

int thread_count() {
  return g_threads > 0 ? g_threads : tbb::info::default_concurrency();
}

// Chunks of `grain` handed out by an atomic counter to thread_count() threads (this one and
// the others it starts); the first exception is rethrown after all have joined, as TBB does.
void parallel_for_threads(int begin, int end, int grain,
                          const std::function<void(int, int)>& body) {
  grain = std::max(grain, 1);
  const int chunks = (end - begin + grain - 1) / grain;
  const int threads = std::min(std::max(thread_count(), 1), chunks);
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  const auto work = [&] {
    for (int c; (c = next.fetch_add(1)) < chunks;) {
      try {
        body(begin + c * grain, std::min(end, begin + (c + 1) * grain));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace wc
