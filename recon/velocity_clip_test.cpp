// Clip-level velocity reconstruction (thesis Sections 3.3-3.4, 3.6): method names, input
// checks, the shape of the result, and on real footage (16 frames of the boiling pot) the
// ordering of thesis figure 3.11: multilayer < advection <= basic in mean ED (eq. 3.46).
#include "recon/velocity_clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.h"
#include "recon/horn_schunck.h"
#include "recon/nakajima.h"
#include "recon/normalise_heights.h"
#include "recon/preprocess.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/video_reader.h"
#include "tests/support/tolerances.h"

namespace wc {
namespace {

TEST(VelocityClip, MethodNamesRoundTrip) {
  for (ReconMethod m : {ReconMethod::Basic, ReconMethod::Advection, ReconMethod::Multilayer,
                        ReconMethod::MultilayerSum, ReconMethod::HornSchunck, ReconMethod::Nakajima})
    EXPECT_EQ(parse_recon_method(recon_method_name(m)), m);
  EXPECT_EQ(recon_method_name(ReconMethod::MultilayerSum), "multilayer-sum");
  EXPECT_EQ(recon_method_name(ReconMethod::HornSchunck), "horn-schunck");
  try {
    parse_recon_method("bogus");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--method"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bogus"), std::string::npos) << e.what();
  }
}

TEST(VelocityClip, RejectsBadInput) {
  const std::vector<Field> one{Field(8, 8)}, two{Field(8, 8), Field(8, 8)};
  const std::vector<Field> mixed{Field(8, 8), Field(9, 8)};
  const MassFlowParams p;
  EXPECT_THROW(reconstruct_velocities(one, one, ReconMethod::Advection, p), Error);
  EXPECT_THROW(reconstruct_velocities(mixed, {}, ReconMethod::Advection, p), Error);
  // The basic method and the baselines need the brightness frames.
  EXPECT_THROW(reconstruct_velocities(two, {}, ReconMethod::Basic, p), Error);
  EXPECT_THROW(reconstruct_velocities(two, one, ReconMethod::HornSchunck, p), Error);
  EXPECT_NO_THROW(reconstruct_velocities(two, {}, ReconMethod::Advection, p));
}

// The boiling pot as the recon pipeline prepares it: frames 1..n, crop 240x160 at 60,40,
// luminance, Gaussian σ = 1, Tsai-Shah (2 iterations), the clip's robust range to [0,1],
// frame means removed (eq. 3.8).
struct Clip {
  std::vector<Field> brightness, sfs;
};
Clip load_pot(int n, bool full_frame = false) {
  VideoReader reader(WATERCAST_SHARED_DATA "/video/boiling_pot_352x288.avi");
  Clip c;
  Field lum;
  while (int(c.sfs.size()) < n && reader.read(lum)) {
    c.brightness.push_back(
        gaussian_lowpass(full_frame ? lum : crop(lum, {60, 40, 240, 160}), 1.0f));
    c.sfs.push_back(sfs_tsai_shah(c.brightness.back(), SfsParams{}));
  }
  const HeightRange r = robust_range(c.sfs);
  for (Field& h : c.sfs) {
    rescale_to_unit(h, r);
    remove_frame_mean(h);
  }
  return c;
}

double mean_speed(const ClipVelocity& c) {
  double s = 0, n = 0;
  for (std::size_t t = 0; t < c.u.size(); ++t)
    for (std::size_t i = 0; i < c.u[t].size(); ++i, ++n)
      s += std::hypot(c.u[t].data()[i], c.v[t].data()[i]);
  return s / n;
}

// Largest |a - b| over the pixels (fields of the same size).
double max_abs_difference(const Field& a, const Field& b) {
  EXPECT_TRUE(a.same_size(b));
  double d = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    d = std::max(d, std::fabs(double(a.data()[i]) - b.data()[i]));
  return d;
}

double stddev(const std::vector<Field>& frames) {
  double s = 0, s2 = 0, n = 0;
  for (const Field& f : frames)
    for (std::size_t i = 0; i < f.size(); ++i, ++n)
      s += f.data()[i], s2 += double(f.data()[i]) * f.data()[i];
  return std::sqrt(s2 / n - (s / n) * (s / n));
}

void check_shape(const ClipVelocity& c, const Clip& clip) {
  const std::size_t frames = clip.sfs.size();
  ASSERT_EQ(c.height.size(), frames);
  ASSERT_EQ(c.u.size(), frames);
  ASSERT_EQ(c.v.size(), frames);
  ASSERT_EQ(c.ed.size(), frames);
  EXPECT_EQ(c.ed[0], 0.0);
  EXPECT_LT(height_error(clip.sfs[0], c.height[0]), 1e-7);  // frame 1 is the SFS frame
  for (std::size_t i = 0; i < c.u.back().size(); ++i) {     // the last frame repeats the one before
    ASSERT_EQ(c.u[frames - 1].data()[i], c.u[frames - 2].data()[i]);
    ASSERT_EQ(c.v[frames - 1].data()[i], c.v[frames - 2].data()[i]);
  }
  for (std::size_t t = 0; t < frames; ++t) {
    EXPECT_TRUE(std::isfinite(c.ed[t]));
    EXPECT_EQ(first_non_finite(c.height[t]), -1);
    EXPECT_EQ(first_non_finite(c.u[t]), -1);
    EXPECT_EQ(first_non_finite(c.v[t]), -1);
  }
}

TEST(VelocityClip, RealFootageOrdersAsThesisFigure311) {
  const Clip clip = load_pot(16);
  const MassFlowParams p;
  double mean_ed[3] = {};
  const ReconMethod methods[3] = {ReconMethod::Basic, ReconMethod::Advection,
                                  ReconMethod::Multilayer};
  std::printf("[boiling pot 240x160, 16 frames] SFS heights' std %.4f\n", stddev(clip.sfs));
  for (int k = 0; k < 3; ++k) {
    int progress_calls = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const ClipVelocity c = reconstruct_velocities(clip.sfs, clip.brightness, methods[k], p,
                                                  [&](int) { ++progress_calls; });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    check_shape(c, clip);
    EXPECT_EQ(progress_calls, 15);
    mean_ed[k] = c.stats.at("mean_ed").get<double>();
    const double speed = mean_speed(c);
    std::printf(
        "  %-10s mean ED %.4f (frame 2 %.4f, frame 16 %.4f), layers %d, mean speed "
        "%.3f px/frame, %.0f ms/frame\n",
        recon_method_name(methods[k]).c_str(), mean_ed[k], c.ed[1], c.ed[15],
        c.stats.at("layers").get<int>(), speed, 1e3 * seconds / 15);
    EXPECT_GT(speed, 0.01);  // velocities are not all ~0
    EXPECT_LT(speed, 5.0);
  }
  EXPECT_LT(mean_ed[2], mean_ed[1]);  // multilayer < advection
  EXPECT_LE(mean_ed[1], (1 + test_support::kAdvectionVsBasicSlack) * mean_ed[0]);  // <= basic
}

// The baselines' velocities are the optical flow of the brightness frames (single-scale
// Horn-Schunck, Nakajima et al.) and their heights are rebuilt from those velocities by eq. 3.40
// without the advection term, frame after frame from the SFS frame: each rebuilt frame is the
// step from the one before with that frame's velocity, bit for bit, and its ED is eq. 3.46
// against the SFS frame (not the SFS frame copied, whose ED would be 0).
TEST(VelocityClip, BaselinesRebuildHeightsToo) {
  const Clip clip = load_pot(4);
  const MassFlowParams p;
  MassFlowParams rebuild = p;
  rebuild.advection = false;
  HornSchunckParams hs;
  hs.scales = 1;
  hs.warps = 1;
  for (ReconMethod m : {ReconMethod::HornSchunck, ReconMethod::Nakajima}) {
    const ClipVelocity c = reconstruct_velocities(clip.sfs, clip.brightness, m, p);
    check_shape(c, clip);
    std::printf("[boiling pot 240x160, 4 frames] %-12s mean ED %.4f, mean speed %.3f px/frame\n",
                recon_method_name(m).c_str(), c.stats.at("mean_ed").get<double>(), mean_speed(c));
    for (std::size_t t = 0; t + 1 < clip.sfs.size(); ++t) {
      const FlowField f = m == ReconMethod::HornSchunck
                              ? horn_schunck(clip.brightness[t], clip.brightness[t + 1], hs)
                              : nakajima_flow(clip.brightness[t], clip.brightness[t + 1], {});
      EXPECT_EQ(max_abs_difference(c.u[t], f.u), 0.0) << "frame " << t + 1;
      EXPECT_EQ(max_abs_difference(c.v[t], f.v), 0.0) << "frame " << t + 1;
      const Field next = rebuild_height_step(c.height[t], c.u[t], c.v[t], rebuild);
      EXPECT_EQ(max_abs_difference(c.height[t + 1], next), 0.0) << "frame " << t + 2;
      EXPECT_DOUBLE_EQ(c.ed[t + 1], height_error(clip.sfs[t + 1], c.height[t + 1]));
      EXPECT_GT(c.ed[t + 1], 1e-3) << "frame " << t + 2 << " is the SFS frame, not rebuilt";
    }
    EXPECT_GT(mean_speed(c), 0.01);
  }
}

}  // namespace
}  // namespace wc
