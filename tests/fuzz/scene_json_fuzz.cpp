// libFuzzer target: scene file text → load_scene (read_json_file, parse_scene: the top level,
// sources and their operations, surface, objects, settings). Any input must give a Scene or a
// wc::Error, never a crash, hang or sanitizer report. The scene lives in a scratch folder with
// small patches p/a, p/b (12x8, 6 frames, 10 fps), p/fast (25 fps), p/tall (12x16) and a
// model models/duck.obj, so scenes that name them reach the operations; those are written
// once at start-up, and each input is only read.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "author/scene.h"
#include "core/error.h"
#include "core/patch.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

void write_patch(const std::filesystem::path& dir, int w, int h, int n, double fps) {
  std::filesystem::create_directories(dir);
  wc::PatchInfo info;
  info.width = w, info.height = h, info.frames = n, info.fps = fps;
  for (int t = 1; t <= n; ++t) {
    wc::PatchFrame f(w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        f.height(x, y) = 0.1f * std::sin(0.7f * x + 0.3f * t);
        f.sfs(x, y) = 0.1f * std::cos(0.5f * y - 0.2f * t);
        f.u(x, y) = 0.2f, f.v(x, y) = -0.1f;
        f.foam(x, y) = (x + y + t) % 4 == 0 ? 1.0f : 0.0f;
      }
    wc::write_patch_frame(wc::patch_frame_path(dir, t), f);
  }
  wc::write_json_file(dir / "patch.json", wc::patch_info_to_json(info));
}

const std::filesystem::path& scene_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = wc::fuzz::scratch_file("scene");
    write_patch(d / "p" / "a", 12, 8, 6, 10);
    write_patch(d / "p" / "b", 12, 8, 6, 10);
    write_patch(d / "p" / "fast", 12, 8, 6, 25);
    write_patch(d / "p" / "tall", 12, 16, 6, 10);
    std::filesystem::create_directories(d / "models");
    std::ofstream(d / "models" / "duck.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scene_dir() / "scene.json";
  wc::fuzz::write_bytes(p, data, size);
  try {
    const wc::Scene scene = wc::load_scene(p);
    (void)scene;
  } catch (const wc::Error&) {
  }
  return 0;
}
