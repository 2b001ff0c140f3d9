// Recon's velocities against a known truth (issue 13): synthetic clips (recon/synthetic_water.h:
// a known height field moved by a known divergence-free velocity, Tsai–Shah shading, FFV1)
// go through the real pipeline (run_recon: decode, low-pass, SFS, normalisation, velocities,
// patch written and read back), and the patch's velocities are compared with the motion
// that made the clip: AEPE and mean speed ÷ true speed per method. Also the real river clip,
// where no truth is known: multilayer's mean speed against advection's.
// The default clips are 128x128, 24 frames (a few seconds); WATERCAST_TRUTH_SIZE=256
// WATERCAST_TRUTH_FRAMES=48 gives issue 13's clips (and adds the baselines to the table).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/patch.h"
#include "recon/recon_pipeline.h"
#include "recon/synthetic_water.h"
#include "recon/video_reader.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

using test_support::TempDir;
namespace fs = std::filesystem;

int env_int(const char* name, int fallback) {
  const char* s = std::getenv(name);
  return s && std::atoi(s) >= 8 ? std::atoi(s) : fallback;
}

SyntheticClipParams clip_params(SyntheticMotionKind kind) {
  SyntheticClipParams p;
  p.width = p.height = env_int("WATERCAST_TRUTH_SIZE", 128);
  p.frames = env_int("WATERCAST_TRUTH_FRAMES", 24);
  p.motion = kind;
  return p;
}

bool full_table() {
  return env_int("WATERCAST_TRUTH_SIZE", 128) >= 256;
}

// --- the generator --------------------------------------------------------------------------

TEST(SyntheticWater, SurfaceMovesWithTheTrueVelocity) {
  for (SyntheticMotionKind kind :
       {SyntheticMotionKind::Translation, SyntheticMotionKind::Rotation}) {
    SyntheticClipParams p = clip_params(kind);
    const SyntheticWater w(p);
    // h(x + d(x), t + 1) = h(x, t), d the true displacement; the gradient's magnitude too.
    for (int t : {0, 5, 17})
      for (double y = 3.5; y < p.height; y += 37.25)
        for (double x = 2.25; x < p.width; x += 29.5) {
          double u, v, gx0, gy0, gx1, gy1;
          w.true_velocity(x, y, u, v);
          EXPECT_NEAR(w.height(x + u, y + v, t + 1), w.height(x, y, t), 1e-9) << x << "," << y;
          w.gradient(x, y, t, gx0, gy0);
          w.gradient(x + u, y + v, t + 1, gx1, gy1);
          EXPECT_NEAR(std::hypot(gx1, gy1), std::hypot(gx0, gy0), 1e-9);
        }
    // The gradient is the height's: central differences of step 1e-4.
    double gx, gy;
    w.gradient(40.3, 61.7, 3, gx, gy);
    EXPECT_NEAR(gx, (w.height(40.3 + 1e-4, 61.7, 3) - w.height(40.3 - 1e-4, 61.7, 3)) / 2e-4, 1e-6);
    EXPECT_NEAR(gy, (w.height(40.3, 61.7 + 1e-4, 3) - w.height(40.3, 61.7 - 1e-4, 3)) / 2e-4, 1e-6);
  }
  // Rotation: the speed is edge_speed at the middle of an edge, 0 at the centre.
  const SyntheticClipParams p = clip_params(SyntheticMotionKind::Rotation);
  const SyntheticWater w(p);
  double u, v;
  w.true_velocity(0.5 * (p.width - 1), 0.5 * (p.height - 1) - 0.5 * p.height, u, v);
  EXPECT_NEAR(std::hypot(u, v), p.edge_speed, 1e-3);
  w.true_velocity(0.5 * (p.width - 1), 0.5 * (p.height - 1), u, v);
  EXPECT_EQ(std::hypot(u, v), 0.0);
}

TEST(SyntheticWater, ShadingHasContrastAndTheVideoIsLossless) {
  const SyntheticClipParams p = clip_params(SyntheticMotionKind::Translation);
  const SyntheticWater w(p);
  TempDir dir("wc_synthetic");
  const fs::path video = dir.path / "clip.avi";
  write_synthetic_video(w, video);
  VideoReader r(video);
  EXPECT_EQ(r.info().width, p.width);
  EXPECT_EQ(r.info().height, p.height);
  Field lum;
  int t = 0;
  while (r.read(lum)) {
    ASSERT_LT(t, p.frames);
    const std::vector<std::uint8_t> want = w.frame_bytes(t);
    int lo = 255, hi = 0;
    for (std::size_t i = 0; i < want.size(); ++i) {
      ASSERT_EQ(std::lround(255.0 * double(lum.data()[i])), long(want[i]))
          << "frame " << t << " px " << i;
      lo = std::min(lo, int(want[i])), hi = std::max(hi, int(want[i]));
    }
    EXPECT_GT(hi - lo, 60) << "frame " << t;  // the shading uses a good part of the 8 bits
    ++t;
  }
  EXPECT_EQ(t, p.frames);
}

// --- recon's velocities against the truth ------------------------------------------------

struct Measured {
  ReconMethod method;
  VelocityAccuracy acc;
  double mean_ed = 0;
  int layers = 1;
};

Measured run_method(const SyntheticWater& water, const fs::path& video, const fs::path& dir,
                    ReconMethod m) {
  ReconOptions o;
  o.video = video;
  o.output = dir / ("patch_" + recon_method_name(m));
  o.method = m;
  o.write_inputs = false;
  const ReconReport rep = run_recon(o);
  const PatchInfo& info = rep.info;
  std::vector<Field> u, v;
  for (int t = 1; t <= info.frames; ++t) {
    PatchFrame f = read_patch_frame(patch_frame_path(o.output, t), info.width, info.height);
    u.push_back(std::move(f.u));
    v.push_back(std::move(f.v));
  }
  Measured r{m, velocity_accuracy(water, u, v, 16)};
  r.mean_ed = std::accumulate(info.ed_per_frame.begin() + 1, info.ed_per_frame.end(), 0.0) /
              double(info.ed_per_frame.size() - 1);
  r.layers = info.extra_metrics.at("velocity").at("layers").get<int>();
  fs::remove_all(o.output);
  return r;
}

std::vector<Measured> measure(SyntheticMotionKind kind, const char* title) {
  const SyntheticClipParams p = clip_params(kind);
  const SyntheticWater water(p);
  TempDir dir("wc_truth");
  const fs::path video = dir.path / "clip.avi";
  write_synthetic_video(water, video);
  std::vector<ReconMethod> methods = {ReconMethod::Basic, ReconMethod::Advection,
                                      ReconMethod::Multilayer, ReconMethod::MultilayerSum};
  if (full_table())
    methods.insert(methods.end(), {ReconMethod::HornSchunck, ReconMethod::Nakajima});
  std::vector<Measured> out;
  std::printf(
      "%s, %dx%d, %d frames, 16-px margin:\n| method | AEPE px/frame | speed ratio | "
      "mean ED | layers |\n|---|---|---|---|---|\n",
      title, p.width, p.height, p.frames);
  for (ReconMethod m : methods) {
    out.push_back(run_method(water, video, dir.path, m));
    const Measured& r = out.back();
    std::printf("| %s | %.3f | %.3f | %.4f | %d |\n", recon_method_name(m).c_str(), r.acc.aepe,
                r.acc.speed_ratio, r.mean_ed, r.layers);
    std::fflush(stdout);
  }
  return out;
}

const Measured& of(const std::vector<Measured>& v, ReconMethod m) {
  for (const Measured& r : v)
    if (r.method == m) return r;
  throw Error("no result for " + recon_method_name(m));
}

// Issue 13's targets: every mass-conserving method within 0.15 px/frame and 15 % of the true
// speed; multilayer within 1.5x advection's AEPE; the literal sum (eqs. 3.44-3.45) too fast.
void check_targets(const std::vector<Measured>& v) {
  for (ReconMethod m : {ReconMethod::Basic, ReconMethod::Advection, ReconMethod::Multilayer}) {
    const Measured& r = of(v, m);
    EXPECT_LE(r.acc.aepe, 0.15) << recon_method_name(m);
    EXPECT_NEAR(r.acc.speed_ratio, 1.0, 0.15) << recon_method_name(m);
  }
  const Measured &adv = of(v, ReconMethod::Advection), &ml = of(v, ReconMethod::Multilayer),
                 &sum = of(v, ReconMethod::MultilayerSum);
  EXPECT_LE(ml.acc.aepe, 1.5 * adv.acc.aepe);
  // The residual pyramid is really used (more than one layer kept), so the comparison above
  // is not multilayer = advection; and the heights fit the SFS heights better (by
  // construction: a layer is kept only if it lowers the mean ED).
  EXPECT_GE(ml.layers, 2);
  EXPECT_LT(ml.mean_ed, adv.mean_ed);
  // Both multilayer variants rebuild the same heights; only the velocity differs.
  EXPECT_EQ(sum.layers, ml.layers);
  EXPECT_DOUBLE_EQ(sum.mean_ed, ml.mean_ed);
  EXPECT_GT(sum.acc.speed_ratio, 1.5) << "the literal sum should multiply the speed";
}

TEST(VelocityTruth, Translation) {
  check_targets(measure(SyntheticMotionKind::Translation, "translation (0.6, 0.25) px/frame"));
}

TEST(VelocityTruth, Rotation) {
  check_targets(
      measure(SyntheticMotionKind::Rotation, "solid-body rotation, 0.8 px/frame at the edge"));
}

// The river with boats (no truth): 40 frames, the water below the bank. Multilayer's mean speed
// within 20 % of advection's (the literal sum: 0.46 against basic 0.27 px/frame, issue 13).
TEST(VelocityTruth, RiverMultilayerSpeedNearAdvection) {
  TempDir dir("wc_truth_river");
  std::vector<ReconMethod> methods = {ReconMethod::Advection, ReconMethod::Multilayer};
  if (full_table())
    methods.insert(methods.end(),
                   {ReconMethod::Basic, ReconMethod::MultilayerSum, ReconMethod::HornSchunck});
  std::vector<double> speed;
  for (ReconMethod m : methods) {
    ReconOptions o;
    o.video = fs::path(WATERCAST_SHARED_DATA) / "video/river_boats_320x240.mp4";
    o.output = dir.path / recon_method_name(m);
    o.roi = Roi{0, 128, 320, 112};
    o.frames = FrameRange{1, 40};
    o.method = m;
    o.write_inputs = false;
    const ReconReport rep = run_recon(o);
    speed.push_back(rep.info.extra_metrics.at("mean_speed").get<double>());
    std::printf("river 1-40, roi 0,128,320,112: %s mean speed %.3f px/frame\n",
                recon_method_name(m).c_str(), speed.back());
    fs::remove_all(o.output);
  }
  EXPECT_NEAR(speed[1] / speed[0], 1.0, 0.2);
}

}  // namespace
}  // namespace wc
