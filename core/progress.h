// A progress reporter: draws a bar on stderr when stderr is a terminal, silent otherwise or
// when quiet. update() is thread-safe and lock-free unless a redraw is due (at most every
// 100 ms, and each update once the count reaches the total). The line shows the count, the
// seconds so far, an estimate of the time left (ETA, from the mean rate so far) and, when the
// options name one, the unit of the count and a rate of the work reported with update()
// (e.g. "frame 3 [=====     ] 120/480 tiles 2.1s 1.25 Mrays/s ETA 6.3s").
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace wc {

// Wall-clock seconds since construction or the last restart(), for the stage times that
// reports give.
class Stopwatch {
 public:
  Stopwatch() : t0_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  void restart() { t0_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point t0_;
};

struct ProgressOptions {
  std::string unit;       // after the count ("tiles"); empty: none
  std::string rate_unit;  // "Mrays/s": shows work / seconds * rate_scale; empty: no rate
  double rate_scale = 1.0;
};

class Progress {
 public:
  Progress(std::string title, std::int64_t total, ProgressOptions options = {});
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // n more of the total done, and `work` more units of the rated work (rays).
  void update(std::int64_t n = 1, std::uint64_t work = 0);
  void done();
  std::int64_t count() const { return count_.load(std::memory_order_relaxed); }
  std::uint64_t work() const { return work_.load(std::memory_order_relaxed); }

  // One line of the bar (without the carriage return): a pure function, for tests.
  static std::string format(const std::string& title, std::int64_t count, std::int64_t total,
                            double seconds, double work, const ProgressOptions& options,
                            bool final);
  // "4.2s", "2m05s", "1h02m".
  static std::string format_duration(double seconds);

  // Global switch set by --quiet.
  static void set_quiet(bool q);
  static bool quiet();

 private:
  void draw(bool final);
  std::string title_;
  std::int64_t total_;
  ProgressOptions options_;
  std::atomic<std::int64_t> count_{0};
  std::atomic<std::uint64_t> work_{0};
  bool enabled_;
  bool finished_ = false;  // under mu_
  std::mutex mu_;          // serialises the draws (and done())
  std::chrono::steady_clock::time_point start_;
  // The last draw, in steady_clock ticks since start_: read without the lock to skip the
  // mutex when no redraw is due, written under it.
  std::atomic<std::chrono::steady_clock::rep> last_draw_{0};
};

}  // namespace wc
