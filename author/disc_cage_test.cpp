// The disc's pole (issue 12: "disc centre: radial starburst out to ~0.25 R ... wanted: no
// visible pattern at the pole"): the written mesh of a flat disc measured within 0.25 R of the
// centre against the rest of the disc, at subdivision levels 0, 1 and 2, for
// scenes/fountain.json's disc (the lake cut at radius 40 with 200 segments: a 200×41 grid), a
// prime W and small discs. Figures per triangle: the aspect, longest edge² / (2·area) (2 for a
// square's half, 1.15 for an equilateral triangle), and the spread of edge lengths, the longest
// edge over the shortest of the zone. Then watertightness and normals on a smooth wave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>
#include <vector>

#include "author/disc_cage.h"
#include "author/shape.h"
#include "author/subdivide.h"
#include "author/subdivide_test_util.h"
#include "author/surface_locator.h"

namespace wc {
namespace {

struct Zone {
  double aspect = 0;  // largest triangle aspect
  double shortest = 1e30, longest = 0;
  double spread() const { return longest / shortest; }
};

struct Figures {
  Zone inner, rest;  // centroid within 0.25 R of the centre, beyond
};

BaseGrid disc_grid(int W, int H, double radius) {
  BaseSpec disc;
  disc.kind = BaseKind::Disc;
  disc.outer_radius = radius;
  return make_base_grid(disc, W, H, "test");
}

// The written mesh of a W×H disc at `level` with the heights h(x, y) (world x, y; 0: flat).
template <class Height>
Mesh disc_mesh(const BaseGrid& base, int level, Height h) {
  const int W = base.width, H = base.height;
  Field height(W, H), zero(W, H, 0.0f);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const Vec3d& p = base.point[base.index(i, j)];
      height(i, j) = float(h(p.x, p.y));
    }
  ShapedGrid g;
  shape_frame(base, height, zero, zero, zero, ShapeSettings{}, g);
  return test::subdivided(base, g, level);
}

Figures figures(const Mesh& m, double radius) {
  Figures f;
  for (const auto& t : m.triangles) {
    const Vec3d a(m.position[t[0]]), b(m.position[t[1]]), c(m.position[t[2]]);
    const double area = 0.5 * length(cross(b - a, c - a));
    const double e0 = length(b - a), e1 = length(c - b), e2 = length(a - c);
    const double e = std::max({e0, e1, e2});
    Zone& z = length((a + b + c) / 3.0) < 0.25 * radius ? f.inner : f.rest;
    z.aspect = std::max(z.aspect, e * e / (2 * area));
    z.shortest = std::min({z.shortest, e0, e1, e2});
    z.longest = std::max(z.longest, e);
  }
  return f;
}

void expect_pole_as_regular(int W, int H, const char* what) {
  const BaseGrid base = disc_grid(W, H, 2.0);
  for (int level : {0, 1, 2}) {
    const Figures f = figures(disc_mesh(base, level, [](double, double) { return 0.0; }), 2.0);
    std::printf(
        "[ measure  ] %s %dx%d, level %d: within 0.25 R: largest aspect %.2f, edge spread "
        "%.2f; beyond: %.2f, %.2f\n",
        what, W, H, level, f.inner.aspect, f.inner.spread(), f.rest.aspect, f.rest.spread());
    EXPECT_LE(f.inner.aspect, 1.3 * f.rest.aspect) << what << " level " << level;
    EXPECT_LE(f.inner.spread(), 1.3 * f.rest.spread()) << what << " level " << level;
    // Near-regular in absolute terms too (a 2:1 rectangle's half is 2.5; the starburst was 31.9
    // at level 0 and 72.8 at level 1).
    EXPECT_LE(f.inner.aspect, 3.0) << what << " level " << level;
  }
}

TEST(ShapeDisc, PoleAsRegularAsTheRestOnTheFountainDisc) {
  expect_pole_as_regular(200, 41, "fountain disc");
}

TEST(ShapeDisc, PoleAsRegularAsTheRestWithAPrimeW) {
  expect_pole_as_regular(199, 41, "prime W");  // no divisors to drop columns by
  expect_pole_as_regular(211, 30, "prime W");
}

TEST(ShapeDisc, PoleAsRegularAsTheRestOnSmallDiscs) {
  // `circular` at radius 10 and 5 with its default segments round(2πR), and radius 3 with 32.
  expect_pole_as_regular(63, 11, "small disc");
  expect_pole_as_regular(31, 6, "small disc");
  expect_pole_as_regular(32, 4, "small disc");
}

TEST(ShapeDisc, RingCountsGrowWithTheRadius) {
  const std::vector<int> n = disc_ring_counts(200, 41);
  EXPECT_EQ(n[0], 1);
  for (int j = 1; j < 41; ++j) {
    EXPECT_GE(n[std::size_t(j)], n[std::size_t(j) - 1]);
    // About one row of arc a segment where the ring keeps fewer than the grid's columns.
    if (n[std::size_t(j)] < 200) {
      EXPECT_NEAR(2 * M_PI * j / n[std::size_t(j)], kDiscArc, 0.05);
    }
  }
  EXPECT_EQ(n[1], 6);  // a hexagon round the centre
  EXPECT_EQ(n[32], 200);
  EXPECT_EQ(n[31], 195);
}

TEST(ShapeDisc, TinyDiscsStillMesh) {
  // Few columns or rows: every triangle faces up, the written surface stays flat.
  for (int W : {3, 4, 5, 7, 8, 13})
    for (int H : {2, 3, 5})
      for (int level : {0, 1}) {
        const Mesh m = disc_mesh(disc_grid(W, H, 1.0), level, [](double, double) { return 0.0; });
        ASSERT_FALSE(m.triangles.empty());
        for (const auto& t : m.triangles) {
          const Vec3d a(m.position[t[0]]), b(m.position[t[1]]), c(m.position[t[2]]);
          EXPECT_GT(cross(b - a, c - a).z, 0) << W << "x" << H << " level " << level;
        }
        for (std::size_t v = 0; v < m.position.size(); ++v) {
          EXPECT_NEAR(m.position[v].z, 0.0f, 1e-5f) << W << "x" << H << " level " << level;
          EXPECT_NEAR(m.normal[v].z, 1.0f, 1e-5f) << W << "x" << H << " level " << level;
        }
      }
}

// Every edge of the welded mesh (vertices with the same position are one: the seam's copies)
// in exactly two triangles, once each way, but the rim's, each in one: closed, no T-junction,
// consistently oriented; and every triangle facing up.
TEST(ShapeDisc, DiscMeshIsWatertight) {
  for (auto [W, H] : {std::pair{200, 41}, std::pair{199, 41}, std::pair{31, 6}})
    for (int level : {0, 1, 2}) {
      const BaseGrid base = disc_grid(W, H, 2.0);
      const Mesh m = disc_mesh(base, level, [](double, double) { return 0.0; });
      // Weld: vertices sorted by position, equal positions one id.
      std::vector<int> order(m.position.size()), id(m.position.size());
      for (std::size_t v = 0; v < order.size(); ++v) order[v] = int(v);
      auto key = [&](int v) {
        const Vec3f& p = m.position[std::size_t(v)];
        return std::tuple{p.x, p.y, p.z};
      };
      std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
      std::vector<int> first;  // a vertex of each id
      for (std::size_t k = 0; k < order.size(); ++k) {
        if (k == 0 || key(order[k]) != key(order[k - 1])) first.push_back(order[k]);
        id[std::size_t(order[k])] = int(first.size()) - 1;
      }
      std::vector<std::pair<int, int>> directed;
      int down = 0;
      for (const auto& t : m.triangles) {
        for (int k = 0; k < 3; ++k) directed.push_back({id[t[k]], id[t[(k + 1) % 3]]});
        const Vec3d a(m.position[t[0]]), b(m.position[t[1]]), c(m.position[t[2]]);
        if (cross(b - a, c - a).z <= 0) ++down;
      }
      std::sort(directed.begin(), directed.end());
      auto uses = [&](std::pair<int, int> e) {
        const auto [lo, hi] = std::equal_range(directed.begin(), directed.end(), e);
        return int(hi - lo);
      };
      int bad = 0, rim = 0, rim_off = 0;
      for (const auto& e : directed) {
        const int back = uses({e.second, e.first});
        if (uses(e) != 1 || back > 1) ++bad;
        if (back == 0) {
          ++rim;
          for (int v : {e.first, e.second})
            if (std::abs(length(Vec3d(m.position[std::size_t(first[std::size_t(v)])])) - 2.0) >
                1e-4)
              ++rim_off;
        }
      }
      EXPECT_EQ(bad, 0) << W << "x" << H << " level " << level;
      EXPECT_EQ(rim_off, 0) << W << "x" << H << " level " << level << ": open edges inside";
      EXPECT_EQ(rim, W << level) << W << "x" << H << " level " << level;
      EXPECT_EQ(down, 0) << W << "x" << H << " level " << level;
    }
}

// A smooth plane wave (wavelength 12 rows, amplitude 0.3 rows) over the disc: the written
// normals against the wave's own, and the written heights against the wave at the vertices'
// (x, y) (level 0: the new vertices of the reduced rings, interpolated along their row, stand
// on the source's surface), within 0.25 R and beyond. Vertex normals are shared by the faces
// round them, so they are continuous across the rings' transitions by construction: what can
// go wrong is their value there.
TEST(ShapeDisc, NormalsAtThePoleAsGoodAsElsewhere) {
  const double R = 2.0, dr = R / 40, k = 2 * M_PI / (12 * dr), A = 0.3 * dr;
  auto wave = [&](double x, double y) { return A * std::sin(k * (0.8 * x + 0.6 * y) + 0.4); };
  for (auto [W, H] : {std::pair{200, 41}, std::pair{199, 41}})
    for (int level : {0, 1, 2}) {
      const BaseGrid base = disc_grid(W, H, R);
      const Mesh m = disc_mesh(base, level, wave);
      double n_in = 0, n_out = 0, h_in = 0, h_out = 0;
      for (std::size_t v = 0; v < m.position.size(); ++v) {
        const Vec3d p(m.position[v]);
        const double g = A * k * std::cos(k * (0.8 * p.x + 0.6 * p.y) + 0.4);
        const Vec3d want = normalize(Vec3d{-0.8 * g, -0.6 * g, 1});
        const double angle =
            std::acos(std::clamp(dot(want, Vec3d(m.normal[v])), -1.0, 1.0)) * 180 / M_PI;
        const double dh = std::abs(p.z - wave(p.x, p.y));
        const bool inner = std::hypot(p.x, p.y) < 0.25 * R;
        if (std::hypot(p.x, p.y) > R - 1.5 * dr) continue;  // the rim's one-sided normals
        (inner ? n_in : n_out) = std::max(inner ? n_in : n_out, angle);
        (inner ? h_in : h_out) = std::max(inner ? h_in : h_out, dh);
      }
      std::printf(
          "[ measure  ] wave over a %dx%d disc, level %d: normal error within 0.25 R %.2f deg, "
          "beyond %.2f deg; height error %.4f, %.4f (amplitude %.4f)\n",
          W, H, level, n_in, n_out, h_in, h_out, A);
      EXPECT_LE(n_in, 1.3 * n_out + 0.05) << W << " level " << level;
      EXPECT_LE(h_in, 1.3 * h_out + 1e-3 * A) << W << " level " << level;
    }
}

// Objects ride the written mesh (surface_locator.h): grid positions near the centre and out to
// the rim are found on it, at the point of the shaped grid (eq. 4.20's bilinear map) to within
// half a row (within a row at the centre itself), at levels 0-2 and with a prime W.
TEST(ShapeDisc, ObjectsFindTheSurfaceNearTheCentre) {
  const double R = 2.0, dr = R / 40;
  for (int W : {200, 199})
    for (int level : {0, 1, 2}) {
      const BaseGrid base = disc_grid(W, 41, R);
      Field zero(W, 41, 0.0f);
      ShapedGrid g;
      shape_frame(base, zero, zero, zero, zero, ShapeSettings{}, g);
      const Mesh m = test::subdivided(base, g, level);
      const SurfaceLocator loc(m, W, 41, true);
      double worst = 0, pole = 0;
      for (double x : {0.0, 0.3, 17.7, 50.0, 123.4, W - 0.1})
        for (double y : {0.0, 0.2, 0.5, 1.0, 1.5, 2.5, 7.3, 20.0, 39.6}) {
          const MeshPoint p = loc.locate(m, x, y);
          ASSERT_GE(p.triangle, 0) << x << "," << y;
          const Vec3d got = interpolate(m.position, m, p), want = map_to_surface(g, x, y);
          (y < 0.5 ? pole : worst) = std::max(y < 0.5 ? pole : worst, length(got - want) / dr);
        }
      std::printf(
          "[ measure  ] %dx41 disc, level %d: located points off the grid's by %.3f rows "
          "(within half a row of the centre %.3f)\n",
          W, level, worst, pole);
      EXPECT_LT(worst, 0.5) << W << " level " << level;
      // Round the centre the fan's (s,t) triangles leave gaps by t = 1 (each has its own s
      // there): a point in one is put on the nearest triangle, still on the written surface.
      EXPECT_LT(pole, 1.0) << W << " level " << level;
    }
}

}  // namespace
}  // namespace wc
