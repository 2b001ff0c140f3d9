#include "core/resume_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <optional>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::TempDir;

void touch(const fs::path& p, const std::string& text = "x") {
  std::ofstream(p) << text;
}

const Json kKey = {{"scene", "a.json"}, {"frames", {1, 10}}};

TEST(ResumableDir, BuildsAtAFixedPartialNameAndCommits) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  EXPECT_EQ(partial_dir_for(target), d.path / ".out.partial");
  {
    ResumableDir dir(target, "author", kKey, false);
    EXPECT_EQ(dir.dir(), d.path / ".out.partial");
    EXPECT_FALSE(dir.resumed());
    touch(dir.dir() / "frame.0001.exr");
    touch(dir.state_path("clip"));
    EXPECT_TRUE(dir.has("frame.0001.exr"));
    EXPECT_FALSE(fs::exists(target));
    dir.commit();
  }
  EXPECT_TRUE(fs::exists(target / "frame.0001.exr"));
  EXPECT_FALSE(fs::exists(target / ".resume.clip"));  // state and manifest removed
  EXPECT_FALSE(fs::exists(target / ".resume.json"));
  EXPECT_FALSE(fs::exists(d.path / ".out.partial"));
}

TEST(ResumableDir, AnErrorLeavesNothing) {
  TempDir d("wc_resume");
  {
    ResumableDir dir(d.path / "out", "author", kKey, false);
    touch(dir.dir() / "frame.0001.exr");
  }
  EXPECT_TRUE(fs::is_empty(d.path));
}

// A killed run: the folder stays (simulated by copying it before the destructor removes it).
fs::path killed_run(const fs::path& target, const Json& key) {
  const fs::path saved = target.parent_path() / "saved";
  ResumableDir dir(target, "author", key, false);
  touch(dir.dir() / "frame.0001.exr", "done");
  touch(dir.dir() / ".frame.0002.tmp-1-2-3.exr", "half");
  fs::copy(dir.dir(), saved, fs::copy_options::recursive);
  return saved;
}

TEST(ResumableDir, ResumeKeepsCompleteFilesAndDropsTemporaries) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  fs::rename(killed_run(target, kKey), partial_dir_for(target));
  ResumableDir dir(target, "author", kKey, true);
  EXPECT_TRUE(dir.resumed());
  EXPECT_TRUE(dir.has("frame.0001.exr"));
  EXPECT_FALSE(fs::exists(dir.dir() / ".frame.0002.tmp-1-2-3.exr"));
}

TEST(ResumableDir, WithoutResumeAStalePartialIsDiscarded) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  fs::rename(killed_run(target, kKey), partial_dir_for(target));
  ResumableDir dir(target, "author", kKey, false);
  EXPECT_FALSE(dir.resumed());
  EXPECT_FALSE(dir.has("frame.0001.exr"));
}

TEST(ResumableDir, ChangedInputsAreRefusedAndThePartialKept) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  fs::rename(killed_run(target, kKey), partial_dir_for(target));
  Json other = kKey;
  other["frames"] = {1, 9};
  try {
    ResumableDir dir(target, "author", other, true);
    FAIL() << "expected a refusal";
  } catch (const Error& e) {
    EXPECT_EQ(e.exit_code(), 1);
    EXPECT_NE(std::string(e.what()).find("(frames)"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::exists(partial_dir_for(target) / "frame.0001.exr"));
  // Another command's partial folder is not resumed either: it starts over.
  ResumableDir dir(target, "recon", kKey, true);
  EXPECT_FALSE(dir.resumed());
}

TEST(ResumableDir, NothingToResumeJustRuns) {
  TempDir d("wc_resume");
  ResumableDir dir(d.path / "out", "author", kKey, true);
  EXPECT_FALSE(dir.resumed());
  dir.commit();
  EXPECT_TRUE(fs::is_directory(d.path / "out"));
}

TEST(ResumableDir, TwoRunsCannotShareTheOutput) {
  TempDir d("wc_resume");
  ResumableDir first(d.path / "out", "author", kKey, false);
  EXPECT_THROW(ResumableDir(d.path / "out", "author", kKey, false), Error);
  EXPECT_TRUE(fs::is_directory(first.dir()));
}

TEST(ResumableDir, ReplacesAnExistingTargetOnlyAtCommit) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  {
    ResumableDir first(target, "author", kKey, false);
    touch(first.dir() / "old");
    first.commit();
  }
  ResumableDir dir(target, "author", kKey, false);
  touch(dir.dir() / "new");
  EXPECT_TRUE(fs::exists(target / "old"));
  dir.commit();
  EXPECT_FALSE(fs::exists(target / "old"));
  EXPECT_TRUE(fs::exists(target / "new"));
}

// A folder holding a file watercast did not write is refused, before and at the swap, and
// the file is kept (core/owned_files.h).
TEST(ResumableDir, RefusesATargetHoldingForeignFiles) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  fs::create_directories(target / "sub");
  touch(target / "sub" / "notes.md", "mine");
  try {
    ResumableDir dir(target, "author", kKey, false);
    FAIL() << "a folder holding sub/notes.md was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sub/notes.md"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(partial_dir_for(target)));
  // Put there while a run writes: refused at the commit, the file kept.
  fs::remove_all(target);
  {
    ResumableDir first(target, "author", kKey, false);
    touch(first.dir() / "a");
    first.commit();
  }
  ResumableDir dir(target, "author", kKey, false);
  touch(dir.dir() / "b");
  touch(target / "late.txt", "mine");
  EXPECT_THROW(dir.commit(), Error);
  EXPECT_TRUE(fs::exists(target / "late.txt"));
  EXPECT_TRUE(fs::exists(target / "a"));
}

// A folder's identity (a patch's: patch.json and frames) changes when any of its files is
// touched, rewritten or added, and not when nothing changed or only a hidden temporary did.
TEST(InputIdentity, CoversEveryFileOfAFolder) {
  TempDir d("wc_identity");
  const fs::path p = d.path / "patch";
  fs::create_directories(p);
  touch(p / "patch.json", "{}");
  touch(p / "frame.0001.exr", "one");
  touch(p / "frame.0002.exr", "two");
  const Json a = input_identity(p);
  EXPECT_EQ(a.at("files"), 3);
  EXPECT_EQ(input_identity(p), a);
  touch(p / ".frame.0003.exr.tmp", "temporary");
  EXPECT_EQ(input_identity(p), a);
  // Touched: the same bytes, a later modification time.
  const auto t = fs::last_write_time(p / "frame.0002.exr");
  fs::last_write_time(p / "frame.0002.exr", t + std::chrono::seconds(5));
  const Json b = input_identity(p);
  EXPECT_NE(b, a);
  touch(p / "patch.json", "{\"frames\": 2}");  // rewritten (another size)
  const Json c = input_identity(p);
  EXPECT_NE(c, b);
  touch(p / "frame.0003.exr", "three");
  EXPECT_NE(input_identity(p), c);
  EXPECT_EQ(input_identity(p).at("files"), 4);
  // A file: its file_identity.
  EXPECT_EQ(input_identity(p / "patch.json"), file_identity(p / "patch.json"));
}

// A frame-numbered output: frame t is f.####, written as "t".
FrameFiles frame_files(int first, int last) {
  return FrameFiles{{first, last},
                    [](int t) { return std::vector<std::string>{"f." + std::to_string(t)}; }};
}
void write_frames(const fs::path& target, const Json& key, int first, int last,
                  const std::string& text, bool resume = false) {
  ResumableDir dir(target, "author", key, resume, frame_files(first, last));
  for (int t = first; t <= last; ++t) touch(dir.dir() / ("f." + std::to_string(t)), text);
  dir.commit();
}
std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
const Json kSettings = {{"scene", "a.json"}};

TEST(ResumableDir, SameSettingsMergeFramesIntoAnExistingOutput) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  write_frames(target, kSettings, 1, 12, "old");
  write_frames(target, kSettings, 15, 15, "old");
  {
    ResumableDir dir(target, "author", kSettings, false, frame_files(10, 13));
    EXPECT_EQ(format_frames(dir.kept_frames()), "1-9, 15");
    EXPECT_EQ(format_frames(dir.output_frames()), "1-13, 15");
    for (int t = 10; t <= 13; ++t) touch(dir.dir() / ("f." + std::to_string(t)), "new");
    EXPECT_EQ(read(target / "f.3"), "old");  // the target is whole until the commit
    dir.commit();
  }
  for (int t : {1, 9, 15}) EXPECT_EQ(read(target / ("f." + std::to_string(t))), "old") << t;
  for (int t : {10, 12, 13}) EXPECT_EQ(read(target / ("f." + std::to_string(t))), "new") << t;
  EXPECT_FALSE(fs::exists(target / "f.14"));
  // The record lists every frame, so a third run keeps them all.
  ResumableDir again(target, "author", kSettings, false, frame_files(14, 14));
  EXPECT_EQ(format_frames(again.kept_frames()), "1-13, 15");
}

TEST(ResumableDir, OtherSettingsAreRefusedUnlessEveryFrameIsWrittenAgain) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  write_frames(target, kSettings, 1, 6, "old");
  const Json other = {{"scene", "b.json"}};
  try {
    ResumableDir dir(target, "author", other, false, frame_files(2, 3));
    FAIL() << "merged frames of other settings";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), target.string() +
                                         ": holds frames 1-6 of other inputs (scene); this run "
                                         "writes 2-3 only: write every frame it holds or remove "
                                         "the folder");
  }
  EXPECT_FALSE(fs::exists(partial_dir_for(target)));  // refused before anything is made
  EXPECT_EQ(read(target / "f.1"), "old");
  // Writing every frame it holds replaces it as a whole.
  write_frames(target, other, 1, 8, "new");
  for (int t = 1; t <= 8; ++t) EXPECT_EQ(read(target / ("f." + std::to_string(t))), "new");
}

TEST(ResumableDir, ResumeListsTheFramesAnInterruptedRunCompleted) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out", saved = d.path / "saved";
  {
    ResumableDir dir(target, "author", kSettings, false, frame_files(1, 6));
    for (int t : {1, 2, 5}) touch(dir.dir() / ("f." + std::to_string(t)));
    touch(dir.dir() / ".f.3.tmp-1");
    fs::copy(dir.dir(), saved, fs::copy_options::recursive);
  }
  fs::rename(saved, partial_dir_for(target));
  {
    // Another range is another run: refused, as any changed input.
    EXPECT_THROW(ResumableDir(target, "author", kSettings, true, frame_files(1, 7)), Error);
  }
  ResumableDir dir(target, "author", kSettings, true, frame_files(1, 6));
  ASSERT_TRUE(dir.resumed());
  EXPECT_EQ(dir.resumed_frames(), (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(resume_summary({1, 6}, dir.resumed_frames()),
            "resume: kept frames 1-2, 5 (3-4, 6 written anew)");
}

TEST(ResumableDir, LinkKeptBringsTheKeptFramesInBeforeTheCommit) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  write_frames(target, kSettings, 1, 4, "old");
  ResumableDir dir(target, "author", kSettings, false, frame_files(2, 2));
  EXPECT_EQ(dir.kept_line(),
            target.string() + ": kept frames 1, 3-4 of the existing output, writing 2");
  EXPECT_FALSE(fs::exists(dir.dir() / "f.3"));
  dir.link_kept();
  // The same file (a hard link), so a file built from every frame can read it now.
  EXPECT_TRUE(fs::equivalent(dir.dir() / "f.3", target / "f.3"));
  EXPECT_TRUE(fs::equivalent(dir.dir() / "f.1", target / "f.1"));
  EXPECT_FALSE(fs::exists(dir.dir() / "f.2"));
  touch(dir.dir() / "f.2", "new");
  dir.link_kept();  // again: nothing changes, the new frame stays
  dir.commit();
  EXPECT_EQ(read(target / "f.2"), "new");
  EXPECT_EQ(read(target / "f.4"), "old");
  // A run that keeps nothing says nothing.
  ResumableDir whole(target, "author", kSettings, false, frame_files(1, 4));
  EXPECT_EQ(whole.kept_line(), "");
}

TEST(ResumableDir, ASeededPartialFolderIsResumed) {
  TempDir d("wc_resume");
  const fs::path target = d.path / "out";
  const fs::path p = seed_partial_dir(target, "export", kSettings, FrameRange{1, 3});
  EXPECT_EQ(p, partial_dir_for(target));
  touch(p / "f.1"), touch(p / "f.3");
  {
    // As a run killed after frames 1 and 3: resumed by the same command, key and range.
    ResumableDir dir(target, "export", kSettings, true, frame_files(1, 3));
    ASSERT_TRUE(dir.resumed());
    EXPECT_EQ(dir.resumed_frames(), (std::vector<int>{1, 3}));
  }
  seed_partial_dir(target, "export", kSettings, FrameRange{1, 3});
  EXPECT_THROW(ResumableDir(target, "export", kSettings, true, frame_files(1, 4)), Error);
}

TEST(ResumeHash, IsStable) {
  EXPECT_EQ(text_hash(""), "cbf29ce484222325");
  EXPECT_EQ(text_hash("a"), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace wc
