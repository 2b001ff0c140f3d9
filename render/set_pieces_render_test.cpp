// Set pieces through the renderer (author/set_pieces.h, author/scene_set.cpp): a disc pool
// with a basin round it, seen straight down, one low-resolution frame. The generated OBJ, its
// MTL and texture are read back by World: the albedo AOV shows the basin's stone on the
// wall's top, the ground beyond it, and the beauty is lit there.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "author/scene.h"
#include "core/patch_source.h"
#include "render/render.h"

namespace wc {
namespace {

TEST(SetPiecesRender, BasinRoundADiscPoolIsDrawnWhereItStands) {
  Scene sc;
  sc.file = "set_pieces_render_test.json";
  sc.name = "set pieces";
  sc.fps = 25;
  sc.frames = {1, 1};
  std::vector<PatchFrame> frames;
  frames.emplace_back(32, 16);  // flat water
  sc.surface.source = std::make_shared<MemoryPatchSource>(std::move(frames), 25.0);
  sc.surface.base.kind = BaseKind::Disc;
  sc.surface.base.inner_radius = 0;
  sc.surface.base.outer_radius = 1.0;
  sc.surface.shape.height_scale = 1;
  sc.surface.shape.fps = 25;
  sc.surface.subdivision = 0;
  sc.set = Json::parse(R"([{"type": "basin", "inset": 0.05, "thickness": 0.3, "height": 0.1,
                           "depth": 0.4, "segments": 128, "color": [0.5, 0.5, 0.5],
                           "color2": [0.5, 0.5, 0.5]}])");
  LightSettings sun;
  sun.direction = {0.2, 0.1, -1};
  sun.intensity = 3;
  sc.lights = {sun};
  sc.environment.ground = true;
  sc.environment.ground_depth = 0.5;
  sc.environment.ground_color = {0.9, 0.1, 0.1};
  const double height = 30, half = 1.6;
  sc.camera.position = {0, 0, height};
  sc.camera.look_at = {0, 0, 0};
  sc.camera.up = {0, 1, 0};
  sc.camera.fov_deg = 2 * std::atan(half / height) * 180 / 3.14159265358979;
  RenderSettings rs;
  const int n = 32;
  rs.width = rs.height = n;
  rs.spp = 4;
  rs.filter = PixelFilter::Box;
  rs.filter_radius = 0.5;
  rs.shutter = 0;
  rs.style = "photoreal";
  FrameRenderer fr(sc, rs);
  Film f;
  fr.render(1, f);
  int top = 0, ground = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      // The pixel's centre on the z = 0 plane (nearly orthographic from 30 units up).
      const double px = (x + 0.5) / n * 2 * half - half, py = half - (y + 0.5) / n * 2 * half;
      const double r = std::hypot(px, py);
      const Rgb a = f.albedo[f.index(x, y)];
      if (r > 1.02 && r < 1.18) {  // the wall's top: 0.95 .. 1.25 (inset 0.05, thickness 0.3)
        // The stone texture, 0.5 through the 8-bit sRGB PNG (0.5029).
        EXPECT_NEAR(a.x, 0.5, 0.01) << x << ", " << y;
        EXPECT_NEAR(a.y, 0.5, 0.01) << x << ", " << y;
        EXPECT_GT(f.beauty[f.index(x, y)].y, 0.1) << "lit at " << x << ", " << y;
        ++top;
      } else if (r > 1.4) {  // past the wall (and its shadow's side does not matter here)
        EXPECT_NEAR(a.x, 0.9, 1e-3) << x << ", " << y;
        EXPECT_NEAR(a.y, 0.1, 1e-3) << x << ", " << y;
        ++ground;
      }
    }
  EXPECT_GT(top, 40);
  EXPECT_GT(ground, 100);
}

}  // namespace
}  // namespace wc
