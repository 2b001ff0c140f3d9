// Base surfaces and shaping (Section 4.6): positions, normals, the velocity frame, placement.
#include "author/shape.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace wc {
namespace {

double dist(const Vec3d& a, const Vec3d& b) {
  return length(a - b);
}

struct Frame {
  Field h, u, v, foam;
  Frame(int w, int hh, float hv = 0, float uv = 0, float vv = 0)
      : h(w, hh, hv), u(w, hh, uv), v(w, hh, vv), foam(w, hh, 0.25f) {}
};

TEST(Shape, RectangleMapsTheImageUnmirroredWithZUp) {
  BaseSpec spec;
  spec.size_x = 4, spec.size_y = 2;
  const BaseGrid b = make_base_grid(spec, 5, 3, "test");
  EXPECT_LT(dist(b.point[b.index(0, 0)], {-2, 1, 0}), 1e-12);  // top-left of the image: NW
  EXPECT_LT(dist(b.point[b.index(4, 2)], {2, -1, 0}), 1e-12);
  EXPECT_LT(dist(b.normal[b.index(2, 1)], {0, 0, 1}), 1e-12);
  Frame f(5, 3, 0.5f, 1.0f, 2.0f);
  ShapeSettings s;
  s.height_scale = 0.2;
  s.fps = 10;
  ShapedGrid g;
  shape_frame(b, f.h, f.u, f.v, f.foam, s, g);
  EXPECT_NEAR(g.position[b.index(0, 0)].z, 0.1, 1e-6);
  // 1 px/frame along x = 1 m per px × 10 fps; v = 2 px/frame downwards in the image = -y.
  EXPECT_NEAR(g.velocity[0].x, 10.0, 1e-5);
  EXPECT_NEAR(g.velocity[0].y, -2 * 1.0 * 10.0, 1e-5);
  EXPECT_FLOAT_EQ(g.foam[7], 0.25f);
}

TEST(Shape, PlacementRotatesScalesAndMoves) {
  BaseSpec spec;
  spec.size_x = 2, spec.size_y = 2;
  const BaseGrid b = make_base_grid(spec, 3, 3, "test");
  Frame f(3, 3, 1.0f, 1.0f, 0.0f);
  ShapeSettings s;
  s.height_scale = 0.5;
  s.fps = 1;
  s.placement.position = {10, 20, 30};
  s.placement.rotation_deg = {0, 0, 90};  // +x -> +y
  s.placement.scale = 2;
  ShapedGrid g;
  shape_frame(b, f.h, f.u, f.v, f.foam, s, g);
  // Grid (2, 1) is local (1, 0, 0.5): scaled (2, 0, 1), rotated (0, 2, 1), moved.
  EXPECT_LT(dist(Vec3d(g.position[b.index(2, 1)]), {10, 22, 31}), 1e-5);
  EXPECT_LT(dist(Vec3d(g.velocity[0]), {0, 2, 0}), 1e-5);
  const Mat3 r = euler_xyz_degrees({90, 0, 0});
  EXPECT_LT(dist(r * Vec3d{0, 1, 0}, {0, 0, 1}), 1e-12);
}

TEST(Shape, StraightStripIsTheRectangle) {
  BaseSpec strip;
  strip.kind = BaseKind::Strip;
  strip.path = {{-3, 0, 0}, {0, 0, 0}, {3, 0, 0}};
  strip.width = 2;
  BaseSpec rect;
  rect.size_x = 6, rect.size_y = 2;
  for (CurveKind c : {CurveKind::Polyline, CurveKind::CatmullRom}) {
    strip.curve = c;
    const BaseGrid a = make_base_grid(strip, 13, 5, "test");
    const BaseGrid b = make_base_grid(rect, 13, 5, "test");
    for (std::size_t k = 0; k < a.point.size(); ++k) {
      ASSERT_LT(dist(a.point[k], b.point[k]), 1e-9);
      ASSERT_LT(dist(a.normal[k], b.normal[k]), 1e-9);
      ASSERT_LT(dist(a.du[k], b.du[k]), 1e-9);
      ASSERT_LT(dist(a.dv[k], b.dv[k]), 1e-9);
    }
  }
}

TEST(Shape, SplineStripPassesThroughItsPointsAndBends) {
  BaseSpec s;
  s.kind = BaseKind::Strip;
  s.curve = CurveKind::CatmullRom;
  for (int k = 0; k <= 8; ++k) {
    const double a = M_PI / 2 * k / 8;
    s.path.push_back({5 * std::cos(a), 5 * std::sin(a), 0});
  }
  s.width = 1;
  const int W = 61, H = 5;
  const BaseGrid b = make_base_grid(s, W, H, "test");
  for (int i = 0; i < W; ++i) {
    EXPECT_NEAR(length(b.point[b.index(i, 2)]), 5.0, 2e-3);       // the centre row on the arc
    EXPECT_NEAR(length(b.point[b.index(i, 0)]), 4.5, 2e-3) << i;  // row 0: inside (left, CCW)
    EXPECT_NEAR(length(b.point[b.index(i, 4)]), 5.5, 2e-3);
    EXPECT_NEAR(b.normal[b.index(i, 2)].z, 1.0, 1e-9);
  }
  // Tangent per grid step: the arc length per column at that row's radius.
  const double step = 5 * M_PI / 2 / (W - 1);
  EXPECT_NEAR(length(b.du[b.index(30, 4)]), step * 5.5 / 5, 1e-3);
  // Too wide: folds on the inside.
  s.width = 12;
  try {
    make_base_grid(s, W, H, "scene.json: surface.base");
    FAIL() << "expected a fold error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("surface.base.width"), std::string::npos) << e.what();
  }
}

TEST(Shape, DescendingStripTiltsItsNormal) {
  BaseSpec s;
  s.kind = BaseKind::Strip;
  s.curve = CurveKind::Polyline;
  s.path = {{0, 0, 2}, {4, 0, 0}};  // a slide down along +x
  s.width = 1;
  const BaseGrid b = make_base_grid(s, 9, 3, "test");
  const Vec3d want = normalize(Vec3d{2, 0, 4});
  EXPECT_LT(dist(b.normal[b.index(4, 1)], want), 1e-9);
}

TEST(Shape, DiscAndRingLayout) {
  BaseSpec d;
  d.kind = BaseKind::Disc;
  d.outer_radius = 3;
  const int W = 8, H = 4;
  const BaseGrid b = make_base_grid(d, W, H, "test");
  EXPECT_TRUE(b.wrap_x && b.centre_row);
  for (int i = 0; i < W; ++i) {
    EXPECT_LT(length(b.point[b.index(i, 0)]), 1e-12);
    EXPECT_NEAR(length(b.point[b.index(i, H - 1)]), 3.0, 1e-12);
  }
  // Column W/4 is θ = π/2: the image's downward direction, so south (-y) seen from above.
  EXPECT_LT(dist(b.point[b.index(W / 4, H - 1)], {0, -3, 0}), 1e-12);
  // Velocity frame: tangential and radial unit directions times the ring spacing (1 world/row).
  EXPECT_LT(dist(b.dv[b.index(0, 2)], {1, 0, 0}), 1e-12);
  EXPECT_LT(dist(b.du[b.index(0, 2)], {0, -1, 0}), 1e-12);
  BaseSpec r = d;
  r.kind = BaseKind::Ring;
  r.inner_radius = 1;
  r.profile = {{0, 0}, {1, 1}};  // rises by 1 from inner to outer edge
  const BaseGrid g = make_base_grid(r, W, 3, "test");
  EXPECT_FALSE(g.centre_row);
  EXPECT_NEAR(g.radius0_rows, 1.0, 1e-12);  // inner radius 1, 1 world per row
  EXPECT_NEAR(g.point[g.index(0, 1)].z, 0.5, 1e-12);
  EXPECT_LT(dist(g.normal[g.index(0, 1)], normalize(Vec3d{-0.5, 0, 1})), 1e-12);
  r.inner_radius = 4;
  EXPECT_THROW(make_base_grid(r, W, 3, "test"), Error);
}

TEST(Shape, SurfaceNormalAndMappingOnAShapedGrid) {
  BaseSpec spec;
  spec.size_x = 10, spec.size_y = 10;
  const int N = 11;
  const BaseGrid b = make_base_grid(spec, N, N, "test");
  Frame f(N, N);
  for (int y = 0; y < N; ++y)
    for (int x = 0; x < N; ++x) f.h(x, y) = float(0.1 * x);  // slope 0.1 along +x
  ShapedGrid g;
  shape_frame(b, f.h, f.u, f.v, f.foam, ShapeSettings{}, g);
  const Vec3d n = surface_normal_at(g, 4.5, 6.2);
  EXPECT_LT(dist(n, normalize(Vec3d{-0.1, 0, 1})), 1e-6);
  const Vec3d p = map_to_surface(g, 4.5, 6.0);
  EXPECT_LT(dist(p, {-0.5, -1.0, 0.45}), 1e-6);
  EXPECT_LT(dist(map_to_surface(g, -3, 50), Vec3d(g.position[b.index(0, N - 1)])), 1e-6);
}

TEST(Shape, RejectsBadBases) {
  BaseSpec s;
  s.size_x = -1;
  EXPECT_THROW(make_base_grid(s, 4, 4, "t"), Error);
  s.size_x = 1;
  EXPECT_THROW(make_base_grid(s, 1, 4, "t"), Error);
  BaseSpec strip;
  strip.kind = BaseKind::Strip;
  strip.path = {{0, 0, 0}};
  EXPECT_THROW(make_base_grid(strip, 4, 4, "t"), Error);
  strip.path = {{0, 0, 0}, {0, 0, 0}};
  EXPECT_THROW(make_base_grid(strip, 4, 4, "t"), Error);
}

}  // namespace
}  // namespace wc
