// Video input on the real clips of ../shared/data/video and on damaged copies of them.
#include "recon/video_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/error.h"
#include "tests/support/errors.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::error_of;

using test_support::TempDir;

namespace fs = std::filesystem;

const fs::path kVideo = fs::path(WATERCAST_SHARED_DATA) / "video";

void copy_prefix(const fs::path& from, const fs::path& to, std::size_t bytes) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> buf(bytes);
  in.read(buf.data(), std::streamsize(bytes));
  std::ofstream out(to, std::ios::binary);
  out.write(buf.data(), in.gcount());
}

TEST(VideoReader, OpensEveryClipWithItsSizeRateAndCount) {
  struct Clip {
    const char* name;
    int w, h, frames;
    double fps;
  };
  for (const Clip& c : {Clip{"boiling_pot_352x288.avi", 352, 288, 250, 25},
                        Clip{"river_boats_320x240.mp4", 320, 240, 150, 25},
                        Clip{"lake_ripples_100x100.mp4", 100, 100, 70, 10},
                        Clip{"flowing_water_100x100.mp4", 100, 100, 70, 10},
                        Clip{"waterfall_128x128.mp4", 128, 128, 64, 20}}) {
    VideoReader r(kVideo / c.name);
    EXPECT_EQ(r.info().width, c.w) << c.name;
    EXPECT_EQ(r.info().height, c.h) << c.name;
    EXPECT_NEAR(r.info().fps, c.fps, 1e-6) << c.name;
    EXPECT_EQ(r.info().reported_frames, c.frames) << c.name;
    EXPECT_EQ(count_video_frames(kVideo / c.name), c.frames) << c.name;
  }
}

TEST(VideoReader, FramesAreLuminanceInUnitRangeAndChangeOverTime) {
  VideoReader r(kVideo / "boiling_pot_352x288.avi");
  Field a, b;
  ASSERT_TRUE(r.read(a));
  ASSERT_TRUE(r.read(b));
  EXPECT_EQ(r.position(), 2);
  ASSERT_EQ(a.width(), 352);
  ASSERT_EQ(a.height(), 288);
  float lo = 1, hi = 0;
  double diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    lo = std::min(lo, a.data()[i]);
    hi = std::max(hi, a.data()[i]);
    diff += std::abs(a.data()[i] - b.data()[i]);
  }
  EXPECT_GE(lo, 0.0f);
  EXPECT_LE(hi, 1.0f);
  EXPECT_GT(hi - lo, 0.5f);                  // a real picture, not a flat frame
  EXPECT_GT(diff / double(a.size()), 1e-3);  // boiling water moves
}

TEST(VideoReader, Rec601LuminanceOfPureColours) {
  const unsigned char bgr[] = {0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255};
  const Field f = bgr_to_luminance(bgr, 4, 1, sizeof bgr);
  EXPECT_NEAR(f(0, 0), 0.299f, 1e-6);  // red
  EXPECT_NEAR(f(1, 0), 0.587f, 1e-6);  // green
  EXPECT_NEAR(f(2, 0), 0.114f, 1e-6);  // blue
  EXPECT_NEAR(f(3, 0), 1.0f, 1e-6);    // white
}

TEST(VideoReader, RangeReadsTheSameFramesAsReadingFromTheStart) {
  const fs::path clip = kVideo / "waterfall_128x128.mp4";
  std::vector<Field> all;
  read_video_frames(*std::make_unique<VideoReader>(clip), std::nullopt, [&](int t, const Field& f) {
    EXPECT_EQ(t, int(all.size()) + 1);
    all.push_back(f);
  });
  ASSERT_EQ(all.size(), 64u);
  VideoReader r(clip);
  std::vector<int> seen;
  const FrameRange got = read_video_frames(r, FrameRange{10, 14}, [&](int t, const Field& f) {
    seen.push_back(t);
    for (std::size_t i = 0; i < f.size(); ++i)
      ASSERT_EQ(f.data()[i], all[std::size_t(t - 1)].data()[i]) << "frame " << t;
  });
  EXPECT_EQ(got.first, 10);
  EXPECT_EQ(got.last, 14);
  EXPECT_EQ(seen, (std::vector<int>{10, 11, 12, 13, 14}));
}

TEST(VideoReader, RangePastTheEndIsAUsageErrorWithTheCount) {
  VideoReader r(kVideo / "lake_ripples_100x100.mp4");
  int code = 0;
  const std::string e = error_of(
      [&] {
        read_video_frames(r, FrameRange{60, 71}, [](int, const Field&) {});
      },
      &code);
  EXPECT_EQ(code, 2);
  EXPECT_NE(e.find("--frames"), std::string::npos) << e;
  EXPECT_NE(e.find("70 frames"), std::string::npos) << e;
}

TEST(VideoReader, RejectsMissingFolderEmptyAndNonVideoFiles) {
  TempDir tmp("wc_video_test");
  const fs::path empty = tmp.path / "empty.mp4", text = tmp.path / "notes.mp4";
  std::ofstream(empty).close();
  std::ofstream(text) << "this is not a video\n";
  struct Case {
    fs::path path;
    const char* says;
  };
  for (const Case& c :
       {Case{tmp.path / "missing.mp4", "no such file"}, Case{tmp.path, "is a folder"},
        Case{empty, "empty"}, Case{text, "not a video"}}) {
    int code = 0;
    const std::string e = error_of([&] { VideoReader r(c.path); }, &code);
    EXPECT_EQ(code, 1) << c.path;
    EXPECT_NE(e.find(c.path.string()), std::string::npos) << e;
    EXPECT_NE(e.find(c.says), std::string::npos) << e;
  }
}

TEST(VideoReader, TruncatedFileSaysHowManyFramesWereRead) {
  TempDir tmp("wc_video_test");
  const fs::path src = kVideo / "boiling_pot_352x288.avi";
  const fs::path cut = tmp.path / "cut.avi";
  copy_prefix(src, cut, fs::file_size(src) / 3);
  VideoReader r(cut);
  EXPECT_EQ(r.info().reported_frames, 250);  // the AVI header still claims the whole clip
  int frames = 0, code = 0;
  const std::string e = error_of(
      [&] { read_video_frames(r, std::nullopt, [&](int, const Field&) { ++frames; }); }, &code);
  EXPECT_EQ(code, 1);
  EXPECT_GT(frames, 10);
  EXPECT_LT(frames, 250);
  EXPECT_NE(e.find("truncated"), std::string::npos) << e;
  EXPECT_NE(e.find("after " + std::to_string(frames) + " frames"), std::string::npos) << e;
  EXPECT_NE(e.find(cut.string()), std::string::npos) << e;
  // A range inside the decodable part still reads; one beyond it fails the same way.
  VideoReader r2(cut);
  int n = 0;
  read_video_frames(r2, FrameRange{2, 5}, [&](int, const Field&) { ++n; });
  EXPECT_EQ(n, 4);
  VideoReader r3(cut);
  const std::string e3 = error_of([&] {
    read_video_frames(r3, FrameRange{1, 250}, [](int, const Field&) {});
  });
  EXPECT_NE(e3.find("truncated"), std::string::npos) << e3;
}

}  // namespace
}  // namespace wc
