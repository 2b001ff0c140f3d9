// A scene with several surfaces renders every one (render_run.cpp: a water mesh and a foam
// map per surface in render/geometry), in process and from the folder `author` wrote: seen
// straight down, the water covers both footprints at their own depths and not the gap
// between them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "author/author_run.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

// Two flat 2 x 2 rectangles, "near" centred at x = -1.5 (z = 0) and "far" at x = +1.5
// (z = -1), seen straight down from z = 4 over a 6 x 3 view; no ground.
Scene two_pools(const test_support::TempDir& tmp) {
  auto surface = [](const char* name, double x, double z) {
    return Json{{"name", name},
                {"source", "w"},
                {"base", {{"type", "rectangle"}, {"size", {2.0, 2.0}}}},
                {"position", {x, 0.0, z}},
                {"height_scale", 1.0},
                {"subdivision", 0}};
  };
  const double fov = 2 * std::atan(1.5 / 4) * 180 / 3.14159265358979;  // 3 units tall at z = 0
  const Json extra = {
      {"surface", nullptr},
      {"surfaces", Json::array({surface("near", -1.5, 0.0), surface("far", 1.5, -1.0)})},
      {"camera",
       {{"position", {0, 0, 4}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov", fov}}},
      {"environment", {{"ground", false}}},
      {"render", {{"resolution", {48, 24}}, {"spp", 1}, {"style", "normals"}}}};
  return test::make_test_scene(tmp, test::PatchSpec{}, extra);
}

// The expected first-hit distance of pixel (x, y)'s centre ray, or kNoHitZ off the water.
float expected_z(int x, int y) {
  const double wx = (x + 0.5) / 48 * 6 - 3, wy = 1.5 - (y + 0.5) / 24 * 3;  // at z = 0
  const double r = std::sqrt(wx * wx + wy * wy + 16) / 4;  // distance per unit of depth
  auto in = [&](double cx, double depth) {
    const double k = depth / 4;  // the ray at that depth
    return std::fabs(wx * k - cx) < 1 && std::fabs(wy * k) < 1;
  };
  if (in(-1.5, 4)) return float(4 * r);
  if (in(1.5, 5)) return float(5 * r);
  return kNoHitZ;
}

// 0 off the water, 1 on the near square, 2 on the far one.
int depth_class(int x, int y) {
  const float z = expected_z(x, y);
  return z == kNoHitZ ? 0 : z < 4.9f ? 1 : 2;  // near: at most 4.82, far: at least 5
}

void expect_both_surfaces(const Film& f) {
  int near = 0, far = 0, gap = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 48; ++x) {
      const float want = expected_z(x, y), got = f.z[f.index(x, y)];
      // Pixels next to an edge (their samples may fall either side) are not judged.
      bool border = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) border |= depth_class(x + dx, y + dy) != depth_class(x, y);
      if (border) continue;
      if (want == kNoHitZ) {
        EXPECT_EQ(got, kNoHitZ) << x << "," << y;
        ++gap;
      } else {
        // The sample lies anywhere in the pixel: the distance changes by up to ~0.08 across half
        // a pixel each way at the far corners.
        EXPECT_NEAR(got, want, 0.1f) << x << "," << y;
        if (depth_class(x, y) == 1)
          ++near;
        else
          ++far;
      }
    }
  EXPECT_GT(near, 100);
  EXPECT_GT(far, 50);
  EXPECT_GT(gap, 50);
}

TEST(RenderSurfaces, EverySurfaceIsDrawnAtItsPlace) {
  test_support::TempDir tmp("render_surfaces");
  const Scene scene = two_pools(tmp);
  ASSERT_EQ(scene.surface_count(), 2u);
  const RenderSettings rs = read_render_settings(scene);
  Film live;
  FrameRenderer(scene, rs).render(2, live);
  expect_both_surfaces(live);
  // From the folder `author` wrote (surface.near.####.ply, ...): the same image.
  author_scene(scene, tmp.path / "authored");
  ASSERT_TRUE(std::filesystem::exists(tmp.path / "authored" / "surface.far.0002.ply"));
  Film from;
  FrameRenderer(scene, rs, tmp.path / "authored").render(2, from);
  expect_both_surfaces(from);
  ASSERT_EQ(live.z.size(), from.z.size());
  EXPECT_EQ(std::memcmp(live.z.data(), from.z.data(), live.z.size() * sizeof(float)), 0);
}

}  // namespace
}  // namespace wc
