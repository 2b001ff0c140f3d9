// A progress reporter: draws a bar on stderr when stderr is a terminal, silent otherwise or
// when quiet. update() is thread-safe and lock-free unless a redraw is due (at most every
// 100 ms, and each update once the count reaches the total).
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

class Progress {
 public:
  Progress(std::string title, std::int64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(std::int64_t n = 1);
  void done();
  std::int64_t count() const { return count_.load(std::memory_order_relaxed); }

  // Global switch set by --quiet.
  static void set_quiet(bool q);
  static bool quiet();

 private:
  void draw(bool final);
  std::string title_;
  std::int64_t total_;
  std::atomic<std::int64_t> count_{0};
  bool enabled_;
  bool finished_ = false;  // under mu_
  std::mutex mu_;          // serialises the draws (and done())
  std::chrono::steady_clock::time_point start_;
  // The last draw, in steady_clock ticks since start_: read without the lock to skip the
  // mutex when no redraw is due, written under it.
  std::atomic<std::chrono::steady_clock::rep> last_draw_{0};
};

}  // namespace wc
