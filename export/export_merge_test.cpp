// `watercast export -o` onto an existing export (export_run.cpp, core/resume_dir.h, docs/export.md
// "Adding frames"), for a scene with two surfaces and a floating object, to pov and exr: pieces
// give the folder of one run byte for byte (every surface's frames, the objects' includes,
// scene.ini over the union, export.json); a gap is listed in export.json and scene.ini covers
// its span; other targets are refused with one line and the folder left as it was.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>

#include "author/author_test_util.h"
#include "core/error.h"
#include "core/json_io.h"
#include "export/export_run.h"

namespace wc {
namespace {

using test::TempDir;

const char* kScene = R"({
  "sources": {"a": "p/a", "b": "p/b"},
  "frames": "1-4",
  "surfaces": [
    {"name": "slide", "source": "a", "base": {"type": "rectangle", "size": [2.9, 2.3]},
     "height_scale": 0.2, "subdivision": 1},
    {"name": "pool", "source": "b", "base": {"type": "disc", "radius": 1.0},
     "position": [3, 0, -0.5], "height_scale": 0.1, "subdivision": 0}
  ],
  "objects": [{"name": "duck", "type": "floating", "surface": "pool", "model": "m.obj",
               "start": [4, 6]}],
  "render": {"resolution": [32, 24]}
})";

// Every file under dir (hidden ones too) and its bytes.
std::map<std::string, std::string> files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      out[e.path().lexically_relative(dir).string()] = {std::istreambuf_iterator<char>(in), {}};
    }
  return out;
}

struct Fixture {
  TempDir dir{"export_merge"};
  Scene scene;
  Fixture() : scene(make()) {}
  Scene make() {
    test::write_wave_patch(dir.path / "p" / "a", 30, 24, 4, 10);
    test::write_wave_patch(dir.path / "p" / "b", 16, 12, 4, 10, 0.7);
    test::write_obj(dir.path / "m.obj");
    return parse_scene(Json::parse(kScene), dir.path / "s.json", dir.path);
  }
  void run(const std::string& out, int a, int b, std::vector<std::string> to = {"pov", "exr"}) {
    export_scene(scene, dir.path / out, to, FrameRange{a, b});
  }
};

TEST(ExportMerge, PiecesGiveTheFolderOfOneRun) {
  Fixture f;
  f.run("one", 1, 4);
  f.run("pieces", 3, 4);
  f.run("pieces", 1, 1);
  f.run("pieces", 2, 3);
  const auto one = files(f.dir.path / "one"), pieces = files(f.dir.path / "pieces");
  ASSERT_EQ(one.size(), pieces.size());
  for (const auto& [name, bytes] : one) {
    ASSERT_TRUE(pieces.count(name)) << name;
    EXPECT_TRUE(pieces.at(name) == bytes) << name;
  }
  EXPECT_TRUE(one.count("water.pool.0004.inc") && one.count("maps.slide.0001.exr") &&
              one.count("objects.0002.inc") && one.count(".watercast-frames.json"));
  EXPECT_NE(one.at("scene.ini").find("Initial_Frame=1\nFinal_Frame=4\n"), std::string::npos);
}

TEST(ExportMerge, AGapIsListedAndTheSceneFilesCoverItsSpan) {
  Fixture f;
  f.run("gap", 4, 4);
  f.run("gap", 1, 1);
  const Json info = read_json_file(f.dir.path / "gap" / "export.json");
  EXPECT_EQ(info.at("frames"), Json::array({1, 4}));
  EXPECT_EQ(info.at("frames_present"), Json::parse("[[1, 1], [4, 4]]"));
  EXPECT_TRUE(fs::exists(f.dir.path / "gap" / "maps.pool.0004.exr"));
  EXPECT_FALSE(fs::exists(f.dir.path / "gap" / "maps.pool.0002.exr"));
  const auto g = files(f.dir.path / "gap");
  EXPECT_NE(g.at("scene.ini").find("Initial_Frame=1\nFinal_Frame=4\n"), std::string::npos);
}

TEST(ExportMerge, OtherTargetsAreRefusedAndTheFolderKept) {
  Fixture f;
  f.run("out", 1, 3);
  const auto before = files(f.dir.path / "out");
  const fs::path out = f.dir.path / "out";
  try {
    f.run("out", 2, 2, {"exr"});
    FAIL() << "merged into an export of other targets";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              out.string() +
                  ": holds frames 1-3 of other inputs (targets); this run writes 2 "
                  "only: write every frame it holds or remove the folder");
  }
  EXPECT_TRUE(files(out) == before);
  EXPECT_FALSE(fs::exists(out.parent_path() / ".out.partial"));
  // Every frame it holds written again: replaced as a whole, by the exr export alone.
  f.run("out", 1, 3, {"exr"});
  EXPECT_FALSE(fs::exists(out / "scene.pov"));
  EXPECT_TRUE(fs::exists(out / "maps.slide.0003.exr"));
}

}  // namespace
}  // namespace wc
