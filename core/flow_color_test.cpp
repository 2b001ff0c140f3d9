// Middlebury flow colour coding: the wheel's table, known colours at known angles, white
// for zero flow, black for unknown flow, normalisation by the maximum radius.
#include "core/flow_color.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/flo_io.h"

namespace wc {
namespace {

Rgb8 wheel_colour(int k) {
  const auto& c = flow_color_wheel()[k];
  return {std::uint8_t(c[0]), std::uint8_t(c[1]), std::uint8_t(c[2])};
}

TEST(FlowColor, WheelSegments) {
  const auto& w = flow_color_wheel();
  EXPECT_EQ(w[0], (std::array<int, 3>{255, 0, 0}));     // red
  EXPECT_EQ(w[15], (std::array<int, 3>{255, 255, 0}));  // yellow starts YG
  EXPECT_EQ(w[21], (std::array<int, 3>{0, 255, 0}));    // green starts GC
  EXPECT_EQ(w[25], (std::array<int, 3>{0, 255, 255}));  // cyan starts CB
  EXPECT_EQ(w[36], (std::array<int, 3>{0, 0, 255}));    // blue starts BM
  EXPECT_EQ(w[49], (std::array<int, 3>{255, 0, 255}));  // magenta starts MR
  EXPECT_EQ(w[14], (std::array<int, 3>{255, 238, 0}));  // 255·14/15
  EXPECT_EQ(w[54], (std::array<int, 3>{255, 0, 43}));   // 255 − 255·5/6 (integer division)
}

TEST(FlowColor, KnownAngles) {
  // (1,0): a = atan2(−0, −1)/π = −1 → wheel position 0, red.
  EXPECT_EQ(flow_color(1, 0), (Rgb8{255, 0, 0}));
  EXPECT_EQ(flow_color(1, -0.0f), (Rgb8{255, 0, 0}));
  // (−1,0): a = 0 → position 27 exactly.
  EXPECT_EQ(flow_color(-1, 0), wheel_colour(27));
  // (0,−1): a = atan2(1, 0)/π = 0.5 → position 40.5, halfway between colours 40 and 41.
  const Rgb8 up = flow_color(0, -1);
  const auto& w = flow_color_wheel();
  for (int b = 0; b < 3; ++b) {
    const int want = int(255.0f * (0.5f * w[40][b] / 255.0f + 0.5f * w[41][b] / 255.0f));
    EXPECT_NEAR((&up.r)[b], want, 1) << b;
  }
  // (0,1): a = −0.5 → position 13.5, between colours 13 (255,221,0) and 14 (255,238,0).
  const Rgb8 down = flow_color(0, 1);
  EXPECT_EQ(down.r, 255);
  EXPECT_NEAR(down.g, 229, 1);
  EXPECT_EQ(down.b, 0);
}

TEST(FlowColor, SaturationAndOutOfRange) {
  EXPECT_EQ(flow_color(0, 0), (Rgb8{255, 255, 255}));  // zero flow is white
  EXPECT_EQ(flow_color(NAN, 0), (Rgb8{0, 0, 0}));
  // Half length: halfway to white. Red (255,0,0) → (255, 127, 127).
  EXPECT_EQ(flow_color(0.5f, 0), (Rgb8{255, 127, 127}));
  // Beyond the radius: the hue at 75 %.
  EXPECT_EQ(flow_color(2, 0), (Rgb8{191, 0, 0}));
}

TEST(FlowColor, FieldNormalisedByMaxRadius) {
  Field u(3, 1, 0.0f), v(3, 1, 0.0f);
  u(0, 0) = 4.0f;  // the longest: full saturation when normalised by the field's max
  u(1, 0) = 2.0f;
  u(2, 0) = 2e9f;  // unknown: black, and ignored by the max
  EXPECT_FLOAT_EQ(max_flow_radius(u, v), 4.0f);
  RgbImage img = flow_to_color(u, v);
  EXPECT_EQ(img.at(0, 0)[0], 255);
  EXPECT_EQ(img.at(0, 0)[1], 0);
  EXPECT_EQ(img.at(1, 0)[1], 127);
  for (int b = 0; b < 3; ++b) EXPECT_EQ(img.at(2, 0)[b], 0);
  img = flow_to_color(u, v, 8.0f);  // a given radius: (4,0) is half saturated
  EXPECT_EQ(img.at(0, 0)[1], 127);
  const Field zero(2, 2, 0.0f);
  img = flow_to_color(zero, zero);
  EXPECT_EQ(img.at(1, 1)[0], 255);
  EXPECT_EQ(img.at(1, 1)[2], 255);
  EXPECT_THROW(flow_to_color(zero, Field(3, 2)), Error);
}

TEST(FlowColor, MiddleburyGroundTruthHueFollowsDirection) {
  // On RubberWhale's true flow: vectors pointing right (+x) are coded reddish, pointing left
  // cyan-blue (red lowest), pointing down (+y) orange-yellow (blue lowest); unknown is black.
  const std::string path = std::string(WATERCAST_SHARED_DATA) + "/flow/RubberWhale/flow10.flo";
  const FlowField flo = read_flo(path);
  RgbImage img = flow_to_color(flo.u, flo.v);
  ASSERT_EQ(img.width, flo.u.width());
  ASSERT_EQ(img.height, flo.u.height());
  const float max_r = max_flow_radius(flo.u, flo.v);
  ASSERT_GT(max_r, 1.0f);
  int right = 0, left = 0, down = 0, unknown = 0;
  constexpr float kSector = 0.25f;  // radians either side of the axis
  for (int y = 0; y < flo.u.height(); ++y)
    for (int x = 0; x < flo.u.width(); ++x) {
      const float a = flo.u(x, y), b = flo.v(x, y);
      const std::uint8_t* px = img.at(x, y);
      if (flow_unknown(a, b)) {
        ASSERT_EQ(px[0] + px[1] + px[2], 0);
        ++unknown;
        continue;
      }
      if (std::hypot(a, b) < 0.3f * max_r) continue;  // too pale to judge the hue
      const float theta = std::atan2(b, a);
      if (std::abs(theta) < kSector) {
        ASSERT_TRUE(px[0] == 255 && px[0] > px[1] && px[0] > px[2]) << x << "," << y;
        ++right;
      } else if (std::abs(theta) > 3.14159f - kSector) {
        ASSERT_TRUE(px[0] < px[1] && px[0] < px[2]) << x << "," << y;
        ++left;
      } else if (std::abs(theta - 1.5708f) < kSector) {
        ASSERT_TRUE(px[2] < px[0] && px[2] < px[1]) << x << "," << y;
        ++down;
      }
    }
  EXPECT_GT(right + left + down, 100);
  EXPECT_GT(unknown, 0);
  std::printf("RubberWhale: %d right, %d left, %d down, %d unknown checked\n", right, left, down,
              unknown);
}

}  // namespace
}  // namespace wc
