// Writes the seed corpus of the fuzz targets: make_seeds OUT_DIR (creates
// OUT_DIR/patch_json/*.json and OUT_DIR/patch_frame/*.exr). Run once; the seeds are committed.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/exr_io.h"
#include "core/patch.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::filesystem::path out = argv[1];
  std::filesystem::create_directories(out / "patch_json");
  std::filesystem::create_directories(out / "patch_frame");
  wc::PatchInfo info;
  info.width = 16;
  info.height = 12;
  info.frames = 3;
  info.method = "multilayer";
  info.parameters = {{"alpha", 1.0}, {"beta", 1.0}};
  info.ed_per_frame = {0.0, 0.01, 0.02};
  info.seconds = 0.5;
  std::ofstream(out / "patch_json" / "valid.json") << wc::patch_info_to_json(info).dump(1);
  std::ofstream(out / "patch_json" / "minimal.json")
      << R"({"format":"watercast-patch","version":1,"width":4,"height":4,"frames":1,"fps":10})";
  wc::PatchFrame f(16, 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      f.height(x, y) = std::sin(0.5f * x) * 0.1f;
      f.sfs(x, y) = std::cos(0.3f * y) * 0.1f;
      f.u(x, y) = 0.2f;
      f.v(x, y) = -0.1f;
      f.foam(x, y) = (x + y) % 5 == 0 ? 1.0f : 0.0f;
    }
  wc::write_patch_frame(out / "patch_frame" / "valid.exr", f);
  // An uncompressed variant gives the fuzzer a different code path.
  wc::write_exr(out / "patch_frame" / "single_channel.exr", {{"height", &f.height}});
  return 0;
}
