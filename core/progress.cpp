#include "core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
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

Progress::Progress(std::string title, std::int64_t total, ProgressOptions options)
    : title_(std::move(title)),
      total_(std::max<std::int64_t>(total, 1)),
      options_(std::move(options)) {
  enabled_ = !g_quiet && isatty(STDERR_FILENO);
  start_ = std::chrono::steady_clock::now();
  if (enabled_) draw(false);
}

Progress::~Progress() {
  done();
}

void Progress::update(std::int64_t n, std::uint64_t work) {
  if (work) work_.fetch_add(work, std::memory_order_relaxed);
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

std::string Progress::format_duration(double seconds) {
  char buf[32];
  if (!(seconds >= 0)) seconds = 0;
  if (seconds < 59.95) {
    std::snprintf(buf, sizeof buf, "%.1fs", seconds);
  } else if (seconds < 3600) {
    const long s = std::lround(seconds);
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    const long m = std::lround(seconds / 60);
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", m / 60, m % 60);
  }
  return buf;
}

std::string Progress::format(const std::string& title, std::int64_t count, std::int64_t total,
                             double seconds, double work, const ProgressOptions& options,
                             bool final) {
  total = std::max<std::int64_t>(total, 1);
  const std::int64_t c = std::clamp<std::int64_t>(count, 0, total);
  const int width = 30;
  std::string bar(std::size_t(width * c / total), '=');
  bar.resize(width, ' ');
  std::string line = title;
  line.append(" [").append(bar).append("] ");
  line.append(std::to_string(c)).append("/").append(std::to_string(total));
  if (!options.unit.empty()) line.append(" ").append(options.unit);
  line.append(" ").append(format_duration(seconds));
  if (!options.rate_unit.empty() && seconds > 0) {
    char buf[64];
    std::snprintf(buf, sizeof buf, " %.2f %s", work / seconds * options.rate_scale,
                  options.rate_unit.c_str());
    line += buf;
  }
  // The time left at the mean rate so far; none before the first unit or at the end.
  if (!final && c > 0 && c < total)
    line.append(" ETA ").append(format_duration(seconds * double(total - c) / double(c)));
  return line;
}

void Progress::draw(bool final) {
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line =
      format(title_, count_, total_, secs, double(work_.load()), options_, final);
  // "\x1b[K" clears what a longer previous line left to the right.
  std::fprintf(stderr, "\r%s\x1b[K%s", line.c_str(), final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace wc
