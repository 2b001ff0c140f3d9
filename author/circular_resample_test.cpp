// Circular resampling (eqs. 4.21–4.26 as read in method.md): a synthetic radial field keeps its
// radial velocity and has no tangential one; a rotation the other way round; heights by eq. 4.21.
#include "author/circular_resample.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace wc {
namespace {

// A w×h frame with u, v = k (x - cx, y - cy) (radial) plus w (-(y - cy), x - cx) (rotation).
PatchFrame swirl(int w, int h, double cx, double cy, double k, double om) {
  PatchFrame f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x - cx, dy = y - cy;
      f.u(x, y) = float(k * dx - om * dy);
      f.v(x, y) = float(k * dy + om * dx);
      f.height(x, y) = float(0.01 * x + 0.02 * y);  // linear: bilinear sampling is exact
      f.foam(x, y) = float(x) / w;
    }
  return f;
}

TEST(CircularResample, LayoutFollowsTheRadiusInPixels) {
  CircularSpec s;
  s.radius = 20;
  EXPECT_EQ(circular_rows(s), 21);  // one grid point per pixel along the radius
  EXPECT_EQ(circular_segments(s), int(std::lround(2 * M_PI * 20)));
  s.segments = 32;
  EXPECT_EQ(circular_segments(s), 32);
}

TEST(CircularResample, RadialFieldKeepsRadialVelocityAndNoTangential) {
  CircularSpec s;
  s.cx = 40, s.cy = 30, s.radius = 25, s.segments = 64;
  const double k = 0.05;
  const PatchFrame out = circular_resample(swirl(81, 61, s.cx, s.cy, k, 0.0), s);
  ASSERT_EQ(out.width(), 64);
  ASSERT_EQ(out.rows(), 26);
  for (int j = 0; j < out.rows(); ++j) {
    const double r = s.radius * j / (out.rows() - 1);
    for (int i = 0; i < out.width(); ++i) {
      EXPECT_NEAR(out.v(i, j), k * r, 1e-4) << "radial at ring " << j;
      EXPECT_NEAR(out.u(i, j), 0.0, 1e-4) << "tangential at ring " << j;
    }
  }
}

TEST(CircularResample, RotationIsPurelyTangential) {
  CircularSpec s;
  s.cx = 30, s.cy = 30, s.radius = 20, s.segments = 48;
  const double om = 0.02;
  const PatchFrame out = circular_resample(swirl(61, 61, s.cx, s.cy, 0.0, om), s);
  for (int j = 0; j < out.rows(); ++j)
    for (int i = 0; i < out.width(); ++i) {
      const double r = s.radius * j / (out.rows() - 1);
      EXPECT_NEAR(out.u(i, j), om * r, 1e-4);
      EXPECT_NEAR(out.v(i, j), 0.0, 1e-4);
    }
}

TEST(CircularResample, HeightsAreTheRectangleSampledOnTheCircle) {
  CircularSpec s;
  s.cx = 40, s.cy = 30, s.radius = 25, s.segments = 40;
  const PatchFrame src = swirl(81, 61, s.cx, s.cy, 0, 0);
  const PatchFrame out = circular_resample(src, s);
  for (int j = 0; j < out.rows(); j += 5)
    for (int i = 0; i < out.width(); i += 3) {
      const double r = s.radius * j / (out.rows() - 1), th = 2 * M_PI * i / out.width();
      const double x = s.cx + r * std::cos(th), y = s.cy + r * std::sin(th);  // eq. 4.21
      EXPECT_NEAR(out.height(i, j), 0.01 * x + 0.02 * y, 1e-5);
      EXPECT_NEAR(out.foam(i, j), x / 81, 1e-5);
    }
  // Row 0 is the centre, in every column.
  for (int i = 0; i < out.width(); ++i)
    EXPECT_NEAR(out.height(i, 0), 0.01 * s.cx + 0.02 * s.cy, 1e-6);
}

TEST(CircularResample, LazySourceAndBounds) {
  CircularSpec s;
  s.cx = 10, s.cy = 10, s.radius = 8;
  std::vector<PatchFrame> frames = {swirl(21, 21, 10, 10, 0.1, 0), swirl(21, 21, 10, 10, 0.2, 0)};
  auto src = std::make_shared<MemoryPatchSource>(frames, 12.0);
  const PatchSourcePtr c = make_circular(src, s);
  EXPECT_EQ(c->frames(), 2);
  EXPECT_EQ(c->fps(), 12.0);
  EXPECT_EQ(c->width(), circular_segments(s));
  EXPECT_EQ(c->height(), 9);
  EXPECT_NEAR(c->frame(2).v(3, 8), 0.2 * 8, 1e-4);
  EXPECT_FALSE(circle_fits({10, 10, 11, 0}, 21, 21));
  EXPECT_TRUE(circle_fits({10, 10, 10, 0}, 21, 21));
  EXPECT_THROW(make_circular(src, {15, 10, 8, 0}), Error);
}

}  // namespace
}  // namespace wc
