// Middlebury error measures on hand-computed cases.
#include "recon/flow_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace wc {
namespace {

FlowField constant(int w, int h, float u, float v) {
  return {Field(w, h, u), Field(w, h, v)};
}

double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

TEST(FlowMetrics, ExactFlowHasNoError) {
  const FlowField f = constant(4, 3, 1.5f, -2.0f);
  const FlowErrors e = flow_errors(f, f);
  EXPECT_EQ(e.known, 12);
  EXPECT_DOUBLE_EQ(e.aepe, 0.0);
  EXPECT_NEAR(e.aae_deg, 0.0, 1e-5);
}

TEST(FlowMetrics, HandComputedEndPointAndAngularErrors) {
  // Pixel 0: (3, 4) against (0, 0): EPE 5, angle acos(1 / sqrt(26)).
  // Pixel 1: (1, 0) against (0, 1): EPE sqrt 2, angle acos(1 / 2) = 60°.
  FlowField f = constant(2, 1, 0.0f, 0.0f), t = constant(2, 1, 0.0f, 0.0f);
  f.u(0, 0) = 3.0f, f.v(0, 0) = 4.0f;
  f.u(1, 0) = 1.0f, t.v(1, 0) = 1.0f;
  const FlowErrors e = flow_errors(f, t);
  EXPECT_EQ(e.known, 2);
  EXPECT_NEAR(e.aepe, (5.0 + std::sqrt(2.0)) / 2.0, 1e-12);
  EXPECT_NEAR(e.aae_deg, (degrees(std::acos(1.0 / std::sqrt(26.0))) + 60.0) / 2.0, 1e-9);
}

TEST(FlowMetrics, OppositeVectorsGiveTheLargestAngle) {
  // (u, v, 1) against (−u, −v, 1) with |w| = 1: cos = (1 − 1) / 2 = 0, so 90°.
  const FlowErrors e = flow_errors(constant(3, 3, 1.0f, 0.0f), constant(3, 3, -1.0f, 0.0f));
  EXPECT_NEAR(e.aae_deg, 90.0, 1e-9);
  EXPECT_NEAR(e.aepe, 2.0, 1e-12);
}

TEST(FlowMetrics, UnknownGroundTruthIsSkipped) {
  FlowField f = constant(3, 1, 0.0f, 0.0f), t = constant(3, 1, 0.0f, 0.0f);
  f.u(1, 0) = 100.0f;  // would dominate if counted
  t.u(1, 0) = 1.7e9f;  // |u| > 1e9: unknown
  t.v(2, 0) = -2e9f;   // |v| > 1e9: unknown
  f.u(0, 0) = 0.5f;
  const FlowErrors e = flow_errors(f, t);
  EXPECT_EQ(e.known, 1);
  EXPECT_NEAR(e.aepe, 0.5, 1e-12);
  EXPECT_FALSE(flow_known(1.7e9f, 0.0f));
  EXPECT_FALSE(flow_known(0.0f, std::nanf("")));
  EXPECT_TRUE(flow_known(1e9f, -1e9f));  // the bound itself is known
  // All unknown: no pixels, no error.
  const FlowErrors none = flow_errors(f, constant(3, 1, 1e10f, 0.0f));
  EXPECT_EQ(none.known, 0);
  EXPECT_EQ(none.aepe, 0.0);
}

TEST(FlowMetrics, SizesMustMatch) {
  EXPECT_THROW(flow_errors(constant(3, 2, 0, 0), constant(2, 3, 0, 0)), Error);
}

}  // namespace
}  // namespace wc
