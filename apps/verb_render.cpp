// watercast render SCENE.json -o IMAGE_PATTERN [--frames A-B] [--spp N] [--resolution WxH]
// [--style S] [--seed N] [--adaptive T] [--resume] [--from DIR] (plus the global --threads N,
// --quiet): one image per frame, EXR or PNG/TIFF/JPEG by the extension
// (../shared/docs/interfaces.md "Rendered images"; docs/rendering.md).
#include <cstdio>
#include <optional>
#include <string>

#include "apps/flag_parse.h"
#include "apps/verbs.h"
#include "author/scene.h"
#include "core/error.h"
#include "core/frame_range.h"
#include "core/progress.h"
#include "render/render.h"
#include "render/style.h"

namespace wc::app {

namespace {
struct RenderArgs {
  std::string scene, out, frames, spp, resolution, style, seed, adaptive, from;
  bool resume = false;
};

void parse_resolution(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  if (x == std::string::npos)
    throw UsageError("--resolution '" + text + "': expected WxH, e.g. 640x360");
  w = parse_int("--resolution", text.substr(0, x));
  h = parse_int("--resolution", text.substr(x + 1));
  check_resolution(w, h, "--resolution", true);
}
}  // namespace

void register_render(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Render a scene: one image per frame (EXR with AOVs, or PNG/TIFF/JPEG)");
  static RenderArgs a;
  cmd->add_option("SCENE", a.scene, "Scene file (JSON, docs/scenes.md)")->required();
  cmd->add_option("-o,--output", a.out,
                  "Image path; #### is the frame number (image.####.exr); .exr .png .tif .jpg")
      ->required();
  cmd->add_option("--frames", a.frames,
                  "Frame range A-B or a single frame A (default: the scene's)");
  cmd->add_option("--spp", a.spp, "Samples per pixel (default: render.spp)");
  cmd->add_option("--resolution", a.resolution, "WxH (default: render.resolution)");
  cmd->add_option("--style", a.style, "Style: " + style_names() + " (default: render.style)");
  cmd->add_option("--seed", a.seed, "Sampler seed (default: render.seed)");
  cmd->add_option("--adaptive", a.adaptive,
                  "Adaptive sampling: a pixel stops once its relative error is below T "
                  "(e.g. 0.01; 0: off; default: render.adaptive)");
  cmd->add_flag("--resume", a.resume,
                "Skip frames already written with the same settings (a killed render continues)");
  cmd->add_option("--from", a.from, "Render a folder written by `watercast author` for this scene");
  cmd->callback([] {
    std::optional<FrameRange> range;
    if (!a.frames.empty()) range = parse_frame_range(a.frames, "--frames");
    if (a.out.empty()) throw UsageError("-o: expected an image path");
    int spp = 0, w = 0, h = 0, seed = -1;
    if (!a.spp.empty()) spp = parse_int("--spp", a.spp, 1, 1 << 20);
    if (!a.resolution.empty()) parse_resolution(a.resolution, w, h);
    if (!a.seed.empty()) seed = parse_int("--seed", a.seed, 0, 2147483647);
    double adaptive = -1;
    if (!a.adaptive.empty()) {
      adaptive = parse_number("--adaptive", a.adaptive);
      if (adaptive < 0 || adaptive > 1)
        throw UsageError("--adaptive '" + a.adaptive + "': expected a threshold from 0 to 1");
    }
    if (!a.style.empty() && !style_known(a.style))
      throw UsageError("--style: unknown style '" + a.style + "' (" + style_names() + ")");
    const Scene scene = load_scene(a.scene);
    RenderSettings rs = read_render_settings(scene);
    if (spp) rs.spp = spp;
    if (w) rs.width = w, rs.height = h;
    if (seed >= 0) rs.seed = std::uint64_t(seed);
    if (adaptive >= 0) rs.adaptive_threshold = adaptive;
    if (!a.style.empty()) rs.style = a.style;
    RenderJob job;
    job.pattern = a.out;
    job.frames = range;
    job.resume = a.resume;
    job.from_dir = a.from;
    const RenderRunResult r = render_scene(scene, rs, job);
    if (!Progress::quiet())
      std::printf("%s: frames %d-%d, %d rendered, %d skipped, %.2f s\n", a.out.c_str(),
                  r.frames.first, r.frames.last, r.rendered, r.skipped, r.seconds);
  });
}

}  // namespace wc::app
