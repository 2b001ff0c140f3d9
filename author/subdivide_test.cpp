// Meshes from the shaped grid (subdivide.h): Catmull–Clark counts at levels 0–3, orientation,
// no degenerate triangles, normals against an analytic height field, (s,t) and seams.
#include "author/subdivide.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <tuple>

#include "author/shape.h"
#include "core/error.h"

namespace wc {
namespace {

struct Fields {
  Field h, u, v, foam;
  Fields(int w, int hgt) : h(w, hgt), u(w, hgt), v(w, hgt), foam(w, hgt) {}
};

ShapedGrid shaped(const BaseGrid& b, const Fields& f, double height_scale = 1.0) {
  ShapeSettings s;
  s.height_scale = height_scale;
  ShapedGrid g;
  shape_frame(b, f.h, f.u, f.v, f.foam, s, g);
  return g;
}

Mesh mesh_of(const BaseGrid& b, const Fields& f, int level, double height_scale = 1.0) {
  SurfaceSubdivider sub(b, level);
  Mesh m;
  sub.prepare(m);
  sub.evaluate(shaped(b, f, height_scale), m);
  return m;
}

Vec3d face_normal(const Mesh& m, const std::array<int, 3>& t) {
  const Vec3d a(m.position[t[0]]), b(m.position[t[1]]), c(m.position[t[2]]);
  return cross(b - a, c - a);
}

TEST(Subdivide, CatmullClarkCountsOfAnOpenQuadCage) {
  const int W = 7, H = 5;
  BaseSpec spec;
  spec.size_x = 3, spec.size_y = 2;
  const BaseGrid b = make_base_grid(spec, W, H, "test");
  Fields f(W, H);
  for (int level = 0; level <= 3; ++level) {
    SurfaceSubdivider sub(b, level);
    // Each level splits every quad into four and adds a point per edge and face:
    // an n×m-quad grid becomes 2n×2m quads.
    const std::size_t qx = (std::size_t(W) - 1) << level, qy = (std::size_t(H) - 1) << level;
    EXPECT_EQ(sub.cage_vertex_count(), std::size_t(W * H));
    EXPECT_EQ(sub.vertex_count(), (qx + 1) * (qy + 1)) << "level " << level;
    EXPECT_EQ(sub.triangle_count(), 2 * qx * qy) << "level " << level;
    Mesh m;
    sub.prepare(m);
    sub.evaluate(shaped(b, f), m);
    EXPECT_EQ(m.vertex_count(), sub.vertex_count());
    EXPECT_EQ(m.triangles.size(), sub.triangle_count());
    EXPECT_NO_THROW(check_mesh(m, "level mesh"));
  }
}

TEST(Subdivide, PlaneWithRandomHeightsHasUpwardNonDegenerateTriangles) {
  const int W = 40, H = 30;
  BaseSpec spec;
  spec.size_x = 4, spec.size_y = 3;
  const BaseGrid b = make_base_grid(spec, W, H, "test");
  Fields f(W, H);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> d(-1, 1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) f.h(x, y) = d(rng), f.foam(x, y) = 0.5f * (d(rng) + 1);
  for (int level = 0; level <= 2; ++level) {
    const Mesh m = mesh_of(b, f, level, 0.02);  // slopes well below 1
    const double cell = 4.0 / ((W - 1) << level);
    for (const auto& t : m.triangles) {
      const Vec3d n = face_normal(m, t);
      ASSERT_GT(length(n), 0.1 * cell * cell) << "degenerate triangle";
      ASSERT_GT(n.z, 0) << "flipped triangle at level " << level;
    }
    for (const Vec3f& n : m.normal) ASSERT_GT(n.z, 0.5f);
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
      ASSERT_GE(m.st[i].x, 0.0f);
      ASSERT_LE(m.st[i].x, 1.0f);
      ASSERT_GE(m.st[i].y, 0.0f);
      ASSERT_LE(m.st[i].y, 1.0f);
      ASSERT_GE(m.foam[i], 0.0f);
      ASSERT_LE(m.foam[i], 1.0f);
    }
  }
}

TEST(Subdivide, NormalsFollowTheHeightGradientOfASineWave) {
  // h = A sin(k X) on a 6×3 rectangle: the unit normal is (-h_X, 0, 1)/|.|.
  const int W = 121, H = 31;
  const double SX = 6, SY = 3, A = 0.15, k = 2 * M_PI / 2.0;  // three wavelengths
  BaseSpec spec;
  spec.size_x = SX, spec.size_y = SY;
  const BaseGrid b = make_base_grid(spec, W, H, "test");
  Fields f(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) f.h(x, y) = float(std::sin(k * b.point[b.index(x, y)].x));
  for (int level = 0; level <= 2; ++level) {
    const Mesh m = mesh_of(b, f, level, A);
    double worst = 0;
    int checked = 0;
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
      const Vec3f p = m.position[i];
      if (std::fabs(p.x) > SX / 2 - 0.2 || std::fabs(p.y) > SY / 2 - 0.2) continue;  // interior
      const double hx = A * k * std::cos(k * p.x);
      const Vec3d want = normalize(Vec3d{-hx, 0, 1});
      worst = std::max(worst, length(Vec3d(m.normal[i]) - want));
      ++checked;
    }
    EXPECT_GT(checked, 100);
    EXPECT_LT(worst, 0.02) << "level " << level;
  }
}

TEST(Subdivide, FoamAndStAtLevelZeroAreTheGridValues) {
  const int W = 9, H = 6;
  BaseSpec spec;
  const BaseGrid b = make_base_grid(spec, W, H, "test");
  Fields f(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) f.foam(x, y) = float(x + 10 * y) / 100.0f;
  const Mesh m = mesh_of(b, f, 0);
  ASSERT_EQ(m.vertex_count(), std::size_t(W * H));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      EXPECT_FLOAT_EQ(m.st[i].x, float(x) / (W - 1));
      EXPECT_FLOAT_EQ(m.st[i].y, 1.0f - float(y) / (H - 1));
      EXPECT_FLOAT_EQ(m.foam[i], f.foam(x, y));
    }
}

// Edges used by one triangle only.
std::size_t boundary_edges(const Mesh& m) {
  // Positions identify vertices across seam copies.
  auto key = [&](int i) {
    const Vec3f p = m.position[i];
    return std::make_tuple(std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5));
  };
  std::map<std::pair<std::tuple<long, long, long>, std::tuple<long, long, long>>, int> count;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e) {
      auto a = key(t[e]), b = key(t[(e + 1) % 3]);
      if (b < a) std::swap(a, b);
      ++count[{a, b}];
    }
  std::size_t n = 0;
  for (const auto& [k, c] : count) n += c == 1;
  return n;
}

TEST(Subdivide, DiscIsClosedRoundWithASeamInSt) {
  const int W = 24, H = 6;  // 24 columns around, 6 rings (row 0 the centre)
  BaseSpec spec;
  spec.kind = BaseKind::Disc;
  spec.outer_radius = 2;
  const BaseGrid b = make_base_grid(spec, W, H, "test");
  Fields f(W, H);
  for (int level = 0; level <= 2; ++level) {
    SurfaceSubdivider sub(b, level);
    // Rows 1-3 (radius j rows) keep round(2π j) = 6, 13, 19 vertices (disc_cage.h), rows 4-5
    // all 24.
    EXPECT_EQ(sub.cage_vertex_count(), std::size_t(1 + 6 + 13 + 19 + W * (H - 4)));
    Mesh m;
    sub.prepare(m);
    sub.evaluate(shaped(b, f), m);
    for (const auto& t : m.triangles) {
      const Vec3d n = face_normal(m, t);
      ASSERT_GT(n.z, 0) << "flipped or degenerate triangle at level " << level;
    }
    for (const Vec3f& n : m.normal) EXPECT_NEAR(n.z, 1.0f, 1e-5f);
    // Only the outer circle is open: W << level edges there.
    EXPECT_EQ(boundary_edges(m), std::size_t(W) << level) << "level " << level;
    float smin = 1, smax = 0, tmin = 1, tmax = 0;
    for (const Vec2f& st : m.st) {
      smin = std::min(smin, st.x), smax = std::max(smax, st.x);
      tmin = std::min(tmin, st.y), tmax = std::max(tmax, st.y);
    }
    EXPECT_FLOAT_EQ(smin, 0.0f);
    EXPECT_FLOAT_EQ(smax, 1.0f);  // the seam's copies carry s = 1
    EXPECT_FLOAT_EQ(tmin, 0.0f);
    EXPECT_FLOAT_EQ(tmax, 1.0f);
    // All output vertices lie within the disc (subdivision shrinks, never grows).
    for (const Vec3f& p : m.position) EXPECT_LE(std::hypot(p.x, p.y), 2.0 + 1e-5);
  }
}

TEST(Subdivide, RingIsAClosedAnnulus) {
  const int W = 30, H = 5;
  BaseSpec spec;
  spec.kind = BaseKind::Ring;
  spec.inner_radius = 1, spec.outer_radius = 2;
  const BaseGrid b = make_base_grid(spec, W, H, "test");
  Fields f(W, H);
  const Mesh m = mesh_of(b, f, 1);
  for (const auto& t : m.triangles) ASSERT_GT(face_normal(m, t).z, 0);
  EXPECT_EQ(boundary_edges(m), std::size_t(2 * W * 2));  // inner and outer circles
  // Refined vertices (2W around, 2H-1 rings) plus one seam copy per ring.
  EXPECT_EQ(m.vertex_count(), std::size_t(2 * W * (2 * H - 1) + (2 * H - 1)));
}

TEST(Subdivide, RejectsBadLevelsAndUnpreparedMeshes) {
  BaseSpec spec;
  const BaseGrid b = make_base_grid(spec, 4, 4, "test");
  EXPECT_THROW(SurfaceSubdivider(b, -1), Error);
  EXPECT_THROW(SurfaceSubdivider(b, SurfaceSubdivider::kMaxLevel + 1), Error);
  SurfaceSubdivider sub(b, 1);
  Fields f(4, 4);
  Mesh m;
  EXPECT_THROW(sub.evaluate(shaped(b, f), m), Error);
}

}  // namespace
}  // namespace wc
