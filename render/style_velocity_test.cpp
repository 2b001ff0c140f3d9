// The velocity style (render/style_velocity.cpp): water translating uniformly at a known
// velocity is everywhere the Middlebury wheel's colour for that direction at full radius, and
// the recorded radius is the speed.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "core/flow_color.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

// Uniform patch velocity (u, v) px/frame; 16 x 12 grid over 4 x 4 units at 10 fps.
Film render_velocity(const test_support::TempDir& tmp, float u, float v) {
  test::PatchSpec p;
  p.u_fn = [u](int, int, int) { return u; };
  p.v_fn = [v](int, int, int) { return v; };
  const Scene scene = test::make_test_scene(
      tmp, p,
      {{"camera",
        {{"position", {0, 0, 3}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov", 40}}},
       {"environment", {{"ground", false}}},
       {"render", {{"resolution", {24, 24}}, {"spp", 2}, {"style", "velocity"}}}});
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(2, f);
  if (const char* out = std::getenv("WATERCAST_STYLE_TEST_IMAGES"))  // to look at the image
    write_film(f,
               std::filesystem::path(out) /
                   (std::string("velocity") + std::to_string(int(u * 10)) + ".png"),
               {.display_referred = true});
  return f;
}

void expect_everywhere(const Film& f, const Rgb8 want) {
  for (std::size_t k = 0; k < f.beauty.size(); ++k) {
    ASSERT_LT(f.z[k], kNoHitZ);  // the view lies inside the water
    EXPECT_NEAR(f.beauty[k].x * 255.f, want.r, 0.01f);
    EXPECT_NEAR(f.beauty[k].y * 255.f, want.g, 0.01f);
    EXPECT_NEAR(f.beauty[k].z * 255.f, want.b, 0.01f);
  }
}

TEST(StyleVelocity, TranslationGivesTheWheelColourOfItsDirection) {
  test_support::TempDir tmp("vel");
  // +x in the patch is +x in the world on a rectangle base: seen from above, to the right.
  const Film right = render_velocity(tmp, 1.f, 0.f);
  expect_everywhere(right, flow_color(1.f, 0.f));  // red
  // Speed: 1 px/frame x (4/15 units/px) x 10 frames/s.
  EXPECT_NEAR(std::atof(right.metadata.at("watercast:velocity_max").c_str()), 4.0 / 15.0 * 10.0,
              1e-3);
  test_support::TempDir tmp2("vel");
  const Film left = render_velocity(tmp2, -0.5f, 0.f);
  expect_everywhere(left, flow_color(-1.f, 0.f));  // the wheel's colour 27 (blue-cyan)
  EXPECT_NEAR(std::atof(left.metadata.at("watercast:velocity_max").c_str()),
              0.5 * 4.0 / 15.0 * 10.0, 1e-3);
}

}  // namespace
}  // namespace wc
