#include "core/output_lock.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

// Whether a child process can lock `files` (OFD locks exclude other open file descriptions,
// of this process too; a child makes the test independent of that detail).
bool other_process_can_lock(const std::vector<fs::path>& files) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    bool locked = true;
    try {
      OutputLocks l(files);  // let go (and its lock file removed) before the exit
    } catch (const Error&) {
      locked = false;
    }
    ::_exit(locked ? 0 : 1);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(OutputLocks, ExcludeTheSameFilesOnlyAndGoAway) {
  TempDir d("wc_lock");
  const fs::path a = d.path / "f.0001.exr", b = d.path / "f.0002.exr", c = d.path / "f.0003.exr";
  {
    OutputLocks held({a, b});
    EXPECT_TRUE(fs::exists(d.path / ".watercast.lock"));
    EXPECT_FALSE(other_process_can_lock({b, c}));
    EXPECT_FALSE(other_process_can_lock({a}));
    EXPECT_TRUE(other_process_can_lock({c}));
    // Within this process too: a second OutputLocks is another open file description.
    try {
      OutputLocks again({c, b});
      FAIL() << "f.0002.exr locked twice";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("f.0002.exr: another watercast is writing it"),
                std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(d.path / ".watercast.lock"));
  EXPECT_TRUE(other_process_can_lock({a, b, c}));
  EXPECT_EQ(d.count(), 0u);
}

}  // namespace
}  // namespace wc
