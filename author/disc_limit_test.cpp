// A disc's limit surface through its cage (issue 12: "the surface passes through the authored
// heights"): the lake footage cut as scenes/fountain.json's disc (`circular` at radius 40 with
// 200 segments: 200×41) on a flat disc, Catmull–Clark level 1 and 2 against level 0 (the cage
// itself: the grid's points and the reduced rings' interpolated ones) at every cage vertex,
// found by its (s,t). The rings near the centre are not a regular grid, so the line-by-line
// prefilter alone does not invert their limit; the exact limit operator's solve does
// (cage_limit.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "author/circular_resample.h"
#include "author/shape.h"
#include "author/subdivide.h"
#include "author/subdivide_test_util.h"
#include "author/test_water.h"

namespace wc {
namespace {

struct Through {
  double rms_ratio_inner = 0, rms_ratio = 0, max_err = 0, rms = 0, max_vel_err = 0,
         max_foam_err = 0;
};

Through through(const PatchFrame& f, int level) {
  BaseSpec disc;
  disc.kind = BaseKind::Disc;
  disc.outer_radius = 2.0;
  const BaseGrid base = make_base_grid(disc, f.width(), f.rows(), "test");
  ShapeSettings s;
  s.height_scale = 0.1;
  s.fps = 10;
  ShapedGrid g;
  shape_frame(base, f.height, f.u, f.v, f.foam, s, g);
  const Mesh cage = test::subdivided(base, g, 0), m = test::subdivided(base, g, level);
  std::map<std::pair<long, long>, int> at;
  for (std::size_t o = 0; o < m.vertex_count(); ++o)
    at[{std::lround(m.st[o].x * 1e5), std::lround(m.st[o].y * 1e5)}] = int(o);
  Through t;
  double a2 = 0, b2 = 0, ai2 = 0, bi2 = 0;
  long n = 0;
  for (std::size_t o = 0; o < cage.vertex_count(); ++o) {
    const auto it = at.find({std::lround(cage.st[o].x * 1e5), std::lround(cage.st[o].y * 1e5)});
    EXPECT_NE(it, at.end());
    if (it == at.end()) continue;
    const double za = cage.position[o].z, zb = m.position[std::size_t(it->second)].z;
    a2 += za * za, b2 += zb * zb, ++n;
    if (std::hypot(cage.position[o].x, cage.position[o].y) < 0.5) ai2 += za * za, bi2 += zb * zb;
    t.max_err = std::max(t.max_err, std::abs(za - zb));
    const std::size_t q = std::size_t(it->second);
    t.max_vel_err = std::max(t.max_vel_err, double(length(cage.velocity[o] - m.velocity[q])));
    t.max_foam_err = std::max(t.max_foam_err, double(std::abs(cage.foam[o] - m.foam[q])));
  }
  t.rms_ratio = std::sqrt(b2 / a2);
  t.rms_ratio_inner = std::sqrt(bi2 / ai2);
  t.rms = std::sqrt(a2 / n);
  return t;
}

TEST(DiscLimit, FountainDiscPassesThroughItsCage) {
  const PatchSourcePtr lake = test::lake_patch(8);
  CircularSpec cs;
  cs.cx = cs.cy = 49.5;
  cs.radius = 40;
  cs.segments = 200;
  const PatchFrame f = circular_resample(lake->frame(5), cs);
  for (int level : {1, 2}) {
    const Through t = through(f, level);
    std::printf(
        "[ measure  ] lake as the fountain's disc 200x41, level %d: heights at the cage "
        "vertices x%.4f RMS (within 0.25 R x%.4f), largest error %.2e (heights' RMS %.2e); "
        "velocity error %.2e, foam error %.2e\n",
        level, t.rms_ratio, t.rms_ratio_inner, t.max_err, t.rms, t.max_vel_err, t.max_foam_err);
    // Line prefilter alone (the zipped rings' limit only approximated): x0.9831, within
    // 0.25 R x0.9694, largest error 6.6e-4.
    EXPECT_NEAR(t.rms_ratio, 1.0, 1e-3);
    EXPECT_NEAR(t.rms_ratio_inner, 1.0, 1e-3);
    EXPECT_LT(t.max_err, 1e-3 * t.rms);  // the solve's tolerance: 1e-5 of the largest height
    EXPECT_LT(t.max_vel_err, 1e-3);
    EXPECT_LT(t.max_foam_err, 1e-3);
  }
}

}  // namespace
}  // namespace wc
