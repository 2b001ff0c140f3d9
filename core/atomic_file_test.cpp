#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::TempDir;

TEST(AtomicFile, AppearsOnlyOnCommit) {
  TempDir d("wc_atomic");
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
  TempDir d("wc_atomic");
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
  TempDir d("wc_atomic");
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
  TempDir d("wc_atomic");
  EXPECT_THROW(AtomicFile(d.path / "nope" / "x.exr"), Error);
}

TEST(AtomicDir, ReplacesAWholeFolderOrNothing) {
  TempDir d("wc_atomic");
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

// A temporary's name fits wherever its target's fits (NAME_MAX 255): a 250-character name is
// written; a 256-character one is refused before anything is written.
TEST(AtomicFile, LongNamesGetATemporaryThatFits) {
  TempDir d("wc_atomic");
  const fs::path target = d.path / (std::string(246, 'n') + ".exr");
  {
    AtomicFile f(target);
    EXPECT_LE(f.temp().filename().string().size(), 255u);
    EXPECT_EQ(f.temp().extension(), ".exr");
    EXPECT_EQ(f.temp().filename().string().rfind(temp_prefix(target), 0), 0u);
    std::ofstream(f.temp()) << 1;
    f.commit();
  }
  EXPECT_TRUE(fs::exists(target));
  EXPECT_THROW(AtomicFile(d.path / (std::string(252, 'n') + ".exr")), Error);
  // Two long names alike but for their end do not share a temporary's prefix.
  EXPECT_NE(temp_prefix(d.path / (std::string(246, 'n') + "a.exr")),
            temp_prefix(d.path / (std::string(246, 'n') + "b.exr")));
}

TEST(AtomicDir, RefusesAFolderHoldingFilesItDidNotWrite) {
  TempDir d("wc_atomic");
  const fs::path target = d.path / "patch";
  fs::create_directories(target);
  std::ofstream(target / "thesis.txt") << "mine";
  EXPECT_THROW(AtomicDir{target}, Error);
  EXPECT_TRUE(fs::exists(target / "thesis.txt"));
  EXPECT_EQ(d.count(), 1u);
}

}  // namespace
}  // namespace wc
