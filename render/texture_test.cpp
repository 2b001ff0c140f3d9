// Textures: sRGB decoding of 8-bit files, linear float files, the bilinear lookup with
// wrapping in s and clamping in t, and errors naming the file.
#include "render/texture.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

namespace fs = std::filesystem;

struct TempDir : test_support::TempDir {
  TempDir() : test_support::TempDir("wc_texture_test") {}
  const fs::path& p = path;
};

template <typename T>
void write_image(const fs::path& f, int w, int h, int nc, OIIO::TypeDesc type,
                 const std::vector<T>& px) {
  auto out = OIIO::ImageOutput::create(f.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(w, h, nc, type);
  ASSERT_TRUE(out->open(f.string(), spec));
  ASSERT_TRUE(out->write_image(type, px.data()));
  out->close();
}

TEST(Texture, DecodesEightBitSrgb) {
  TempDir d;
  const auto f = d.p / "tex.png";
  // 2x1 RGB: (0, 128, 255) and (64, 188, 10).
  write_image<unsigned char>(f, 2, 1, 3, OIIO::TypeDesc::UINT8, {0, 128, 255, 64, 188, 10});
  const Texture t(f);
  ASSERT_EQ(t.width(), 2);
  ASSERT_EQ(t.height(), 1);
  auto srgb = [](double c) {
    c /= 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  EXPECT_FLOAT_EQ(t.texel(0, 0).x, 0.f);
  EXPECT_NEAR(t.texel(0, 0).y, 0.2158605, 1e-5);  // the textbook value of sRGB 128
  EXPECT_NEAR(t.texel(0, 0).z, 1.0, 1e-6);
  EXPECT_NEAR(t.texel(1, 0).x, srgb(64), 1e-5);
  EXPECT_NEAR(t.texel(1, 0).y, srgb(188), 1e-5);
  EXPECT_NEAR(t.texel(1, 0).z, srgb(10), 1e-6);  // the linear toe of the curve
}

TEST(Texture, FloatFilesStayLinearAndGreyIsReplicated) {
  TempDir d;
  const auto f = d.p / "tex.exr";
  write_image<float>(f, 2, 1, 1, OIIO::TypeDesc::FLOAT, {0.5f, 7.25f});
  const Texture t(f);
  EXPECT_FLOAT_EQ(t.texel(0, 0).x, 0.5f);
  EXPECT_FLOAT_EQ(t.texel(0, 0).z, 0.5f);
  EXPECT_FLOAT_EQ(t.texel(1, 0).y, 7.25f);
}

TEST(Texture, BilinearWrapsInSAndClampsInT) {
  // 2x2: rows top to bottom (v = 1 is the top row, OBJ's convention).
  const Texture t(2, 2, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}});
  // Texel centres.
  EXPECT_FLOAT_EQ(t.lookup({0.25f, 0.75f}).x, 0.f);  // top-left
  EXPECT_FLOAT_EQ(t.lookup({0.75f, 0.75f}).x, 1.f);
  EXPECT_FLOAT_EQ(t.lookup({0.25f, 0.25f}).x, 2.f);  // bottom-left
  // Between all four: the mean; a quarter of the way: the bilinear weights.
  EXPECT_FLOAT_EQ(t.lookup({0.5f, 0.5f}).x, 1.5f);
  EXPECT_NEAR(t.lookup({0.375f, 0.75f}).x, 0.75f * 0.f + 0.25f * 1.f, 1e-6f);  // 1/4 across
  EXPECT_NEAR(t.lookup({0.25f, 0.625f}).x, 0.75f * 0.f + 0.25f * 2.f, 1e-6f);  // 1/4 down
  // s wraps: u = 0 is halfway between the last and the first column; u + 1 is u.
  EXPECT_FLOAT_EQ(t.lookup({0.f, 0.75f}).x, 0.5f);
  EXPECT_FLOAT_EQ(t.lookup({1.25f, 0.25f}).x, 2.f);
  EXPECT_FLOAT_EQ(t.lookup({-0.75f, 0.75f}).x, 0.f);
  // t clamps: above the top row and below the bottom one, the edge rows.
  EXPECT_FLOAT_EQ(t.lookup({0.25f, 1.f}).x, 0.f);
  EXPECT_FLOAT_EQ(t.lookup({0.25f, 5.f}).x, 0.f);
  EXPECT_FLOAT_EQ(t.lookup({0.75f, -3.f}).x, 3.f);
}

TEST(Texture, ErrorsNameTheFile) {
  TempDir d;
  auto message = [](const fs::path& f) {
    try {
      Texture t(f);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string missing = message(d.p / "nope.png");
  EXPECT_NE(missing.find("nope.png"), std::string::npos) << missing;
  const auto bad = d.p / "bad.png";
  std::FILE* f = std::fopen(bad.c_str(), "wb");
  std::fputs("\x89PNG garbage", f);
  std::fclose(f);
  const std::string corrupt = message(bad);
  EXPECT_NE(corrupt.find("bad.png"), std::string::npos) << corrupt;
  const auto nan = d.p / "nan.exr";
  write_image<float>(nan, 1, 1, 1, OIIO::TypeDesc::FLOAT, {std::nanf("")});
  const std::string non_finite = message(nan);
  EXPECT_NE(non_finite.find("nan.exr"), std::string::npos) << non_finite;
  EXPECT_NE(non_finite.find("non-finite"), std::string::npos) << non_finite;
}

}  // namespace
}  // namespace wc
