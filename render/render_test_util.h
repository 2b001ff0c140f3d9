// Test scenes for render/*_test.cpp (header-only): a synthetic water patch written into a
// temporary folder (height, velocity and foam given as functions of grid position and frame)
// and a scene JSON around it, loaded with load_scene. The scene's other sections are the
// caller's (JSON merged over the defaults below).
#pragma once
#include <cmath>
#include <functional>
#include <string>

#include "author/scene.h"
#include "core/patch.h"
#include "tests/support/temp_dir.h"

namespace wc::test {

struct PatchSpec {
  int width = 16, height = 12, frames = 3;
  double fps = 10;
  std::function<float(int x, int y, int t)> height_fn = [](int, int, int) { return 0.f; };
  std::function<float(int x, int y, int t)> u_fn = [](int, int, int) { return 0.f; };
  std::function<float(int x, int y, int t)> v_fn = [](int, int, int) { return 0.f; };
  std::function<float(int x, int y, int t)> foam_fn = [](int, int, int) { return 0.f; };
};

inline void write_test_patch(const std::filesystem::path& dir, const PatchSpec& s) {
  std::filesystem::create_directories(dir);
  PatchInfo info;
  info.width = s.width, info.height = s.height, info.frames = s.frames, info.fps = s.fps;
  info.method = "synthetic";
  info.ed_per_frame.assign(std::size_t(s.frames), 0.0);
  for (int t = 1; t <= s.frames; ++t) {
    PatchFrame f(s.width, s.height);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        f.height(x, y) = s.height_fn(x, y, t);
        f.sfs(x, y) = f.height(x, y);
        f.u(x, y) = s.u_fn(x, y, t);
        f.v(x, y) = s.v_fn(x, y, t);
        f.foam(x, y) = s.foam_fn(x, y, t);
      }
    write_patch_frame(patch_frame_path(dir, t), f);
  }
  write_json_file(dir / "patch.json", patch_info_to_json(info));
}

// A scene in `tmp` over a patch written from `patch`: the surface a rectangle of `size` world
// units centred at the origin (rest level z = 0), subdivision 0; `extra` merged on top (camera,
// lights, environment, render, set, objects...).
inline Scene make_test_scene(const test_support::TempDir& tmp, const PatchSpec& patch,
                             const Json& extra = Json::object(), double size = 4.0) {
  write_test_patch(tmp.path / "p", patch);
  Json j = {{"sources", {{"w", "p"}}},
            {"surface",
             {{"source", "w"},
              {"base", {{"type", "rectangle"}, {"size", Json::array({size, size})}}},
              {"height_scale", 1.0},
              {"subdivision", 0},
              {"foam", {{"from_patch", true}}}}}};
  j.merge_patch(extra);
  write_json_file(tmp.path / "scene.json", j);
  return load_scene(tmp.path / "scene.json");
}

}  // namespace wc::test
