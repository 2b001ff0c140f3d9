// Extending (Section 4.3, Figure 4.8): with random start frames the copies in one frame are no
// more alike than unrelated water; the same seed gives the same frames bit for bit.
#include "author/extend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "author/blend.h"
#include "author/cyclic_shift.h"
#include "author/loop.h"
#include "author/test_water.h"
#include "tests/support/tolerances.h"

namespace wc {
namespace {

using test::error_of;

constexpr int kW = 96, kH = 80, kO = 24, kStep = kW - kO;

// Mean |NCC| of the heights of the copies in one row of an extension: each copy's columns
// kO..kW-kO-1 (outside every overlap), all pairs, frames 1, 6, 11, ...
double copies_ncc(const PatchSource& ext, int copies) {
  double s = 0;
  int n = 0;
  for (int t = 1; t <= ext.frames(); t += 5) {
    const PatchFrame f = ext.frame(t);
    for (int i = 0; i < copies; ++i)
      for (int j = i + 1; j < copies; ++j) {
        s += std::abs(
            test::ncc(f.height, i * kStep + kO, 0, f.height, j * kStep + kO, 0, kW - 2 * kO, kH));
        ++n;
      }
  }
  return s / n;
}

TEST(Extend, RandomStartsHideTheRepetition) {
  auto src = test::pot_patch(70, 90, kW, kH, 1, 60);
  const int copies = 4, width = copies * kW - (copies - 1) * kO;
  // Several seeds: the level must not depend on a lucky draw.
  std::vector<double> extended;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    auto ext = make_extend(src, width, kH, kO, seed);
    ASSERT_EQ(ext->width(), width);
    ASSERT_EQ(ext->height(), kH);
    ASSERT_EQ(ext->frames(), 60 - 60 / 5);
    extended.push_back(copies_ncc(*ext, copies));
  }
  const double worst = *std::max_element(extended.begin(), extended.end());
  double mean_ext = 0;
  for (double e : extended) mean_ext += e / extended.size();
  // The same tiling with every copy starting at frame 1: the copies are the same water.
  auto looped = make_loop(src, 60 / 5);
  PatchSourcePtr naive = looped;
  for (int i = 1; i < copies; ++i) naive = make_blend(naive, looped, BlendAxis::X, kO);
  const double repeated = copies_ncc(*naive, copies);
  // Unrelated water: the same place of the looped clip at every pair of moments 2 or more
  // frames apart (lag 1 is still alike), and the pot against the lake.
  double unrelated = 0;
  int n = 0;
  const int T = looped->frames();
  for (int t = 1; t <= T; t += 4)
    for (int d = 2; d <= T - 2; d += 2) {
      unrelated +=
          std::abs(test::ncc(looped->frame(t).height, kO, 0,
                             looped->frame((t - 1 + d) % T + 1).height, kO, 0, kW - 2 * kO, kH));
      ++n;
    }
  unrelated /= n;
  double lake = 0;
  auto lk = test::lake_patch(48);
  for (int t = 1; t <= 48; t += 5)
    lake += std::abs(test::ncc(looped->frame(t).height, kO, 0, lk->frame(t).height, 10, 10,
                               kW - 2 * kO, kH)) /
            10;
  std::printf(
      "[ measure  ] mean |NCC| between copies in one frame: random starts %.3f (6 "
      "seeds, worst %.3f), all starting at frame 1 %.3f; unrelated water: same place, "
      "other moments %.3f, pot vs lake %.3f\n",
      mean_ext, worst, repeated, unrelated, lake);
  EXPECT_GT(repeated, 0.95);
  EXPECT_LT(mean_ext, unrelated + 0.02);
  EXPECT_LT(worst, unrelated + 0.05);
}

TEST(Extend, SameSeedSameBitsOtherSeedOtherFrames) {
  auto src = test::pot_patch(70, 90, 64, 48, 1, 30);
  auto a = make_extend(src, 150, 100, 16, 42);
  auto b = make_extend(src, 150, 100, 16, 42);
  auto c = make_extend(src, 150, 100, 16, 43);
  ASSERT_EQ(a->width(), 150);
  ASSERT_EQ(a->height(), 100);
  int differ = 0;
  for (int t = 1; t <= a->frames(); ++t) {
    const PatchFrame fa = a->frame(t);
    ASSERT_TRUE(test::same_bits(fa, b->frame(t))) << "frame " << t;
    differ += !test::same_bits(fa, c->frame(t));
  }
  EXPECT_EQ(differ, a->frames());
}

TEST(Extend, TwoDimensionalTilingKeepsTheSpread) {
  // 2 x 2 copies of the looped source L (64x48, overlap 16, loop overlap 8 frames), each a
  // cyclic shift of L, so each copy's temporal sigma is L's. The corrected blend (eqs.
  // 4.3-4.5) then gives, exactly: in the first row's x overlap (columns 48..63, rows 0..31,
  // alpha = (x-48)/16) sigma = (1-alpha) sigma_L(x, y) + alpha sigma_L(x-48, y); in the y
  // overlap left of the x overlap (rows 32..47, columns 0..47, alpha = (y-32)/16)
  // sigma = (1-alpha) sigma_L(x, y) + alpha sigma_L(x, y-32).
  auto src = test::pot_patch(70, 90, 64, 48, 1, 40);
  auto ext = make_extend(src, 2 * 64 - 16, 2 * 48 - 16, 16, 3, 8);
  ASSERT_EQ(ext->frames(), 32);
  auto looped = make_loop(src, 8);
  const auto& so = ext->stats().stddev.height;
  const auto& sl = looped->stats().stddev.height;
  double worst_x = 0, worst_y = 0, mean_src = 0, mean_x = 0, mean_y = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 48; x < 64; ++x) {
      const double al = (x - 48) / 16.0, want = (1 - al) * sl(x, y) + al * sl(x - 48, y);
      worst_x = std::max(worst_x, std::abs(so(x, y) / want - 1));
    }
  for (int y = 32; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const double al = (y - 32) / 16.0, want = (1 - al) * sl(x, y) + al * sl(x, y - 32);
      worst_y = std::max(worst_y, std::abs(so(x, y) / want - 1));
    }
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) mean_src += src->stats().stddev.height(x, y) / (64 * 48);
  for (int y = 0; y < 32; ++y) mean_x += so(56, y) / 32;
  for (int x = 0; x < 48; ++x) mean_y += so(x, 40) / 48;
  std::printf(
      "[ measure  ] 2x2 extension: mean temporal sigma of the source %.4f, at the x "
      "overlap centre %.4f, at the y overlap centre %.4f; worst |sigma/eq. 4.3 - 1| over the "
      "x overlap %.2g, the y overlap %.2g\n",
      mean_src, mean_x, mean_y, worst_x, worst_y);
  EXPECT_LE(worst_x, test_support::kDampingCorrectionSlack);
  EXPECT_LE(worst_y, test_support::kDampingCorrectionSlack);
}

TEST(Extend, FramesFromSeveralThreadsAtOnce) {
  // A renderer may ask for frames in parallel: the lazily computed blend weights and the
  // scratch frames are shared safely, and the frames are those of a sequential run.
  auto src = test::pot_patch(70, 90, 64, 48, 1, 30);
  auto shared = make_extend(src, 150, 90, 16, 5);
  auto reference = make_extend(src, 150, 90, 16, 5);
  const int n = shared->frames();
  std::vector<PatchFrame> got(static_cast<std::size_t>(n));
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int t = 1 + k; t <= n; t += 4) got[std::size_t(t - 1)] = shared->frame(t);
    });
  for (auto& th : threads) th.join();
  for (int t = 1; t <= n; ++t)
    EXPECT_TRUE(test::same_bits(got[std::size_t(t - 1)], reference->frame(t))) << t;
}

TEST(Extend, CyclicShiftWraps) {
  auto src = test::synthetic_patch(2, 2, 5, 25, [](int, int, int, int t) { return t; });
  auto s = make_cyclic_shift(src, 4);
  EXPECT_EQ(s->frame(1).height(0, 0), 4);
  EXPECT_EQ(s->frame(2).height(0, 0), 5);
  EXPECT_EQ(s->frame(3).height(0, 0), 1);
  EXPECT_EQ(s->frame(5).height(0, 0), 3);
  EXPECT_EQ(error_of([&] { make_cyclic_shift(src, 6); }),
            "start frame 6 is outside the patch's frames 1-5");
}

TEST(Extend, RejectsBadSizes) {
  auto src = test::synthetic_patch(50, 40, 10, 25, [](int, int, int, int) { return 0; });
  EXPECT_EQ(error_of([&] { make_extend(src, 200, 40, 50, 1); }),
            "overlap 50 is not narrower than the patch (50 px)");
  EXPECT_EQ(error_of([&] { make_extend(src, 50, 100, 40, 1); }),
            "overlap 40 is not shorter than the patch (40 px)");
  EXPECT_EQ(error_of([&] { make_extend(src, 0, 100, 10, 1); }),
            "extend size 0x100 must be at least 1x1");
  EXPECT_EQ(error_of([&] { make_extend(src, 100, 100, 0, 1); }), "overlap 0 must be at least 1 px");
  EXPECT_EQ(error_of([&] { make_extend(src, 100, 100, 10, 1, 6); }),
            "loop overlap 6 frames is more than half the patch's 10 frames");
  // Smaller than the patch: a crop of one copy.
  EXPECT_EQ(make_extend(src, 30, 20, 10, 1)->width(), 30);
}

}  // namespace
}  // namespace wc
