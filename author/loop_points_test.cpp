// Automatic loop points (author/loop_points.h): a periodic clip loops at a multiple of its
// period with no seam; on the real lake the chosen seam costs no more than the best of the
// loops a user would pick by hand, and its blended steps are ordinary; a scene with
// "overlap": "auto" writes its choice to author.json.
#include "author/loop_points.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>

#include "author/author_run.h"
#include "author/demo_scene_test_util.h"
#include "author/loop.h"
#include "author/test_water.h"

namespace wc {
namespace {

using test::mean_abs_diff;
using test_support::TempDir;

double median_source_step(const PatchSource& src) {
  std::vector<double> v;
  for (int t = 1; t < src.frames(); ++t)
    v.push_back(mean_abs_diff(src.frame(t).height, src.frame(t + 1).height));
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The steps (mean |dh|, over the median source step) through a loop's blend: from the last
// plain frame through the K blended frames and the wrap to frame 1: the largest, and the
// largest departure |step - 1| from an ordinary step (what blend_step_cost predicts).
struct BlendSteps {
  double worst = 0, departure = 0;
};
BlendSteps blend_steps(const PatchSource& loop, int K, double median) {
  const int n = loop.frames();
  BlendSteps b;
  Field prev = loop.frame(n - K).height;
  for (int t = n - K + 1; t <= n + 1; ++t) {
    const Field cur = loop.frame(t <= n ? t : 1).height;
    const double r = mean_abs_diff(prev, cur) / median;
    b.worst = std::max(b.worst, r);
    b.departure = std::max(b.departure, std::fabs(r - 1));
    prev = cur;
  }
  return b;
}

TEST(LoopPoints, PeriodicClipLoopsOnItsPeriod) {
  const int P = 12;
  auto clip = test::synthetic_patch(16, 12, 50, 10, [](int c, int x, int y, int t) {
    const double a = 2 * M_PI * t / P + 0.4 * x - 0.3 * y;
    return c == 4 ? 0.0 : std::sin(a + c) + 0.3 * std::cos(2 * a);
  });
  const FrameDistances d(*clip);
  EXPECT_NEAR(d(3, 3 + P), 0.0, 1e-9);
  EXPECT_NEAR(d(5, 5 + 2 * P), 0.0, 1e-9);
  EXPECT_GT(d(3, 3 + P / 2), 1.0);  // half a period away: far
  EXPECT_NEAR(d(3, 9), d(9, 3), 1e-12);
  LoopSearch q;
  q.min_overlap = 3, q.max_overlap = 6, q.min_frames = 20;
  const LoopChoice c = choose_loop(d, q);
  EXPECT_NEAR(c.distance, 0.0, 1e-6);  // the blocks merged are the same frames
  EXPECT_NEAR(c.cost, 0.0, 0.05);      // so every step through the seam is a source step
  EXPECT_EQ((c.length - c.overlap) % P, 0) << c.length << " " << c.overlap;
  // Played round, the loop is the clip itself: every output frame equals its source frame.
  auto loop = make_chosen_loop(clip, c);
  ASSERT_EQ(loop->frames(), c.length - c.overlap);
  for (int t : {1, 10, 20, loop->frames()})
    EXPECT_LT(mean_abs_diff(loop->frame(t).height, clip->frame(c.start - 1 + c.overlap + t).height),
              1e-5)
        << t;
}

TEST(LoopPoints, RealClipSeamNoWorseThanManualChoices) {
  // The lake (60 frames, which skip now and then: docs/authoring_ops.md): the automatic
  // loop's predicted seam cost is no higher than the best of the loops over the whole clip a
  // user would pick by hand (K = 4..12), and measured on the output frames its steps are
  // ordinary: within the 1.5x, and within 15% of the median step (the best manual
  // loop, K = 10, measures 0.09, the worst 1.11: docs/authoring_ops.md).
  auto lake = test::lake_patch(60);
  const FrameDistances d(*lake);
  LoopSearch q;
  q.min_overlap = 4, q.max_overlap = 12, q.min_frames = 30;
  const LoopChoice best = choose_loop(d, q);
  const double median = median_source_step(*lake);
  const BlendSteps chosen = blend_steps(*make_chosen_loop(lake, best), best.overlap, median);
  double manual_cost = 1e30, manual_departure = 1e30;
  for (int K : {4, 6, 8, 10, 12}) {
    const double c = blend_step_cost(d, 1, 60, K);
    const BlendSteps m = blend_steps(*make_loop(lake, K), K, median);
    std::printf(
        "[ measure  ] lake loop, manual: frames 1-60, K = %d: seam cost %.2f, measured "
        "departure %.2f (worst step %.2f x the median)\n",
        K, c, m.departure, m.worst);
    manual_cost = std::min(manual_cost, c);
    manual_departure = std::min(manual_departure, m.departure);
    if (K == 12) {
      EXPECT_GT(c, 0.8);  // the manual K = 12 lands its wrap on the clip's 12 -> 13 skip
      EXPECT_GT(m.departure, 0.8);
    }
  }
  std::printf(
      "[ measure  ] lake loop, automatic: frames %d-%d, K = %d: seam cost %.2f (best manual "
      "%.2f), measured departure %.2f, worst step %.2f x the median (best manual departure "
      "%.2f)\n",
      best.start, best.start + best.length - 1, best.overlap, best.cost, manual_cost,
      chosen.departure, chosen.worst, manual_departure);
  EXPECT_LE(best.cost, manual_cost);
  EXPECT_NEAR(best.cost, blend_step_cost(d, best.start, best.length, best.overlap), 1e-12);
  EXPECT_NEAR(best.distance, seam_cost(d, best.start, best.length, best.overlap), 1e-12);
  EXPECT_LE(chosen.worst, 1.5);
  EXPECT_LE(chosen.departure, 0.15);  // every step within 15% of an ordinary one
}

TEST(LoopPoints, ChosenLoopsBlendInOrdinarySteps) {
  // For several fixed K, the loop's place and length chosen by the seam search: every step
  // through the blend (entry, blended frames, wrap), measured on the output, within 1.5x the
  // median source step, and the predicted departure (blend_step_cost) within 0.15 of the
  // measured one.
  auto lake = test::lake_patch(60);
  const FrameDistances d(*lake);
  const double median = median_source_step(*lake);
  for (int K : {4, 6, 8, 10, 12}) {
    LoopSearch q;
    q.min_overlap = q.max_overlap = K;
    q.min_frames = 30;
    const LoopChoice c = choose_loop(d, q);
    const BlendSteps b = blend_steps(*make_chosen_loop(lake, c), K, median);
    std::printf(
        "[ measure  ] lake loop K = %d placed by the search: frames %d-%d, seam cost %.2f "
        "(distance %.2f), measured departure %.2f, worst step %.2f x the median\n",
        K, c.start, c.start + c.length - 1, c.cost, c.distance, b.departure, b.worst);
    EXPECT_LE(b.worst, 1.5) << K;
    EXPECT_NEAR(c.cost, b.departure, 0.15) << K;
  }
}

TEST(LoopPoints, PredictionFollowsTheMeasuredSeam) {
  // blend_step_cost predicts the blend author/loop_profile.h makes (its speed and arc): over
  // 40 loops of the lake drawn at random (K 4-12, >= 30 frames played), the predicted
  // departure against the one measured on the output frames.
  auto lake = test::lake_patch(60);
  const FrameDistances d(*lake);
  const double median = median_source_step(*lake);
  std::uint32_t seed = 12345;
  const auto draw = [&](int n) {
    seed = seed * 1103515245u + 12345u;
    return int((seed >> 8) % std::uint32_t(n));
  };
  std::vector<double> predicted, measured;
  double error = 0;
  for (int c = 0; c < 40; ++c) {
    const int K = 4 + draw(9), shortest = std::max(2 * K, 30 + K);
    const int L = shortest + draw(60 - shortest + 1), a = 1 + draw(60 - L + 1);
    LoopChoice ch;
    ch.start = a, ch.length = L, ch.overlap = K;
    predicted.push_back(blend_step_cost(d, a, L, K));
    measured.push_back(blend_steps(*make_chosen_loop(lake, ch), K, median).departure);
    error += std::fabs(predicted.back() - measured.back()) / 40;
  }
  double mp = 0, mm = 0, spm = 0, spp = 0, smm = 0;
  for (std::size_t k = 0; k < predicted.size(); ++k)
    mp += predicted[k] / 40, mm += measured[k] / 40;
  for (std::size_t k = 0; k < predicted.size(); ++k) {
    spm += (predicted[k] - mp) * (measured[k] - mm);
    spp += (predicted[k] - mp) * (predicted[k] - mp);
    smm += (measured[k] - mm) * (measured[k] - mm);
  }
  const double r = spm / std::sqrt(spp * smm);
  std::printf(
      "[ measure  ] 40 random lake loops: predicted vs measured departure: correlation %.3f, "
      "mean |error| %.3f (measured mean %.2f)\n",
      r, error, mm);
  EXPECT_GE(r, 0.85);
  EXPECT_LE(error, 0.12);
}

TEST(LoopPoints, SceneChoosesAndReportsItsLoop) {
  TempDir dir("loop_points_test");
  const Scene s = test::demo_scene("demo.json", dir.path, 40, [](Json& j) {
    j["sources"]["looped"]["overlap"] = "auto";
    j["objects"] = Json::array();
  });
  const LoopChoice* c = chosen_loop_of(*s.sources.at("looped"));
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->automatic);
  EXPECT_GE(c->overlap, 4);  // "auto": K in [T/10, T/4] = [4, 10]
  EXPECT_LE(c->overlap, 10);
  EXPECT_GE(c->length - c->overlap, 20);  // at least half the clip
  const FrameDistances d(*s.sources.at("pond"));
  EXPECT_LE(c->cost, blend_step_cost(d, 1, 40, 8));  // the scene's own manual K = 8
  author_scene(s, dir.path / "out", FrameRange{1, 1});
  std::ifstream in(dir.path / "out" / "author.json");
  const Json info = Json::parse(in);
  ASSERT_EQ(info["loops"].size(), 1u);
  const Json& l = info["loops"][0];
  EXPECT_EQ(l["source"], "looped");
  EXPECT_EQ(l["overlap"], c->overlap);
  EXPECT_EQ(l["source_frames"][0], c->start);
  EXPECT_TRUE(l["automatic"].get<bool>());
  EXPECT_NEAR(l["seam_cost"].get<double>(), c->cost, 1e-9);
  EXPECT_EQ(s.frames.last, c->length - c->overlap);
}

}  // namespace
}  // namespace wc
