#include "core/field.h"
#include "core/field_buffer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

namespace wc {
namespace {

Field ramp() {
  // f(x, y) = x + 10 y on a 3x2 grid, with one odd value to make bilinear non-trivial.
  Field f(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) f(x, y) = float(x + 10 * y);
  f(2, 1) = 40.0f;
  return f;
}

TEST(Field, StorageIsRowMajorAndAligned) {
  Field f(5, 4, 1.5f);
  EXPECT_EQ(f.size(), 20u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(f.data()) % 64, 0u);
  f(3, 2) = 7.0f;
  EXPECT_EQ(f.data()[2 * 5 + 3], 7.0f);
  EXPECT_EQ(f.row(2)[3], 7.0f);
}

TEST(Field, BilinearMatchesHandComputedValues) {
  const Field f = ramp();
  // At pixel centres: exact values.
  EXPECT_FLOAT_EQ(f.sample(1, 0), 1.0f);
  EXPECT_FLOAT_EQ(f.sample(2, 1), 40.0f);
  // Between (0,0)=0, (1,0)=1, (0,1)=10, (1,1)=11 at (0.25, 0.5): 0.25 + 5 = 5.25.
  EXPECT_FLOAT_EQ(f.sample(0.25f, 0.5f), 5.25f);
  // Between (1,0)=1, (2,0)=2, (1,1)=11, (2,1)=40 at (1.5, 0.5):
  // top 1.5, bottom 25.5, mean 13.5.
  EXPECT_FLOAT_EQ(f.sample(1.5f, 0.5f), 13.5f);
  // At (1.75, 0.25): top 1.75, bottom 11*0.25 + 40*0.75 = 32.75; 0.75*1.75 + 0.25*32.75 = 9.5.
  EXPECT_FLOAT_EQ(f.sample(1.75f, 0.25f), 9.5f);
}

TEST(Field, SamplingClampsToTheEdge) {
  const Field f = ramp();
  EXPECT_FLOAT_EQ(f.sample(-3.0f, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(f.sample(9.0f, 9.0f), 40.0f);
  EXPECT_FLOAT_EQ(f.sample(0.5f, -1.0f), 0.5f);
  EXPECT_FLOAT_EQ(f.clamped(-1, 5), 10.0f);
}

TEST(Field, FindsNonFiniteValues) {
  Field f(4, 4);
  EXPECT_EQ(first_non_finite(f), -1);
  f(2, 3) = NAN;
  EXPECT_EQ(first_non_finite(f), 3 * 4 + 2);
  f(1, 0) = INFINITY;
  EXPECT_EQ(first_non_finite(f), 1);
}

TEST(Field, EnsureSizeKeepsStorageOfTheRightSizeOnly) {
  Field f(6, 4, 2.0f);
  const float* before = f.data();
  ensure_size(f, 6, 4);
  EXPECT_EQ(f.data(), before);  // kept, values too
  EXPECT_EQ(f(5, 3), 2.0f);
  ensure_size(f, 4, 6);  // same pixel count, other shape: a new field
  EXPECT_EQ(f.width(), 4);
  EXPECT_EQ(f.height(), 6);
  ensure_size(f, 3, 2);
  EXPECT_EQ(f.width(), 3);
  EXPECT_EQ(f.height(), 2);
  EXPECT_EQ(f.size(), 6u);
}

TEST(Field, SizeTextIsWidthByHeight) {
  EXPECT_EQ(size_text(640, 480), "640x480");
  EXPECT_EQ(size_text(Field(3, 7)), "3x7");
}

}  // namespace
}  // namespace wc
