// The example scenes (scenes/*.json) on real water, for the author tests: their recon sources
// (author/source_recon.h: a clip of scenes/footage reconstructed on first use) are stood in for
// by the same clips, cropped to the same ROI, made into patches without recon
// (author/test_water.h: smoothed luminance minus its temporal mean as height, shifted heights
// as velocities, the bright part as foam), at most `frames` frames from the same first frame,
// written to disk, so no test reconstructs or writes a cache; the scene file itself is read
// unchanged but for those sources (and "../out/demo/..." patch paths of older scenes).
#pragma once
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "author/scene.h"
#include "author/test_water.h"
#include "core/frame_range.h"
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

// The stand-in of a recon definition of `scenes`: a patch folder under dir.
inline std::string stand_in_patch(const Json& def, const std::filesystem::path& dir, int frames) {
  namespace fs = std::filesystem;
  struct Clip {
    const char* name;
    int w, h;
    double fps;
  };
  static const Clip clips[] = {{"lake_ripples_100x100.mp4", 100, 100, 10},
                               {"flowing_water_100x100.mp4", 100, 100, 10},
                               {"waterfall_128x128.mp4", 128, 128, 20},
                               {"river_boats_320x240.mp4", 320, 240, 25},
                               {"boiling_pot_352x288.avi", 352, 288, 25}};
  const std::string video = fs::path(def.at("video").get<std::string>()).filename().string();
  for (const Clip& c : clips) {
    if (video != c.name) continue;
    int x = 0, y = 0, w = c.w, h = c.h, first = 1, count = frames;
    if (def.contains("roi"))
      x = def["roi"][0], y = def["roi"][1], w = def["roi"][2], h = def["roi"][3];
    if (def.contains("frames")) {
      const FrameRange r = parse_frame_range(def["frames"].get<std::string>());
      first = r.first;
      count = std::min(frames, r.count());
    }
    const std::string key = video + "-" + std::to_string(x) + "-" + std::to_string(y) + "-" +
                            std::to_string(w) + "-" + std::to_string(h) + "-" +
                            std::to_string(first) + "-" + std::to_string(count);
    const fs::path p = dir / "stand_in" / (key + ".patch");
    fs::create_directories(p.parent_path());
    if (!fs::exists(p))
      write_patch(p, *real_patch("video/" + video, x, y, w, h, first, count, c.fps));
    return p.string();
  }
  throw Error("no stand-in for " + video);
}

// scenes/NAME with its recon sources (and demo patches) replaced by real patches written under
// `dir`; `edit` may change the scene's JSON before it is parsed.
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
  for (auto& [key, def] : j["sources"].items()) {
    if (def.is_string() && def.get<std::string>().rfind("../out/demo/", 0) == 0)
      def = (demo / def.get<std::string>().substr(12)).string();
    if (def.is_object() && def.value("op", "") == "recon") def = stand_in_patch(def, dir, frames);
  }
  if (edit) edit(j);
  return parse_scene(j, scenes / name, scenes);
}

}  // namespace wc::test
