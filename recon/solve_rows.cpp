// The velocity solvers' use of the cores (solve_rows.h).
#include "recon/solve_rows.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>

namespace wc {

namespace {
thread_local bool t_serial = false;
}  // namespace

bool serial_rows() {
  return t_serial;
}

SerialRows::SerialRows(bool on) : previous_(t_serial) {
  t_serial = t_serial || on;
}

SerialRows::~SerialRows() {
  t_serial = previous_;
}

void solve_units(int units, const std::function<void(int)>& solve) {
  if (units <= 0) return;
  const int threads = std::max(thread_count(), 1);
  const int parallel_from = units - (threads - 1);  // these units keep parallel row loops
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  parallel_for(
      0, std::min(threads, units),
      [&](int, int) {
        for (int k; (k = next.fetch_add(1)) < units;) {
          try {
            const SerialRows serial(k < parallel_from);
            solve(k);
          } catch (...) {
            next.store(units);
            const std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) error = std::current_exception();
          }
        }
      },
      1);
  if (error) std::rethrow_exception(error);
}

}  // namespace wc
