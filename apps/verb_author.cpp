// watercast author SCENE.json -o DIR [--frames A-B]: per-frame authored output of a scene
// (../shared/docs/interfaces.md "Authored output"; docs/scenes.md, docs/authoring.md).
#include <cstdio>
#include <optional>
#include <string>

#include "apps/verbs.h"
#include "author/author_run.h"
#include "author/scene.h"
#include "core/error.h"
#include "core/frame_range.h"

namespace wc::app {

namespace {
struct AuthorArgs {
  std::string scene, out, frames, format = "ply";
  bool resume = false;
};
}  // namespace

void register_author(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "author",
      "Author a scene: per-frame surface meshes (PLY), foam maps (EXR), object transforms");
  static AuthorArgs a;
  cmd->add_option("SCENE", a.scene, "Scene file (JSON, docs/scenes.md)")->required();
  cmd->add_option("-o,--output", a.out,
                  "Output folder (replaced only when complete; an earlier output of the same "
                  "scene keeps its frames outside --frames)")
      ->required();
  cmd->add_option("--frames", a.frames,
                  "Frame range A-B or a single frame A (default: the scene's)");
  cmd->add_option("--format", a.format,
                  "Surface files: ply (default) or compact (topology once, per frame only what "
                  "moves; docs/formats.md)");
  cmd->add_flag("--resume", a.resume,
                "Continue an interrupted run (killed) of the same command from its complete "
                "frames; refused if the scene changed");
  cmd->callback([] {
    std::optional<FrameRange> range;
    if (!a.frames.empty()) range = parse_frame_range(a.frames, "--frames");
    if (a.out.empty()) throw UsageError("-o: expected an output folder");
    const SurfaceFormat format = parse_surface_format(a.format, "--format");
    const Scene scene = load_scene(a.scene);
    check_output_spares_inputs(scene, a.out);
    const AuthorResult r = author_scene(scene, a.out, range, a.resume, format);
    std::printf("%s: frames %d-%d, %zu vertices, %zu triangles a frame, %.2f s\n", a.out.c_str(),
                r.frames.first, r.frames.last, r.vertices, r.triangles, r.seconds);
  });
}

}  // namespace wc::app
