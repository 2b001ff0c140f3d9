// The video module (core/media_libav.h, FFmpeg's libraries alone) against OpenCV's FFmpeg
// backend in the media module (core/media.h), the decoder recon used before: on every bundled
// clip and on the damaged and tiny videos of scripts/make-bad-videos, the same capture
// properties, the same number of frames and every frame's BGR bytes the same.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "core/media.h"
#include "core/media_libav.h"
#include "recon/video_reader.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

const fs::path kVideo = fs::path(WATERCAST_SHARED_DATA) / "video";

// Decodes `path` with both and compares; returns the number of frames (-1 when neither opens).
int compare_decoders(const fs::path& path) {
  const media::VideoModule* libav = media::video_module();
  EXPECT_NE(libav, nullptr) << "watercast_video.so did not load";
  if (!libav) return -1;
  media::VideoProps pa, pb;
  std::unique_ptr<media::VideoDecoder> a = libav->open_video(path.string(), pa);
  std::unique_ptr<media::VideoDecoder> b =
      media::module("for the test").open_video(path.string(), pb);
  EXPECT_EQ(a != nullptr, b != nullptr) << path << ": one decoder opens it, the other not";
  if (!a || !b) return -1;
  EXPECT_EQ(pa.width, pb.width) << path;
  EXPECT_EQ(pa.height, pb.height) << path;
  EXPECT_EQ(pa.frame_count, pb.frame_count) << path;
  EXPECT_EQ(pa.fps, pb.fps) << path;
  EXPECT_EQ(pa.backend, pb.backend) << path;
  int n = 0;
  for (;; ++n) {
    media::FrameView fa, fb;
    const bool ra = a->read(fa), rb = b->read(fb);
    EXPECT_EQ(ra, rb) << path << ": frame " << n + 1 << " decodes with one decoder only";
    if (!ra || !rb) break;
    EXPECT_EQ(fa.width, fb.width) << path;
    EXPECT_EQ(fa.height, fb.height) << path;
    EXPECT_EQ(fa.channels, fb.channels) << path;
    if (fa.width != fb.width || fa.height != fb.height || fa.channels != fb.channels) break;
    int rows_differing = 0;
    for (int y = 0; y < fa.height; ++y)
      if (std::memcmp(fa.data + std::size_t(y) * fa.step, fb.data + std::size_t(y) * fb.step,
                      std::size_t(fa.width) * std::size_t(fa.channels)) != 0)
        ++rows_differing;
    EXPECT_EQ(rows_differing, 0) << path << ": frame " << n + 1;
    if (rows_differing) break;
  }
  return n;
}

TEST(VideoDecoderMatch, EveryBundledClipDecodesToOpenCvsPixels) {
  struct Clip {
    const char* name;
    int frames;
  };
  for (const Clip& c : {Clip{"boiling_pot_352x288.avi", 250}, Clip{"river_boats_320x240.mp4", 150},
                        Clip{"lake_ripples_100x100.mp4", 70}, Clip{"flowing_water_100x100.mp4", 70},
                        Clip{"waterfall_128x128.mp4", 64}})
    EXPECT_EQ(compare_decoders(kVideo / c.name), c.frames) << c.name;
}

TEST(VideoDecoderMatch, DamagedAndTinyVideosAsOpenCvReadsThem) {
  test_support::TempDir dir;
  const std::string cmd = std::string(WATERCAST_SOURCE_DIR) + "/scripts/make-bad-videos '" +
                          dir.path.string() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  // Neither opens these.
  for (const char* f : {"text.mp4", "empty.mp4", "noise.avi"})
    EXPECT_EQ(compare_decoders(dir.path / f), -1) << f;
  // Both stop at the same frame of the cut files; the valid ones decode whole.
  EXPECT_GT(compare_decoders(dir.path / "truncated.mp4"), 0);
  EXPECT_GT(compare_decoders(dir.path / "truncated.avi"), 0);
  EXPECT_EQ(compare_decoders(dir.path / "one_frame.mp4"), 1);
  EXPECT_EQ(compare_decoders(dir.path / "tiny_2x2.avi"), 5);
  EXPECT_EQ(compare_decoders(dir.path / "short.mp4"), 10);
}

TEST(VideoDecoderMatch, ARotatedStreamIsLeftToOpenCvWhichTurnsItUpright) {
  test_support::TempDir dir;
  const fs::path plain = dir.path / "plain.mp4", rotated = dir.path / "rotated.mp4";
  // The rotation as a stream copy's tag: the mov muxer writes it as the display matrix.
  const std::string ff = "ffmpeg -nostdin -v error -y ";
  const std::string cmd = ff + "-f lavfi -i testsrc=size=64x48:rate=25 -frames:v 4 -c:v libx264 " +
                          "-pix_fmt yuv420p '" + plain.string() + "' && " + ff + "-i '" +
                          plain.string() + "' -c copy -metadata:s:v:0 rotate=90 '" +
                          rotated.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const media::VideoModule* libav = media::video_module();
  ASSERT_NE(libav, nullptr);
  media::VideoProps p;
  EXPECT_EQ(libav->open_video(rotated.string(), p), nullptr);
  VideoReader r(rotated);  // through the media module
  EXPECT_EQ(r.info().width, 48);
  EXPECT_EQ(r.info().height, 64);
  Field f;
  ASSERT_TRUE(r.read(f));
  EXPECT_EQ(f.width(), 48);
  EXPECT_EQ(f.height(), 64);
}

}  // namespace
}  // namespace wc
