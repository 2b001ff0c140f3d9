// The authoring frame loop (author_run.h) end to end on synthetic patches on disk: the files
// of every frame, PLY against the grid (level 0: exact values), foam EXR in (s,t) space,
// velocity units, objects against an independent advection, --frames sub-ranges, and a
// failed run leaving nothing behind.
#include "author/author_run.h"

#include <gtest/gtest.h>

#include <cmath>

#include "author/advect.h"
#include "author/author_test_util.h"
#include "author/ply_writer.h"
#include "core/error.h"
#include "core/exr_io.h"

namespace wc {
namespace {

using test::TempDir;

Json scene_json(int level) {
  Json j = Json::parse(R"({
    "sources": {"a": "p/a", "b": "p/b",
                "ab": {"op": "blend", "inputs": ["a", "b"], "axis": "x", "overlap": 8}},
    "surface": {"source": "ab", "base": {"type": "rectangle", "size": [5.2, 2.3]},
                "height_scale": 0.2,
                "foam": {"layers": [{"source": "b", "opacity": 0.5}]}},
    "global_flow": [0.25, 0.0],
    "objects": [
      {"name": "duck", "type": "floating", "model": "m.obj", "start": [3.5, 10.25]},
      {"name": "reed", "type": "anchored", "model": "m.obj", "root": [40, 5], "speed_ref": 0.3}
    ]})");
  j["surface"]["subdivision"] = level;
  return j;
}

struct RunSetup {
  TempDir dir{"author_run_test"};
  RunSetup() {
    test::write_wave_patch(dir.path / "p" / "a", 30, 24, 6, 10);
    test::write_wave_patch(dir.path / "p" / "b", 30, 24, 6, 10, 0.7);
    test::write_obj(dir.path / "m.obj");
  }
  Scene scene(int level) const {
    return parse_scene(scene_json(level), dir.path / "s.json", dir.path);
  }
};

const RunSetup& setup() {
  static const RunSetup s;
  return s;
}

TEST(AuthorRun, WritesEveryFrameWithGridValuesAtLevelZero) {
  const RunSetup& su = setup();
  const Scene s = su.scene(0);
  const fs::path out = su.dir.path / "out0";
  const AuthorResult r = author_scene(s, out, std::nullopt);
  const int W = 52, H = 24;  // 30 + 30 - 8
  EXPECT_EQ(r.vertices, std::size_t(W * H));
  EXPECT_EQ(r.frames.first, 1);
  EXPECT_EQ(r.frames.last, 6);
  for (int t = 1; t <= 6; ++t) {
    char name[64];
    std::snprintf(name, sizeof name, "surface.%04d.ply", t);
    ASSERT_TRUE(fs::exists(out / name)) << name;
    std::snprintf(name, sizeof name, "foam.%04d.exr", t);
    ASSERT_TRUE(fs::exists(out / name)) << name;
  }
  EXPECT_TRUE(fs::exists(out / "objects.json"));
  EXPECT_TRUE(fs::exists(out / "author.json"));
  // Frame 3: PLY vertex (i, j) is grid point (i, j).
  const Mesh m = read_surface_ply(out / "surface.0003.ply");
  const ExrImage foam = read_exr(out / "foam.0003.exr");
  ASSERT_EQ(foam.width, W);
  ASSERT_EQ(foam.height, H);
  ASSERT_TRUE(foam.channels.count("foam"));
  const PatchFrame f = s.surface.source->frame(3);
  for (int j = 0; j < H; j += 5)
    for (int i = 0; i < W; i += 7) {
      const std::size_t k = std::size_t(j) * W + i;
      EXPECT_NEAR(m.st[k].x, double(i) / (W - 1), 1e-6);
      EXPECT_NEAR(m.st[k].y, 1 - double(j) / (H - 1), 1e-6);
      EXPECT_NEAR(m.foam[k], foam.channels.at("foam")(i, j), 1e-6);  // the EXR in (s,t) space
      EXPECT_NEAR(m.position[k].z, 0.2 * f.height(i, j), 1e-5);
      // px/frame × world per px × fps; the global flow is in u.
      EXPECT_NEAR(m.velocity[k].x, f.u(i, j) * (5.2 / (W - 1)) * 10, 1e-4);
      EXPECT_NEAR(m.velocity[k].y, -f.v(i, j) * (2.3 / (H - 1)) * 10, 1e-4);
    }
  EXPECT_GT(f.u(0, 0), 0.25f);  // wave_frame's u >= 0.1, plus the global flow 0.25
}

TEST(AuthorRun, ObjectsFollowTheVelocityField) {
  const RunSetup& su = setup();
  const Scene s = su.scene(1);
  const fs::path out = su.dir.path / "out1";
  author_scene(s, out, std::nullopt);
  const Json j = read_json_file(out / "objects.json");
  ASSERT_EQ(j["objects"].size(), 2u);
  const Json& duck = j["objects"][0]["frames"];
  ASSERT_EQ(duck.size(), 6u);
  // Independent advection with the same fields: eqs. 4.18–4.19 frame after frame.
  const GridMotion g = plane_motion(52, 24);
  Vec2d p{3.5, 10.25};
  for (int t = 1; t <= 6; ++t) {
    EXPECT_NEAR(duck[t - 1]["grid"][0].get<double>(), p.x, 1e-9) << "frame " << t;
    EXPECT_NEAR(duck[t - 1]["grid"][1].get<double>(), p.y, 1e-9);
    const PatchFrame f = s.surface.source->frame(t);
    p = advect_step(g, f.u, f.v, p, {0, 0});
  }
  // Rotations are unit quaternions; the reed's root stays put and it bends downstream (+x).
  const Json& reed = j["objects"][1]["frames"];
  for (const Json& fr : reed) {
    double n = 0;
    for (double q : fr["rotation"]) n += q * q;
    EXPECT_NEAR(n, 1.0, 1e-9);
    EXPECT_EQ(fr["position"], reed[0]["position"]);
    EXPECT_GT(fr["tip"][0].get<double>(), fr["position"][0].get<double>());
    EXPECT_GT(fr["bend"].get<double>(), 1.0);
  }
  // A sub-range continues the same motion.
  const fs::path part = su.dir.path / "out_part";
  author_scene(s, part, FrameRange{4, 5});
  EXPECT_FALSE(fs::exists(part / "surface.0003.ply"));
  EXPECT_TRUE(fs::exists(part / "surface.0004.ply"));
  const Json jp = read_json_file(part / "objects.json");
  EXPECT_EQ(jp["frames"], Json::array({4, 5}));
  EXPECT_EQ(jp["objects"][0]["frames"][0]["grid"], duck[3]["grid"]);
  EXPECT_EQ(jp["objects"][1]["frames"][1]["rotation"], reed[4]["rotation"]);
}

TEST(AuthorRun, FailedRunLeavesNothing) {
  TempDir d("author_fail_test");
  test::write_wave_patch(d.path / "p" / "a", 20, 16, 5, 10);
  test::write_wave_patch(d.path / "p" / "b", 20, 16, 5, 10);
  test::write_obj(d.path / "m.obj");
  Json j = scene_json(1);
  j.erase("objects");
  const Scene s = parse_scene(j, d.path / "s.json", d.path);
  fs::remove(d.path / "p" / "b" / "frame.0004.exr");  // fails part way through
  const fs::path out = d.path / "out";
  EXPECT_THROW(author_scene(s, out, std::nullopt), Error);
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(d.path))
    EXPECT_EQ(e.path().filename().string().find(".out.tmp"), std::string::npos) << e.path();
  EXPECT_THROW(author_scene(s, d.path / "out", FrameRange{2, 9}), UsageError);
  EXPECT_THROW(author_scene(s, d.path / "no" / "out", std::nullopt), Error);
}

}  // namespace
}  // namespace wc
