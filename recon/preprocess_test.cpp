// Preprocessing: ROI parsing and checks, crop, the Gaussian low-pass against its analytic
// properties, and the 8-bit input frames.
#include "recon/preprocess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/error.h"
#include "recon/video_reader.h"
#include "tests/support/errors.h"

namespace wc {
namespace {

using test_support::error_of;

TEST(Preprocess, ParsesRoiAndRejectsMalformedText) {
  const Roi r = parse_roi("60,40,240,160");
  EXPECT_EQ(r.x, 60);
  EXPECT_EQ(r.y, 40);
  EXPECT_EQ(r.w, 240);
  EXPECT_EQ(r.h, 160);
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "a,b,c,d", "-1,0,10,10", "1.5,0,10,10",
                          "1,,3,4", "1,2,3,4,", " 1,2,3,4"}) {
    const std::string e = error_of<UsageError>([&] { parse_roi(bad); });
    EXPECT_NE(e.find("--roi"), std::string::npos) << "'" << bad << "' -> " << e;
  }
}

TEST(Preprocess, RoiMustLieInsideTheFrameAndBeLargeEnough) {
  check_roi(Roi{0, 0, 352, 288}, 352, 288);
  check_roi(Roi{344, 280, 8, 8}, 352, 288);
  for (const Roi& bad : {Roi{300, 0, 60, 10}, Roi{0, 280, 10, 10}, Roi{0, 0, 7, 100},
                         Roi{0, 0, 100, 4}, Roi{400, 400, 10, 10}}) {
    const std::string e = error_of<UsageError>([&] { check_roi(bad, 352, 288); });
    EXPECT_NE(e.find("--roi"), std::string::npos) << e;
    EXPECT_NE(e.find("352x288"), std::string::npos) << e;
  }
}

TEST(Preprocess, CropTakesTheRoiPixels) {
  Field f(10, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 10; ++x) f(x, y) = float(x + 100 * y);
  const Field c = crop(f, Roi{3, 2, 4, 3});
  ASSERT_EQ(c.width(), 4);
  ASSERT_EQ(c.height(), 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) EXPECT_EQ(c(x, y), float(x + 3 + 100 * (y + 2)));
}

TEST(Preprocess, LowpassKeepsConstantsAndSigmaZeroIsIdentity) {
  Field f(40, 30, 0.37f);
  const Field g = gaussian_lowpass(f, 2.0f);
  for (std::size_t i = 0; i < g.size(); ++i) EXPECT_NEAR(g.data()[i], 0.37f, 1e-6);
  Field n(9, 9);
  n(4, 4) = 1;
  const Field same = gaussian_lowpass(n, 0.0f);
  for (std::size_t i = 0; i < n.size(); ++i) EXPECT_EQ(same.data()[i], n.data()[i]);
}

// The separable sum written out per pixel, as the low-pass was first written: each output the
// sum from 0 of the kernel's taps in order, borders clamped; the horizontal pass then the
// vertical one. The kernel is rebuilt here the same way (sampled exp, normalised in double).
Field reference_lowpass(const Field& f, float sigma) {
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> k(std::size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) {
    const double w = std::exp(-double(i) * i / (2.0 * double(sigma) * sigma));
    k[std::size_t(i + radius)] = float(w);
    sum += w;
  }
  for (float& w : k) w = float(w / sum);
  const int w = f.width(), h = f.height();
  Field tmp(w, h), out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0;
      for (int i = -radius; i <= radius; ++i)
        s += k[std::size_t(i + radius)] * f(std::clamp(x + i, 0, w - 1), y);
      tmp(x, y) = s;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0;
      for (int i = -radius; i <= radius; ++i)
        s += k[std::size_t(i + radius)] * tmp(x, std::clamp(y + i, 0, h - 1));
      out(x, y) = s;
    }
  return out;
}

TEST(Preprocess, LowpassEqualsThePerPixelSumBitForBit) {
  // Widths narrower than the kernel, just wider, odd, and the pot's; noise with a sign.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> d(-1.0f, 1.0f);
  for (float sigma : {0.7f, 1.0f, 2.5f})
    for (int w : {1, 2, 5, 7, 8, 16, 17, 61, 352}) {
      Field f(w, 9);
      for (std::size_t i = 0; i < f.size(); ++i) f.data()[i] = d(rng);
      const Field g = gaussian_lowpass(f, sigma), r = reference_lowpass(f, sigma);
      ASSERT_TRUE(g.same_size(r));
      for (std::size_t i = 0; i < g.size(); ++i)
        ASSERT_EQ(std::bit_cast<std::uint32_t>(g.data()[i]),
                  std::bit_cast<std::uint32_t>(r.data()[i]))
            << "sigma " << sigma << ", width " << w << ", pixel " << i;
    }
}

TEST(Preprocess, LowpassImpulseResponseIsAUnitGaussianOfTheGivenSigma) {
  for (float sigma : {0.7f, 1.0f, 2.5f}) {
    Field f(41, 41);
    f(20, 20) = 1.0f;
    const Field g = gaussian_lowpass(f, sigma);
    double sum = 0, var_x = 0, var_y = 0, asym = 0;
    for (int y = 0; y < 41; ++y)
      for (int x = 0; x < 41; ++x) {
        sum += g(x, y);
        var_x += g(x, y) * (x - 20.0) * (x - 20.0);
        var_y += g(x, y) * (y - 20.0) * (y - 20.0);
        asym += std::abs(g(x, y) - g(40 - x, y)) + std::abs(g(x, y) - g(y, x));
      }
    EXPECT_NEAR(sum, 1.0, 1e-5);
    // A sampled, truncated (3 sigma) Gaussian: variance sigma^2 within a few percent.
    EXPECT_NEAR(var_x, sigma * sigma, 0.03 * sigma * sigma + 0.01) << sigma;
    EXPECT_NEAR(var_y, var_x, 1e-6);
    EXPECT_LT(asym, 1e-5);
    // Separable: the response is the outer product of its central row and column.
    EXPECT_NEAR(g(23, 18) * g(20, 20), g(23, 20) * g(20, 18), 1e-7);
  }
}

TEST(Preprocess, LowpassRemovesNoiseFromARealFrame) {
  VideoReader r(std::filesystem::path(WATERCAST_SHARED_DATA) / "video/boiling_pot_352x288.avi");
  Field frame;
  ASSERT_TRUE(r.read(frame));
  Field f = crop(frame, Roi{60, 60, 240, 150});
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  Field noisy = f;
  for (std::size_t i = 0; i < noisy.size(); ++i) noisy.data()[i] += noise(rng);
  const auto mad = [](const Field& a, const Field& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a.data()[i] - b.data()[i]);
    return s / double(a.size());
  };
  const Field clean = gaussian_lowpass(f, 1.0f);
  const Field denoised = gaussian_lowpass(noisy, 1.0f);
  // Low-passing takes the noisy frame much closer to the low-passed clean one.
  EXPECT_LT(mad(denoised, clean), 0.4 * mad(noisy, f));
  EXPECT_NEAR(mean(clean), mean(f), 1e-3);  // brightness is kept
}

TEST(Preprocess, GreyBytesRoundTripAndClamp) {
  Field f(4, 1);
  f(0, 0) = -0.2f;
  f(1, 0) = 0.5f;
  f(2, 0) = 100.0f / 255.0f;
  f(3, 0) = 1.7f;
  const auto b = to_grey_bytes(f);
  EXPECT_EQ(b, (std::vector<std::uint8_t>{0, 128, 100, 255}));
  const Field g = from_grey_bytes(b, 4, 1);
  EXPECT_FLOAT_EQ(g(2, 0), 100.0f / 255.0f);
  Field c = f;
  clamp_unit(c);
  EXPECT_EQ(c(0, 0), 0.0f);
  EXPECT_EQ(c(3, 0), 1.0f);
}

// The rounding without the library call against std::lround itself: at the floats around
// every half step (where the two could part), on a fine grid, and outside [0, 1] and NaN.
TEST(Preprocess, GreyBytesRoundLikeLround) {
  std::vector<float> xs = {-1.0f, -0.0f, 0.0f, 1.0f, 2.0f, std::nanf("")};
  for (int k = 0; k < 256; ++k) {
    float v = (float(k) + 0.5f) / 255.0f;
    for (int i = 0; i < 8; ++i) v = std::nextafter(v, 0.0f);
    for (int i = 0; i < 17; ++i, v = std::nextafter(v, 2.0f)) xs.push_back(v);
  }
  for (int i = 0; i <= 100000; ++i) xs.push_back(float(i) / 100000.0f);
  Field f(int(xs.size()), 1);
  for (std::size_t i = 0; i < xs.size(); ++i) f.data()[i] = xs[i];
  const auto b = to_grey_bytes(f);
  for (std::size_t i = 0; i < xs.size(); ++i)
    ASSERT_EQ(b[i], std::uint8_t(std::lround(std::clamp(xs[i], 0.0f, 1.0f) * 255.0f)))
        << "x = " << xs[i];
}

}  // namespace
}  // namespace wc
