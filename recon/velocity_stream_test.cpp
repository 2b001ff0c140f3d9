// Recon in bounded memory against the whole-clip reference, bit for bit (issue 25): the
// streamed normalisation (recon/streaming_normalise.h) equals normalise_heights.h on the
// whole clip, and the windowed velocities (recon/velocity_stream.h) equal
// reconstruct_velocities (recon/velocity_clip.h) for every method, with windows that cut the
// clip anywhere and a pass stopped and continued from its state (a resumed run).
#include "recon/velocity_stream.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "recon/normalise_heights.h"
#include "recon/preprocess.h"
#include "recon/sfs_tsai_shah.h"
#include "recon/streaming_normalise.h"
#include "recon/video_reader.h"

namespace wc {
namespace {

bool same_bits(const Field& a, const Field& b) {
  return a.same_size(b) && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Frames of the boiling pot (crop 96x80 at 120,100): low-passed luminance and raw SFS depths.
struct Raw {
  std::vector<Field> light, depth;
};
Raw load_raw(int n) {
  VideoReader reader(WATERCAST_SHARED_DATA "/video/boiling_pot_352x288.avi");
  Raw r;
  Field lum;
  while (int(r.depth.size()) < n && reader.read(lum)) {
    r.light.push_back(gaussian_lowpass(crop(lum, {120, 100, 96, 80}), 1.0f));
    r.depth.push_back(sfs_tsai_shah(r.light.back(), SfsParams{}));
  }
  return r;
}

FrameReader reader_of(const std::vector<Field>& frames) {
  return [&frames](int t, Field& f) { f = frames[std::size_t(t)]; };
}

TEST(StreamingNormalise, EqualsTheWholeClipBitForBit) {
  const Raw raw = load_raw(20);
  ASSERT_EQ(raw.depth.size(), 20u);
  for (bool temporal : {true, false})
    for (auto [lo, hi] : {std::pair{0.5, 99.5}, std::pair{0.0, 100.0}, std::pair{10.0, 10.0}}) {
      std::vector<Field> whole = raw.depth;
      const HeightRange r = robust_range(whole, lo, hi);
      for (Field& h : whole) {
        rescale_to_unit(h, r);
        remove_frame_mean(h);
      }
      if (temporal) remove_temporal_mean(whole);
      const ClipNormalisation c =
          streaming_normalisation(20, reader_of(raw.depth), lo, hi, temporal);
      EXPECT_EQ(c.range.lo, r.lo) << lo;
      EXPECT_EQ(c.range.hi, r.hi) << hi;
      Field f;
      for (int t = 0; t < 20; ++t) {
        c.apply(raw.depth[std::size_t(t)], t, f);
        EXPECT_TRUE(same_bits(f, whole[std::size_t(t)]))
            << "frame " << t << " temporal " << temporal;
      }
    }
}

TEST(StreamingNormalise, PercentilesOfKnownValuesWithNegativesAndNonFinite) {
  // 0..999 shuffled into frames with negatives and NaN/Inf mixed in: the exact order statistics.
  std::vector<Field> frames(4, Field(25, 11));
  int k = 0;
  for (Field& f : frames)
    for (std::size_t i = 0; i < f.size(); ++i, ++k) f.data()[i] = float((k * 7919) % 1100) - 100.0f;
  frames[1].data()[3] = NAN;
  frames[2].data()[5] = INFINITY;
  const HeightRange want = robust_range(frames, 1.0, 99.0);
  const HeightRange got = streaming_robust_range(4, reader_of(frames), 1.0, 99.0);
  EXPECT_EQ(got.lo, want.lo);
  EXPECT_EQ(got.hi, want.hi);
  EXPECT_NEAR(got.lo, -100.0f + 0.01f * 1097.0f, 0.6f);  // ~1 % of 1100 values above -100
}

ClipVelocity reference(const std::vector<Field>& sfs, const std::vector<Field>& light,
                       ReconMethod m, const MassFlowParams& p) {
  return reconstruct_velocities(sfs, light, m, p);
}

// The streamed pass, stopped after `stop_after` windows and continued from a copy of its state.
struct Streamed {
  std::vector<Field> height, u, v;
  std::vector<double> ed;
  Json stats;
};
Streamed streamed(const std::vector<Field>& sfs, const std::vector<Field>& light, ReconMethod m,
                  const MassFlowParams& p, int window, int stop_after) {
  VelocityInput in;
  in.frames = int(sfs.size());
  in.sfs = reader_of(sfs);
  in.brightness = reader_of(light);
  const std::vector<std::pair<int, int>> sizes =
      velocity_levels(m, sfs[0].width(), sfs[0].height());
  std::vector<std::vector<std::vector<Field>>> levels(sfs.size());  // frame, kind, level
  VelocitySink sink;
  sink.frames = [&](const std::vector<VelocityFrame>& fs) {
    for (const VelocityFrame& f : fs) {
      auto& l = levels[std::size_t(f.t)];
      l.assign(3, {});
      for (std::size_t i = 0; i < f.rebuilt.size(); ++i) {
        l[0].push_back(*f.rebuilt[i]);
        l[1].push_back(*f.u[i]);
        l[2].push_back(*f.v[i]);
      }
    }
  };
  int windows = 0;
  VelocityState saved;
  struct Stop {};
  sink.checkpoint = [&](const VelocityState& s) {
    if (++windows == stop_after) {
      saved = s;
      throw Stop{};
    }
  };
  VelocityState st;
  try {
    stream_velocities(in, m, p, st, sink, window);
  } catch (const Stop&) {
    sink.checkpoint = {};
    stream_velocities(in, m, p, saved, sink, window);
    st = saved;
  }
  Streamed out;
  const LayerChoice c = choose_layers(st);
  out.stats = velocity_stats(m, p, st, c, out.ed, 0.0);
  const LayerVelocity lv =
      m == ReconMethod::MultilayerSum ? LayerVelocity::Sum : LayerVelocity::Transport;
  for (std::size_t t = 0; t < sfs.size(); ++t) {
    VelocityFrame f;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      f.rebuilt.push_back(&levels[t][0][i]);
      f.u.push_back(&levels[t][1][i]);
      f.v.push_back(&levels[t][2][i]);
    }
    Field h, u, v;
    combine_levels(f, c.layers, lv, sizes, h, u, v);
    out.height.push_back(h);
    out.u.push_back(u);
    out.v.push_back(v);
  }
  return out;
}

TEST(VelocityStream, EveryMethodEqualsTheWholeClipBitForBit) {
  const Raw raw = load_raw(37);
  std::vector<Field> sfs = raw.depth;
  const HeightRange r = robust_range(sfs);
  for (Field& h : sfs) {
    rescale_to_unit(h, r);
    remove_frame_mean(h);
  }
  remove_temporal_mean(sfs);
  for (ReconMethod m :
       {ReconMethod::Basic, ReconMethod::Advection, ReconMethod::Multilayer,
        ReconMethod::MultilayerSum, ReconMethod::HornSchunck, ReconMethod::Nakajima}) {
    MassFlowParams p;
    p.max_iterations = 400;
    const ClipVelocity ref = reference(sfs, raw.light, m, p);
    // Windows of 16 pairs (37 frames: 16 + 16 + 4), stopped after the first and continued.
    const Streamed s = streamed(sfs, raw.light, m, p, 16, 1);
    ASSERT_EQ(s.height.size(), ref.height.size());
    for (std::size_t t = 0; t < sfs.size(); ++t) {
      EXPECT_TRUE(same_bits(s.height[t], ref.height[t])) << recon_method_name(m) << " h " << t;
      EXPECT_TRUE(same_bits(s.u[t], ref.u[t])) << recon_method_name(m) << " u " << t;
      EXPECT_TRUE(same_bits(s.v[t], ref.v[t])) << recon_method_name(m) << " v " << t;
    }
    EXPECT_EQ(s.ed, ref.ed) << recon_method_name(m);
    Json a = s.stats, b = ref.stats;
    a.erase("seconds"), b.erase("seconds");
    EXPECT_EQ(a, b) << recon_method_name(m);
  }
}

TEST(VelocityStream, JacobiRunsAreNotCutByTheWindow) {
  const Raw raw = load_raw(35);
  std::vector<Field> sfs = raw.depth;
  const HeightRange r = robust_range(sfs);
  for (Field& h : sfs) rescale_to_unit(h, r), remove_frame_mean(h);
  MassFlowParams p;
  p.solver = FlowSolverKind::Jacobi;
  p.max_iterations = 300;
  const ClipVelocity ref = reference(sfs, raw.light, ReconMethod::Advection, p);
  for (int window : {16, 32}) {
    const Streamed s = streamed(sfs, raw.light, ReconMethod::Advection, p, window, 1);
    for (std::size_t t = 0; t < sfs.size(); ++t)
      EXPECT_TRUE(same_bits(s.u[t], ref.u[t])) << "window " << window << " frame " << t;
    EXPECT_EQ(s.ed, ref.ed);
  }
}

}  // namespace
}  // namespace wc

namespace wc {
namespace {

// A residual layer whose solver broke down ends the pyramid before it (instead of failing the
// run), and the patch's statistics say which layer and why; a failure past the layer the ED
// chooses changes nothing.
TEST(VelocityStream, AFailedResidualLayerEndsThePyramid) {
  VelocityState st;
  const int T = 4;
  // Mean ED of the partial sums over frames 2..4: 0.4, 0.3, 0.2, 0.1 (each layer helps).
  for (double e : {0.4, 0.3, 0.2, 0.1}) st.ed.push_back(std::vector<double>(T, e));
  st.iterations.assign(4, std::vector<int>(T - 1, 1));
  st.next = T;
  const MassFlowParams p;
  std::vector<double> ed;
  LayerChoice c = choose_layers(st);
  EXPECT_EQ(c.layers, 4);
  st.failed_level = 2;
  st.failed_what = "mass flow: the conjugate-gradient iteration diverged";
  c = choose_layers(st);
  EXPECT_EQ(c.layers, 2);
  Json stats = velocity_stats(ReconMethod::Multilayer, p, st, c, ed, 0.0);
  ASSERT_TRUE(stats.contains("failed_layer"));
  EXPECT_EQ(stats["failed_layer"]["layer"], 3);
  EXPECT_EQ(stats["failed_layer"]["error"], st.failed_what);
  EXPECT_DOUBLE_EQ(ed[1], 0.3);  // the ED of the two layers kept
  // The ED stops shrinking at the third layer: the failure at the fourth is never reached.
  st.ed[2].assign(T, 0.35);
  st.failed_level = 3;
  c = choose_layers(st);
  EXPECT_EQ(c.layers, 2);
  stats = velocity_stats(ReconMethod::Multilayer, p, st, c, ed, 0.0);
  EXPECT_FALSE(stats.contains("failed_layer"));
}

}  // namespace
}  // namespace wc
