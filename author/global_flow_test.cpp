// Global flow (Section 4.4): the vector is added to every velocity, nothing else changes.
#include "author/global_flow.h"

#include <gtest/gtest.h>

#include <limits>

#include "author/test_water.h"

namespace wc {
namespace {

TEST(GlobalFlow, AddsTheVectorToEveryVelocity) {
  auto src = test::pot_patch(70, 90, 40, 30, 1, 10);
  auto g = make_global_flow(src, 0.75, -0.25);
  for (int t : {1, 10}) {
    const PatchFrame a = src->frame(t), b = g->frame(t);
    for (int y = 0; y < 30; ++y)
      for (int x = 0; x < 40; ++x) {
        ASSERT_EQ(b.u(x, y), a.u(x, y) + 0.75f);
        ASSERT_EQ(b.v(x, y), a.v(x, y) - 0.25f);
        ASSERT_EQ(b.height(x, y), a.height(x, y));
        ASSERT_EQ(b.sfs(x, y), a.sfs(x, y));
        ASSERT_EQ(b.foam(x, y), a.foam(x, y));
      }
  }
  // The temporal mean of u moves by the vector, its spread does not.
  EXPECT_NEAR(g->stats().mean.u(5, 5), src->stats().mean.u(5, 5) + 0.75, 1e-5);
  EXPECT_NEAR(g->stats().stddev.v(5, 5), src->stats().stddev.v(5, 5), 1e-5);
}

TEST(GlobalFlow, RejectsNonFiniteVectors) {
  auto src = test::synthetic_patch(4, 4, 1, 25, [](int, int, int, int) { return 0; });
  EXPECT_EQ(
      test::error_of([&] { make_global_flow(src, std::numeric_limits<double>::quiet_NaN(), 0); }),
      "global flow nan,0 must be finite");
}

}  // namespace
}  // namespace wc
