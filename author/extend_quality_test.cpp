// The extension evaluated directly (extend_tiles.h) against the tree of blends it replaces
// (make_extend_blend_tree, fig. 4.8), on the real lake footage: the same copies from the same
// start frames give the same frames, every channel, every pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "author/extend.h"
#include "author/extend_tiles.h"
#include "author/loop.h"
#include "author/test_water.h"

namespace wc {
namespace {

double max_diff(const PatchFrame& a, const PatchFrame& b) {
  double d = 0;
  for (int c = 0; c < kPatchChannels; ++c)
    for (std::size_t i = 0; i < channel(a, c).size(); ++i)
      d = std::max(d, double(std::abs(channel(a, c).data()[i] - channel(b, c).data()[i])));
  return d;
}

TEST(ExtendQuality, DirectTilingEqualsTheTreeOfBlends) {
  const PatchSourcePtr looped = make_loop(test::lake_patch(40), 8);
  const int P = looped->frames();
  // 3 x 3 copies of 100 x 100 with 20 px overlaps, cropped to 230 x 190 (the last column and
  // row of copies cut), start frames spread over the loop.
  const int nx = 3, ny = 3, W = 230, H = 190, N = 20;
  std::vector<int> start;
  for (int k = 0; k < nx * ny; ++k) start.push_back(1 + (k * 11) % P);
  const PatchSourcePtr direct = make_tiled_extension(looped, W, H, N, nx, ny, start);
  const PatchSourcePtr tree = make_extend_blend_tree(looped, W, H, N, nx, ny, start);
  ASSERT_EQ(direct->width(), W);
  ASSERT_EQ(direct->height(), H);
  ASSERT_EQ(direct->frames(), tree->frames());
  double worst = 0;
  for (int t : {1, 9, P}) worst = std::max(worst, max_diff(direct->frame(t), tree->frame(t)));
  std::printf(
      "[ measure  ] direct tiling vs tree of blends, 230x190 of the lake: max |diff| %.3g\n",
      worst);
  EXPECT_LE(worst, 1e-6);
}

TEST(ExtendQuality, DirectTilingEqualsTheTreeWhenTheOverlapsTouch) {
  // overlap 50 of 100: a copy's two overlaps just touch (the limit of the direct form).
  const PatchSourcePtr looped = make_loop(test::lake_patch(40), 8);
  const int P = looped->frames();
  const std::vector<int> start = {1, 17, P, 5, 30, 12};
  const PatchSourcePtr direct = make_tiled_extension(looped, 180, 140, 50, 3, 2, start);
  const PatchSourcePtr tree = make_extend_blend_tree(looped, 180, 140, 50, 3, 2, start);
  EXPECT_LE(max_diff(direct->frame(4), tree->frame(4)), 1e-6);
}

}  // namespace
}  // namespace wc
