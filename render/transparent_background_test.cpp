// render.transparent_background (docs/rendering.md "Film and output"): alpha is the coverage
// of geometry, the beauty premultiplied by it. Flat water 1 x 1 unit seen straight down from
// 4 units (fov 30: the view spans 2.14 units), so the image has water in its middle, the
// environment around it and edge pixels between. The camera rays that miss the water go down
// and see the sky's horizon colour (the uniform band under the horizon), so the opaque and the
// transparent films of the same samples differ by exactly (1 - alpha) x horizon per pixel.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>

#include "core/error.h"
#include "render/render.h"
#include "render/render_test_util.h"

namespace wc {
namespace {

const Vec3f kHorizon{0.7f, 0.8f, 0.9f};

Json view(bool transparent) {
  return {
      {"camera", {{"position", {0, 0, 4}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fov", 30}}},
      {"environment",
       {{"ground", false},
        {"sky_horizon", {kHorizon.x, kHorizon.y, kHorizon.z}},
        {"sky_zenith", {0.2, 0.4, 0.8}}}},
      {"render",
       {{"resolution", {32, 32}},
        {"spp", 8},
        {"max_depth", 4},
        {"transparent_background", transparent}}}};
}

Film render_view(const test_support::TempDir& tmp, bool transparent) {
  const Scene scene = test::make_test_scene(tmp, test::PatchSpec{}, view(transparent), 1.0);
  Film f;
  FrameRenderer(scene, read_render_settings(scene)).render(1, f);
  return f;
}

TEST(TransparentBackground, AlphaIsCoverageAndTheBeautyIsPremultiplied) {
  test_support::TempDir a("tb"), b("tb");
  const Film opaque = render_view(a, false), clear = render_view(b, true);
  EXPECT_FALSE(opaque.transparent);
  EXPECT_TRUE(clear.transparent);
  int empty = 0, full = 0, edge = 0;
  for (std::size_t k = 0; k < clear.alpha.size(); ++k) {
    EXPECT_EQ(opaque.alpha[k], 1.f);
    const float al = clear.alpha[k];
    ASSERT_GE(al, 0.f);
    ASSERT_LE(al, 1.f);
    if (al == 0.f) {
      ++empty;
      EXPECT_EQ(clear.beauty[k].x, 0.f);
      EXPECT_EQ(clear.beauty[k].y, 0.f);
      EXPECT_EQ(clear.beauty[k].z, 0.f);
      EXPECT_NEAR(opaque.beauty[k].y, kHorizon.y, 1e-5f);  // the opaque film shows the sky
    } else if (al == 1.f) {
      ++full;
      EXPECT_EQ(clear.beauty[k].x, opaque.beauty[k].x);  // the same samples, all covered
      EXPECT_EQ(clear.beauty[k].z, opaque.beauty[k].z);
    } else {
      ++edge;
    }
    // Premultiplied: what the transparent film left out is the sky seen by the escaped
    // fraction of the samples.
    const Rgb missing = opaque.beauty[k] - clear.beauty[k];
    EXPECT_NEAR(missing.x, (1.f - al) * kHorizon.x, 1e-5f) << k;
    EXPECT_NEAR(missing.y, (1.f - al) * kHorizon.y, 1e-5f) << k;
    EXPECT_NEAR(missing.z, (1.f - al) * kHorizon.z, 1e-5f) << k;
  }
  // The water spans 1 / 2.14 of the view's width: about 15 of 32 pixels each way.
  EXPECT_GT(full, 150);
  EXPECT_GT(empty, 500);
  EXPECT_GT(edge, 20);
}

TEST(TransparentBackground, EightBitFilesCarryStraightAlpha) {
  test_support::TempDir tmp("tb");
  const Film f = render_view(tmp, true);
  const auto png = tmp.path / "a.png", jpg = tmp.path / "a.jpg";
  write_film(f, png, {});
  write_film(f, jpg, {});
  OIIO::ImageSpec config;  // read the file's values as stored (OIIO premultiplies by default)
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(png.string(), &config);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec spec = in->spec();
  ASSERT_EQ(spec.nchannels, 4);
  EXPECT_EQ(spec.alpha_channel, 3);
  std::vector<std::uint8_t> px(std::size_t(spec.width) * spec.height * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
  in->close();
  for (std::size_t k = 0; k < f.alpha.size(); ++k) {
    EXPECT_EQ(px[4 * k + 3], std::lround(f.alpha[k] * 255.f)) << k;
    if (f.alpha[k] > 0.5f) {  // straight colour: the premultiplied value over alpha
      const float g = f.beauty[k].y / f.alpha[k];
      const float want = 255.f * srgb_encode(view_transform(g, ViewTransform::Standard));
      EXPECT_NEAR(float(px[4 * k + 1]), want, 1.5f) << k;  // the dither: +-1 code, rounded
    }
  }
  auto j = OIIO::ImageInput::open(jpg.string());
  ASSERT_TRUE(j);
  EXPECT_EQ(j->spec().nchannels, 3);  // no alpha in JPEG: the premultiplied image over black
  j->close();
}

TEST(TransparentBackground, SceneKey) {
  EXPECT_FALSE(read_render_settings(Json::object(), "s.json").transparent_background);
  EXPECT_TRUE(read_render_settings(Json{{"transparent_background", true}}, "s.json")
                  .transparent_background);
  try {
    read_render_settings(Json{{"transparent_background", 1}}, "s.json");
    FAIL() << "a number was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: render.transparent_background"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace wc
