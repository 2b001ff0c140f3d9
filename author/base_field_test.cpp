// author/base_field.h: the rectangle's separable base grid holds W + H values a field and gives
// bit for bit the per-point values the rectangle's arrays held before (its formula), and a frame
// shaped on it is bit for bit the frame shaped on the same values stored per point.
#include "author/base_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "author/shape.h"
#include "core/field.h"

namespace wc {
namespace {

bool same_bits(const Vec3d& a, const Vec3d& b) {
  return std::memcmp(&a, &b, sizeof(Vec3d)) == 0;
}

BaseField stored_copy(const BaseField& f) {
  std::vector<Vec3d> v(f.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = f[i];
  return BaseField(std::move(v));
}

TEST(BaseField, RectangleIsItsFormulaBitForBit) {
  BaseSpec spec;
  spec.size_x = 3.3;
  spec.size_y = 1.7;
  const int W = 13, H = 7;
  const BaseGrid g = make_base_grid(spec, W, H, "test");
  EXPECT_FALSE(g.point.stored());
  ASSERT_EQ(g.point.size(), std::size_t(W * H));
  const double dx = spec.size_x / (W - 1), dy = spec.size_y / (H - 1);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) {
      const std::size_t k = g.index(i, j);
      const Vec3d want{i * dx - 0.5 * spec.size_x, 0.5 * spec.size_y - j * dy, 0.0};
      EXPECT_TRUE(same_bits(g.point[k], want)) << i << "," << j;
      EXPECT_TRUE(same_bits(g.point.at(i, j, W), want));
      EXPECT_TRUE(same_bits(g.normal[k], Vec3d{0, 0, 1}));
      EXPECT_TRUE(same_bits(g.du[k], Vec3d{dx, 0, 0}));
      EXPECT_TRUE(same_bits(g.dv.at(i, j, W), Vec3d{0, -dy, 0}));
    }
  // The corners of the image: top-left north-west, bottom-right south-east.
  EXPECT_TRUE(same_bits(g.point[0], Vec3d{-1.65, 0.85, 0}));
  EXPECT_NEAR(g.point[g.index(W - 1, H - 1)].x, 1.65, 1e-15);
  EXPECT_NEAR(g.point[g.index(W - 1, H - 1)].y, -0.85, 1e-15);
}

TEST(BaseField, StoredKeepsItsValues) {
  const std::vector<Vec3d> v = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}, {0.1, 0.2, 0.3}};
  const BaseField f(v);
  EXPECT_TRUE(f.stored());
  ASSERT_EQ(f.size(), 4u);
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(same_bits(f[i], v[i]));
  EXPECT_TRUE(same_bits(f.at(1, 1, 2), v[3]));
}

TEST(BaseField, ShapedFrameOnTheRectangleEqualsThePerPointGrid) {
  BaseSpec spec;
  spec.size_x = 2.5;
  spec.size_y = 1.25;
  const int W = 33, H = 17;
  const BaseGrid sep = make_base_grid(spec, W, H, "test");
  BaseGrid per_point = sep;  // the same values, stored per point as before
  per_point.point = stored_copy(sep.point);
  per_point.normal = stored_copy(sep.normal);
  per_point.du = stored_copy(sep.du);
  per_point.dv = stored_copy(sep.dv);
  ASSERT_TRUE(per_point.point.stored());
  Field h(W, H), u(W, H), v(W, H), foam(W, H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      h(x, y) = float(0.1 * std::sin(0.3 * x + 0.2 * y));
      u(x, y) = float(0.5 * std::cos(0.1 * x * y));
      v(x, y) = float(-0.25 * std::sin(0.7 * y));
      foam(x, y) = float(x % 3) / 2.f;
    }
  ShapeSettings s;
  s.height_scale = 1.7;
  s.placement.position = {0.5, -1, 0.25};
  s.placement.rotation_deg = {10, -20, 35};
  s.placement.scale = 1.3;
  ShapedGrid a, b;
  shape_frame(sep, h, u, v, foam, s, a);
  shape_frame(per_point, h, u, v, foam, s, b);
  ASSERT_EQ(a.position.size(), b.position.size());
  EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.position.size() * sizeof(Vec3f)),
            0);
  EXPECT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), a.velocity.size() * sizeof(Vec3f)),
            0);
}

}  // namespace
}  // namespace wc
