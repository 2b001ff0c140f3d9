#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"

namespace wc {
namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("wc_atomic_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(rand()));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::size_t count() const {
    std::size_t n = 0;
    for (auto& e : fs::directory_iterator(path)) (void)e, ++n;
    return n;
  }
};

TEST(AtomicFile, AppearsOnlyOnCommit) {
  TempDir d;
  const fs::path target = d.path / "out.exr";
  {
    AtomicFile f(target);
    EXPECT_EQ(f.temp().extension(), ".exr");
    std::ofstream(f.temp()) << "data";
    EXPECT_FALSE(fs::exists(target));
    f.commit();
  }
  EXPECT_TRUE(fs::exists(target));
  EXPECT_EQ(d.count(), 1u);
}

TEST(AtomicFile, LeavesNothingWhenAbandoned) {
  TempDir d;
  const fs::path target = d.path / "out.txt";
  try {
    AtomicFile f(target);
    std::ofstream(f.temp()) << "partial";
    throw Error("simulated failure");
  } catch (const Error&) {
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(d.count(), 0u);
}

TEST(AtomicFile, KeepsTheOldFileUntilCommit) {
  TempDir d;
  const fs::path target = d.path / "keep.txt";
  std::ofstream(target) << "old";
  {
    AtomicFile f(target);
    std::ofstream(f.temp()) << "new";
  }
  std::ifstream in(target);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "old");
}

TEST(AtomicFile, RejectsMissingOutputFolder) {
  TempDir d;
  EXPECT_THROW(AtomicFile(d.path / "nope" / "x.exr"), Error);
}

TEST(AtomicDir, ReplacesAWholeFolderOrNothing) {
  TempDir d;
  const fs::path target = d.path / "patch";
  {
    AtomicDir dir(target);
    std::ofstream(dir.temp() / "a") << 1;
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(d.count(), 0u);
  {
    AtomicDir dir(target);
    std::ofstream(dir.temp() / "a") << 1;
    dir.commit();
  }
  {
    AtomicDir dir(target);
    std::ofstream(dir.temp() / "b") << 2;
    dir.commit();
  }
  EXPECT_TRUE(fs::exists(target / "b"));
  EXPECT_FALSE(fs::exists(target / "a"));
  EXPECT_EQ(d.count(), 1u);
}

}  // namespace
}  // namespace wc
