// watercast flow FRAME1 FRAME2 -o OUT.flo [--method horn-schunck|nakajima] [--alpha A]
// [--scales N] [--warps N] ...: optical flow from FRAME1 to FRAME2 as a Middlebury .flo file
// (../shared/docs/interfaces.md). Horn–Schunck is coarse-to-fine with warping by default
// (IPOL 2013); --scales 1 is single-scale; --method nakajima adds the 2D continuity penalty of
// Nakajima et al. (recon/horn_schunck.h, recon/nakajima.h, docs/recon_flow.md). --truth GT.flo
// prints the Middlebury errors (AEPE, AAE) of the result.
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "apps/flag_parse.h"
#include "apps/verbs.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/field.h"
#include "core/flo_io.h"
#include "core/image_io.h"
#include "recon/contact_sheet.h"  // read_grey_image_quietly
#include "recon/flow_metrics.h"
#include "recon/horn_schunck.h"
#include "recon/nakajima.h"

namespace wc::app {

namespace {

struct FlowOptions {
  std::string frame1, frame2, output, truth;
  std::string method = "horn-schunck";
  // Kept as text so that every bad value gets our own one-line message naming the flag.
  std::string alpha, gamma, scales, warps, iterations, cold_iterations, epsilon, presmoothing,
      interpolation;
};

HornSchunckParams parse_params(const FlowOptions& o, float& gamma) {
  HornSchunckParams p;
  if (!o.alpha.empty()) p.alpha = parse_float("--alpha", o.alpha, 0, true, "a number > 0");
  if (!o.scales.empty()) p.scales = parse_int("--scales", o.scales, 1, 64);
  if (!o.warps.empty()) p.warps = parse_int("--warps", o.warps, 1, 10000);
  if (!o.iterations.empty()) p.max_iterations = parse_int("--iterations", o.iterations, 1, 1000000);
  if (!o.cold_iterations.empty())
    p.cold_start_iterations = parse_int("--cold-iterations", o.cold_iterations, 1, 1000000);
  if (!o.epsilon.empty())
    p.epsilon = parse_float("--epsilon", o.epsilon, 0, false, "a number >= 0");
  if (!o.presmoothing.empty())
    p.presmoothing = parse_float("--presmoothing", o.presmoothing, 0, false, "a number >= 0");
  if (o.interpolation == "bilinear")
    p.interpolation = Interpolation::Bilinear;
  else if (!o.interpolation.empty() && o.interpolation != "bicubic")
    throw UsageError("--interpolation '" + o.interpolation + "': expected bicubic or bilinear");
  if (o.method != "horn-schunck" && o.method != "nakajima")
    throw UsageError("--method '" + o.method + "': expected horn-schunck or nakajima");
  gamma = 0.0f;
  if (o.method == "nakajima")
    gamma = o.gamma.empty() ? NakajimaParams{}.gamma
                            : parse_float("--gamma", o.gamma, 0, false, "a number >= 0");
  else if (!o.gamma.empty())
    throw UsageError("--gamma is a weight of --method nakajima only");
  validate(p);
  return p;
}

void run_flow(const FlowOptions& o) {
  float gamma = 0.0f;
  const HornSchunckParams p = parse_params(o, gamma);
  const std::filesystem::path out(o.output);
  if (out.extension() != ".flo")
    throw UsageError("-o '" + o.output + "': expected a .flo file name");
  check_writable_parent(out);
  const Field f1 = read_grey_image_quietly(o.frame1);
  const Field f2 = read_grey_image_quietly(o.frame2);
  auto size = [](const Field& f) { return size_text(f.width(), f.height()); };
  if (!f1.same_size(f2))
    throw Error(o.frame2 + ": image is " + size(f2) + " but " + o.frame1 + " is " + size(f1));
  FlowField truth;
  if (!o.truth.empty()) {
    truth = read_flo(o.truth);
    if (!truth.u.same_size(f1))
      throw Error(o.truth + ": ground truth is " + size(truth.u) + " but the frames are " +
                  size(f1));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const FlowField flow = o.method == "nakajima" ? horn_schunck_with_divergence(f1, f2, p, gamma)
                                                : horn_schunck(f1, f2, p);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (first_non_finite(flow.u) >= 0 || first_non_finite(flow.v) >= 0)
    throw Error("the flow is not finite (try a larger --alpha)");
  write_flo(out, flow);
  double mean = 0;
  for (std::size_t i = 0; i < flow.u.size(); ++i)
    mean += std::hypot(double(flow.u.data()[i]), double(flow.v.data()[i]));
  mean /= double(flow.u.size());
  std::printf("%s: %s, %s, mean |w| %.3f px, %.3f s\n", o.output.c_str(), size(f1).c_str(),
              o.method.c_str(), mean, seconds);
  if (!o.truth.empty()) {
    const FlowErrors e = flow_errors(flow, truth);
    std::printf("AEPE %.4f px, AAE %.3f deg over %lld known pixels\n", e.aepe, e.aae_deg, e.known);
  }
}

}  // namespace

void register_flow(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "flow", "Optical flow between two images (Horn-Schunck or Nakajima), Middlebury .flo");
  static FlowOptions o;
  cmd->add_option("FRAME1", o.frame1, "First image (grey or colour, 8-bit value / 255)")
      ->required();
  cmd->add_option("FRAME2", o.frame2, "Second image, the same size")->required();
  cmd->add_option("-o,--output", o.output, "Output .flo file (flow from FRAME1 to FRAME2)")
      ->required();
  cmd->add_option("--method", o.method, "horn-schunck (default) or nakajima");
  cmd->add_option("--alpha", o.alpha, "Smoothness weight, 0..255 image units (default 7)");
  cmd->add_option("--gamma", o.gamma,
                  "Nakajima: weight of the divergence penalty, 0..255 units (default 7)");
  cmd->add_option("--scales", o.scales,
                  "Pyramid levels (zoom 0.5); default: down to ~16 px; 1 = single-scale");
  cmd->add_option("--warps", o.warps,
                  "Linearisations per scale (default 10; --scales 1 --warps 1 is HS 1981)");
  cmd->add_option("--iterations", o.iterations, "SOR sweeps per linearisation (default 20)");
  cmd->add_option("--cold-iterations", o.cold_iterations,
                  "SOR sweep cap of the first linearisation, from zero flow (default 1000)");
  cmd->add_option("--epsilon", o.epsilon,
                  "Stop a linearisation's sweeps when their RMS change (px) is below this "
                  "(default 0.001)");
  cmd->add_option("--presmoothing", o.presmoothing,
                  "Gaussian sigma applied to both frames first, pixels (default 0.8)");
  cmd->add_option("--interpolation", o.interpolation, "Warping: bicubic (default) or bilinear");
  cmd->add_option("--truth", o.truth, "Ground-truth .flo: print AEPE and AAE of the result");
  cmd->callback([] { run_flow(o); });
}

}  // namespace wc::app
