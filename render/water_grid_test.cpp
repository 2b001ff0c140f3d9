// render/water_grid.cpp: the authored rectangle's and ring's triangles are found to be grids (a
// disc's are not), split along Embree's diagonal in every quad at levels 0 and 1; a World that
// hands Embree the grid meets every camera and shadow ray where the World of the mesh's own
// triangles does (same distance, normals, (s, t), velocity, foam, crossings).
#include "render/water_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "author/render_settings.h"
#include "author/surface_author.h"
#include "render/device.h"
#include "render/geometry.h"
#include "render/render_test_util.h"
#include "render/shadow_filter.h"

namespace wc {
namespace {

test::PatchSpec wavy() {
  test::PatchSpec p;
  p.width = 33, p.height = 27, p.frames = 2;
  p.height_fn = [](int x, int y, int t) {
    return 0.15f * std::sin(0.7f * x + 0.4f * y + t) + 0.05f * std::cos(1.3f * x - 0.9f * y);
  };
  p.u_fn = [](int, int y, int) { return 0.8f + 0.05f * float(y); };
  p.v_fn = [](int x, int, int) { return -0.3f + 0.02f * float(x); };
  p.foam_fn = [](int x, int y, int) { return (x + y) % 5 == 0 ? 1.f : 0.f; };
  return p;
}

Scene scene_with(const test_support::TempDir& tmp, const Json& surface) {
  return test::make_test_scene(tmp, wavy(),
                               {{"environment", {{"ground", false}}}, {"surface", surface}});
}

struct Built {
  SurfaceAuthor sa;
  Field foam;
  explicit Built(const Scene& s, int t = 1) : sa(s) {
    sa.load(t);
    sa.build();
    foam = sa.foam_map();
  }
  SurfaceFrame frame() const { return {&sa.mesh(), &foam, false}; }
};

TEST(WaterGrid, RectangleRingAndDisc) {
  test_support::TempDir tmp("wgrid");
  {
    const Built b(scene_with(tmp, {{"subdivision", 0}}));
    WaterGrid g;
    ASSERT_TRUE(find_water_grid(b.sa.mesh(), g, 8));
    EXPECT_EQ(g.width, 33);  // the patch's columns (the mesh's rows)
    EXPECT_EQ(g.height, 27);
    EXPECT_TRUE(g.vertex.empty());         // the mesh is written row by row: no vertex table
    EXPECT_EQ(g.matching_quads, g.quads);  // level 0: Embree's triangles are the mesh's
    EXPECT_EQ(g.quads, std::size_t(32 * 26));
    EXPECT_EQ(g.tiles.size(), std::size_t(5 * 4));  // 7 quads a tile
    // Every grid point names a different mesh vertex, and grid neighbours are mesh neighbours.
    std::vector<int> used(b.sa.mesh().vertex_count(), 0);
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) ++used[g.mesh_vertex(x, y)];
    EXPECT_EQ(*std::min_element(used.begin(), used.end()), 1);
    EXPECT_EQ(*std::max_element(used.begin(), used.end()), 1);
  }
  {
    const Built b(scene_with(tmp, {{"subdivision", 1}}));
    WaterGrid g;
    ASSERT_TRUE(find_water_grid(b.sa.mesh(), g));
    EXPECT_EQ(std::size_t(g.width) * std::size_t(g.height), b.sa.mesh().vertex_count());
    EXPECT_EQ(g.quads, b.sa.mesh().triangles.size() / 2);
    EXPECT_EQ(g.matching_quads, g.quads);
  }
  {
    const Built b(scene_with(
        tmp,
        {{"base",
          {{"type", "ring"}, {"size", nullptr}, {"inner_radius", 0.5}, {"outer_radius", 2.0}}}}));
    WaterGrid g;
    ASSERT_TRUE(find_water_grid(b.sa.mesh(), g));  // opened at its seam (copied vertices)
    EXPECT_EQ(std::size_t(g.width) * std::size_t(g.height), b.sa.mesh().vertex_count());
  }
  {
    const Built b(
        scene_with(tmp, {{"base", {{"type", "disc"}, {"size", nullptr}, {"radius", 2.0}}}}));
    WaterGrid g;
    EXPECT_FALSE(find_water_grid(b.sa.mesh(), g));  // zipped rings: Embree gets triangles
  }
}

// Rays from above at many angles and shutter times, and shadow rays up through the water.
template <typename F>
void for_rays(F&& f) {
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 48; ++j) {
      Ray r;
      r.o = {-2.2f + 0.092f * float(i), -2.2f + 0.092f * float(j), 2.5f};
      const float a = 0.37f * float(i * 7 + j), tilt = 0.05f + 0.6f * float((i + 3 * j) % 11) / 10;
      r.d = normalize(Vec3f(tilt * std::cos(a), tilt * std::sin(a), -1.f));
      r.time = float((i * 13 + j * 5) % 17) / 16.f;
      f(r);
    }
}

void same_hits(int level) {
  test_support::TempDir tmp("wgrid");
  const Scene scene = scene_with(tmp, {{"subdivision", level}});
  const RenderSettings rs;  // shutter 0.5: two time steps
  EmbreeDevice device;
  World grid(device, scene, rs, 0.0), tri(device, scene, rs, 0.0, {true, false});
  const Built b(scene);
  grid.update({b.frame()}, {}, {});
  tri.update({b.frame()}, {}, {});
  ASSERT_EQ(grid.grid_surfaces(), 1);
  ASSERT_EQ(tri.grid_surfaces(), 0);
  WaterGrid g;
  ASSERT_TRUE(find_water_grid(b.sa.mesh(), g));
  ASSERT_EQ(g.matching_quads, g.quads);  // Embree's triangles are the mesh's
  int hits = 0, crossings = 0;
  auto near3 = [](const Vec3f& a, const Vec3f& b, float tol) {
    return std::fabs(a.x - b.x) < tol && std::fabs(a.y - b.y) < tol && std::fabs(a.z - b.z) < tol;
  };
  for_rays([&](const Ray& r) {
    const SurfaceHit a = grid.intersect(r), c = tri.intersect(r);
    ASSERT_EQ(a.valid, c.valid);
    if (!a.valid) return;
    ++hits;
    EXPECT_NEAR(a.distance, c.distance, 1e-5f * c.distance);
    EXPECT_TRUE(near3(a.sp.ng, c.sp.ng, 1e-4f)) << a.sp.ng.z << " " << c.sp.ng.z;
    EXPECT_TRUE(near3(a.sp.n, c.sp.n, 1e-4f));
    EXPECT_TRUE(near3(a.velocity, c.velocity, 1e-4f));
    EXPECT_NEAR(a.sp.uv.x, c.sp.uv.x, 1e-5f);
    EXPECT_NEAR(a.sp.uv.y, c.sp.uv.y, 1e-5f);
    EXPECT_NEAR(a.foam, c.foam, 1e-4f);
    // A shadow ray from below the hit back up through the surface.
    Ray s;
    s.o = a.sp.p + r.d * 0.3f;
    s.d = -r.d;
    s.time = r.time;
    WaterCrossings xa, xc;
    ASSERT_TRUE(grid.water_crossings(s, xa));
    ASSERT_TRUE(tri.water_crossings(s, xc));
    ASSERT_EQ(xa.count, xc.count);
    for (int k = 0; k < xa.count; ++k) {
      ++crossings;
      EXPECT_NEAR(xa.c[k].t, xc.c[k].t, 1e-5f);
      EXPECT_TRUE(near3(xa.c[k].shading_normal(), xc.c[k].shading_normal(), 1e-4f));
      EXPECT_TRUE(near3(xa.c[k].geometric_normal(), xc.c[k].geometric_normal(), 1e-4f));
    }
  });
  EXPECT_GT(hits, 1400);
  EXPECT_GE(crossings, hits);
}

TEST(WaterGrid, SameHitsAsTheMeshTrianglesAtLevelZero) {
  same_hits(0);
}
TEST(WaterGrid, SameHitsAsTheMeshTrianglesAtLevelOne) {
  same_hits(1);
}

}  // namespace
}  // namespace wc
