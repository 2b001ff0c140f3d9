// render/camera_packet.cpp: a packet of camera rays gives bit for bit the hits the same rays
// give one at a time (the image does not depend on the packet), for 4-, 8- and 16-wide packets
// with motion blur (every ray its own time), over wavy water, the bed and the sky.
#include <gtest/gtest.h>

#include <cmath>

#include "author/render_settings.h"
#include "author/surface_author.h"
#include "render/device.h"
#include "render/geometry.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

TEST(CameraPacket, SameHitsAsSingleRays) {
  test_support::TempDir tmp("packet");
  test::PatchSpec p;
  p.width = 24, p.height = 20;
  p.height_fn = [](int x, int y, int t) { return 0.1f * std::sin(0.5f * x + 0.3f * y + t); };
  p.u_fn = [](int, int, int) { return 0.5f; };
  p.foam_fn = [](int x, int, int) { return x > 12 ? 1.f : 0.f; };
  const Scene scene = test::make_test_scene(tmp, p);
  RenderSettings rs;
  rs.shutter = 0.5;
  EmbreeDevice device;
  World w(device, scene, rs, 0.0);
  SurfaceAuthor sa(scene);
  sa.load(2);
  sa.build();
  const Field foam = sa.foam_map();
  w.update({{&sa.mesh(), &foam, false}}, {}, {});
  int compared = 0, water = 0, ground = 0, missed = 0;
  for (int n : {2, 3, 4, 7, 8, 13, 16}) {
    for (int k = 0; k < 40; ++k) {
      Ray rays[16];
      SurfaceHit packet[16];
      for (int j = 0; j < n; ++j) {  // from above, fanning out over the water and the bed
        const float a = 0.37f * float(k * 16 + j);
        rays[j].o = {0.3f * std::cos(a), 0.2f * std::sin(a), 2.5f};
        const float dz = j % 5 == 4 ? 0.3f : -1.f;  // every fifth looks up at the sky
        rays[j].d = normalize(Vec3f(0.9f * std::sin(1.3f * a), 0.9f * std::cos(0.7f * a), dz));
        rays[j].time = float(j) / 15.f;
      }
      w.intersect_packet(rays, n, packet);
      for (int j = 0; j < n; ++j) {
        const SurfaceHit one = w.intersect(rays[j]);
        const SurfaceHit& h = packet[j];
        ASSERT_EQ(one.valid, h.valid);
        ++compared;
        if (!one.valid) {
          ++missed;
          continue;
        }
        water += one.kind == SurfaceKind::Water;
        ground += one.kind == SurfaceKind::Ground;
        EXPECT_EQ(one.kind, h.kind);
        EXPECT_EQ(one.geom_id, h.geom_id);
        // Bit for bit: the film must not depend on how the camera rays were traced. (The
        // bed's two 2e4-unit triangles share a diagonal on which the edge test ties over about
        // 1e-3 units; there the packet and the single ray may name different triangles of it,
        // whose hit is the same: normal up, (s, t) the point's x, y.)
        if (one.kind != SurfaceKind::Ground) {
          EXPECT_EQ(one.prim_id, h.prim_id);
          EXPECT_EQ(one.bary.x, h.bary.x);
          EXPECT_EQ(one.bary.y, h.bary.y);
        }
        EXPECT_EQ(one.distance, h.distance);
        EXPECT_EQ(one.sp.p.x, h.sp.p.x);
        EXPECT_EQ(one.sp.uv.x, h.sp.uv.x);
        EXPECT_EQ(one.sp.uv.y, h.sp.uv.y);
        EXPECT_EQ(one.sp.ng.x, h.sp.ng.x);
        EXPECT_EQ(one.sp.ng.y, h.sp.ng.y);
        EXPECT_EQ(one.sp.ng.z, h.sp.ng.z);
        EXPECT_EQ(one.sp.n.z, h.sp.n.z);
        EXPECT_EQ(one.velocity.x, h.velocity.x);
        EXPECT_EQ(one.foam, h.foam);
      }
    }
  }
  EXPECT_EQ(compared, 40 * (2 + 3 + 4 + 7 + 8 + 13 + 16));
  EXPECT_GT(water, 500);  // the rays meet the water, the bed and the sky
  EXPECT_GT(ground, 0);
  EXPECT_GT(missed, 0);
}

}  // namespace
}  // namespace wc
