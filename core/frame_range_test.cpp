#include "core/frame_range.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace wc {
namespace {

TEST(FrameRange, ParsesRangesAndSingleFrames) {
  auto r = parse_frame_range("3-17");
  EXPECT_EQ(r.first, 3);
  EXPECT_EQ(r.last, 17);
  EXPECT_EQ(r.count(), 15);
  r = parse_frame_range("5");
  EXPECT_EQ(r.first, 5);
  EXPECT_EQ(r.last, 5);
  r = parse_frame_range("1-1");
  EXPECT_EQ(r.count(), 1);
}

TEST(FrameRange, RejectsBadRangesWithUsageErrors) {
  for (const char* bad : {"", "0", "0-3", "5-2", "a-b", "1-", "-4", "3-4-5", "1.5", " 2", "-",
                          "99999999999-1", "+3"}) {
    try {
      parse_frame_range(bad, "--frames");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_EQ(e.exit_code(), 2);
      EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
    }
  }
}

TEST(FrameRange, ChecksAgainstTheFramesAvailable) {
  EXPECT_NO_THROW(check_frame_range(parse_frame_range("1-10"), 10));
  EXPECT_THROW(check_frame_range(parse_frame_range("5-11"), 10), UsageError);
}

TEST(FramePattern, ExpandsHashRuns) {
  EXPECT_EQ(expand_frame_pattern("beauty.####.exr", 7), "beauty.0007.exr");
  EXPECT_EQ(expand_frame_pattern("a/b##.png", 123), "a/b123.png");
  EXPECT_EQ(expand_frame_pattern("f.#.png", 42), "f.42.png");
  EXPECT_EQ(expand_frame_pattern("still.png", 3), "still.png");
  EXPECT_EQ(expand_frame_pattern("x.####.exr", 12345), "x.12345.exr");
  EXPECT_TRUE(has_frame_pattern("x.####.exr"));
  EXPECT_FALSE(has_frame_pattern("x.exr"));
}

TEST(FrameRange, FormatsFrameSetsAsRuns) {
  EXPECT_EQ(format_frames({}), "none");
  EXPECT_EQ(format_frames({7}), "7");
  EXPECT_EQ(format_frames({15, 3, 1, 2, 12, 4, 2}), "1-4, 12, 15");
  const auto runs = frame_runs({5, 6, 9});
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0], std::make_pair(5, 6));
  EXPECT_EQ(runs[1], std::make_pair(9, 9));
  EXPECT_EQ(frames_missing({1, 5}, {1, 2, 5}), (std::vector<int>{3, 4}));
}

TEST(FrameRange, ResumeSummarySaysWhichFramesWereKept) {
  std::vector<int> kept;
  for (int t = 1; t <= 12; ++t) kept.push_back(t);
  kept.push_back(15);
  EXPECT_EQ(resume_summary({1, 15}, kept), "resume: kept frames 1-12, 15 (13-14 written anew)");
  EXPECT_EQ(resume_summary({3, 4}, {}, "rendered"), "resume: kept no frames (3-4 rendered anew)");
  EXPECT_EQ(resume_summary({3, 4}, {3, 4}), "resume: kept frames 3-4 (none written anew)");
}

}  // namespace
}  // namespace wc
