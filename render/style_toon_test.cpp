// The toon style (render/style_toon.cpp): few distinct shades on a lit surface, ink outlines at
// the silhouette of the water against the sky, a hard highlight of the sun on water.
#include <gtest/gtest.h>

#include <cstdlib>

#include <cmath>
#include <set>
#include <tuple>

#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

using Key = std::tuple<float, float, float>;
Key key(const Rgb& c) {
  return {c.x, c.y, c.z};
}

// Wavy water (every slope, so every N·L) 4 x 4 units, seen obliquely so that its far edge meets
// the sky; a sun from the side; 1 sample per pixel: each pixel is one shade.
Film render_toon(const test_support::TempDir& tmp, const Json& lights) {
  test::PatchSpec p;
  p.height_fn = [](int x, int y, int) { return 0.25f * std::sin(0.8f * x) * std::cos(0.6f * y); };
  const Scene scene = test::make_test_scene(
      tmp, p,
      {{"camera", {{"position", {0, -5, 2.2}}, {"look_at", {0, 0.5, 0}}, {"fov", 40}}},
       {"lights", lights},
       {"environment", {{"ground", false}}},
       {"render", {{"resolution", {48, 32}}, {"spp", 1}, {"style", "toon"}, {"filter", "box"}}}});
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(1, f);
  if (const char* out = std::getenv("WATERCAST_STYLE_TEST_IMAGES"))  // to look at the image
    write_film(f,
               std::filesystem::path(out) /
                   (std::string("toon") + std::to_string(lights.dump().size()) + ".png"),
               {.display_referred = true});
  return f;
}

TEST(StyleToon, ThreeBandsFlatColoursAndOutlines) {
  test_support::TempDir tmp("toon");
  const Film f = render_toon(
      tmp, Json::array({{{"type", "sun"}, {"direction", {1, 0.3, -0.6}}, {"intensity", 3}}}));
  const Rgb ink{0.03f, 0.03f, 0.05f}, white{1, 1, 1}, sky{0.78f, 0.87f, 0.96f};
  std::set<Key> water;
  int n_ink = 0, silhouette_ink = 0, silhouette = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const std::size_t k = f.index(x, y);
      const Rgb c = f.beauty[k];
      const bool is_ink = key(c) == key(ink);
      n_ink += is_ink;
      if (f.z[k] < kNoHitZ && !is_ink && key(c) != key(white)) water.insert(key(c));
      if (f.z[k] >= kNoHitZ) {
        EXPECT_EQ(key(c), key(sky)) << x << "," << y;
      }
      // A water pixel under a sky pixel: the silhouette.
      if (y > 0 && f.z[k] < kNoHitZ && f.z[f.index(x, y - 1)] >= kNoHitZ) {
        ++silhouette;
        silhouette_ink += is_ink;
      }
    }
  // The water's one flat colour in three bands (no foam here).
  EXPECT_LE(water.size(), 3u);
  EXPECT_GE(water.size(), 2u);  // the waves do produce more than one band
  ASSERT_GT(silhouette, 10);
  EXPECT_EQ(silhouette_ink, silhouette);         // every silhouette pixel is inked
  EXPECT_LT(n_ink, f.width() * f.height() / 3);  // outlines, not a dark image
}

TEST(StyleToon, HardHighlightWhereTheSunReflects) {
  test_support::TempDir tmp("toon");
  // The sun behind the water, low, towards the camera: its mirror reflection lands in view.
  const Film f = render_toon(
      tmp, Json::array({{{"type", "sun"}, {"direction", {0, -1, -0.35}}, {"intensity", 3}}}));
  int white = 0;
  for (const Rgb& c : f.beauty) white += c.x == 1.f && c.y == 1.f && c.z == 1.f;
  EXPECT_GT(white, 0);
  EXPECT_LT(white, f.width() * f.height() / 4);
}

}  // namespace
}  // namespace wc
