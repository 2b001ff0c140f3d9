// render/shadow_filter.cpp: one rtcOccluded1 through the water's occlusion filter finds the
// crossings the per-crossing loop of rtcIntersect1 finds (World::intersect_shape from each
// crossing's offset origin): the same number, distances within the offsets' drift, the same
// normals; an opaque surface before tmax blocks it; a plain occlusion query sees the water as
// opaque.
#include <gtest/gtest.h>

#include <cmath>

#include "author/render_settings.h"
#include "author/surface_author.h"
#include "render/device.h"
#include "render/direct_light.h"
#include "render/geometry.h"
#include "render/render_test_util.h"
#include "render/shadow_filter.h"

namespace wc {
namespace {

struct Loop {  // the per-crossing reference
  int count = 0;
  float t[64];
  float tol[64];  // the drift of the restarted origins (eps off the surface each)
  Vec3f n[64];
  bool blocked = false;
};

Loop crossings_by_loop(const World& w, Ray r) {
  Loop out;
  float at = 0, offsets = 0;
  for (int k = 0; k < 64; ++k) {
    const SurfaceHit h = w.intersect_shape(r);
    if (!h.valid) return out;
    if (h.kind != SurfaceKind::Water) {
      out.blocked = true;
      return out;
    }
    at += h.distance;
    out.t[out.count] = at;
    // The restarted origins lie `offsets` off the ray's line: a hit at a grazing angle moves
    // along the ray by up to that over the cosine.
    out.tol[out.count] = 1e-5f + 2.f * offsets / std::max(std::fabs(dot(r.d, h.sp.ng)), 1e-3f);
    out.n[out.count++] = h.sp.n;
    const Vec3f o = offset_origin(h.sp, r.d);
    offsets += length(o - h.sp.p);
    r.o = o;
    r.tmax = std::isfinite(r.tmax) ? std::max(0.f, r.tmax - h.distance) : r.tmax;
  }
  return out;
}

TEST(ShadowFilter, SameCrossingsAsOneRayPerCrossing) {
  test_support::TempDir tmp("shadow");
  test::PatchSpec p;  // steep waves: grazing rays cross them several times
  p.width = 40, p.height = 30;
  p.height_fn = [](int x, int y, int) { return 0.25f * std::sin(0.7f * x) + 0.05f * y / 30.f; };
  const Scene scene = test::make_test_scene(tmp, p, {{"environment", {{"ground", true}}}});
  RenderSettings rs;
  rs.shutter = 0.5;
  EmbreeDevice device;
  World w(device, scene, rs, -0.3);
  SurfaceAuthor sa(scene);
  sa.load(1);
  sa.build();
  w.update({{&sa.mesh(), nullptr, false}}, {}, {});
  int rays = 0, multi = 0, blocked = 0, total = 0;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 20; ++j) {
      Ray r;
      r.o = {-2.f + 0.07f * i, -1.5f + 0.15f * j, -0.2f};  // below the crests
      const float a = 0.1f + 0.08f * j;                    // grazing to steep
      r.d = normalize(Vec3f(std::cos(a), 0.2f, (i % 3 == 0 ? -1.f : 1.f) * std::sin(a)));
      r.time = float(i % 7) / 6.f;
      if (i % 5 == 0) r.tmax = 1.5f;
      WaterCrossings xs;
      const bool open = w.water_crossings(r, xs);
      const Loop ref = crossings_by_loop(w, r);
      ++rays;
      ASSERT_EQ(open, !ref.blocked) << i << " " << j;
      if (!open) {
        ++blocked;
        continue;
      }
      ASSERT_EQ(xs.count, ref.count) << i << " " << j;
      multi += xs.count > 1;
      total += xs.count;
      for (int k = 0; k < xs.count; ++k) {
        EXPECT_NEAR(xs.c[k].t, ref.t[k], ref.tol[k]);
        const Vec3f n = xs.c[k].shading_normal();
        EXPECT_NEAR(dot(n, ref.n[k]), 1.f, 1e-5f);
      }
      // A plain occlusion query: the water (or the bed) is opaque.
      EXPECT_EQ(w.occluded(r), ref.count > 0 || ref.blocked);
    }
  EXPECT_EQ(rays, 1200);
  EXPECT_GT(multi, 50);    // rays crossing the waves two or more times
  EXPECT_GT(blocked, 50);  // rays down to the bed
  EXPECT_GT(total, 800);
}

}  // namespace
}  // namespace wc
