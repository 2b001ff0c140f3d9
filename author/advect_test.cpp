// Object advection (eqs. 4.11–4.19) and paths on a curved strip (eq. 4.20).
#include "author/advect.h"

#include <gtest/gtest.h>

#include <cmath>

#include "author/circular_resample.h"
#include "author/shape.h"

namespace wc {
namespace {

TEST(Advect, UniformGlobalFlowMovesExactly) {
  const Field u(50, 40, 0.0f), v(50, 40, 0.0f);
  const GridMotion g = plane_motion(50, 40);
  Vec2d p{3.0, 30.0};
  const Vec2d flow{0.75, -0.5};  // exact in binary
  for (int n = 1; n <= 40; ++n) {
    p = advect_step(g, u, v, p, flow);
    EXPECT_DOUBLE_EQ(p.x, 3.0 + 0.75 * n);
    EXPECT_DOUBLE_EQ(p.y, std::max(0.0, 30.0 - 0.5 * n));  // clamped at row 0
  }
}

TEST(Advect, LinearFieldMatchesTheIteratedAnalyticPath) {
  // u(x, y) = a x + b, v(x, y) = c y + d: bilinear interpolation of a linear field is exact, so
  // x_n = (x0 + b/a)(1 + a)^n - b/a, and the same for y.
  const int W = 200, H = 120;
  const double a = 0.02, b = 0.3, c = -0.01, d = 0.4;
  Field u(W, H), v(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) u(x, y) = float(a * x + b), v(x, y) = float(c * y + d);
  const GridMotion g = plane_motion(W, H);
  Vec2d p{10.0, 20.0};
  for (int n = 1; n <= 30; ++n) {
    p = advect_step(g, u, v, p, {0, 0});
    const double xe = (10.0 + b / a) * std::pow(1 + a, n) - b / a;
    const double ye = (20.0 + d / c) * std::pow(1 + c, n) - d / c;
    EXPECT_NEAR(p.x, xe, 1e-4 * (1 + n));
    EXPECT_NEAR(p.y, ye, 1e-4 * (1 + n));
  }
}

TEST(Advect, BilinearVelocityBetweenGridPoints) {
  // Eqs. 4.11–4.17 at (x, y) = (1.25, 2.5) from four grid values.
  Field u(4, 4, 0.0f), v(4, 4, 0.0f);
  u(1, 2) = 1, u(2, 2) = 2, u(1, 3) = 3, u(2, 3) = 4;
  const Vec2d vel = velocity_at(plane_motion(4, 4), u, v, {1.25, 2.5}, {0.5, 0});
  const double w1 = 0.25, w3 = 0.5;
  const double want = w1 * (w3 * 4 + (1 - w3) * 2) + (1 - w1) * (w3 * 3 + (1 - w3) * 1);
  EXPECT_NEAR(vel.x, want + 0.5, 1e-6);
}

TEST(Advect, ClampsToTheNearestBoundaryPosition) {
  Field u(10, 8, 3.0f), v(10, 8, 0.25f);
  const GridMotion g = plane_motion(10, 8);
  Vec2d p{5, 1};
  p = advect_step(g, u, v, p, {0, 0});
  EXPECT_DOUBLE_EQ(p.x, 8);
  p = advect_step(g, u, v, p, {0, 0});
  EXPECT_DOUBLE_EQ(p.x, 9);    // stopped at the last column
  EXPECT_DOUBLE_EQ(p.y, 1.5);  // still moving along the border
  const Vec2d q = advect_step(g, u, v, {0, 0}, {-20, -20});
  EXPECT_DOUBLE_EQ(q.x, 0);
  EXPECT_DOUBLE_EQ(q.y, 0);
}

TEST(Advect, PathsOnACurvedStripFollowEq420) {
  // A strip along a half circle of radius 10 (polyline of 181 points), 4 wide; a grid of
  // W×H = 101×21. Objects move at one column per frame along rows; mapped with eq. 4.20 their
  // world paths are arcs of the row's radius, and the world speed on the outside of the bend is
  // amplified by r_outer / r_inner.
  BaseSpec spec;
  spec.kind = BaseKind::Strip;
  spec.curve = CurveKind::Polyline;
  for (int k = 0; k <= 180; ++k) {
    const double a = M_PI * k / 180;
    spec.path.push_back({10 * std::cos(a), 10 * std::sin(a), 0});
  }
  spec.width = 4;
  const int W = 101, H = 21;
  const BaseGrid base = make_base_grid(spec, W, H, "test");
  Field h(W, H), u(W, H, 1.0f), v(W, H), foam(W, H);
  ShapeSettings s;
  ShapedGrid shaped;
  shape_frame(base, h, u, v, foam, s, shaped);
  const GridMotion g = grid_motion_of(base);
  // Travel direction counter-clockwise: row 0 (left) is the inside of the bend, radius 8.
  double speed[2];
  for (int which = 0; which < 2; ++which) {
    const double row = which == 0 ? 0 : H - 1, r_row = which == 0 ? 8 : 12;
    Vec2d p{20.3, row};
    Vec3d prev = map_to_surface(shaped, p.x, p.y);
    double total = 0;
    for (int n = 0; n < 40; ++n) {
      p = advect_step(g, u, v, p, {0, 0});
      const Vec3d q = map_to_surface(shaped, p.x, p.y);
      EXPECT_NEAR(std::hypot(q.x, q.y), r_row, 0.02);  // on the row's arc
      total += length(q - prev);
      prev = q;
    }
    speed[which] = total / 40;
  }
  EXPECT_NEAR(speed[1] / speed[0], 12.0 / 8.0, 0.03);
  // Eq. 4.20 itself: at a grid vertex the vertex, between vertices the bilinear blend.
  const Vec3d v00(shaped.position[base.index(30, 4)]), v10(shaped.position[base.index(31, 4)]);
  const Vec3d v01(shaped.position[base.index(30, 5)]), v11(shaped.position[base.index(31, 5)]);
  const Vec3d m = map_to_surface(shaped, 30.25, 4.75);
  const Vec3d want = (v11 * 0.75 + v10 * 0.25) * 0.25 + (v01 * 0.75 + v00 * 0.25) * 0.75;
  EXPECT_NEAR(length(m - want), 0.0, 1e-5);
  EXPECT_NEAR(length(map_to_surface(shaped, 30, 4) - v00), 0.0, 1e-6);
}

TEST(Advect, DiscPathsCrossTheCentreAndCircleRound) {
  // The polar field of a uniform flow of (1, 0) px/frame over a rectangle, cut as a disc of
  // radius 20 px: a particle 5 px left of the centre goes straight through it.
  PatchFrame rect(41, 41);
  rect.u.fill(1.0f);
  CircularSpec cs;
  cs.cx = 20, cs.cy = 20, cs.radius = 20, cs.segments = 128;
  const PatchFrame polar = circular_resample(rect, cs);
  BaseSpec spec;
  spec.kind = BaseKind::Disc;
  spec.outer_radius = 2;
  const BaseGrid base = make_base_grid(spec, polar.width(), polar.rows(), "test");
  const GridMotion g = grid_motion_of(base);
  Vec2d p{polar.width() / 2.0, 5};  // θ = π, r = 5: image (15, 20)
  for (int n = 0; n < 8; ++n) p = advect_step(g, polar.u, polar.v, p, {0, 0});
  const double th = 2 * M_PI * p.x / polar.width();
  EXPECT_NEAR(p.y * std::cos(th), 3.0, 0.01);  // image x = 23
  EXPECT_NEAR(p.y * std::sin(th), 0.0, 0.01);
  // Solid rotation, tangential speed ω r: θ advances by atan(ω) a frame and the chord step
  // moves out to r sqrt(1 + ω²).
  const int W = 64, H = 21;
  const BaseGrid base2 = make_base_grid(spec, W, H, "test");
  const GridMotion g2 = grid_motion_of(base2);
  const double om = 0.05;
  Field ut(W, H), vt(W, H, 0.0f);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) ut(i, j) = float(om * j);
  const Vec2d q{10, 12};
  const Vec2d q1 = advect_step(g2, ut, vt, q, {0, 0});
  EXPECT_NEAR(q1.y, 12 * std::sqrt(1 + om * om), 1e-3);
  EXPECT_NEAR((q1.x - q.x) * 2 * M_PI / W, std::atan(om), 1e-4);
  // Columns wrap round.
  const Vec2d q2 = advect_step(g2, ut, vt, {W - 0.2, 12}, {0, 0});
  EXPECT_LT(q2.x, 2.0);
}

}  // namespace
}  // namespace wc
