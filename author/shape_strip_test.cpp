// The strip base at render quality (issue 12): the water slide of scenes/water_slide.json (a
// Catmull–Rom centre line that bends and descends, 0.8 wide) carrying its 340×50 grid (the
// flowing demo patch stretched ×2 and blended), flat (heights 0), subdivision 0. Measured on
// the written mesh: the normal change between adjacent columns and the ratio of adjacent column
// spacings, along every row (the edges included).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "author/shape.h"
#include "author/subdivide.h"
#include "core/json_io.h"

namespace wc {
namespace {

BaseSpec slide_base() {
  const Json scene = read_json_file(std::string(WATERCAST_SOURCE_DIR) + "/scenes/water_slide.json");
  const Json& b =
      (scene.contains("surfaces") ? scene.at("surfaces").at(0) : scene.at("surface")).at("base");
  BaseSpec s;
  s.kind = BaseKind::Strip;
  s.curve =
      b.at("curve").get<std::string>() == "polyline" ? CurveKind::Polyline : CurveKind::CatmullRom;
  s.width = b.at("width").get<double>();
  for (const Json& p : b.at("path"))
    s.path.push_back(
        {p[0].get<double>(), p[1].get<double>(), p.size() > 2 ? p[2].get<double>() : 0});
  return s;
}

double angle_deg(Vec3f a, Vec3f b) {
  return std::acos(std::clamp(double(dot(normalize(a, a), normalize(b, b))), -1.0, 1.0)) * 180 /
         M_PI;
}

struct StripFigures {
  double max_turn = 0;         // largest normal change between adjacent columns, degrees
  double max_turn_change = 0;  // largest change of that turn from one column pair to the next
  double min_ratio = 1e9, max_ratio = 0;  // adjacent column spacings
};

StripFigures measure(const BaseSpec& spec, int W, int H) {
  const BaseGrid base = make_base_grid(spec, W, H, "test");
  const Field zero(W, H, 0.0f);
  ShapedGrid g;
  shape_frame(base, zero, zero, zero, zero, ShapeSettings{}, g);
  SurfaceSubdivider sub(base, 0);
  Mesh m;
  sub.prepare(m);
  sub.evaluate(g, m);
  StripFigures f;
  for (int j = 0; j < H; ++j) {
    double prev_turn = -1;
    for (int i = 0; i + 1 < W; ++i) {
      const std::size_t a = std::size_t(j) * W + i;
      const double turn = angle_deg(m.normal[a], m.normal[a + 1]);
      f.max_turn = std::max(f.max_turn, turn);
      if (prev_turn >= 0)
        f.max_turn_change = std::max(f.max_turn_change, std::abs(turn - prev_turn));
      prev_turn = turn;
      if (i + 2 < W) {
        const double d0 = length(m.position[a + 1] - m.position[a]);
        const double d1 = length(m.position[a + 2] - m.position[a + 1]);
        f.min_ratio = std::min(f.min_ratio, d1 / d0);
        f.max_ratio = std::max(f.max_ratio, d1 / d0);
      }
    }
  }
  return f;
}

TEST(ShapeStrip, WaterSlideNormalsAreContinuousAndColumnsEvenlySpaced) {
  const StripFigures f = measure(slide_base(), 340, 50);
  std::printf(
      "[ measure  ] slide strip 340x50, level 0: normal change between adjacent columns "
      "max %.2f deg (its change column to column %.3f deg); adjacent spacing ratio "
      "%.3f-%.3f\n",
      f.max_turn, f.max_turn_change, f.min_ratio, f.max_ratio);
  EXPECT_LE(f.max_turn, 2.0);
  EXPECT_LE(f.max_turn_change, 0.25);  // varying smoothly: no column stands out
  EXPECT_GE(f.min_ratio, 0.8);
  EXPECT_LE(f.max_ratio, 1.25);
}

TEST(ShapeStrip, ColumnsLieAtEqualArcLengthOfTheCentreLine) {
  const BaseSpec s = slide_base();
  const int W = 340, H = 51;  // an odd height: row 25 is the centre line
  const BaseGrid b = make_base_grid(s, W, H, "test");
  double lo = 1e9, hi = 0;
  for (int i = 0; i + 1 < W; ++i) {
    const double d = length(b.point[b.index(i + 1, 25)] - b.point[b.index(i, 25)]);
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  EXPECT_LT(hi / lo, 1.0005) << lo << " " << hi;  // chords of equal arcs of a smooth curve
}

TEST(ShapeStrip, CrossDirectionIsRotationMinimising) {
  // A helix: the rotation-minimising frame's across-vector turns about the tangent by nothing,
  // so its rate of change has no component along the normal (A' ⟂ N), unlike a frame kept
  // horizontal, which twists on a climbing turn.
  BaseSpec s;
  s.kind = BaseKind::Strip;
  s.width = 0.5;
  for (int k = 0; k <= 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    s.path.push_back({3 * std::cos(a), 3 * std::sin(a), 0.5 * a});
  }
  const int W = 400, H = 3;
  const BaseGrid b = make_base_grid(s, W, H, "test");
  double worst = 0;
  for (int i = 20; i + 21 < W; ++i) {
    const Vec3d a0 = normalize(b.point[b.index(i, 2)] - b.point[b.index(i, 0)]);
    const Vec3d a1 = normalize(b.point[b.index(i + 1, 2)] - b.point[b.index(i + 1, 0)]);
    const Vec3d n = normalize(b.normal[b.index(i, 1)] + b.normal[b.index(i + 1, 1)]);
    const double step = length(b.point[b.index(i + 1, 1)] - b.point[b.index(i, 1)]);
    worst = std::max(worst, std::abs(dot(a1 - a0, n)) / step);
  }
  std::printf("[ measure  ] helix strip: twist |A' . N| %.2e per unit length\n", worst);
  EXPECT_LT(worst, 1e-3);  // the horizontal across-vector of before: 0.070
}

}  // namespace
}  // namespace wc
