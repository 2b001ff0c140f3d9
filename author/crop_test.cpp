// Cropping in space and time: exact values on a synthetic patch whose every value encodes its
// channel, position and frame.
#include "author/crop.h"

#include <gtest/gtest.h>

#include "author/test_water.h"

namespace wc {
namespace {

using test::error_of;

double code(int c, int x, int y, int t) {
  return c * 1e6 + t * 1e4 + y * 100 + x;
}

PatchSourcePtr coded(int w, int h, int frames) {
  return test::synthetic_patch(w, h, frames, 25, code);
}

TEST(Crop, CutsRegionAndFrames) {
  auto src = coded(20, 15, 12);
  auto c = make_crop(src, 3, 4, 10, 6, 5, 4);
  ASSERT_EQ(c->width(), 10);
  ASSERT_EQ(c->height(), 6);
  ASSERT_EQ(c->frames(), 4);
  EXPECT_EQ(c->fps(), 25);
  for (int t = 1; t <= 4; ++t) {
    const PatchFrame f = c->frame(t);
    for (int ch = 0; ch < kPatchChannels; ++ch)
      for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 10; ++x)
          ASSERT_EQ(channel(f, ch)(x, y), float(code(ch, x + 3, y + 4, t + 4)));
  }
}

TEST(Crop, ZeroFramesMeansToTheEnd) {
  auto c = make_crop(coded(8, 8, 12), 0, 0, 8, 8, 10);
  EXPECT_EQ(c->frames(), 3);
  EXPECT_EQ(c->frame(3).height(2, 1), float(code(0, 2, 1, 12)));
}

TEST(Crop, TimeOnlyCropPassesFramesThrough) {
  auto src = coded(8, 8, 12);
  auto c = make_crop(src, 0, 0, 8, 8, 4, 5);
  PatchFrame scratch, s2;
  EXPECT_EQ(&c->frame_view(2, scratch), &src->frame_view(5, s2));
}

TEST(Crop, StatsAreThoseOfTheCroppedFrames) {
  auto src = test::pot_patch(70, 90, 64, 48, 1, 40);
  auto c = make_crop(src, 10, 5, 30, 20, 11, 20);
  const PatchStats direct = compute_patch_stats(*src, 11, 30);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) {
      EXPECT_NEAR(c->stats().mean.sfs(x, y), direct.mean.sfs(x + 10, y + 5), 1e-6);
      EXPECT_NEAR(c->stats().stddev.height(x, y), direct.stddev.height(x + 10, y + 5), 1e-6);
    }
}

TEST(Crop, RejectsWhatDoesNotFit) {
  auto src = coded(20, 15, 12);
  EXPECT_EQ(error_of([&] { make_crop(src, 15, 0, 10, 5); }),
            "crop 10x5 at 15,0 does not fit the patch (20x15 px)");
  EXPECT_EQ(error_of([&] { make_crop(src, -1, 0, 10, 5); }),
            "crop 10x5 at -1,0 does not fit the patch (20x15 px)");
  EXPECT_EQ(error_of([&] { make_crop(src, 0, 0, 0, 5); }), "crop size 0x5 must be at least 1x1");
  EXPECT_EQ(error_of([&] { make_crop(src, 0, 0, 5, 5, 13); }),
            "crop first frame 13 is outside the patch's frames 1-12");
  EXPECT_EQ(error_of([&] { make_crop(src, 0, 0, 5, 5, 10, 5); }),
            "crop frames 10-14 go past the patch's last frame (12)");
  EXPECT_EQ(error_of([&] { make_crop(src, 0, 0, 5, 5, 1, -2); }),
            "crop frame count -2 is negative");
  EXPECT_EQ(error_of([&] { make_crop(src, 0, 0, 5, 5)->frame(13); }), "frame 13 out of range 1-12");
}

}  // namespace
}  // namespace wc
