// The height style (render/style_height.cpp): a known height field (a ramp along x, 0 to 0.3
// world units above rest) seen from above; the printed/recorded range is the field's, the ramp
// ends are viridis's ends at the lowest and highest pixels, brightness rises with height, and
// what is not water is grey.
#include <gtest/gtest.h>

#include <cstdlib>

#include <cstdio>

#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
Rgb height_ramp(float t);  // render/style_height.cpp
namespace {

TEST(StyleHeight, RampEndsAreTheFieldsMinAndMax) {
  test_support::TempDir tmp("height");
  test::PatchSpec p;
  p.height_fn = [](int x, int, int) { return 0.02f * float(x); };  // 0 .. 0.3 over 16 columns
  const Scene scene = test::make_test_scene(
      tmp, p,
      {{"camera",
        {{"position", {0, 0, 6}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov", 45}}},
       {"environment", {{"ground", false}}},
       {"render", {{"resolution", {40, 40}}, {"spp", 4}, {"style", "height"}}}});
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(1, f);
  if (const char* out = std::getenv("WATERCAST_STYLE_TEST_IMAGES"))  // to look at the image
    write_film(f, std::filesystem::path(out) / ("height.png"), {.display_referred = true});
  double lo = 0, hi = 0;
  ASSERT_EQ(std::sscanf(f.metadata.at("watercast:height_range").c_str(), "%lf %lf", &lo, &hi), 2);
  // The view holds the whole surface (about 0.12 units a pixel, 0.01 of height a pixel).
  EXPECT_NEAR(lo, 0.0, 0.015);
  EXPECT_NEAR(hi, 0.3, 0.015);
  const Rgb r0 = height_ramp(0), r1 = height_ramp(1);
  EXPECT_NEAR(r0.x, 0.267004, 1e-6);  // viridis's ends
  EXPECT_NEAR(r1.y, 0.906157, 1e-6);
  // The middle row from left to right: grey background, then the ramp rising, then grey.
  const int y = 20;
  float last = -1, first_water = -1;
  int water = 0;
  for (int x = 0; x < f.width(); ++x) {
    const std::size_t k = f.index(x, y);
    const Rgb c = f.beauty[k];
    if (!(f.z[k] < kNoHitZ)) {
      EXPECT_FLOAT_EQ(c.x, c.y);
      EXPECT_FLOAT_EQ(c.y, c.z);  // grey
      continue;
    }
    // Interior water pixels: luminance rises with height (viridis is monotonic in lightness).
    if (x > 0 && x + 1 < f.width() && f.z[k - 1] < kNoHitZ && f.z[k + 1] < kNoHitZ) {
      const float l = luminance(c);
      if (first_water < 0) first_water = l;
      EXPECT_GT(l, last) << "x " << x;
      last = l;
      ++water;
    }
  }
  ASSERT_GT(water, 20);
  EXPECT_LT(first_water, luminance(height_ramp(0.15f)));
  EXPECT_GT(last, luminance(height_ramp(0.85f)));
}

}  // namespace
}  // namespace wc
