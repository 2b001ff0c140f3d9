#include "core/progress.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace wc {
namespace {

// Runs body with stderr on a pseudo-terminal (so Progress draws) and returns what it wrote.
template <typename Body>
std::string terminal_output(Body body) {
  int master = -1, slave = -1;
  if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) {
    ADD_FAILURE() << "openpty failed: no pseudo-terminal to draw on";
    return {};
  }
  std::fflush(stderr);
  const int saved = dup(STDERR_FILENO);
  dup2(slave, STDERR_FILENO);
  body();
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  close(slave);
  fcntl(master, F_SETFL, O_NONBLOCK);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = read(master, buf, sizeof buf)) > 0;) out.append(buf, std::size_t(n));
  close(master);
  return out;
}

TEST(Progress, CountsUpdatesFromManyThreads) {
  Progress p("count", 8 * 10000);
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 10000; ++i) p.update();
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(p.count(), 80000);
}

// Reads `what` at `i` (advancing past it) or fails.
bool take(const std::string& s, std::size_t& i, const std::string& what) {
  if (s.compare(i, what.size(), what) != 0) return false;
  i += what.size();
  return true;
}
// Reads N.Ns (one or more digits, a point, one digit, "s").
bool take_seconds(const std::string& s, std::size_t& i) {
  const std::size_t start = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  return i > start && take(s, i, ".") && i < s.size() &&
         std::isdigit(static_cast<unsigned char>(s[i++])) && take(s, i, "s");
}
// Reads c repeated: at least `least` times, exactly `exactly` times when it is not -1.
bool take_run(const std::string& s, std::size_t& i, char c, int least, int exactly = -1) {
  int n = 0;
  while (i < s.size() && s[i] == c) ++i, ++n;
  return n >= least && (exactly < 0 || n == exactly);
}
// The bar's lines: "\rframes [   ] 0/4 T\e[K" first, then any number of
// "\rframes [==  ] k/4 T( ETA T)?\e[K" (k 1-4), and last "\rframes [30 x =] 4/4 T\e[K" with
// the end of the line ("\r?\n"); T seconds with one decimal.
bool bar_lines_match(const std::string& s) {
  std::size_t i = 0;
  if (!(take(s, i, "\rframes [") && take_run(s, i, ' ', 0) && take(s, i, "] 0/4 ") &&
        take_seconds(s, i) && take(s, i, "\x1b[K")))
    return false;
  for (;;) {
    const std::size_t line = i;
    std::size_t j = i;
    // The last line: a full bar at 4/4 and the end of the output.
    if (take(s, j, "\rframes [") && take_run(s, j, '=', 30, 30) && take(s, j, "] 4/4 ") &&
        take_seconds(s, j) && take(s, j, "\x1b[K")) {
      std::size_t k = j;
      take(s, k, "\r");  // optional before the newline
      if (take(s, k, "\n") && k == s.size()) return true;
    }
    i = line;
    if (!(take(s, i, "\rframes [") && take_run(s, i, '=', 1) && take_run(s, i, ' ', 0) &&
          take(s, i, "] ") && i < s.size() && s[i] >= '1' && s[i] <= '4' && (++i, true) &&
          take(s, i, "/4 ") && take_seconds(s, i)))
      return false;
    std::size_t e = i;
    if (take(s, e, " ETA ") && take_seconds(s, e)) i = e;
    if (!take(s, i, "\x1b[K")) return false;
  }
}

TEST(Progress, DrawsTheBarOnATerminal) {
  const bool was_quiet = Progress::quiet();
  Progress::set_quiet(false);
  const std::string out = terminal_output([] {
    Progress p("frames", 4);
    for (int i = 0; i < 4; ++i) p.update();
    p.done();
    p.done();  // once only
  });
  Progress::set_quiet(was_quiet);
  // The first draw (at construction), a draw for each update at the total (with an ETA until
  // the last), the final line; each line clears the rest of the terminal line.
  EXPECT_TRUE(bar_lines_match(out)) << out;
  EXPECT_NE(out.find("\rframes [==============================] 4/4 "), std::string::npos);
}

TEST(Progress, FormatsUnitRateAndTimeLeft) {
  const ProgressOptions tiles{"tiles", "Mrays/s", 1e-6};
  // 120 of 480 tiles in 2 s with 2.5 M rays: 1.25 Mrays/s; the rest at the same pace: 6 s.
  EXPECT_EQ(Progress::format("frame 3", 120, 480, 2.0, 2.5e6, tiles, false),
            "frame 3 [=======                       ] 120/480 tiles 2.0s 1.25 Mrays/s ETA 6.0s");
  // The final line: no ETA.
  EXPECT_EQ(Progress::format("frame 3", 480, 480, 8.0, 1e7, tiles, true),
            "frame 3 [==============================] 480/480 tiles 8.0s 1.25 Mrays/s");
  // Before the first tile there is no estimate; nor a rate at 0 s.
  EXPECT_EQ(Progress::format("f", 0, 10, 0.0, 0, tiles, false),
            "f [                              ] 0/10 tiles 0.0s");
  // Without options: the count and the time (the other verbs' bars), and the ETA.
  EXPECT_EQ(Progress::format("author", 1, 4, 10.0, 0, {}, false),
            "author [=======                       ] 1/4 10.0s ETA 30.0s");
  // Minutes and hours, a count past the total clamped.
  EXPECT_EQ(Progress::format("x", 1, 121, 30.0, 0, {}, false),
            "x [                              ] 1/121 30.0s ETA 1h00m");
  EXPECT_EQ(Progress::format_duration(125.2), "2m05s");
  EXPECT_EQ(Progress::format_duration(59.9), "59.9s");
  EXPECT_EQ(Progress::format_duration(60.0), "1m00s");
  EXPECT_EQ(Progress::format("x", 7, 5, 1.0, 0, {}, true),
            "x [==============================] 5/5 1.0s");
}

TEST(Progress, AddsTheWorkOfEveryThread) {
  Progress p("rays", 4 * 1000, {"tiles", "Mrays/s", 1e-6});
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) p.update(1, 3);
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(p.count(), 4000);
  EXPECT_EQ(p.work(), 12000u);
}

TEST(Progress, QuietOrNotATerminalWritesNothing) {
  const bool was_quiet = Progress::quiet();
  Progress::set_quiet(true);
  const std::string out = terminal_output([] {
    Progress p("frames", 2);
    p.update(2);
  });
  Progress::set_quiet(was_quiet);
  EXPECT_EQ(out, "");
}

}  // namespace
}  // namespace wc
