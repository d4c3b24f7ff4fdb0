// common/math.hpp: the one pi and the one angle wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/math.hpp"

namespace {

using common::kPi;
using common::wrap_angle_rad;

TEST(CommonMath, PiIsTheDoubleNearestPi) { EXPECT_EQ(kPi, 3.14159265358979323846); }

TEST(CommonMath, WrapIsIntoMinusPiToPi) {
  EXPECT_EQ(wrap_angle_rad(-kPi), kPi);  // the open end moves to the closed one
  EXPECT_EQ(wrap_angle_rad(kPi), kPi);
  EXPECT_NEAR(wrap_angle_rad(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(-3.0 * kPi / 2.0), kPi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(7.0 * kPi), kPi, 1e-14);
  EXPECT_NEAR(wrap_angle_rad(1000.25 * 2.0 * kPi), 0.25 * 2.0 * kPi, 1e-12);
  for (double a = -50.0; a <= 50.0; a += 0.37) {
    const double w = wrap_angle_rad(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-13) << a;
  }
}

TEST(CommonMath, WrapLeavesAnAngleInsideUnchanged) {
  // Exact, not a + pi - pi: a controller's error signal is not perturbed by the wrap.
  for (const double a : {0.0, 0.25, -0.25, 1e-300, -3.0, 3.0, kPi - 1e-12, -kPi + 1e-12})
    EXPECT_EQ(wrap_angle_rad(a), a) << a;
}

TEST(CommonMath, WrapInDegrees) {
  EXPECT_EQ(common::wrap_angle_deg(-180.0), 180.0);
  EXPECT_EQ(common::wrap_angle_deg(180.0), 180.0);
  EXPECT_EQ(common::wrap_angle_deg(359.5), -0.5);
  EXPECT_EQ(common::wrap_angle_deg(-359.5), 0.5);
  EXPECT_EQ(common::wrap_angle_deg(-179.25), -179.25);
  EXPECT_EQ(common::wrap_angle_deg(0.1 - 360.0), 0.1 - 360.0 + 360.0);
}

TEST(CommonMath, WrapOfNanIsNan) { EXPECT_TRUE(std::isnan(wrap_angle_rad(std::nan("")))); }

}  // namespace
