// The wireframe style (render/style_wireframe.cpp): flat water (a 16 x 12 grid over 4 x 4
// units, subdivision 0) seen straight down; where the grid's lines project the pixels are
// ink, between the lines and the cells' diagonals they are the shaded grey.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/camera.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

// 0 for grey, 1 for the ink colour (0.9, 0.35, 0.05): the red-blue difference.
float inkness(const Rgb& c) {
  return (c.x - c.z) / 0.85f;
}

TEST(StyleWireframe, EdgePixelsWhereTriangleEdgesProject) {
  test_support::TempDir tmp("wire");
  const Scene scene = test::make_test_scene(
      tmp, test::PatchSpec{},
      {{"camera",
        {{"position", {0, 0, 4}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov", 50}}},
       {"lights",
        Json::array({{{"type", "sun"}, {"direction", {0.3, 0.2, -1}}, {"intensity", 3}}})},
       {"environment", {{"ground", false}}},
       {"render",
        {{"resolution", {128, 128}}, {"spp", 16}, {"style", "wireframe"}, {"filter", "box"}}}});
  const RenderSettings rs = read_render_settings(scene);
  Film f;
  FrameRenderer(scene, rs).render(1, f);
  if (const char* out = std::getenv("WATERCAST_STYLE_TEST_IMAGES"))  // to look at the image
    write_film(f, std::filesystem::path(out) / "wireframe.png", {.display_referred = true});
  const Camera cam(scene.camera, rs.width, rs.height);
  const double dx = 4.0 / 15, dy = 4.0 / 11;  // vertex spacing in world units
  int on = 0, off = 0;
  for (int j = 0; j < 11; ++j)
    for (int i = 0; i < 15; ++i) {
      const float x0 = float(-2 + i * dx), y0 = float(-2 + j * dy);
      float fx, fy;
      // The cell's left edge at mid-height: a vertical grid line.
      if (cam.project({x0, y0 + float(dy / 2), 0}, fx, fy) && fx >= 1 && fy >= 1 &&
          fx < rs.width - 1 && fy < rs.height - 1) {
        EXPECT_GT(inkness(f.beauty[f.index(int(fx), int(fy))]), 0.3f) << i << "," << j;
        ++on;
      }
      // A point 2+ pixels from every edge of the cell's two triangles.
      if (cam.project({x0 + float(dx / 2), y0 + float(0.2 * dy), 0}, fx, fy) && fx >= 0 &&
          fy >= 0 && fx < rs.width && fy < rs.height) {
        EXPECT_NEAR(inkness(f.beauty[f.index(int(fx), int(fy))]), 0.f, 1e-6f) << i << "," << j;
        ++off;
      }
    }
  EXPECT_GT(on, 80);
  EXPECT_GT(off, 80);
}

}  // namespace
}  // namespace wc
