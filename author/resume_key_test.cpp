// author --resume's key (author/resume_key.h) covers every patch folder the scene reads:
// named, inline ({"op": "patch"}) and nested inside operations, so touching or
// rewriting any file of any of them refuses a resume; an unchanged scene keeps its key.
#include "author/resume_key.h"

#include <gtest/gtest.h>

#include <chrono>

#include "author/author_test_util.h"

namespace wc {
namespace {

using test::TempDir;

// c is named; a inline inside a blend inside a crop; b inline one level deeper still.
const char* kScene = R"({
  "sources": {"c": "p/c"},
  "surface": {"source": {"op": "crop", "x": 2, "y": 0, "width": 40,
                         "input": {"op": "blend", "axis": "x", "overlap": 8,
                                   "inputs": [{"op": "patch", "path": "p/a"},
                                              {"op": "crop", "x": 0, "y": 0,
                                               "input": {"op": "patch", "path": "p/b"}}]}},
              "base": {"type": "rectangle", "size": [4, 2]},
              "foam": {"layers": [{"source": "c"}]}}})";

struct KeyScene {
  TempDir dir{"resume_key_test"};
  KeyScene() {
    for (const char* p : {"a", "b", "c"}) test::write_wave_patch(dir.path / "p" / p, 30, 24, 4, 10);
  }
  Json key() const {
    const Scene s = parse_scene(Json::parse(kScene), dir.path / "s.json", dir.path);
    return author_resume_key(s, SurfaceFormat::Ply);
  }
  void touch(const std::string& file) const {
    const fs::path f = dir.path / "p" / file;
    fs::last_write_time(f, fs::last_write_time(f) + std::chrono::seconds(3));
  }
};

TEST(AuthorResumeKey, SameSceneSameKey) {
  const KeyScene s;
  EXPECT_EQ(s.key(), s.key());
  EXPECT_EQ(s.key().at("inputs").size(), 3u);
}

TEST(AuthorResumeKey, TouchingAnyFileOfAnInlinePatchChangesIt) {
  const KeyScene s;
  for (const char* f : {"a/frame.0003.exr", "a/patch.json", "b/frame.0001.exr", "c/patch.json"}) {
    const Json before = s.key();
    s.touch(f);
    const Json after = s.key();
    EXPECT_NE(after, before) << f;
    EXPECT_NE(after.at("inputs"), before.at("inputs")) << f;
    EXPECT_EQ(after.at("scene_content"), before.at("scene_content")) << f;
  }
}

TEST(AuthorResumeKey, RewritingAnInlinePatchChangesIt) {
  const KeyScene s;
  const Json before = s.key();
  fs::remove_all(s.dir.path / "p" / "a");
  test::write_wave_patch(s.dir.path / "p" / "a", 30, 24, 4, 10, 0.5);
  EXPECT_NE(s.key().at("inputs"), before.at("inputs"));
}

}  // namespace
}  // namespace wc
