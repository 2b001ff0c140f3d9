#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace wc {

namespace {
std::atomic<bool> g_quiet{false};
}

void Progress::set_quiet(bool q) {
  g_quiet = q;
}
bool Progress::quiet() {
  return g_quiet;
}

Progress::Progress(std::string title, std::int64_t total)
    : title_(std::move(title)), total_(std::max<std::int64_t>(total, 1)) {
  enabled_ = !g_quiet && isatty(STDERR_FILENO);
  start_ = std::chrono::steady_clock::now();
  if (enabled_) draw(false);
}

Progress::~Progress() {
  done();
}

void Progress::update(std::int64_t n) {
  count_.fetch_add(n, std::memory_order_relaxed);
  if (!enabled_) return;
  const auto now = (std::chrono::steady_clock::now() - start_).count();
  const auto interval = std::chrono::steady_clock::duration(std::chrono::milliseconds(100)).count();
  const auto due = [&] {
    return now - last_draw_.load(std::memory_order_relaxed) > interval ||
           count_.load(std::memory_order_relaxed) >= total_;
  };
  // Checked first on the atomics alone, so an update with no redraw due never takes the mutex;
  // again under it, where the draws are serialised (the same draws as a check under the lock).
  if (!due()) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (due()) {
    last_draw_.store(now, std::memory_order_relaxed);
    draw(false);
  }
}

void Progress::done() {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mu_);
  if (finished_) return;
  finished_ = true;
  draw(true);
}

void Progress::draw(bool final) {
  const std::int64_t c = std::min<std::int64_t>(count_, total_);
  const int width = 30;
  const int filled = int(width * c / total_);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(std::size_t(filled), '=');
  bar.resize(width, ' ');
  std::fprintf(stderr, "\r%s [%s] %lld/%lld %.1fs%s", title_.c_str(), bar.c_str(), (long long)c,
               (long long)total_, secs, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace wc
