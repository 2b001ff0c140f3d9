// render/render_run.cpp and the tile loop: frames identical whatever the thread count, the
// settings hash, the normals style on flat water, and motion blur: a surface translating at a
// known velocity blurs its edge over the analytic width.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/parallel.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

// Flat water 2 x 2 units seen straight down from 4 units (fov 30), no ground, a sun.
Json top_view(const Json& render) {
  return {
      {"camera", {{"position", {0, 0, 4}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov", 30}}},
      {"environment", {{"ground", false}}},
      {"render", render}};
}

bool same_film(const Film& a, const Film& b) {
  auto eq = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(x[0])) == 0;
  };
  return eq(a.beauty, b.beauty) && eq(a.z, b.z) && eq(a.normal, b.normal) &&
         eq(a.albedo, b.albedo) && eq(a.foam, b.foam) && eq(a.motion, b.motion);
}

// The same frame with one and two threads, caustics "off" and "manifold" (whose solver's seeds
// come from the sample's own numbers), with motion blur (the default shutter).
void expect_identical_for_any_thread_count(const std::string& caustics) {
  test_support::TempDir tmp("rr");
  test::PatchSpec p;
  p.height_fn = [](int x, int y, int t) { return 0.05f * std::sin(0.9f * x - 0.4f * y + t); };
  p.u_fn = [](int, int, int) { return 0.3f; };
  p.foam_fn = [](int x, int y, int) { return (x + y) % 5 == 0 ? 1.f : 0.f; };
  const Scene scene = test::make_test_scene(
      tmp, p,
      {{"camera", {{"position", {0, -4, 3}}, {"look_at", {0, 0, 0}}}},
       {"render",
        {{"resolution", {24, 16}}, {"spp", 4}, {"max_depth", 4}, {"caustics", caustics}}}},
      2.0);
  const RenderSettings rs = read_render_settings(scene);
  Film one, two;
  set_thread_count(1);
  FrameRenderer(scene, rs).render(2, one);
  set_thread_count(2);
  FrameRenderer(scene, rs).render(2, two);
  set_thread_count(0);
  EXPECT_TRUE(same_film(one, two)) << caustics;
  double sum = 0;
  for (const Rgb& c : one.beauty) sum += c.x + c.y + c.z;
  EXPECT_GT(sum, 0);
}

TEST(RenderRun, IdenticalForAnyThreadCount) {
  expect_identical_for_any_thread_count("off");
  expect_identical_for_any_thread_count("manifold");
}

TEST(RenderRun, SettingsHashFollowsTheSettings) {
  test_support::TempDir tmp("rr");
  const Scene scene =
      test::make_test_scene(tmp, test::PatchSpec{}, top_view({{"resolution", {8, 8}}}));
  RenderSettings rs = read_render_settings(scene);
  const std::string h = FrameRenderer(scene, rs).settings_hash();
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(FrameRenderer(scene, rs).settings_hash(), h);
  rs.spp += 1;
  EXPECT_NE(FrameRenderer(scene, rs).settings_hash(), h);
  rs = read_render_settings(scene);
  rs.style = "clay";
  EXPECT_NE(FrameRenderer(scene, rs).settings_hash(), h);
}

TEST(RenderRun, NormalsOfFlatWater) {
  test_support::TempDir tmp("rr");
  const Scene scene = test::make_test_scene(
      tmp, test::PatchSpec{},
      top_view({{"resolution", {16, 16}}, {"spp", 2}, {"style", "normals"}}), 8.0);
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(1, f);
  for (const Rgb& c : f.beauty) {
    EXPECT_NEAR(c.x, 0.5f, 1e-5f);
    EXPECT_NEAR(c.y, 0.5f, 1e-5f);
    EXPECT_NEAR(c.z, 1.f, 1e-5f);
  }
  for (const Vec3f& n : f.normal) EXPECT_NEAR(n.z, 1.f, 1e-5f);
  // Z: the distance along the ray, 4 / cos(angle off the axis); the corners (14.5° by 8.2°
  // off) at most 4.3.
  for (float z : f.z) {
    EXPECT_GE(z, 4.f - 1e-4f);
    EXPECT_LE(z, 4.3f);
  }
  EXPECT_NEAR(f.z[f.index(8, 8)], 4.f, 0.01f);
}

// The water's right edge, moving along +x: across it the coverage falls from 1 to 0 as a ramp
// as wide as the distance the edge travels while the shutter is open. The box filter adds a
// uniform spread of 1 px; the ramp's width follows from the edge profile's variance:
// var = (W^2 + 1) / 12.
TEST(RenderRun, MotionBlurWidthIsTheDistanceTravelled) {
  test_support::TempDir tmp("rr");
  test::PatchSpec p;
  p.width = 11, p.height = 11, p.fps = 10;
  const float u = 4.f;  // px of the patch a frame; the patch spans 1 unit over 10 px
  p.u_fn = [u](int, int, int) { return u; };
  const double shutter = 0.5;
  const Scene scene = test::make_test_scene(tmp, p,
                                            top_view({{"resolution", {96, 96}},
                                                      {"spp", 64},
                                                      {"style", "normals"},
                                                      {"shutter", shutter},
                                                      {"filter", "box"}}),
                                            1.0);
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(1, f);
  // Image scale: 96 px over 2 * 4 * tan(15°) units.
  const double px_per_unit = 96 / (2 * 4 * std::tan(15 * kPi / 180));
  const double travel_units = u * 0.1 * shutter;  // 0.1 units a patch px, per frame × shutter
  const double want = travel_units * px_per_unit;
  // Mean profile over the middle rows, coverage = blue channel (1 on water, 0 off it).
  std::vector<double> prof(96, 0.0);
  int rows = 0;
  for (int y = 30; y < 66; ++y, ++rows)
    for (int x = 0; x < 96; ++x) prof[std::size_t(x)] += f.beauty[f.index(x, y)].z;
  for (double& v : prof) v /= rows;
  // Right edge: x from the centre onward; derivative as a distribution of the edge position.
  double w = 0, m = 0, m2 = 0;
  for (int x = 48; x < 95; ++x) {
    const double d = prof[std::size_t(x)] - prof[std::size_t(x) + 1];
    w += d, m += d * (x + 1), m2 += d * (x + 1) * (x + 1);
  }
  ASSERT_GT(w, 0.95);
  const double var = m2 / w - (m / w) * (m / w);
  const double width = std::sqrt(std::max(0.0, 12 * var - 1));
  EXPECT_NEAR(width, want, 0.05 * want) << "edge at " << m / w;
  // The blur's centre is the edge at the frame's time (the shutter is centred on it).
  EXPECT_NEAR(m / w, 48 + 0.5 * px_per_unit, 0.5);
}

}  // namespace
}  // namespace wc
