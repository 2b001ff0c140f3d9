// Small synthetic water patches for the author tests: travelling sine waves with matching
// velocities and a foam band, written with PatchWriter (a real patch folder on disk).
#pragma once
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/json_io.h"
#include "core/patch.h"
#include "tests/support/temp_dir.h"

namespace wc::test {

using test_support::TempDir;

namespace fs = std::filesystem;

inline PatchFrame wave_frame(int w, int h, int t, double phase = 0.0) {
  PatchFrame f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double a = 0.3 * x + 0.2 * y - 0.5 * t + phase;
      f.height(x, y) = float(0.5 * std::sin(a));
      f.sfs(x, y) = f.height(x, y);
      f.u(x, y) = float(0.2 + 0.1 * std::cos(a));
      f.v(x, y) = float(0.05 * std::sin(0.1 * x));
      f.foam(x, y) = float(std::clamp(std::sin(a) - 0.5, 0.0, 1.0));
    }
  return f;
}

inline void write_wave_patch(const fs::path& dir, int w, int h, int frames, double fps,
                             double phase = 0.0) {
  fs::create_directories(dir.parent_path());
  PatchWriter pw(dir, w, h);
  for (int t = 1; t <= frames; ++t) pw.write(t, wave_frame(w, h, t, phase));
  PatchInfo info;
  info.fps = fps;
  info.frames = frames;
  info.ed_per_frame.assign(std::size_t(frames), 0.0);
  info.method = "synthetic";
  pw.finish(info);
}

// A scratch folder removed at the end of the test.
// A minimal OBJ model (a unit square) for objects.
inline void write_obj(const fs::path& p) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
}

}  // namespace wc::test
