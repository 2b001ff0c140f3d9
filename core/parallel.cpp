#include "core/parallel.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <memory>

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

int thread_count() { return g_threads > 0 ? g_threads : tbb::info::default_concurrency(); }

}  // namespace wc
