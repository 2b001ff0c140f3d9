// Foam layers tile and loop like their surface (author/foam_layer.h), and the patch's own
// foam is used only where the scene asks for it (foam.from_patch).
#include "author/foam_layer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "author/demo_scene_test_util.h"
#include "author/surface_author.h"
#include "author/test_water.h"

namespace wc {
namespace {

using test::mean_abs_diff;
using test_support::TempDir;

TEST(FoamLayer, TilesAtItsOwnScaleInsteadOfStretching) {
  // Foam stripes 6 px apart on a 30 x 24 layer, laid over a 100 x 60 surface.
  auto layer = test::synthetic_patch(30, 24, 20, 10, [](int c, int x, int y, int t) {
    return c == 4 ? 0.5 + 0.5 * std::sin(2 * M_PI * x / 6.0 + 0.1 * t + 0.05 * y) : 0.0;
  });
  auto tiled = tile_foam_layer(layer, 100, 60, 20, 1);
  ASSERT_EQ(tiled->width(), 100);
  ASSERT_EQ(tiled->height(), 60);
  const Field f = tiled->frame(3).foam;
  // The stripes keep their 6 px period everywhere, far from the first tile too (stretched
  // over the surface they would be 6 * 99/29 = 20.5 px apart).
  double same = 0, half = 0;
  int n = 0;
  for (int y = 0; y < 60; ++y)
    for (int x = 0; x + 6 < 100; ++x) {
      same += std::abs(f(x + 6, y) - f(x, y));
      half += std::abs(f(x + 3, y) - f(x, y));
      ++n;
    }
  std::printf(
      "[ measure  ] foam layer tiled 30x24 -> 100x60: mean |f(x+6) - f(x)| %.3f, "
      "|f(x+3) - f(x)| %.3f\n",
      same / n, half / n);
  EXPECT_LT(same / n, 0.1 * half / n);
}

TEST(FoamLayer, ShortLayerLoopsWithoutAJump) {
  auto lake = test::lake_patch(30);
  auto layer = tile_foam_layer(lake, 100, 100, 60, 1);  // the surface plays 60 frames
  ASSERT_LT(layer->frames(), 60);
  EXPECT_EQ(foam_layer_frame(*layer, 1), 1);
  EXPECT_EQ(foam_layer_frame(*layer, layer->frames() + 2), 2);
  std::vector<double> steps;
  for (int t = 1; t < layer->frames(); ++t)
    steps.push_back(mean_abs_diff(layer->frame(t).foam, layer->frame(t + 1).foam));
  const double wrap = mean_abs_diff(layer->frame(layer->frames()).foam, layer->frame(1).foam);
  const double naive = mean_abs_diff(lake->frame(30).foam, lake->frame(1).foam);
  std::sort(steps.begin(), steps.end());
  const double median = steps[steps.size() / 2];
  std::printf(
      "[ measure  ] foam layer of 30 frames looped: wrap step %.2f x the median step "
      "(played round unlooped: %.2f x)\n",
      wrap / median, naive / median);
  EXPECT_LE(wrap, 1.5 * median);
}

TEST(FoamLayer, PatchFoamOnlyWhenAsked) {
  // scenes/demo.json has no foam key: the lake's glints are not foam any more.
  TempDir dir("foam_layer_test");
  auto bright = [](const Field& f) {
    int n = 0;
    for (std::size_t i = 0; i < f.size(); ++i) n += f.data()[i] > 0.1f;
    return double(n) / f.size();
  };
  const Scene plain = test::demo_scene("demo.json", dir.path);
  EXPECT_FALSE(plain.surface.patch_foam);
  const Scene asked = test::demo_scene("demo.json", dir.path, 40, [](Json& j) {
    j["surface"]["foam"] = {{"from_patch", true}};
  });
  SurfaceAuthor a(plain), b(asked);
  a.load(5), b.load(5);
  a.build(false), b.build(false);
  std::printf(
      "[ measure  ] demo.json frame 5: foam > 0.1 on %.1f%% of the surface without a foam "
      "key (with from_patch: %.1f%%)\n",
      100 * bright(a.foam()), 100 * bright(b.foam()));
  EXPECT_EQ(bright(a.foam()), 0.0);
  EXPECT_GT(bright(b.foam()), 0.01);
  for (std::size_t i = 0; i < b.foam().size(); ++i)
    ASSERT_EQ(b.foam().data()[i], std::clamp(b.patch().foam.data()[i], 0.0f, 1.0f));
}

}  // namespace
}  // namespace wc
