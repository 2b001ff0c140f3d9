// Foam maps (thesis Section 4.5): threshold, (E − T)/(1 − T) above it, 0 elsewhere, mask.
#include "recon/foam_extract.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "core/image_io.h"

namespace wc {
namespace {

TEST(FoamExtract, HandValues) {
  Field e(5, 1);
  const float v[5] = {0.0f, 0.5f, 0.6f, 0.75f, 1.0f};
  for (int x = 0; x < 5; ++x) e(x, 0) = v[x];
  const Field f = extract_foam(e, {0.5f});
  EXPECT_FLOAT_EQ(f(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(f(1, 0), 0.0f);  // not above the threshold
  EXPECT_NEAR(f(2, 0), 0.2f, 1e-6);
  EXPECT_NEAR(f(3, 0), 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(f(4, 0), 1.0f);
  const Field g = extract_foam(e, {0.2f});
  EXPECT_NEAR(g(1, 0), 0.375f, 1e-6);   // (0.5 − 0.2)/0.8
  EXPECT_NEAR(g(3, 0), 0.6875f, 1e-6);  // (0.75 − 0.2)/0.8
}

TEST(FoamExtract, MaskRestrictsToRegion) {
  Field e(4, 2, 0.9f), mask(4, 2, 0.0f);
  mask(1, 0) = 1.0f;
  mask(2, 1) = 0.7f;
  mask(3, 1) = 0.4f;  // below 0.5: outside
  const Field f = extract_foam(e, {0.5f}, mask);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      const bool inside = (x == 1 && y == 0) || (x == 2 && y == 1);
      EXPECT_NEAR(f(x, y), inside ? 0.8f : 0.0f, 1e-6) << x << "," << y;
    }
  EXPECT_THROW(extract_foam(e, {0.5f}, Field(3, 2)), Error);
}

TEST(FoamExtract, EveryPixelAsItsDefinitionBitForBit) {
  // 37x3 (vector lanes and a tail), luminance in [-0.2, 1.3] with NaN and infinities, masked
  // and not, thresholds inside (0, 1) and at 1: each pixel against the definition written as
  // a branch, (E − T)/(1 − T) capped at 1 where E > T and the mask > 0.5.
  Field e(37, 3), mask(37, 3);
  unsigned seed = 99;
  const auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return float(seed >> 8) / float(1u << 24);
  };
  for (std::size_t i = 0; i < e.size(); ++i) {
    e.data()[i] = -0.2f + 1.5f * next();
    mask.data()[i] = next();
  }
  e(3, 0) = std::nanf("");
  e(20, 1) = INFINITY;
  e(21, 1) = -INFINITY;
  for (float t : {0.3f, 0.7f, 1.0f})
    for (bool masked : {false, true}) {
      const Field f = extract_foam(e, {t}, masked ? mask : Field());
      const float inv = t < 1.0f ? 1.0f / (1.0f - t) : 0.0f;
      for (std::size_t i = 0; i < e.size(); ++i) {
        const float v = e.data()[i];
        float want = 0.0f;
        if (v > t && (!masked || mask.data()[i] > 0.5f))
          want = t < 1.0f ? std::min(1.0f, (v - t) * inv) : 1.0f;
        ASSERT_EQ(std::bit_cast<std::uint32_t>(f.data()[i]), std::bit_cast<std::uint32_t>(want))
            << "t " << t << (masked ? " masked" : "") << ", pixel " << i;
      }
    }
}

TEST(FoamExtract, ThresholdLimits) {
  Field e(2, 1, 1.0f);
  e(0, 0) = 0.0f;
  EXPECT_FLOAT_EQ(extract_foam(e, {1.0f})(1, 0), 0.0f);  // nothing above 1
  EXPECT_FLOAT_EQ(extract_foam(e, {0.0f})(1, 0), 1.0f);
  EXPECT_FLOAT_EQ(extract_foam(e, {0.0f})(0, 0), 0.0f);
  EXPECT_THROW(extract_foam(e, {-0.1f}), UsageError);
  EXPECT_THROW(extract_foam(e, {1.5f}), UsageError);
}

TEST(FoamExtract, RealImageFoamIsBrightPixelsOnly) {
  // An 8-bit image from the shared data: every foam pixel is one brighter than the
  // threshold, with the stated rescale; the rest are 0.
  const Field e = read_grey_image(std::string(WATERCAST_SHARED_DATA) + "/sfs/mozart/frontal.png");
  const Field f = extract_foam(e, {0.6f});
  int foam = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    const float b = e.data()[i], o = f.data()[i];
    if (b > 0.6f) {
      ++foam;
      ASSERT_NEAR(o, (b - 0.6f) / 0.4f, 1e-6);
    } else {
      ASSERT_EQ(o, 0.0f);
    }
  }
  EXPECT_GT(foam, 100);
}

}  // namespace
}  // namespace wc
