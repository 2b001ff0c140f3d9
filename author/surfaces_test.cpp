// Several surfaces a scene (docs/scenes.md "Several surfaces"): `surfaces` parses into named
// surfaces with objects on the surface they name; each kind of mistake is one error naming
// the field; `author` writes every surface's files under its name, each the same bytes as a
// scene of that surface alone, and objects ride their own surface.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "author/author_run.h"
#include "author/author_test_util.h"
#include "core/error.h"

namespace wc {
namespace {

using test::TempDir;

struct Patches {
  TempDir dir{"surfaces_test"};
  Patches() {
    test::write_wave_patch(dir.path / "p" / "a", 30, 24, 6, 10);
    test::write_wave_patch(dir.path / "p" / "b", 16, 12, 4, 10, 0.7);
    test::write_wave_patch(dir.path / "p" / "fast", 16, 12, 4, 30);
    test::write_obj(dir.path / "m.obj");
  }
};

const Patches& setup() {
  static const Patches s;
  return s;
}

// A river (rectangle) and a pool (disc) beside it, a duck on the pool, a reed by the river.
Json two_surfaces() {
  return Json::parse(R"({
    "sources": {"a": "p/a", "b": "p/b"},
    "surfaces": [
      {"name": "river", "source": "a", "base": {"type": "rectangle", "size": [2.9, 2.3]},
       "height_scale": 0.2, "subdivision": 1, "foam": {"from_patch": true}},
      {"name": "pool", "source": "b", "base": {"type": "disc", "radius": 1.0},
       "position": [3, 0, -0.5], "height_scale": 0.1, "subdivision": 0}
    ],
    "objects": [
      {"name": "duck", "type": "floating", "surface": "pool", "model": "m.obj",
       "start_world": [3.2, 0.1], "heading": "flow"},
      {"name": "reed", "type": "anchored", "model": "m.obj", "root": [10, 5]}
    ]})");
}

Scene parse(const Json& j) {
  return parse_scene(j, "scenes/two.json", setup().dir.path);
}

std::string error_of(const Json& j) {
  try {
    parse(j);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in) << p;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Surfaces, ParseNamesSurfacesAndTheObjectsOnThem) {
  const Scene s = parse(two_surfaces());
  ASSERT_EQ(s.surface_count(), 2u);
  EXPECT_EQ(s.surface_at(0).name, "river");
  EXPECT_EQ(s.surface_at(1).name, "pool");
  EXPECT_EQ(s.surface_at(1).field, "surfaces[1]");
  EXPECT_EQ(s.surface_at(1).base.kind, BaseKind::Disc);
  EXPECT_EQ(s.surface_at(1).subdivision, 0);
  // The scene's frames are those every surface has: b has 4.
  EXPECT_EQ(s.frames.first, 1);
  EXPECT_EQ(s.frames.last, 4);
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].surface, 1u);
  EXPECT_DOUBLE_EQ(s.objects[0].world.z, -0.5);  // [x, y] lies on its own surface's level
  EXPECT_EQ(s.objects[1].surface, 0u);           // default: the first
  // The one-surface shorthand is unnamed.
  Json one = two_surfaces();
  one["surface"] = one["surfaces"][0];
  one["surface"].erase("name");
  one.erase("surfaces");
  one["objects"][0].erase("surface");
  one["objects"][0]["start"] = {5, 5};
  one["objects"][0].erase("start_world");
  const Scene o = parse(one);
  EXPECT_EQ(o.surface_count(), 1u);
  EXPECT_EQ(o.surface.name, "");
  EXPECT_EQ(o.surface.field, "surface");
}

TEST(Surfaces, MistakesNameTheField) {
  struct Case {
    std::function<void(Json&)> edit;
    const char* expect;
  };
  const Case cases[] = {
      {[](Json& j) { j["surface"] = j["surfaces"][0]; },
       "scenes/two.json: surfaces: give surface (one surface) or surfaces (a list), not both"},
      {[](Json& j) { j["surfaces"] = Json::array(); },
       "scenes/two.json: surfaces: expected at least one surface"},
      {[](Json& j) { j["surfaces"][1].erase("name"); },
       "scenes/two.json: surfaces[1].name: missing"},
      {[](Json& j) { j["surfaces"][1]["name"] = "a/b"; },
       "scenes/two.json: surfaces[1].name: 'a/b' is not a surface name"},
      {[](Json& j) { j["surfaces"][1]["name"] = "a b"; }, "surfaces[1].name: 'a b' is not"},
      {[](Json& j) { j["surfaces"][1]["name"] = ""; }, "surfaces[1].name: '' is not"},
      {[](Json& j) { j["surfaces"][1]["name"] = "river"; },
       "scenes/two.json: surfaces[1].name: 'river' is used twice"},
      {[](Json& j) { j["surfaces"][0]["colour"] = 1; },
       "scenes/two.json: surfaces[0].colour: unknown key"},
      {[](Json& j) { j["surfaces"][1]["height_scale"] = "x"; },
       "scenes/two.json: surfaces[1].height_scale: expected a number"},
      {[](Json& j) { j["surfaces"][1]["source"] = "nope"; }, "surfaces[1].source"},
      {[](Json& j) {
         j["surfaces"][1]["base"] = {{"type", "hexagon"}};
       },
       "scenes/two.json: surfaces[1].base.type: unknown base 'hexagon'"},
      {[](Json& j) { j["objects"][0]["surface"] = "lake"; },
       "scenes/two.json: objects[0].surface: no surface 'lake' (the scene's surfaces: river, "
       "pool)"},
      {[](Json& j) {
         j["objects"][0].erase("start_world");
         j["objects"][0]["start"] = {20, 5};  // inside a's 30×24, outside b's 16×12
       },
       "scenes/two.json: objects[0].start: outside the surface's 16x12 grid"},
      {[](Json& j) {
         j["sources"]["f"] = "p/fast";
         j["surfaces"][1]["source"] = "f";
       },
       "scenes/two.json: surfaces[1].source: runs at 30 fps, surfaces[0].source at 10"},
      {[](Json& j) { j["frames"] = "1-6"; },
       "scenes/two.json: frames: 1-6 is past the end of surfaces[1].source (4 frames)"},
      {[](Json& j) {  // the shorthand has no name
         j["surface"] = j["surfaces"][0];
         j.erase("surfaces");
       },
       "scenes/two.json: surface.name: unknown key"},
      {[](Json& j) {
         j["surface"] = j["surfaces"][0];
         j["surface"].erase("name");
         j.erase("surfaces");
         j["objects"][0]["surface"] = "river";
       },
       "scenes/two.json: objects[0].surface: the scene has one unnamed surface"},
  };
  for (const Case& c : cases) {
    Json j = two_surfaces();
    c.edit(j);
    const std::string e = error_of(j);
    EXPECT_NE(e.find(c.expect), std::string::npos) << "expected: " << c.expect << "\ngot: " << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

// One surface of the two, alone (the shorthand), with the objects on it.
Json alone(std::size_t k) {
  Json j = two_surfaces();
  j["surface"] = j["surfaces"][k];
  j["surface"].erase("name");
  j.erase("surfaces");
  Json objs = Json::array();
  for (Json o : j["objects"])
    if (o.value("surface", std::string("river")) == (k == 0 ? "river" : "pool")) {
      o.erase("surface");
      objs.push_back(o);
    }
  j["objects"] = objs;
  return j;
}

TEST(Surfaces, AuthorWritesEverySurfaceUnderItsName) {
  const Patches& su = setup();
  const fs::path out = su.dir.path / "two";
  const FrameRange frames{2, 3};
  const AuthorResult r = author_scene(parse(two_surfaces()), out, frames);
  EXPECT_FALSE(fs::exists(out / "surface.0002.ply"));
  EXPECT_FALSE(fs::exists(out / "foam.0002.exr"));
  const Json info = read_json_file(out / "author.json");
  ASSERT_EQ(info.at("surfaces").size(), 2u);
  std::size_t vertices = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    SCOPED_TRACE(k);
    const std::string name = k == 0 ? "river" : "pool";
    const Json& e = info.at("surfaces")[k];
    EXPECT_EQ(e.at("name"), name);
    EXPECT_EQ(e.at("surface").at("files"), "surface." + name + ".####.ply");
    EXPECT_EQ(e.at("foam").at("files"), "foam." + name + ".####.exr");
    vertices += e.at("surface").at("vertices").get<std::size_t>();
    // Each surface is the same as in a scene of it alone: its mesh and foam files byte for
    // byte, and the objects on it move the same.
    const fs::path one = su.dir.path / ("alone_" + name);
    author_scene(parse(alone(k)), one, frames);
    for (int t = 2; t <= 3; ++t) {
      const std::string ply = expand_frame_pattern("surface." + name + ".####.ply", t);
      const std::string exr = expand_frame_pattern("foam." + name + ".####.exr", t);
      ASSERT_TRUE(fs::exists(out / ply)) << ply;
      ASSERT_TRUE(fs::exists(out / exr)) << exr;
      EXPECT_EQ(bytes(out / ply), bytes(one / expand_frame_pattern("surface.####.ply", t)));
      EXPECT_EQ(bytes(out / exr), bytes(one / expand_frame_pattern("foam.####.exr", t)));
    }
    const Json both = read_json_file(out / "objects.json").at("objects");
    const Json single = read_json_file(one / "objects.json").at("objects");
    ASSERT_EQ(single.size(), 1u);
    const Json& mine = both[k == 0 ? 1 : 0];  // the scene's order: duck (pool), reed (river)
    EXPECT_EQ(mine.at("name"), single[0].at("name"));
    EXPECT_EQ(mine.at("frames"), single[0].at("frames"));
  }
  EXPECT_EQ(r.vertices, vertices);
  // The duck floats on the pool: near its level (z = -0.5, waves of 0.1 × the patch's).
  const Json duck = read_json_file(out / "objects.json").at("objects")[0];
  for (const Json& f : duck.at("frames")) EXPECT_NEAR(f.at("position")[2].get<double>(), -0.5, 0.2);
}

}  // namespace
}  // namespace wc
