// Scene files (docs/scenes.md): a scene using every feature parses into the right settings;
// each kind of mistake is one error naming the file and the field; the example scenes in
// scenes/ load and author with synthetic patches standing in for the demo's.
#include "author/scene.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "author/author_run.h"
#include "author/author_test_util.h"
#include "author/surface_author.h"
#include "author/demo_scene_test_util.h"
#include "core/error.h"

namespace wc {
namespace {

using test::TempDir;

// Patches: a, b 60×40 at 10 fps (24 frames), c 60×40 at 30 fps, big 120×90.
struct Fixture {
  TempDir dir{"scene_test"};
  Fixture() {
    test::write_wave_patch(dir.path / "p" / "a", 60, 40, 24, 10);
    test::write_wave_patch(dir.path / "p" / "b", 60, 40, 24, 10, 1.0);
    test::write_wave_patch(dir.path / "p" / "c", 60, 40, 24, 30);
    test::write_wave_patch(dir.path / "p" / "big", 120, 90, 24, 10);
    test::write_obj(dir.path / "models" / "duck.obj");
  }
  Scene load(const Json& j) const { return parse_scene(j, "scenes/test.json", dir.path); }
};

// Written once for all the tests here.
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

Json full_scene() {
  return Json::parse(R"({
    "format": "watercast-scene", "version": 1, "name": "everything", "fps": 10, "frames": "2-20",
    "sources": {
      "a": "p/a",
      "b": {"op": "patch", "path": "p/b"},
      "big": "p/big",
      "river": {"op": "blend", "inputs": ["a", "b", {"op": "crop", "input": "a", "x": 0, "y": 0}],
                "axis": "x", "overlap": [20, 15]},
      "looped": {"op": "loop", "input": "river", "overlap": 4},
      "springs": {"op": "composite", "base": "big", "inner": "a", "x": 30, "y": 20,
                  "mode": "additive", "gain": 0.5},
      "wide": {"op": "extend", "input": "a", "width": 100, "height": 50, "overlap": 10, "seed": 3},
      "disc": {"op": "circular", "input": "big", "centre": [60, 45], "radius": 30},
      "tall": {"op": "stretch", "input": "a", "y": 2},
      "later": {"op": "shift", "input": "a", "start": 5},
      "pushed": {"op": "global_flow", "input": "a", "flow": [0.5, 0]}
    },
    "surface": {
      "source": "looped",
      "base": {"type": "strip", "path": [[0, 0], [4, 0, 0], [8, 2]], "width": 2},
      "height_scale": 0.1, "position": [1, 2, 3], "rotation": [0, 0, 30], "scale": 2,
      "subdivision": 2,
      "foam": {"from_patch": false, "layers": [{"source": "b", "opacity": 0.5}],
               "resolution": [64, 32]}
    },
    "global_flow": [0.25, 0],
    "objects": [
      {"name": "duck", "type": "floating", "model": "models/duck.obj", "start": [10, 20],
       "scale": 0.2, "heading": "flow", "offset": 0.01},
      {"type": "anchored", "model": "models/duck.obj", "root": [50, 10], "length": 1.5,
       "max_bend": 30, "speed_ref": 0.2, "response": 0.3}
    ],
    "camera": {"position": [0, -10, 5], "look_at": [0, 0, 0], "fov": 40},
    "lights": [{"type": "sun", "direction": [0, 1, -1], "intensity": 3},
               {"type": "point", "position": [0, 0, 4], "color": [1, 0.9, 0.8]}],
    "environment": {"water_ior": 1.33, "ground_depth": 0.5},
    "render": {"resolution": [320, 240], "spp": 4, "style": "clay", "seed": 7},
    "export": {"targets": ["vdb", "pov"], "vdb_voxel_size": 0.02}
  })");
}

TEST(Scene, EveryFeatureParses) {
  const Fixture& fx = fixture();
  const Scene s = fx.load(full_scene());
  EXPECT_EQ(s.name, "everything");
  EXPECT_EQ(s.fps, 10);
  EXPECT_EQ(s.frames.first, 2);
  EXPECT_EQ(s.frames.last, 20);
  // 60 + 60 - 20 + 60 - 15 wide, looped: 24 - 4 frames.
  EXPECT_EQ(s.surface.source->width(), 145);
  EXPECT_EQ(s.surface.source->height(), 40);
  EXPECT_EQ(s.surface.source->frames(), 20);
  EXPECT_EQ(s.sources.at("springs")->width(), 120);
  EXPECT_EQ(s.sources.at("wide")->width(), 100);
  EXPECT_EQ(s.sources.at("disc")->height(), 31);
  EXPECT_EQ(s.sources.at("tall")->height(), 80);
  EXPECT_EQ(s.surface.base.kind, BaseKind::Strip);
  EXPECT_EQ(s.surface.base.path.size(), 3u);
  EXPECT_EQ(s.surface.subdivision, 2);
  EXPECT_DOUBLE_EQ(s.surface.shape.placement.scale, 2);
  EXPECT_FALSE(s.surface.patch_foam);
  ASSERT_EQ(s.surface.foam_layers.size(), 1u);
  EXPECT_EQ(s.surface.foam_width, 64);
  EXPECT_DOUBLE_EQ(s.global_flow.x, 0.25);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].heading, Heading::Flow);
  EXPECT_EQ(s.objects[1].name, "anchored2");
  EXPECT_TRUE(s.objects[1].model.is_absolute());
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.render.at("style"), "clay");  // kept as data; render/ checks it
  EXPECT_EQ(s.export_settings.targets.size(), 2u);
  // The global flow is in the surface's velocities: frame velocity = blend + 0.25.
  const PatchFrame f = s.surface.source->frame(3);
  EXPECT_TRUE(std::isfinite(f.u(10, 10)));
}

struct BadCase {
  const char* pointer;  // JSON pointer to change ("" = remove nothing)
  const char* value;    // new value (JSON), or null to remove the member
  const char* expect;   // substring of the one-line error
};

TEST(Scene, MistakesNameTheField) {
  const Fixture& fx = fixture();
  const BadCase cases[] = {
      {"/surface/height_scale", R"("tall")",
       "scenes/test.json: surface.height_scale: expected a number"},
      {"/colour", R"(1)", "scenes/test.json: colour: unknown key"},
      {"/sources/b/paht", R"("p/b")", "sources.b.paht: unknown key"},
      {"/sources/a", R"("p/missing")", "sources.a: no such patch folder"},
      {"/sources/b/path", R"("p/nope")", "sources.b.path: no such patch folder"},
      {"/sources/river/overlap", R"([80, 15])",
       "sources.river.overlap[0]: 80 px is wider than inputs[1] (60 px wide)"},
      {"/sources/river/overlap", R"([20, "x"])", "sources.river.overlap[1]: expected an integer"},
      {"/sources/river/overlap", R"([20])", "sources.river.overlap: expected 2 overlaps"},
      {"/sources/river/inputs/1", R"({"op": "patch", "path": "p/c"})",
       "sources.river.inputs[1]: runs at 30 fps, inputs[0] at 10 fps"},
      {"/sources/river/inputs/1", R"("big")", "sources.river.inputs[1]: height 90 differs"},
      {"/sources/river/axis", R"("z")", "sources.river.axis: expected \"x\" or \"y\""},
      {"/sources/springs/inner", R"({"op": "patch", "path": "p/c"})",
       "sources.springs.inner: runs at 30 fps"},
      {"/sources/springs/x", R"(70)", "sources.springs.x: expected an integer in [0, 60]"},
      {"/sources/looped/overlap", R"(50)",
       "sources.looped.overlap: expected an integer in [1, 12]"},
      {"/sources/wide/overlap", R"(45)", "sources.wide.overlap: expected an integer in [1, 39]"},
      {"/sources/disc/radius", R"(50)", "sources.disc.radius: a disc of radius 50"},
      {"/sources/tall/op", R"("squash")", "sources.tall.op: unknown operation 'squash'"},
      {"/sources/later/input", R"("nobody")", "sources.later.input: no source named 'nobody'"},
      {"/sources/later/input", R"("later")", "refers to itself"},
      {"/surface/source", R"(3)", "surface.source: expected a source name"},
      {"/surface/base/type", R"("cone")", "surface.base.type: unknown base 'cone'"},
      {"/surface/base/width", R"(40)", "surface.base.width: a strip 40 wide folds"},
      {"/surface/base/path", R"([[0, 0]])", "surface.base.path: expected at least two points"},
      {"/surface/subdivision", R"(9)", "surface.subdivision: expected an integer in [0, 4]"},
      {"/surface/foam/layers/0/source", R"({"op": "patch", "path": "p/c"})",
       "surface.foam.layers[0].source: runs at 30"},
      {"/surface/foam/layers/0/opacity", R"(2)",
       "surface.foam.layers[0].opacity: expected a number in [0, 1]"},
      {"/fps", R"(25)", "fps: the scene says 25"},
      {"/frames", R"("5-90")", "frames: 5-90 is past the end"},
      {"/frames", R"("9-3")", "frames: '9-3' is reversed"},
      {"/objects/0/model", R"("models/goose.obj")", "objects[0].model: no such file"},
      {"/objects/0/start", R"([500, 1])", "objects[0].start: outside the surface's 145x40 grid"},
      {"/objects/0/type", R"("flying")", "objects[0].type: unknown object type"},
      {"/objects/1/max_bend", R"(120)", "objects[1].max_bend: expected a number in [0, 90]"},
      {"/objects/1/name", R"("duck")", "objects[1].name: 'duck' is used twice"},
      {"/camera/up", R"([0, 2, -1])", "camera.up: must not be parallel"},
      {"/lights/0/type", R"("laser")", "lights[0].type: expected \"sun\" or \"point\""},
      {"/environment/hdri", R"("sky.exr")", "environment.hdri: no such file"},
      {"/render", R"(7)", "render: expected an object"},
      {"/export/targets/1", R"("fbx")", "export.targets[1]: unknown export target 'fbx'"},
  };
  for (const BadCase& c : cases) {
    Json j = full_scene();
    j[Json::json_pointer(c.pointer)] = Json::parse(c.value);
    try {
      fx.load(j);
      ADD_FAILURE() << c.pointer << " = " << c.value << ": no error";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(c.expect), std::string::npos) << c.pointer << ": got '" << m << "'";
      EXPECT_EQ(m.find('\n'), std::string::npos);
      EXPECT_EQ(e.exit_code(), 1);
    }
  }
  Json j = full_scene();
  j.erase("surface");
  EXPECT_THROW(
      {
        try {
          fx.load(j);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("surface: missing"), std::string::npos);
          throw;
        }
      },
      Error);
}

TEST(Scene, ObjectOnTheWorldSurfaceAndOffIt) {
  const Fixture& fx = fixture();
  Json j = Json::parse(R"({"sources": {"a": "p/a"},
    "surface": {"source": "a", "base": {"type": "rectangle", "size": [5.9, 3.9]}},
    "objects": [{"type": "floating", "model": "models/duck.obj", "start_world": [1.0, -0.5]}]})");
  const Scene s = fx.load(j);
  SurfaceAuthor sa(s);
  ObjectSimulator sim(s.objects, sa.base(), s.surface.shape, "objects");
  sa.load(1);
  sa.build();
  const auto poses = sim.poses(sa.shaped());
  // x = -2.95 + 0.1 i, y = 1.95 - 0.1 j: the point (1.0, -0.5) is grid (39.5, 24.5).
  EXPECT_NEAR(poses[0].grid.x, 39.5, 1e-6);
  EXPECT_NEAR(poses[0].grid.y, 24.5, 1e-6);
  j["objects"][0]["start_world"] = {9.0, 0.0};
  const Scene off = fx.load(j);
  SurfaceAuthor sa2(off);
  try {
    ObjectSimulator bad(off.objects, sa2.base(), off.surface.shape, "scenes/test.json: objects");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("objects[0].start_world: the point is not on the water"),
              std::string::npos)
        << e.what();
  }
}

// The examples in scenes/ reconstruct their footage (recon sources): stand-ins of the same
// clips, ROIs and first frames (author/demo_scene_test_util.h) let each one load and author
// its first frame here.
TEST(Scene, ExampleScenesLoadAndAuthor) {
  const fs::path src = fs::path(WATERCAST_SOURCE_DIR) / "scenes";
  TempDir tmp("example_scenes");
  int n = 0;
  for (const auto& e : fs::directory_iterator(src)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().filename().string());
    ++n;
    const auto t0 = std::chrono::steady_clock::now();
    const Scene s = test::demo_scene(e.path().filename().string(), tmp.path);
    const FrameRange one{s.frames.first, s.frames.first};
    const AuthorResult r = author_scene(s, tmp.path / ("out_" + e.path().stem().string()), one);
    EXPECT_GT(r.triangles, 0u);
    std::printf("[ measure  ] %s: %zu vertices, %.2f s\n", e.path().filename().c_str(), r.vertices,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    EXPECT_TRUE(fs::exists(tmp.path / ("out_" + e.path().stem().string()) / "objects.json"));
  }
  EXPECT_EQ(n, 7) << "example scenes";
}

}  // namespace
}  // namespace wc
