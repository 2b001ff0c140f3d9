// The shared stencils: every caller's field form is the same floats, and the stencils are the
// finite differences they claim (exact where a difference is exact).
#include "recon/derivatives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "recon/horn_schunck.h"
#include "recon/mass_flow.h"
#include "tests/support/fields.h"

namespace wc {
namespace {

using test_support::make_field;

bool same_bits(const Field& a, const Field& b) {
  return a.same_size(b) && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

TEST(Derivatives, MassFlowAndHornSchunckShareOneCubeStencil) {
  const auto e = [](double t) {
    return [t](double x, double y) { return std::sin(0.37 * x + 0.11 * t) * std::cos(0.23 * y); };
  };
  const Field e0 = make_field(23, 17, e(0)), e1 = make_field(23, 17, e(1));
  const BrightnessDerivatives m = brightness_derivatives(e0, e1);
  const BrightnessTerm h = cube_derivatives(e0, e1);
  EXPECT_TRUE(same_bits(m.ex, h.a));
  EXPECT_TRUE(same_bits(m.ey, h.b));
  EXPECT_TRUE(same_bits(m.et, h.c));
  // The per-pixel form at an interior pixel and at the far corner (clamped cube).
  const std::pair<int, int> points[] = {{5, 9}, {22, 16}};
  for (const auto& xy : points) {
    const int x = xy.first, y = xy.second;
    const int yp = std::min(y + 1, 16), xp = std::min(x + 1, 22);
    const CubeDerivatives d =
        cube_derivatives_at(e0.row(y), e0.row(yp), e1.row(y), e1.row(yp), x, xp);
    EXPECT_EQ(d.ex, m.ex(x, y));
    EXPECT_EQ(d.ey, m.ey(x, y));
    EXPECT_EQ(d.et, m.et(x, y));
  }
  EXPECT_EQ(m.ex(22, 16), 0.0f);  // the clamped cube has no extent past the corner
  EXPECT_EQ(m.ey(22, 16), 0.0f);
}

TEST(Derivatives, CentralDifferencesAreExactOnAQuadraticAndOneSidedHalvesAtTheBorder) {
  // f = x² + 3xy - y²: (f(x+1) - f(x-1)) / 2 = 2x + 3y exactly (small integers: exact floats).
  const Field f = make_field(9, 7, [](double x, double y) { return x * x + 3 * x * y - y * y; });
  const Field dx = central_dx(f), dy = central_dy(f);
  for (int y = 1; y < 6; ++y)
    for (int x = 1; x < 8; ++x) {
      EXPECT_EQ(dx(x, y), float(2 * x + 3 * y)) << x << "," << y;
      EXPECT_EQ(dy(x, y), float(3 * x - 2 * y)) << x << "," << y;
    }
  // Past the border the neighbour copies the border pixel: (f(1) - f(0)) / 2.
  EXPECT_EQ(dx(0, 3), 0.5f * (f(1, 3) - f(0, 3)));
  EXPECT_EQ(dx(8, 3), 0.5f * (f(8, 3) - f(7, 3)));
  EXPECT_EQ(dy(4, 0), 0.5f * (f(4, 1) - f(4, 0)));
  EXPECT_EQ(dy(4, 6), 0.5f * (f(4, 6) - f(4, 5)));
}

}  // namespace
}  // namespace wc
