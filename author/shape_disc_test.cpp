// Closed surfaces at render quality (issue 12): a band of the flowing demo footage extended to
// 200×30 (scenes/fountain.json's "band": extend, overlap 20, seed 5) wrapped round a ring.
// The extension does not repeat across its width, so column W-1 meets column 0 at θ = 0 with
// a step that is not one of the water's own; the shaping closes it (shape.h: the seam closure).
// Measured on the shaped heights: the mean |step| across θ = 0 over the mean |step| between
// neighbouring columns elsewhere, over every row and 6 frames.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "author/extend.h"
#include "author/shape.h"
#include "author/test_water.h"

namespace wc {
namespace {

struct Seam {
  double ratio = 0, worst_row_ratio = 0;
};

// Heights along the normal, from the shaped positions (the ring is flat: z).
Seam seam_figures(const PatchSourcePtr& band, const BaseGrid& base) {
  const int W = base.width, H = base.height;
  double seam = 0, step = 0;
  long ns = 0, nst = 0;
  std::vector<double> row_seam(std::size_t(H), 0.0), row_step(std::size_t(H), 0.0);
  ShapeSettings s;
  for (int t = 1; t <= 31; t += 6) {
    const PatchFrame f = band->frame(t);
    ShapedGrid g;
    shape_frame(base, f.height, f.u, f.v, f.foam, s, g);
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const double d = std::abs(double(g.position[std::size_t(j) * W + (i + 1) % W].z) -
                                  g.position[std::size_t(j) * W + i].z);
        if (i == W - 1) {
          seam += d, ++ns, row_seam[std::size_t(j)] += d;
        } else {
          step += d, ++nst, row_step[std::size_t(j)] += d / (W - 1);
        }
      }
  }
  Seam r;
  r.ratio = (seam / ns) / (step / nst);
  for (int j = 0; j < H; ++j)
    r.worst_row_ratio =
        std::max(r.worst_row_ratio, row_seam[std::size_t(j)] / row_step[std::size_t(j)]);
  return r;
}

TEST(ShapeDisc, RingSeamAtThetaZeroIsAnOrdinaryStep) {
  const PatchSourcePtr flowing =
      test::real_patch("video/flowing_water_100x100.mp4", 0, 0, 100, 100, 1, 40, 10.0);
  const PatchSourcePtr band = make_extend(flowing, 200, 30, 20, 5);
  BaseSpec ring;
  ring.kind = BaseKind::Ring;
  ring.inner_radius = 2.0;
  ring.outer_radius = 2.6;
  const BaseGrid base = make_base_grid(ring, band->width(), band->height(), "test");
  const Seam s = seam_figures(band, base);
  std::printf(
      "[ measure  ] band 200x30 round a ring: step across theta = 0 over the mean angular "
      "step %.2f (worst row %.2f)\n",
      s.ratio, s.worst_row_ratio);
  EXPECT_LE(s.ratio, 1.5);
  EXPECT_LE(s.worst_row_ratio, 2.5);  // every row closed, not only on average
}

TEST(ShapeDisc, SeamClosureLeavesAPeriodicSourceAlone) {
  // A travelling wave with a whole number of periods round: already seamless, kept exactly
  // (to float rounding).
  const int W = 64, H = 8;
  Field h(W, H), z(W, H, 0.0f);
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i) h(i, j) = float(0.1 * std::sin(2 * M_PI * 3 * i / W + j));
  BaseSpec ring;
  ring.kind = BaseKind::Ring;
  ring.inner_radius = 1;
  ring.outer_radius = 2;
  const BaseGrid base = make_base_grid(ring, W, H, "test");
  ShapedGrid g;
  shape_frame(base, h, z, z, z, ShapeSettings{}, g);
  double worst = 0;
  for (int j = 0; j < H; ++j)
    for (int i = 0; i < W; ++i)
      worst = std::max(worst, std::abs(double(g.position[std::size_t(j) * W + i].z) - h(i, j)));
  // Only the curvature term of the seam's step estimate remains: A k^2 / 2 at most, spread.
  EXPECT_LT(worst, 0.1 * std::pow(2 * M_PI * 3 / W, 2));
}

// The pole: disc_cage_test.cpp.

}  // namespace
}  // namespace wc
