#include "core/progress.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <cstdio>
#include <regex>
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
  // The first draw (at construction), a draw for each update at the total, the final line.
  const std::regex line(R"(\rframes \[( *)\] 0/4 \d+\.\ds)"
                        R"((\rframes \[=+ *\] [1-4]/4 \d+\.\ds)*)"
                        R"(\rframes \[={30}\] 4/4 \d+\.\ds\r?\n)");
  EXPECT_TRUE(std::regex_match(out, line)) << out;
  EXPECT_NE(out.find("\rframes [==============================] 4/4 "), std::string::npos);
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
