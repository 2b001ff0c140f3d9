// The EXR export on a real water patch: at the grid's own resolution the maps hold the grid's
// values exactly (height × height_scale × scale along the normal, world velocities, foam);
// at another resolution, a pixel between grid samples holds their bilinear mix.
#include <gtest/gtest.h>

#include <cmath>

#include "author/surface_author.h"
#include "author/test_water.h"
#include "core/exr_io.h"
#include "export/export_run.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

Scene real_scene() {
  Scene sc;
  sc.file = "memory.json";
  sc.dir = ".";
  sc.surface.source =
      test::real_patch("video/lake_ripples_100x100.mp4", 10, 10, 30, 20, 1, 2, 10.0);
  sc.surface.base.kind = BaseKind::Rectangle;
  sc.surface.base.size_x = 1.5, sc.surface.base.size_y = 1.0;
  sc.surface.shape.height_scale = 0.3;
  sc.surface.shape.fps = 10.0;
  sc.surface.shape.placement.scale = 2.0;
  sc.surface.shape.placement.rotation_deg = {0, 0, 30};
  sc.surface.subdivision = 0;
  sc.fps = 10.0;
  sc.frames = {1, 2};
  return sc;
}

TEST(ExportExr, MapsHoldTheGridsValues) {
  const Scene sc = real_scene();
  test_support::TempDir tmp("export_exr_test");
  export_scene(sc, tmp.path / "out", {"exr"}, FrameRange{2, 2});
  const ExrImage img = read_exr(tmp.path / "out" / "maps.0002.exr");
  ASSERT_EQ(img.width, 30);
  ASSERT_EQ(img.height, 20);
  EXPECT_EQ(img.types.at("foam"), ChannelType::Half);
  EXPECT_EQ(img.types.at("height"), ChannelType::Float);
  SurfaceAuthor sa(sc);
  sa.load(2);
  sa.build();
  const ShapedGrid& g = sa.shaped();
  double hmax = 0;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 30; ++i) {
      const float h = sa.patch().height(i, j) * 0.3f * 2.0f;
      EXPECT_FLOAT_EQ(img.channels.at("height")(i, j), h);
      // The shaped surface lies h above the base along its normal (+z here).
      EXPECT_NEAR(g.position[std::size_t(j) * 30 + i].z, h, 1e-5);
      const Vec3f v = g.velocity[std::size_t(j) * 30 + i];
      EXPECT_FLOAT_EQ(img.channels.at("vel.u")(i, j), v.x);
      EXPECT_FLOAT_EQ(img.channels.at("vel.v")(i, j), v.y);
      EXPECT_FLOAT_EQ(img.channels.at("vel.w")(i, j), v.z);
      EXPECT_NEAR(img.channels.at("foam")(i, j), sa.foam()(i, j), 1e-3);
      hmax = std::max(hmax, double(std::fabs(h)));
    }
  EXPECT_GT(hmax, 1e-3);
}

TEST(ExportExr, OtherResolutionsInterpolate) {
  Scene sc = real_scene();
  sc.export_settings.exr_width = 59, sc.export_settings.exr_height = 39;  // 2 (W-1) + 1
  test_support::TempDir tmp("export_exr_test");
  export_scene(sc, tmp.path / "out", {"exr"}, FrameRange{1, 1});
  const ExrImage img = read_exr(tmp.path / "out" / "displacement.0001.exr");
  ASSERT_EQ(img.width, 59);
  SurfaceAuthor sa(sc);
  sa.load(1);
  sa.build();
  const Field& h = sa.patch().height;
  for (int j = 0; j < 19; ++j)
    for (int i = 0; i < 29; ++i) {
      const float mid = 0.25f * 0.6f * (h(i, j) + h(i + 1, j) + h(i, j + 1) + h(i + 1, j + 1));
      EXPECT_NEAR(img.channels.at("Y")(2 * i + 1, 2 * j + 1), mid, 1e-5);
      EXPECT_NEAR(img.channels.at("Y")(2 * i, 2 * j), 0.6f * h(i, j), 1e-6);
    }
}

}  // namespace
}  // namespace wc
