// watercast export SCENE.json --to pov|blender|vdb|exr -o DIR [--frames A-B] [--resume]:
// files for external tools (docs/export.md). Several targets at once: --to pov,vdb or
// --to repeated; each then gets DIR/<target>/. Onto an earlier export of the same scene and
// targets, --frames adds or replaces those frames and keeps the others (export_run.h).
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "apps/verbs.h"
#include "author/scene.h"
#include "core/error.h"
#include "core/frame_range.h"
#include "export/export_run.h"

namespace wc::app {

namespace {
struct ExportArgs {
  std::string scene, out, frames;
  std::vector<std::string> to;
  bool resume = false;
};
}  // namespace

void register_export(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export", "Export a scene for external tools: POV-Ray, Blender, OpenVDB, OpenEXR maps");
  static ExportArgs a;
  cmd->add_option("SCENE", a.scene, "Scene file (JSON, docs/scenes.md)")->required();
  cmd->add_option("--to", a.to,
                  "Target(s): pov, blender, vdb, exr; comma-separated or repeated (several: "
                  "one subfolder each)")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("-o,--output", a.out,
                  "Output folder (replaced only when complete; an earlier export of the same "
                  "scene and targets keeps its frames outside --frames)")
      ->required();
  cmd->add_option("--frames", a.frames,
                  "Frame range A-B or a single frame A (default: the scene's)");
  cmd->add_flag("--resume", a.resume,
                "Continue an interrupted (killed) run of the same command from its complete "
                "frames; refused if the scene changed");
  cmd->callback([] {
    const std::vector<std::string> targets = parse_export_targets(a.to);
    std::optional<FrameRange> range;
    if (!a.frames.empty()) range = parse_frame_range(a.frames, "--frames");
    if (a.out.empty()) throw UsageError("-o: expected an output folder");
    const Scene scene = load_scene(a.scene);
    check_output_spares_inputs(scene, a.out);
    const ExportResult r = export_scene(scene, a.out, targets, range, a.resume);
    std::string t;
    for (const std::string& n : r.targets) t += (t.empty() ? "" : ",") + n;
    std::printf("%s: %s, frames %d-%d (%d written), %zu vertices, %zu triangles a frame, %.2f s\n",
                a.out.c_str(), t.c_str(), r.frames.first, r.frames.last, r.frames_written,
                r.vertices, r.triangles, r.seconds);
  });
}

}  // namespace wc::app
