// render/film.cpp: EXR channel names (Nuke's layer convention) and types, PNG tone mapping,
// the sRGB curve, the filmic curve, the dither, the filter sampler, the settings hash metadata.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/film.h"
#include "tests/support/temp_dir.h"

namespace wc {
namespace {

Film test_film(int w, int h) {
  Film f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t k = f.index(x, y);
      f.beauty[k] = {0.1f * x, 0.2f, 0.05f * y};
      f.z[k] = 3.f + x;
      f.normal[k] = {0, 0, 1};
      f.albedo[k] = {0.5f, 0.25f, 0.125f};
      f.foam[k] = 0.5f;
      f.motion[k] = {1.5f, -2.f};
    }
  f.metadata["watercast:settings"] = "0123456789abcdef";
  return f;
}

TEST(Film, ExrChannelsAndValues) {
  test_support::TempDir tmp("film");
  const auto path = tmp.path / "a.exr";
  write_film(test_film(5, 3), path, {});
  auto in = OIIO::ImageInput::open(path.string());
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& s = in->spec();
  const std::vector<std::string> want = {"R",        "G",    "B",        "A",        "Z",
                                         "N.X",      "N.Y",  "N.Z",      "albedo.R", "albedo.G",
                                         "albedo.B", "foam", "motion.X", "motion.Y"};
  std::vector<std::string> got(s.channelnames.begin(), s.channelnames.end());
  std::sort(got.begin(), got.end());
  std::vector<std::string> sorted = want;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(got, sorted);
  EXPECT_EQ(s.format, OIIO::TypeDesc::FLOAT);
  std::vector<float> px(std::size_t(s.width) * s.height * s.nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, s.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  auto ch = [&](const std::string& n) {
    for (int c = 0; c < s.nchannels; ++c)
      if (s.channelnames[std::size_t(c)] == n) return c;
    return -1;
  };
  const std::size_t p = (std::size_t(1) * 5 + 4) * std::size_t(s.nchannels);  // x 4, y 1
  EXPECT_FLOAT_EQ(px[p + std::size_t(ch("R"))], 0.4f);
  EXPECT_FLOAT_EQ(px[p + std::size_t(ch("B"))], 0.05f);
  EXPECT_FLOAT_EQ(px[p + std::size_t(ch("Z"))], 7.f);
  EXPECT_FLOAT_EQ(px[p + std::size_t(ch("motion.Y"))], -2.f);
  EXPECT_FLOAT_EQ(px[p + std::size_t(ch("albedo.G"))], 0.25f);
  in->close();
  EXPECT_EQ(read_settings_hash(path), "0123456789abcdef");
}

TEST(Film, ExrHalf) {
  test_support::TempDir tmp("film");
  OutputOptions o;
  o.exr_half = true;
  write_film(test_film(4, 2), tmp.path / "h.exr", o);
  auto in = OIIO::ImageInput::open((tmp.path / "h.exr").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
}

// The EXR of test_film as OpenImageIO writes it (what write_film did before it went through
// OpenEXR directly, film_exr.cpp): the same channels, ZIP, DateTime empty, the metadata.
void write_with_openimageio(const Film& f, const std::filesystem::path& path, bool half) {
  const std::vector<std::string> names = {"R",        "G",    "B",        "A",        "Z",
                                          "N.X",      "N.Y",  "N.Z",      "albedo.R", "albedo.G",
                                          "albedo.B", "foam", "motion.X", "motion.Y"};
  const int C = 14;
  std::vector<float> px;
  for (std::size_t i = 0; i < f.beauty.size(); ++i)
    for (float v : {f.beauty[i].x, f.beauty[i].y, f.beauty[i].z, f.alpha[i], f.z[i], f.normal[i].x,
                    f.normal[i].y, f.normal[i].z, f.albedo[i].x, f.albedo[i].y, f.albedo[i].z,
                    f.foam[i], f.motion[i].x, f.motion[i].y})
      px.push_back(v);
  OIIO::ImageSpec spec(f.width(), f.height(), C,
                       half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.alpha_channel = 3;
  spec.z_channel = 4;
  spec.attribute("compression", "zip");
  spec.attribute("DateTime", "");
  for (const auto& [k, v] : f.metadata) spec.attribute(k, v);
  spec.attribute("ImageDescription", "watercast settings " + f.metadata.at("watercast:settings"));
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out && out->open(path.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
  ASSERT_TRUE(out->close());
}

std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Film, ExrIsTheFileOpenImageIOWrites) {
  test_support::TempDir tmp("film");
  Film f = test_film(37, 21);  // more than one 16-line ZIP block, odd values
  for (std::size_t k = 0; k < f.beauty.size(); ++k) {
    f.beauty[k].y = std::sin(0.37f * float(k)) * 3.1f;
    f.alpha[k] = float(k % 7) / 7.f;
    f.foam[k] = 1.f / (1.f + float(k));
  }
  f.metadata["watercast:frame"] = "7";
  f.metadata["Software"] = "watercast render";
  for (bool half : {false, true}) {
    OutputOptions o;
    o.exr_half = half;
    write_film(f, tmp.path / "ours.exr", o);
    write_with_openimageio(f, tmp.path / "oiio.exr", half);
    const std::string a = bytes_of(tmp.path / "ours.exr"), b = bytes_of(tmp.path / "oiio.exr");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << (half ? "half" : "float") << ": " << a.size() << " vs " << b.size()
                        << " bytes";
  }
}

TEST(Film, ExrSettingsHashNeedsTheWholeFile) {
  test_support::TempDir tmp("film");
  const auto path = tmp.path / "a.exr";
  write_film(test_film(40, 40), path, {});
  EXPECT_EQ(read_settings_hash(path), "0123456789abcdef");
  const std::string all = bytes_of(path);
  for (std::size_t keep : {all.size() - 1, all.size() / 2, std::size_t(100)}) {
    const auto cut = tmp.path / "cut.exr";
    std::ofstream(cut, std::ios::binary).write(all.data(), std::streamsize(keep));
    EXPECT_EQ(read_settings_hash(cut), "") << keep << " of " << all.size() << " bytes";
  }
  // A file whose only trace of the hash is ImageDescription (OpenEXR's `comments`).
  Film f = test_film(3, 2);
  f.metadata.erase("watercast:settings");
  f.metadata["ImageDescription"] = "watercast settings feedfacecafebeef";
  write_film(f, tmp.path / "d.exr", {});
  EXPECT_EQ(read_settings_hash(tmp.path / "d.exr"), "feedfacecafebeef");
  EXPECT_EQ(read_settings_hash(tmp.path / "missing.exr"), "");
}

TEST(Film, PngToneMappedAndTagged) {
  test_support::TempDir tmp("film");
  Film f(64, 64);
  for (Rgb& b : f.beauty) b = {0.2140f, 0.2140f, 4.f};  // sRGB(0.214) = 0.5; 4 clips to 1
  f.metadata["watercast:settings"] = "feedc0de";
  write_film(f, tmp.path / "a.png", {});
  auto in = OIIO::ImageInput::open((tmp.path / "a.png").string());
  ASSERT_TRUE(in);
  std::vector<unsigned char> px(64 * 64 * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  double mean_r = 0;
  for (int i = 0; i < 64 * 64; ++i) {
    mean_r += px[std::size_t(i) * 3];
    EXPECT_EQ(px[std::size_t(i) * 3 + 2], 255);
  }
  mean_r /= 64 * 64;
  EXPECT_NEAR(mean_r, 0.5 * 255, 0.3);  // the dither keeps the mean
  EXPECT_EQ(read_settings_hash(tmp.path / "a.png"), "feedc0de");
  // One stop of exposure doubles the linear value.
  OutputOptions o;
  o.exposure = 1;
  write_film(f, tmp.path / "b.png", o);
  auto in2 = OIIO::ImageInput::open((tmp.path / "b.png").string());
  ASSERT_TRUE(in2->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  EXPECT_NEAR(px[0], srgb_encode(0.428f) * 255, 1.01);
}

TEST(Film, Curves) {
  EXPECT_NEAR(srgb_encode(0.214041f), 0.5f, 1e-4);
  EXPECT_NEAR(srgb_encode(0.002f), 0.02584f, 1e-5);
  EXPECT_FLOAT_EQ(view_transform(3.f, ViewTransform::Standard), 1.f);
  EXPECT_FLOAT_EQ(view_transform(0.3f, ViewTransform::Standard), 0.3f);
  EXPECT_FLOAT_EQ(view_transform(-1.f, ViewTransform::Filmic), 0.f);
  float last = 0;
  for (float x = 0.01f; x < 12; x *= 1.3f) {  // increasing, below 1, towards 1
    const float y = view_transform(x, ViewTransform::Filmic);
    EXPECT_GT(y, last) << x;
    EXPECT_LE(y, 1.f);
    last = y;
  }
  EXPECT_GT(last, 0.97f);
  // Narkowicz's fit at 0.6 x = 1: 2.54 / 3.16.
  EXPECT_NEAR(view_transform(1.f / 0.6f, ViewTransform::Filmic), 2.54f / 3.16f, 1e-5);
}

TEST(Film, DitherIsDeterministicAndUnbiased) {
  EXPECT_EQ(dither_8bit(0.3f, 5, 7, 1, 42), dither_8bit(0.3f, 5, 7, 1, 42));
  double sum = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 200; ++x) sum += dither_8bit(0.1234f, x, y, 0, 3);
  EXPECT_NEAR(sum / 40000, 0.1234 * 255, 0.05);
  EXPECT_EQ(dither_8bit(0.f, 1, 1, 0, 0), 0);
  EXPECT_EQ(dither_8bit(1.f, 1, 1, 0, 0), 255);
}

TEST(Film, FilterSamplerFollowsTheProfile) {
  for (PixelFilter pf : {PixelFilter::BlackmanHarris, PixelFilter::Gaussian, PixelFilter::Box}) {
    const FilterSampler f(pf, 1.5f);
    // The profile's variance by quadrature, against the samples'.
    double w = 0, v = 0;
    for (int i = 0; i < 10000; ++i) {
      const double x = -f.radius() + (i + 0.5) * 2 * f.radius() / 10000;
      w += f.eval(float(x));
      v += f.eval(float(x)) * x * x;
    }
    v /= w;
    double m = 0, m2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const double x = f.sample((i + 0.5f) / n);
      EXPECT_LE(std::fabs(x), f.radius() + 1e-6);
      m += x, m2 += x * x;
    }
    EXPECT_NEAR(m / n, 0, 1e-3);
    EXPECT_NEAR(m2 / n, v, 0.01 * v) << filter_name(pf);
  }
}

}  // namespace
}  // namespace wc
