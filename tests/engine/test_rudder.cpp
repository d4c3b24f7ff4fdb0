// Rudder actuator: exact rate-limited stepping, hard-over clamp, ideal mode.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/rudder.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// From midships to hard over (35 deg) at 2.3 deg/s takes 35/2.3 = 15.217 s: the first step at which the
// rudder stands at 35 deg is within one step of that, and it never passes 35 deg.
TEST(Rudder, RampReachesHardOverInAngleOverRate) {
  engine::RudderActuator rudder;  // defaults: 35 deg, 2.3 deg/s
  const double dt_s = 0.01;
  int reached_step = -1;
  for (int k = 1; k <= 3000; ++k) {
    const double a = rudder.step(90.0 * kDeg, dt_s);
    ASSERT_LE(a, 35.0 * kDeg + 1e-15) << "step " << k;
    if (reached_step < 0 && a >= 35.0 * kDeg - 1e-12) reached_step = k;
    // Before reaching it the angle is exactly rate * time.
    if (reached_step < 0) {
      ASSERT_NEAR(a, 2.3 * kDeg * dt_s * k, 1e-12);
    }
  }
  const double expected_s = 35.0 / 2.3;
  ASSERT_GT(reached_step, 0);
  EXPECT_NEAR(reached_step * dt_s, expected_s, dt_s);
  EXPECT_NEAR(rudder.angle_rad(), 35.0 * kDeg, 1e-15);
}

// A command inside the limits is reached exactly, with no overshoot, from either side.
TEST(Rudder, StopsExactlyOnTargetBothWays) {
  engine::RudderActuator rudder;
  for (int k = 0; k < 1000; ++k) rudder.step(10.0 * kDeg, 0.1);
  EXPECT_DOUBLE_EQ(rudder.angle_rad(), 10.0 * kDeg);
  for (int k = 0; k < 1000; ++k) {
    const double a = rudder.step(-20.0 * kDeg, 0.1);
    ASSERT_GE(a, -20.0 * kDeg);
  }
  EXPECT_DOUBLE_EQ(rudder.angle_rad(), -20.0 * kDeg);
  // A step from -20 towards +35 over 1 s moves exactly 2.3 deg.
  rudder.step(35.0 * kDeg, 1.0);
  EXPECT_NEAR(rudder.angle_rad(), -17.7 * kDeg, 1e-14);
  EXPECT_NEAR(rudder.rate_rad_s(), 2.3 * kDeg, 1e-14);
}

TEST(Rudder, IdealIsInstantButClamped) {
  engine::RudderConfig config;
  config.ideal = true;
  engine::RudderActuator rudder(config);
  EXPECT_DOUBLE_EQ(rudder.step(15.0 * kDeg, 0.001), 15.0 * kDeg);
  EXPECT_DOUBLE_EQ(rudder.step(-35.0 * kDeg, 0.001), -35.0 * kDeg);
  EXPECT_DOUBLE_EQ(rudder.step(50.0 * kDeg, 0.001), 35.0 * kDeg);
}

TEST(Rudder, RejectsBadSettings) {
  engine::RudderConfig config;
  config.max_rate_rad_s = 0.0;
  ASSERT_TRUE(engine::validate(config).has_value());
  EXPECT_NE(engine::validate(config)->find("rudder.max_rate_rad_s"), std::string::npos);
  EXPECT_THROW(engine::RudderActuator{config}, std::invalid_argument);
  config.ideal = true;  // an ideal rudder needs no rate
  EXPECT_FALSE(engine::validate(config).has_value());
  config.max_angle_rad = -1.0;
  EXPECT_NE(engine::validate(config)->find("rudder.max_angle_rad"), std::string::npos);
}

}  // namespace
