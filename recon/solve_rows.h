// How the velocity solvers use the cores (docs/recon_pipeline.md, "Speed"). A window's frame
// pairs are solved in parallel, each pair on one thread: its row loops (the multigrid's
// sweeps, residuals and transfers, the system's build, the rebuild of eq. 3.40) then run
// straight through instead of forking and joining ~250 times a pair, and a thread waiting in
// one of them never picks up another pair's solve (TBB's work stealing), which needed a fresh
// solver workspace. Only the last pairs, which the other threads may finish before, keep their
// row loops parallel, so no core idles at a window's end. Every row loop computes each row
// the same way whichever thread runs it and however the rows are cut, so the result does not
// depend on any of this.
#pragma once
#include <functional>

#include "core/parallel.h"

namespace wc {

// True inside a SerialRows scope on this thread.
bool serial_rows();

// While alive (and `on`), solver_rows runs on the calling thread.
class SerialRows {
 public:
  explicit SerialRows(bool on = true);
  ~SerialRows();
  SerialRows(const SerialRows&) = delete;
  SerialRows& operator=(const SerialRows&) = delete;

 private:
  bool previous_;
};

// parallel_for, or body(begin, end) on this thread inside a SerialRows scope.
template <typename Body>
void solver_rows(int begin, int end, const Body& body, int grain = 8) {
  if (end <= begin) return;
  if (serial_rows())
    body(begin, end);
  else
    parallel_for(begin, end, body, grain);
}

// solve(k) for k in [0, units), in parallel, each on one thread (inside SerialRows) but for
// the last thread_count() - 1 units, whose row loops stay parallel. Units are taken in
// increasing order; the first exception stops the others taking new units and is rethrown.
void solve_units(int units, const std::function<void(int)>& solve);

}  // namespace wc
