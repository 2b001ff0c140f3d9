// `watercast export` of a scene with several surfaces (export_run.cpp, docs/export.md): one
// exporter per target and surface; each surface's files carry its name and hold the same
// bytes as the export of a scene of that surface alone; POV-Ray's scene.pov draws every
// surface; Blender's blender.json lists every surface's object, files and counts.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "author/author_test_util.h"
#include "core/error.h"
#include "core/exr_io.h"
#include "export/export_run.h"

namespace wc {
namespace {

using test::TempDir;

Json scene_json() {
  return Json::parse(R"({
    "sources": {"a": "p/a", "b": "p/b"},
    "surfaces": [
      {"name": "slide", "source": "a", "base": {"type": "rectangle", "size": [2.9, 2.3]},
       "height_scale": 0.2, "subdivision": 1, "foam": {"from_patch": true}},
      {"name": "pool", "source": "b", "base": {"type": "disc", "radius": 1.0},
       "position": [3, 0, -0.5], "height_scale": 0.1, "subdivision": 0}
    ],
    "objects": [{"name": "duck", "type": "floating", "surface": "pool", "model": "m.obj",
                 "start": [4, 6]}],
    "render": {"resolution": [32, 24]}
  })");
}

// Surface k alone, as the one-surface shorthand.
Json alone(std::size_t k) {
  Json j = scene_json();
  j["surface"] = j["surfaces"][k];
  j["surface"].erase("name");
  j.erase("surfaces");
  if (k == 0)
    j.erase("objects");
  else
    j["objects"][0].erase("surface");
  return j;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in) << p;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct Patches {
  TempDir dir{"export_surfaces"};
  Patches() {
    test::write_wave_patch(dir.path / "p" / "a", 30, 24, 3, 10);
    test::write_wave_patch(dir.path / "p" / "b", 16, 12, 3, 10, 0.7);
    test::write_obj(dir.path / "m.obj");
  }
  Scene scene(const Json& j) const { return parse_scene(j, dir.path / "s.json", dir.path); }
};

TEST(ExportSurfaces, EverySurfaceUnderItsNameAsIfAlone) {
  const Patches su;
  const FrameRange frames{2, 3};
  const ExportResult r =
      export_scene(su.scene(scene_json()), su.dir.path / "two", {"pov", "blender", "exr"}, frames);
  EXPECT_EQ(r.frames_written, 2);
  const fs::path two = su.dir.path / "two";
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string name = k == 0 ? "slide" : "pool";
    SCOPED_TRACE(name);
    const fs::path one = su.dir.path / ("alone_" + name);
    export_scene(su.scene(alone(k)), one, {"pov", "blender", "exr"}, frames);
    for (int t = 2; t <= 3; ++t)
      for (const std::string f :
           {"maps.####.exr", "displacement.####.exr", "velocity.####.exr", "maps_foam.####.png",
            "water.####.inc", "pigment.####.png", "water.####.bin", "foam.####.png"}) {
        const std::string plain = expand_frame_pattern(f, t);
        const std::size_t at = f.find("####");
        const std::string named =
            expand_frame_pattern(f.substr(0, at) + name + "." + f.substr(at), t);
        ASSERT_TRUE(fs::exists(two / named)) << named;
        EXPECT_FALSE(fs::exists(two / plain)) << plain;
        EXPECT_EQ(bytes(two / named), bytes(one / plain)) << named;
      }
    // Blender's files named once per surface: topology.NAME.bin, water.NAME.pc2 (the surface
    // alone: topology.bin, water.pc2).
    for (const std::string f : {"topology", "water"}) {
      const std::string ext = f == "water" ? ".pc2" : ".bin";
      ASSERT_TRUE(fs::exists(two / (f + "." + name + ext))) << f << ext;
      EXPECT_EQ(bytes(two / (f + "." + name + ext)), bytes(one / (f + ext)));
    }
    EXPECT_FALSE(fs::exists(two / "water.pc2"));
    // The maps are the surface's own grid: 30×24 and the disc's 16×12.
    const ExrImage m = read_exr(two / ("maps." + name + ".0002.exr"));
    EXPECT_EQ(m.channels.at("height").width(), k == 0 ? 30 : 16);
    EXPECT_EQ(m.channels.at("height").height(), k == 0 ? 24 : 12);
  }
  // The objects, once, and the duck as posed on the pool alone.
  EXPECT_EQ(bytes(two / "objects.0002.inc"), bytes(su.dir.path / "alone_pool/objects.0002.inc"));
  // scene.pov includes and draws both surfaces' frames.
  const std::string pov = bytes(two / "scene.pov");
  for (const char* name : {"slide", "pool"}) {
    EXPECT_NE(pov.find(std::string("#include concat(\"water.") + name + ".\", Frame, \".inc\")"),
              std::string::npos)
        << pov;
    EXPECT_NE(pov.find(std::string("png concat(\"pigment.") + name + ".\", Frame, \".png\")"),
              std::string::npos);
  }
}

// blender.json (read by load.py) names each surface's object and files and holds its counts,
// which equal those of the surface exported alone; the totals are their sums.
TEST(ExportSurfaces, BlenderListsEverySurface) {
  const Patches su;
  const FrameRange frames{2, 3};
  export_scene(su.scene(scene_json()), su.dir.path / "b", {"blender"}, frames);
  const Json j = read_json_file(su.dir.path / "b/blender.json");
  ASSERT_EQ(j.at("surfaces").size(), 2u);
  std::size_t vertices = 0, triangles = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const std::string name = k == 0 ? "slide" : "pool";
    const Json& s = j.at("surfaces")[k];
    EXPECT_EQ(s.at("object"), name);
    EXPECT_EQ(s.at("topology"), "topology." + name + ".bin");
    EXPECT_EQ(s.at("positions"), "water." + name + ".####.bin");
    EXPECT_EQ(s.at("cache"), "water." + name + ".pc2");
    EXPECT_EQ(s.at("foam"), "foam." + name + ".####.png");
    export_scene(su.scene(alone(k)), su.dir.path / ("alone_" + name), {"blender"}, frames);
    const Json one = read_json_file(su.dir.path / ("alone_" + name) / "blender.json");
    ASSERT_EQ(one.at("surfaces").size(), 1u);
    EXPECT_EQ(one.at("surfaces")[0].at("object"), "Water");
    EXPECT_EQ(one.at("surfaces")[0].at("positions"), "water.####.bin");
    EXPECT_EQ(s.at("vertices"), one.at("vertices"));
    EXPECT_EQ(s.at("triangles"), one.at("triangles"));
    vertices += s.at("vertices").get<std::size_t>();
    triangles += s.at("triangles").get<std::size_t>();
  }
  EXPECT_EQ(j.at("vertices").get<std::size_t>(), vertices);
  EXPECT_EQ(j.at("triangles").get<std::size_t>(), triangles);
  // The objects (on the pool) once, with a pose per frame.
  ASSERT_EQ(j.at("objects").size(), 1u);
  EXPECT_EQ(j.at("objects")[0].at("frames").size(), 2u);
}

}  // namespace
}  // namespace wc
