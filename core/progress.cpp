#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace wc {

namespace {
std::atomic<bool> g_quiet{false};
}

void Progress::set_quiet(bool q) { g_quiet = q; }
bool Progress::quiet() { return g_quiet; }

Progress::Progress(std::string title, std::int64_t total)
    : title_(std::move(title)), total_(std::max<std::int64_t>(total, 1)) {
  enabled_ = !g_quiet && isatty(STDERR_FILENO);
  start_ = last_draw_ = std::chrono::steady_clock::now();
  if (enabled_) draw(false);
}

Progress::~Progress() { done(); }

void Progress::update(std::int64_t n) {
  count_ += n;
  if (!enabled_) return;
  auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mu_);
  if (now - last_draw_ > std::chrono::milliseconds(100) || count_ >= total_) {
    last_draw_ = now;
    draw(false);
  }
}

void Progress::done() {
  if (!enabled_ || finished_) return;
  std::lock_guard<std::mutex> lock(mu_);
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
