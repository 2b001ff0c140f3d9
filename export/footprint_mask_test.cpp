// footprint_mask (footprint_mask.h): the rasterised base covers its analytic area to within
// the pixel ring the dilation adds, in world coordinates (placement included), and nothing
// beyond one pixel of it.
#include <gtest/gtest.h>

#include <cmath>

#include "author/author_test_util.h"
#include "export/footprint_mask.h"

namespace wc {
namespace {

using test::TempDir;

struct Masks {
  TempDir dir{"footprint_mask"};
  Masks() { test::write_wave_patch(dir.path / "p", 30, 24, 2, 10); }
  FootprintMask of(const char* base, const char* placement) const {
    return footprint_mask(scene(base, placement), 0, 256);
  }
  Scene scene(const char* base, const char* placement) const {
    const Json j =
        Json::parse(std::string(R"({"sources": {"a": "p"}, "surface": {"source": "a", "base": )") +
                    base + placement + "}}");
    return parse_scene(j, dir.path / "s.json", dir.path);
  }
};

double covered_area(const FootprintMask& m) {
  std::size_t n = 0;
  for (unsigned char v : m.pixels) n += v != 0;
  return double(n) * (m.x1 - m.x0) / m.width * (m.y1 - m.y0) / m.height;
}

bool inside(const FootprintMask& m, double x, double y) {
  const int i = int((x - m.x0) / (m.x1 - m.x0) * m.width);
  const int j = int((m.y1 - y) / (m.y1 - m.y0) * m.height);
  return i >= 0 && j >= 0 && i < m.width && j < m.height &&
         m.pixels[std::size_t(j) * m.width + i] != 0;
}

TEST(FootprintMask, ARectangleAndADiscCoverTheirAreaWhereThePlacementPutsThem) {
  const Masks ms;
  {
    const FootprintMask m =
        ms.of(R"({"type": "rectangle", "size": [4, 2]})", R"(, "position": [10, -3, 0])");
    const double px = (m.x1 - m.x0) / m.width;
    // 4 x 2 plus the dilation's ring of one pixel (and up to one more from the centres' rule).
    EXPECT_GT(covered_area(m), 8.0);
    EXPECT_LT(covered_area(m), (4 + 4 * px) * (2 + 4 * px));
    EXPECT_TRUE(inside(m, 10, -3));
    EXPECT_TRUE(inside(m, 11.9, -2.1));
    EXPECT_FALSE(inside(m, 12 + 3 * px, -3));
    EXPECT_FALSE(inside(m, 10, -4 - 3 * px));
    EXPECT_NEAR(0.5 * (m.x0 + m.x1), 10, 1e-9);
  }
  {
    const FootprintMask m =
        ms.of(R"({"type": "disc", "radius": 1.5})", R"(, "position": [0, 0, -1])");
    const double px = (m.x1 - m.x0) / m.width, r = 1.5;
    // The polygonal disc (30 columns round) inside the circle, the dilation outside it.
    const double polygon = 0.5 * 30 * r * r * std::sin(2 * M_PI / 30);
    EXPECT_GT(covered_area(m), polygon);
    EXPECT_LT(covered_area(m), M_PI * (r + 2 * px) * (r + 2 * px));
    EXPECT_TRUE(inside(m, 0, 0));
    EXPECT_TRUE(inside(m, 0, 1.45));
    EXPECT_FALSE(inside(m, 1.2, 1.2));  // outside the circle (1.70 from the centre)
  }
}

// blender.json's bounds (footprint_bounds) are the image's (footprint_mask), for a placed,
// rotated base.
TEST(FootprintMask, BoundsWithoutPixelsAreTheMasks) {
  const Masks ms;
  const Scene sc = ms.scene(R"({"type": "rectangle", "size": [3, 1]})",
                            R"(, "position": [2, 1, 0], "rotation": [0, 0, 30])");
  const FootprintMask m = footprint_mask(sc, 0), b = footprint_bounds(sc, 0);
  EXPECT_TRUE(b.pixels.empty());
  EXPECT_EQ(b.width, m.width);
  EXPECT_EQ(b.height, m.height);
  EXPECT_EQ(b.x0, m.x0);
  EXPECT_EQ(b.y0, m.y0);
  EXPECT_EQ(b.x1, m.x1);
  EXPECT_EQ(b.y1, m.y1);
  EXPECT_GT(m.height, 0.6 * m.width);  // rotated 30 degrees: 2.37 by 3.10, not 1 by 3
}

}  // namespace
}  // namespace wc
