#include "core/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

namespace fs = std::filesystem;
using test_support::TempDir;

std::string error_of(const fs::path& p, std::uint64_t cap = 1 << 20) {
  try {
    read_input_file(p, cap);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(InputFile, ReadsRegularFilesOnlyAndNamesThePath) {
  TempDir d("wc_input");
  const fs::path f = d.write("a.json", "{\"a\": 1}");
  EXPECT_EQ(read_input_file(f, 100), "{\"a\": 1}");
  EXPECT_EQ(error_of(f, 3), f.string() + ": larger than 3 bytes");
  EXPECT_EQ(error_of("/dev/zero").rfind("/dev/zero: is not a regular file", 0), 0u);
  ASSERT_EQ(::mkfifo((d.path / "p").c_str(), 0600), 0);
  EXPECT_EQ(error_of(d.path / "p").rfind((d.path / "p").string() + ": is not a regular file", 0),
            0u);
  EXPECT_EQ(error_of(d.path).rfind(d.path.string() + ": is a folder", 0), 0u);
  EXPECT_EQ(error_of(d.path / "none"), (d.path / "none").string() + ": no such file");
  fs::create_symlink("l2", d.path / "l1");
  fs::create_symlink("l1", d.path / "l2");
  EXPECT_EQ(error_of(d.path / "l1"), (d.path / "l1").string() + ": a loop of symbolic links");
  fs::create_symlink("gone", d.path / "dangling");
  EXPECT_EQ(error_of(d.path / "dangling"),
            (d.path / "dangling").string() + ": a symbolic link to a missing file");
  EXPECT_EQ(error_of(f / "x"), (f / "x").string() + ": a part of the path is not a folder");
}

}  // namespace
}  // namespace wc
