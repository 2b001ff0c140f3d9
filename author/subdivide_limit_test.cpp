// Subdivision that keeps the waves (issue 12): the lake demo footage (100×100, real heights)
// on a rectangle, Catmull–Clark level 1. At the original grid's vertices the written surface
// must carry the authored heights (RMS ratio, largest error), and the finest detail (the
// 5-point Laplacian of the heights over the original grid) must keep its power; velocities
// and foam are carried the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "author/shape.h"
#include "author/subdivide.h"
#include "author/subdivide_prefilter.h"
#include "author/test_water.h"

namespace wc {
namespace {

struct Kept {
  double rms_ratio = 0, detail_ratio = 0, max_err = 0, max_vel_err = 0, max_foam_err = 0;
};

// Output vertex at original grid point (i, j), found by its (s,t).
std::vector<int> original_vertices(const Mesh& m, int W, int H, bool wrap) {
  std::vector<int> at(std::size_t(W) * H, -1);
  const double sw = wrap ? W : W - 1;
  for (std::size_t o = 0; o < m.vertex_count(); ++o) {
    const double x = m.st[o].x * sw, y = (1 - m.st[o].y) * (H - 1);
    const long xi = std::lround(x), yi = std::lround(y);
    if (std::abs(x - xi) > 1e-3 || std::abs(y - yi) > 1e-3 || xi >= W || yi >= H) continue;
    at[std::size_t(yi) * W + xi] = int(o);
  }
  return at;
}

Kept measure(const PatchFrame& f, const BaseSpec& spec, int level) {
  const int W = f.width(), H = f.rows();
  const BaseGrid base = make_base_grid(spec, W, H, "test");
  ShapeSettings s;
  s.height_scale = 0.1;
  s.fps = 10;
  ShapedGrid g;
  shape_frame(base, f.height, f.u, f.v, f.foam, s, g);
  SurfaceSubdivider sub(base, level);
  Mesh m;
  sub.prepare(m);
  sub.evaluate(g, m);
  const std::vector<int> at = original_vertices(m, W, H, base.wrap_x);
  Kept k;
  double a2 = 0, b2 = 0, la2 = 0, lb2 = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const std::size_t q = std::size_t(j) * W + i;
      EXPECT_GE(at[q], 0) << i << "," << j;
      if (at[q] < 0) return k;
      const double za = g.position[q].z, zb = m.position[std::size_t(at[q])].z;
      a2 += za * za, b2 += zb * zb;
      k.max_err = std::max(k.max_err, std::abs(za - zb));
      k.max_vel_err =
          std::max(k.max_vel_err, double(length(g.velocity[q] - m.velocity[std::size_t(at[q])])));
      k.max_foam_err =
          std::max(k.max_foam_err, double(std::abs(g.foam[q] - m.foam[std::size_t(at[q])])));
      if (i > 0 && j > 0 && i + 1 < W && j + 1 < H) {
        auto lap = [&](auto z) {
          return 4 * z(i, j) - z(i - 1, j) - z(i + 1, j) - z(i, j - 1) - z(i, j + 1);
        };
        const double la =
            lap([&](int x, int y) { return double(g.position[std::size_t(y) * W + x].z); });
        const double lb = lap([&](int x, int y) {
          return double(m.position[std::size_t(at[std::size_t(y) * W + x])].z);
        });
        la2 += la * la, lb2 += lb * lb;
      }
    }
  k.rms_ratio = std::sqrt(b2 / a2);
  k.detail_ratio = lb2 / la2;
  return k;
}

TEST(SubdivideLimit, PrefilterInvertsTheBSplineLimitFilter) {
  // Two components interleaved (stride 2), open and closed lines, short and long.
  for (bool periodic : {false, true})
    for (int n : {3, 4, 7, 40}) {
      std::vector<float> x(std::size_t(2 * n)), y;
      for (int k = 0; k < 2 * n; ++k) x[std::size_t(k)] = float(std::sin(1.7 * k) + 0.3 * k);
      y = x;
      bspline_prefilter_line(y.data(), 2, n, 2, periodic);
      bspline_limit_line(y.data(), 2, n, 2, periodic);
      for (int k = 0; k < 2 * n; ++k)
        EXPECT_NEAR(y[std::size_t(k)], x[std::size_t(k)], 2e-5) << n << " " << periodic << " " << k;
    }
}

TEST(SubdivideLimit, LevelOnePassesThroughTheAuthoredLakeHeights) {
  const PatchSourcePtr lake = test::lake_patch(8);
  const PatchFrame f = lake->frame(5);
  BaseSpec rect;
  rect.size_x = rect.size_y = 1.98;  // scenes/lake_reeds.json: 0.02 a pixel
  double hrms = 0;
  for (int j = 0; j < f.rows(); ++j)
    for (int i = 0; i < f.width(); ++i) hrms += double(f.height(i, j)) * f.height(i, j);
  hrms = 0.1 * std::sqrt(hrms / (double(f.width()) * f.rows()));
  for (int level : {1, 2}) {
    const Kept k = measure(f, rect, level);
    std::printf(
        "[ measure  ] lake 100x100, level %d: heights at the original vertices x%.4f RMS "
        "(largest error %.2e, heights' RMS %.2e); finest detail power x%.4f; velocity "
        "error %.2e, foam error %.2e\n",
        level, k.rms_ratio, k.max_err, hrms, k.detail_ratio, k.max_vel_err, k.max_foam_err);
    EXPECT_GE(k.rms_ratio, 0.98);
    EXPECT_LE(k.rms_ratio, 1.02);
    EXPECT_GE(k.detail_ratio, 0.95);
    EXPECT_LE(k.detail_ratio, 1.05);
    EXPECT_LT(k.max_err, 1e-2 * hrms);  // interpolated: float rounding only
    EXPECT_LT(k.max_vel_err, 1e-3);
    EXPECT_LT(k.max_foam_err, 1e-3);
  }
}

TEST(SubdivideLimit, RingAlsoInterpolates) {
  const PatchSourcePtr lake = test::lake_patch(8);
  const PatchFrame f = lake->frame(3);
  BaseSpec ring;
  ring.kind = BaseKind::Ring;
  ring.inner_radius = 1;
  ring.outer_radius = 2;
  const Kept k = measure(f, ring, 1);  // closed round in θ: the periodic prefilter
  std::printf("[ measure  ] lake on a ring, level 1: heights x%.4f RMS, detail power x%.4f\n",
              k.rms_ratio, k.detail_ratio);
  EXPECT_GE(k.rms_ratio, 0.98);
  EXPECT_LE(k.rms_ratio, 1.02);
  EXPECT_GE(k.detail_ratio, 0.95);
  EXPECT_LE(k.detail_ratio, 1.05);
}

}  // namespace
}  // namespace wc
