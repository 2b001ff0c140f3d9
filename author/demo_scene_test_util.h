// The example scenes (scenes/*.json) on real water, for the author tests: the demo's two
// patches, which scripts/demo reconstructs from scenes/footage into out/demo/, are stood in
// for by the same clips made into patches without recon (author/test_water.h: smoothed
// luminance minus its temporal mean as height, shifted heights as velocities, the bright part
// as foam), 40 frames at 10 fps like the demo's, written to disk; the scene file itself is
// read unchanged but for its "../out/demo/..." patch paths.
#pragma once
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "author/scene.h"
#include "author/test_water.h"
#include "core/json_io.h"
#include "core/patch.h"
#include "tests/support/temp_dir.h"

namespace wc::test {

inline void write_patch(const std::filesystem::path& dir, const PatchSource& src) {
  PatchWriter pw(dir, src.width(), src.height());
  for (int t = 1; t <= src.frames(); ++t) pw.write(t, src.frame(t));
  PatchInfo info;
  info.fps = src.fps();
  info.frames = src.frames();
  info.ed_per_frame.assign(std::size_t(src.frames()), 0.0);
  info.method = "test_water";
  pw.finish(info);
}

// scenes/NAME with its demo patches replaced by real patches written under `dir`; `edit`
// may change the scene's JSON before it is parsed.
inline Scene demo_scene(const std::string& name, const std::filesystem::path& dir, int frames = 40,
                        const std::function<void(Json&)>& edit = nullptr) {
  namespace fs = std::filesystem;
  const fs::path demo = dir / "demo";
  fs::create_directories(demo);
  if (!fs::exists(demo / "lake.patch"))
    write_patch(demo / "lake.patch",
                *real_patch("video/lake_ripples_100x100.mp4", 0, 0, 100, 100, 1, frames, 10.0));
  if (!fs::exists(demo / "flowing.patch"))
    write_patch(demo / "flowing.patch",
                *real_patch("video/flowing_water_100x100.mp4", 0, 0, 100, 100, 1, frames, 10.0));
  const fs::path scenes = fs::path(WATERCAST_SOURCE_DIR) / "scenes";
  std::ifstream in(scenes / name);
  if (!in) throw Error("cannot read " + (scenes / name).string());
  Json j = Json::parse(in);
  for (auto& [key, def] : j["sources"].items())
    if (def.is_string() && def.get<std::string>().rfind("../out/demo/", 0) == 0)
      def = (demo / def.get<std::string>().substr(12)).string();
  if (edit) edit(j);
  return parse_scene(j, scenes / name, scenes);
}

}  // namespace wc::test
