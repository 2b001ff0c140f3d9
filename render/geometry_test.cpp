// render/geometry.cpp: refitting the water's BVH gives the same hits as rebuilding it; the
// water's two time steps follow its velocities; (s, t), normals and foam are interpolated; the
// set is placed; an object instance follows its pose; the ground lies ground_depth below.
#include <gtest/gtest.h>

#include <cmath>

#include "author/render_settings.h"
#include "author/surface_author.h"
#include "core/error.h"
#include "core/progress.h"
#include "render/device.h"
#include "render/geometry.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

test::PatchSpec wavy() {
  test::PatchSpec p;
  p.width = 24, p.height = 20, p.frames = 3;
  p.height_fn = [](int x, int y, int t) { return 0.1f * std::sin(0.5f * x + 0.3f * y + t); };
  p.u_fn = [](int, int, int) { return 0.5f; };
  p.foam_fn = [](int x, int, int) { return x > 12 ? 1.f : 0.f; };
  return p;
}

TEST(Geometry, RefitEqualsRebuild) {
  test_support::TempDir tmp("geom");
  const Scene scene = test::make_test_scene(tmp, wavy(), {{"environment", {{"ground", false}}}});
  const RenderSettings rs;
  EmbreeDevice device;
  World refit(device, scene, rs, 0.0, {true}), rebuild(device, scene, rs, 0.0, {false});
  SurfaceAuthor sa(scene);
  double t_refit = 0, t_rebuild = 0;
  for (int t = 1; t <= 3; ++t) {
    sa.load(t);
    sa.build();
    const Field foam = sa.foam_map();
    const SurfaceFrame sf{&sa.mesh(), &foam, false};
    refit.update({sf}, {}, {});
    rebuild.update({sf}, {}, {});
    t_refit += refit.seconds_last_commit();
    t_rebuild += rebuild.seconds_last_commit();
    int hits = 0;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j) {
        Ray r;
        r.o = {-2.5f + 0.125f * i, -2.5f + 0.125f * j, 3};
        r.d = normalize(Vec3f(0.1f, 0.05f, -1));
        r.time = 0.3f;
        const SurfaceHit a = refit.intersect(r), b = rebuild.intersect(r);
        ASSERT_EQ(a.valid, b.valid);
        if (!a.valid) continue;
        ++hits;
        EXPECT_EQ(a.prim_id, b.prim_id);
        EXPECT_NEAR(a.distance, b.distance, 1e-5f);
      }
    EXPECT_GT(hits, 900);
  }
  RecordProperty("refit_seconds", std::to_string(t_refit));
  RecordProperty("rebuild_seconds", std::to_string(t_rebuild));
}

TEST(Geometry, WaterInterpolationAndMotion) {
  test_support::TempDir tmp("geom");
  test::PatchSpec p;  // flat, moving along +x at 2 px a frame, foam on the right half
  p.width = 11, p.height = 11;
  p.u_fn = [](int, int, int) { return 2.f; };
  p.foam_fn = [](int x, int, int) { return x >= 5 ? 1.f : 0.f; };
  const Scene scene = test::make_test_scene(tmp, p, {{"environment", {{"ground", false}}}}, 1.0);
  RenderSettings rs;
  rs.shutter = 0.5;
  EmbreeDevice device;
  World w(device, scene, rs, 0.0);
  SurfaceAuthor sa(scene);
  sa.load(1);
  sa.build();
  const Field foam = sa.foam_map();
  w.update({{&sa.mesh(), &foam, false}}, {}, {});
  // 1 unit wide over 10 px: 0.1 units a px, 2 px a frame at 10 fps = 2 units/s.
  const float speed = 2.f;
  auto hit_at = [&](float x, float time) {
    Ray r;
    r.o = {x, 0.1f, 1};
    r.d = {0, 0, -1};
    r.time = time;
    return w.intersect(r);
  };
  const SurfaceHit h = hit_at(0.2f, 0.5f);
  ASSERT_TRUE(h.valid);
  EXPECT_EQ(h.kind, SurfaceKind::Water);
  EXPECT_NEAR(h.distance, 1.f, 1e-5f);
  EXPECT_NEAR(h.sp.ng.z, 1.f, 1e-5f);  // faces up, out of the water
  EXPECT_NEAR(h.sp.n.z, 1.f, 1e-5f);
  EXPECT_NEAR(h.velocity.x, speed, 1e-4f);
  EXPECT_NEAR(h.sp.uv.x, 0.7f, 1e-4f);  // s = (x + 0.5) / 1
  EXPECT_NEAR(h.sp.uv.y, 0.6f, 1e-4f);  // t = (y + 0.5) / 1
  EXPECT_NEAR(h.foam, 1.f, 1e-5f);
  EXPECT_NEAR(hit_at(-0.2f, 0.5f).foam, 0.f, 1e-5f);
  // The right edge (x = 0.5 at the frame's time) moves by speed * shutter / fps = 0.1 over the
  // shutter: at time 0 it is at 0.45, at time 1 at 0.55.
  EXPECT_TRUE(hit_at(0.44f, 0.f).valid);
  EXPECT_FALSE(hit_at(0.46f, 0.f).valid);
  EXPECT_TRUE(hit_at(0.54f, 1.f).valid);
  EXPECT_FALSE(hit_at(0.56f, 1.f).valid);
}

TEST(Geometry, GroundSetAndObjects) {
  test_support::TempDir tmp("geom");
  tmp.write("tri.obj", "v -1 -1 0\nv 1 -1 0\nv 0 1 0\nf 1 2 3\n");
  const Json extra = {
      {"environment", {{"ground", true}, {"ground_depth", 0.75}}},
      {"set", Json::array({{{"model", "tri.obj"}, {"position", {10, 0, 2}}, {"scale", 2.0}}})},
      {"objects",
       Json::array(
           {{{"name", "d"}, {"type", "floating"}, {"model", "tri.obj"}, {"start", {5, 5}}}})}};
  const Scene scene = test::make_test_scene(tmp, test::PatchSpec{}, extra);
  RenderSettings rs;
  EmbreeDevice device;
  World w(device, scene, rs, 0.0);
  SurfaceAuthor sa(scene);
  sa.load(1);
  sa.build();
  ObjectPose now, before;
  now.position = {20, 0, 1};
  before.position = {19.9, 0, 1};
  w.update({{&sa.mesh(), nullptr, false}}, {now}, {before});
  auto down = [&](float x, float y) {
    Ray r;
    r.o = {x, y, 5};
    r.d = {0, 0, -1};
    return w.intersect(r);
  };
  const SurfaceHit g = down(50, 50);
  ASSERT_TRUE(g.valid);
  EXPECT_EQ(g.kind, SurfaceKind::Ground);
  EXPECT_NEAR(g.sp.p.z, -0.75f, 1e-4f);
  EXPECT_NE(g.material, nullptr);
  const SurfaceHit s = down(10, -1.5f);  // scaled by 2: spans y -2..2
  ASSERT_TRUE(s.valid);
  EXPECT_EQ(s.kind, SurfaceKind::Set);
  EXPECT_NEAR(s.sp.p.z, 2.f, 1e-4f);
  EXPECT_NEAR(s.sp.ng.z, 1.f, 1e-5f);  // faces the ray
  const SurfaceHit o = down(20, 0);
  ASSERT_TRUE(o.valid);
  EXPECT_EQ(o.kind, SurfaceKind::Object);
  EXPECT_NEAR(o.sp.p.z, 1.f, 1e-4f);
  EXPECT_NEAR(o.velocity.x, 0.1f * float(scene.fps), 1e-3f);  // 0.1 a frame
  EXPECT_EQ(w.triangle_count(), sa.mesh().triangles.size() + 2 + 1 + 1);
}

TEST(Geometry, BadSetModelNamesTheField) {
  test_support::TempDir tmp("geom");
  tmp.write("bad.obj", "v 0 0 0\n");
  const Scene scene = test::make_test_scene(tmp, test::PatchSpec{},
                                            {{"set", Json::array({{{"model", "bad.obj"}}})}});
  EmbreeDevice device;
  try {
    World w(device, scene, RenderSettings{}, 0.0);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scene.json: set[0].model: "), std::string::npos) << m;
    EXPECT_NE(m.find("no triangles"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace wc
