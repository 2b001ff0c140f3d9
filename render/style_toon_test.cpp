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
  auto hit = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < f.width() && y < f.height() && f.z[f.index(x, y)] < kNoHitZ;
  };
  auto inked = [&](int x, int y) { return key(f.beauty[f.index(x, y)]) == key(ink); };
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      const Rgb c = f.beauty[f.index(x, y)];
      const bool is_ink = inked(x, y);
      n_ink += is_ink;
      if (hit(x, y) && !is_ink && key(c) != key(white)) water.insert(key(c));
      // A pixel whose one sample saw the sky is the sky, or the outline along the water's edge
      // (the outlines' G-buffer, 3x3 rays a pixel, found water in it): then it touches water.
      if (!hit(x, y) &&
          !(is_ink && (hit(x - 1, y) || hit(x + 1, y) || hit(x, y - 1) || hit(x, y + 1)))) {
        EXPECT_EQ(key(c), key(sky)) << x << "," << y;
      }
      // A water pixel under a sky pixel: the silhouette, inked on the one or the other.
      if (y > 0 && hit(x, y) && !hit(x, y - 1)) {
        ++silhouette;
        silhouette_ink += is_ink || inked(x, y - 1);
      }
    }
  // The water's one flat colour in three bands (no foam here).
  EXPECT_LE(water.size(), 3u);
  EXPECT_GE(water.size(), 2u);  // the waves do produce more than one band
  ASSERT_GT(silhouette, 10);
  EXPECT_EQ(silhouette_ink, silhouette);         // the whole silhouette is inked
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

TEST(StyleToon, NoInkOnTheBedAtAGrazingAngle) {
  // The bed seen towards the horizon at a low resolution (the render_regression scene's
  // 64x36 showed stray ink dots there): 16 jittered samples a pixel through the default filter.
  // The only outline is the bed against the sky: at most one inked pixel a column (the
  // pixel under the horizon), none elsewhere.
  test_support::TempDir tmp("toon");
  test::PatchSpec p;
  const Scene scene = test::make_test_scene(
      tmp, p,
      {{"camera", {{"position", {0, 20, 1}}, {"look_at", {0, 60, -1.2}}, {"fov", 40}}},
       {"lights", Json::array({{{"type", "sun"}, {"direction", {0.4, 0.6, -1}}}})},
       {"environment", {{"ground", true}, {"ground_depth", 0.5}}},
       {"render", {{"resolution", {64, 36}}, {"spp", 16}, {"style", "toon"}}}});
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(1, f);
  const Rgb ink{0.03f, 0.03f, 0.05f};
  int bed = 0, sky = 0;
  for (int x = 0; x < f.width(); ++x) {
    int inked = 0;
    for (int y = 0; y < f.height(); ++y) {
      const std::size_t k = f.index(x, y);
      inked += key(f.beauty[k]) == key(ink);
      (f.z[k] < kNoHitZ ? bed : sky) += 1;
    }
    EXPECT_LE(inked, 1) << "column " << x;
  }
  EXPECT_GT(bed, 64 * 20);  // the bed fills most of the view, the sky is above it
  EXPECT_GT(sky, 64 * 2);
}

}  // namespace
}  // namespace wc
