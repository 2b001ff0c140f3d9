// watercast recon VIDEO -o PATCH [--roi X,Y,W,H] [--frames A-B] [--method M]
// [--foam-threshold T]
//   [--rectify x1,y1,...,x4,y4 --rectify-size W,H] and the parameters of every
//   stage:
// the reconstruction of thesis Chapter 3 (recon/recon_pipeline.h,
// docs/recon_pipeline.md). Every flag value is checked here or in
// check_recon_options: a bad one is a UsageError (exit 2) naming the flag.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/flag_parse.h"
#include "apps/verbs.h"
#include "core/error.h"
#include "core/frame_range.h"
#include "core/progress.h"
#include "recon/recon_pipeline.h"

namespace wc::app {

namespace {

struct ReconFlags {
  std::string video, output, roi, frames, method = "multilayer", foam_threshold, foam_mask;
  std::string rectify, rectify_size, sigma, sfs_iterations, light, temporal_mean = "on";
  std::string alpha, beta, epsilon, max_iterations, base_depth, min_depth, solver;
  std::string frame_compression;
  bool compare = false, no_inputs = false, resume = false;
};

ReconOptions to_options(const ReconFlags& f) {
  ReconOptions o;
  o.video = f.video;
  o.output = f.output;
  if (!f.frames.empty()) o.frames = parse_frame_range(f.frames, "--frames");
  if (!f.roi.empty()) o.roi = parse_roi(f.roi, "--roi");
  if (!f.rectify.empty() && f.rectify_size.empty())
    throw UsageError("--rectify-size: needed with --rectify (the W,H of the top-down grid)");
  if (f.rectify.empty() && !f.rectify_size.empty())
    throw UsageError("--rectify-size: given without --rectify");
  if (!f.rectify.empty()) {
    Rectification r;
    r.quad = parse_rectify_points(f.rectify, "--rectify");
    parse_rectify_size(f.rectify_size, r.width, r.height, "--rectify-size");
    o.rectify = r;
  }
  o.method = parse_recon_method(f.method);
  if (!f.foam_threshold.empty())
    o.foam.threshold = float(parse_number("--foam-threshold", f.foam_threshold));
  o.foam_mask = f.foam_mask;
  if (!f.sigma.empty()) o.sigma = float(parse_number("--sigma", f.sigma));
  if (!f.sfs_iterations.empty()) o.sfs.iterations = parse_int("--sfs-iterations", f.sfs_iterations);
  if (!f.light.empty()) parse_light("--light", f.light, o.sfs);
  if (f.temporal_mean != "on" && f.temporal_mean != "off")
    throw UsageError("--temporal-mean: '" + f.temporal_mean + "' is not on or off");
  o.temporal_mean = f.temporal_mean == "on";
  MassFlowParams& p = o.flow;
  if (!f.alpha.empty()) p.alpha = float(parse_number("--alpha", f.alpha));
  if (!f.beta.empty()) p.beta = float(parse_number("--beta", f.beta));
  if (!f.epsilon.empty()) p.epsilon = float(parse_number("--epsilon", f.epsilon));
  if (!f.max_iterations.empty()) p.max_iterations = parse_int("--max-iterations", f.max_iterations);
  if (!f.base_depth.empty()) p.base_depth = float(parse_number("--base-depth", f.base_depth));
  if (!f.min_depth.empty()) {
    p.min_depth = float(parse_number("--min-depth", f.min_depth));
    if (!(p.min_depth > 0)) throw UsageError("--min-depth: must be positive");
  }
  if (!f.solver.empty()) {
    if (f.solver != "fast" && f.solver != "jacobi")
      throw UsageError("--solver: '" + f.solver + "' is not fast or jacobi");
    p.solver = f.solver == "jacobi" ? FlowSolverKind::Jacobi : FlowSolverKind::Fast;
  }
  o.compare = f.compare;
  o.write_inputs = !f.no_inputs;
  if (!f.frame_compression.empty())
    o.frame_compression = parse_exr_compression(f.frame_compression, "--frame-compression");
  o.resume = f.resume;
  check_recon_options(o);
  return o;
}

}  // namespace

void register_recon(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "recon", "Reconstruct a water patch (heights, velocities, foam) from a video");
  static ReconFlags f;
  cmd->add_option("VIDEO", f.video, "Input video (any format ffmpeg reads)")->required();
  cmd->add_option("-o,--output", f.output, "Output patch folder")->required();
  cmd->add_option("--roi", f.roi, "Crop X,Y,W,H (pixels; W,H >= 8)");
  cmd->add_option("--frames", f.frames, "Frame range A-B (1-based, inclusive), default all");
  cmd->add_option("--method", f.method,
                  "basic | advection | multilayer (default) | multilayer-sum (eqs. 3.44-3.45 "
                  "literally) | horn-schunck | nakajima");
  cmd->add_option("--foam-threshold", f.foam_threshold, "Foam luminance threshold (0.5)");
  cmd->add_option("--foam-mask", f.foam_mask, "Image (patch size): foam only where > 0.5");
  cmd->add_option("--rectify", f.rectify,
                  "x1,y1,...,x4,y4: a rectangle on the water, clockwise from top-left");
  cmd->add_option("--rectify-size", f.rectify_size, "W,H of the rectified top-down grid");
  cmd->add_option("--sigma", f.sigma, "Gaussian low-pass sigma before SFS, pixels (1.0)");
  cmd->add_option("--sfs-iterations", f.sfs_iterations, "Tsai-Shah iterations (2)");
  cmd->add_option("--light", f.light, "Light direction Sx,Sy,Sz (0,0,1)");
  cmd->add_option("--temporal-mean", f.temporal_mean,
                  "on | off: remove each pixel's temporal mean, eq. 3.9 (on; off for "
                  "waterfalls)");
  cmd->add_option("--alpha", f.alpha, "Smoothness weight (1)");
  cmd->add_option("--beta", f.beta, "Mass-conservation weight (1)");
  cmd->add_option("--epsilon", f.epsilon, "Flow stopping threshold (0.001)");
  cmd->add_option("--max-iterations", f.max_iterations, "Cap on flow sweeps (20000)");
  cmd->add_option("--base-depth", f.base_depth, "Base depth H0, normalised height units (1)");
  cmd->add_option("--min-depth", f.min_depth, "Smallest depth d = H0 + h (0.05)");
  cmd->add_option("--solver", f.solver, "fast (default) | jacobi");
  cmd->add_flag("--compare", f.compare,
                "Also run basic, advection and multilayer and record each "
                "one's ED curve");
  cmd->add_flag("--no-inputs", f.no_inputs, "Do not write input.####.png");
  cmd->add_option("--frame-compression", f.frame_compression,
                  "none (default: fastest) | rle (17 % smaller) | zip: of frame.####.exr");
  cmd->add_flag("--resume", f.resume,
                "Continue an interrupted run (killed) of the same command from its checkpoint "
                "and complete frames; refused if the video or a flag changed");
  cmd->callback([] {
    const ReconOptions o = to_options(f);
    const ReconReport r = run_recon(o);
    if (Progress::quiet()) return;
    double ed = 0;
    for (double e : r.info.ed_per_frame) ed += e / double(r.info.ed_per_frame.size());
    std::printf("%s: %dx%d, %d frames, method %s, mean ED %.4g, %.2f s\n", o.output.c_str(),
                r.info.width, r.info.height, r.info.frames, r.info.method.c_str(), ed,
                r.info.seconds);
  });
}

}  // namespace wc::app
