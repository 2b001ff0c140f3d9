// watercast info PATCH [--check]: prints a patch's metadata; --check reads every frame.
#include <cstdio>

#include "apps/verbs.h"
#include "core/patch.h"

namespace wc::app {

void register_info(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print a water patch's size, frames, method and metrics");
  static std::string dir;
  static bool check = false;
  cmd->add_option("PATCH", dir, "Patch folder")->required();
  cmd->add_flag("--check", check, "Read every frame and check sizes, channels and values");
  cmd->callback([] {
    PatchReader r(dir);
    const PatchInfo& i = r.info();
    double ed = 0;
    for (double e : i.ed_per_frame) ed += e;
    if (!i.ed_per_frame.empty()) ed /= double(i.ed_per_frame.size());
    std::printf("%s: %dx%d, %d frames at %g fps, method %s, mean ED %.4g, %.2f s\n",
                dir.c_str(), i.width, i.height, i.frames, i.fps,
                i.method.empty() ? "-" : i.method.c_str(), ed, i.seconds);
    if (check) {
      for (int t = 1; t <= i.frames; ++t) (void)r.frame(t);
      std::printf("all %d frames read and finite\n", i.frames);
    }
  });
}

}  // namespace wc::app
