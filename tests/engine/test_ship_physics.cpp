// The engine's ship physics against closed forms: Nomoto step response, free roll decay, heel in a steady
// turn, heave settling. Each runs the full Bullet engine (all degrees of freedom active unless stated).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine_test_support.hpp"
#include "hydro/kappa.hpp"

namespace {

using engine_test::kd_m;

// Nomoto mode, first order T r' + r = K delta (Motora 1958 eq. 17): steady turning rate K delta within 1 %,
// the 63.2 % rise time equal to T within 2 %. Ideal rudder step at t = 0, open water.
TEST(NomotoMode, StepResponseGivesKDeltaAndT) {
  const double K_per_s = 0.015, T_s = 150.0, delta_rad = hydro::deg_to_rad(5.0);
  engine::ScenarioConfig config = engine_test::open_water_scenario();
  config.ship.hydro.kind = engine::HydroModelKind::kNomoto;
  config.ship.hydro.nomoto_source = engine::NomotoSource::kGivenKT;
  config.ship.hydro.nomoto_K_per_s = K_per_s;
  config.ship.hydro.nomoto_T_s = T_s;
  config.ship.hydro.surge = engine::SurgeModel::kHoldSpeed;
  config.control.mode = engine::ControlMode::fixed;
  config.control.fixed_rudder_rad = delta_rad;
  config.initial.offset_m = -4000;
  config.run.duration_s = 8 * T_s;
  config.recorder.output_interval_s = 0.05;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  ASSERT_EQ(result.summary.stop_reason, engine::StopReason::kDuration);

  const double steady = K_per_s * delta_rad;
  EXPECT_NEAR(result.samples.back().r_rad_s, steady, 0.01 * steady);
  // Rise time: first time r reaches (1 - 1/e) K delta.
  const double target = (1 - std::exp(-1.0)) * steady;
  double rise_s = -1;
  for (std::size_t i = 1; i < result.samples.size(); ++i) {
    const engine::Sample& a = result.samples[i - 1];
    const engine::Sample& b = result.samples[i];
    if (a.r_rad_s < target && b.r_rad_s >= target) {
      rise_s = a.time_s + (b.time_s - a.time_s) * (target - a.r_rad_s) / (b.r_rad_s - a.r_rad_s);
      break;
    }
  }
  std::printf("Nomoto: steady r %.6g rad/s (K delta %.6g), 63 %% rise %.3f s (T %.1f s)\n",
              result.samples.back().r_rad_s, steady, rise_s, T_s);
  EXPECT_NEAR(rise_s, T_s, 0.02 * T_s);
  // Sway from the pivot point: v = -l_p r in the steady turn (Motora eqs. 5-10).
  const double l_p = config.ship.hydro.pivot_point_forward_of_G_over_L * config.ship.L_m;
  EXPECT_NEAR(result.samples.back().v_m_s, -l_p * steady, 0.02 * l_p * steady);
}

// Free roll decay from 5 deg, underway on a straight course (sway and yaw stay zero by symmetry).
engine::RunResult roll_decay(double damping_ratio) {
  engine::ScenarioConfig config = engine_test::open_water_scenario();
  config.ship.roll.damping_ratio = damping_ratio;
  config.initial.roll_rad = hydro::deg_to_rad(5.0);
  config.run.duration_s = 120;
  config.recorder.output_interval_s = 0.05;
  engine::Simulation simulation(config);
  return simulation.run();
}

// Undamped: the period is 2 pi kappa / sqrt(g GM) (Nasu 1991 eq. 2-2) within 1 %. (With sin(phi) the period
// at 5 deg is 0.05 % longer than the small-angle value: well inside the bar.)
TEST(Roll, FreeDecayPeriodIsTwoPiKappaOverRootGGM) {
  const engine::RunResult result = roll_decay(0.0);
  const auto crossings =
      engine_test::upward_zero_crossings(result.samples, [](const engine::Sample& s) { return s.roll_rad; });
  ASSERT_GE(crossings.size(), 5u);
  const double measured_s =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  engine::ScenarioConfig config = engine_test::open_water_scenario();
  const double kappa_m =
      hydro::kappa_over_B_imo(config.ship.L_m, config.ship.B_m, config.ship.d_m) * config.ship.B_m;
  const double expected_s = 2 * hydro::kPi * kappa_m / std::sqrt(hydro::kGravity_m_s2 * config.ship.GM_m);
  RecordProperty("roll_period_s", std::to_string(measured_s));
  EXPECT_NEAR(measured_s, expected_s, 0.01 * expected_s);
  // Undamped: the amplitude is kept (semi-implicit Euler conserves energy to O(h^2)).
  const auto peaks =
      engine_test::peak_values(result.samples, [](const engine::Sample& s) { return s.roll_rad; });
  ASSERT_GE(peaks.size(), 5u);
  EXPECT_NEAR(peaks.back(), hydro::deg_to_rad(5.0), 0.01 * hydro::deg_to_rad(5.0));
}

// One value of g per run, the scene's (environment.gravity_m_s2): scenes/roll_decay.yaml's ship (kappa
// 17.5 m, GM 5 m, zeta 0.05) under g = 9.0 rolls with the damped period 2 pi kappa / sqrt(g GM) / sqrt(1 -
// zeta^2) = 16.41 s within 1 % (with the roll restoring at 9.81 it rolled at 15.72 s).
TEST(Roll, PeriodFollowsTheScenesGravity) {
  engine::ScenarioConfig config = engine_test::open_water_scenario();
  config.environment.gravity_m_s2 = 9.0;
  config.ship.GM_m = 5.0;
  config.ship.roll.gyradius_source = engine::RollGyradiusSource::kGiven;
  config.ship.roll.gyradius_m = 17.5;
  config.ship.roll.damping_ratio = 0.05;
  config.ship.vertical.squat = engine::SquatFormula::kNone;
  config.initial.roll_rad = hydro::deg_to_rad(5.0);
  config.run.duration_s = 120;
  config.recorder.output_interval_s = 0.05;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  const auto crossings =
      engine_test::upward_zero_crossings(result.samples, [](const engine::Sample& s) { return s.roll_rad; });
  ASSERT_GE(crossings.size(), 4u);
  const double measured_s =
      (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const double expected_s = 2 * hydro::kPi * 17.5 / std::sqrt(9.0 * 5.0) / std::sqrt(1 - 0.05 * 0.05);
  std::printf("roll period at g = 9.0: %.3f s (expected %.3f s)\n", measured_s, expected_s);
  EXPECT_NEAR(expected_s, 16.41, 0.005);
  EXPECT_NEAR(measured_s, expected_s, 0.01 * expected_s);
}

// Damped (zeta = 0.05): the logarithmic decrement ln(phi_n / phi_n+1) = 2 pi zeta / sqrt(1 - zeta^2) within 5
// %.
TEST(Roll, LogDecrementMatchesTheDampingRatio) {
  const double zeta = 0.05;
  const engine::RunResult result = roll_decay(zeta);
  const auto peaks =
      engine_test::peak_values(result.samples, [](const engine::Sample& s) { return s.roll_rad; });
  ASSERT_GE(peaks.size(), 4u);
  const double n = static_cast<double>(peaks.size() - 1);
  const double measured = std::log(peaks.front() / peaks.back()) / n;
  const double expected = 2 * hydro::kPi * zeta / std::sqrt(1 - zeta * zeta);
  RecordProperty("log_decrement", std::to_string(measured));
  EXPECT_NEAR(measured, expected, 0.05 * expected);
}

// Steady turn (Matsumura's derivatives, delta = 10 deg, open water): heel against the textbook
// tan(phi) = V^2 (KG - d/2) / (g R GM) within 15 %. The engine heels OUTWARD (phi < 0 in a starboard turn).
// Expected difference: the textbook puts the whole side force at half draft; the engine puts the rudder's
// part (about 15 % of it, opposite in sign) at the rudder's centre (0.4 d above the keel), which reduces the
// heeling lever by roughly (z_R - z_H) |Y_R| / (z_H Y) ~ 9 %; the drift angle adds another ~1 % (M u r vs M
// V^2/R).
TEST(Roll, SteadyTurnHeelMatchesTheTextbookFormula) {
  engine::ScenarioConfig config = engine_test::open_water_scenario();
  config.control.mode = engine::ControlMode::fixed;
  config.control.fixed_rudder_rad = hydro::deg_to_rad(10.0);
  config.ship.hydro.surge = engine::SurgeModel::kHoldSpeed;  // X = 0 would bleed speed in the turn (u' = r v)
  config.initial.offset_m = -3000;
  config.run.duration_s = 1500;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  ASSERT_EQ(result.summary.stop_reason, engine::StopReason::kDuration);
  const engine::Sample& s = result.samples.back();
  ASSERT_GT(s.r_rad_s, 0);
  const double V = std::hypot(s.u_m_s, s.v_m_s);
  const double R = V / s.r_rad_s;
  const engine::ShipConfig& ship = config.ship;
  const double tan_phi = V * V * (ship.KG_m - 0.5 * ship.d_m) / (hydro::kGravity_m_s2 * R * ship.GM_m);
  const double expected_rad = -std::atan(tan_phi);
  RecordProperty("heel_ratio", std::to_string(s.roll_rad / expected_rad));
  std::printf("steady turn: R %.1f m, heel %.4f deg, textbook %.4f deg (ratio %.3f)\n", R,
              hydro::rad_to_deg(s.roll_rad), hydro::rad_to_deg(expected_rad), s.roll_rad / expected_rad);
  EXPECT_LT(s.roll_rad, 0) << "outward heel";
  EXPECT_NEAR(s.roll_rad, expected_rad, 0.15 * std::abs(expected_rad));
  // And the turn itself is Nomoto's K delta of the derivative set within 2 % (the second-order model's steady
  // state: the same K).
  const double K = simulation.model().nomoto_K_per_s();
  EXPECT_NEAR(s.r_rad_s, K * config.control.fixed_rudder_rad, 0.02 * K * config.control.fixed_rudder_rad);
}

// Heave: released 0.5 m above its draft the hull settles at the draft within 1 cm; the first overshoot is the
// damped oscillator's 0.5 exp(-zeta pi / sqrt(1 - zeta^2)) within 5 %.
TEST(Heave, ReleasedHalfAMetreHighSettlesAtItsDraft) {
  engine::ScenarioConfig config = engine_test::open_water_scenario();
  config.ship.vertical.squat = engine::SquatFormula::kNone;
  config.initial.heave_offset_m = -0.5;
  config.run.duration_s = 150;
  config.recorder.output_interval_s = 0.05;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  const double static_z = config.ship.d_m - config.ship.KG_m;
  EXPECT_NEAR(result.samples.back().z_m, static_z, 0.01);
  // Keel depth = the draft.
  EXPECT_NEAR(result.samples.back().z_m + config.ship.KG_m, kd_m, 0.01);
  double max_overshoot_m = 0;
  for (const engine::Sample& s : result.samples)
    max_overshoot_m = std::max(max_overshoot_m, s.z_m - static_z);
  const double zeta = config.ship.vertical.heave_damping_ratio;
  const double expected = 0.5 * std::exp(-zeta * hydro::kPi / std::sqrt(1 - zeta * zeta));
  std::printf("heave: final keel depth %.5f m (draft %.1f), overshoot %.5f m (expected %.5f)\n",
              result.samples.back().z_m + config.ship.KG_m, kd_m, max_overshoot_m, expected);
  EXPECT_NEAR(max_overshoot_m, expected, 0.05 * expected);
}

}  // namespace
