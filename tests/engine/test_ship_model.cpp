// ShipModel (mass, inertia, the Nomoto sources) and the wiring of the bank effect's width and depth
// corrections.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/ship_model.hpp"
#include "engine_test_support.hpp"
#include "hydro/kappa.hpp"
#include "hydro/nomoto.hpp"
#include "hydro/wall_effect.hpp"

namespace {

constexpr double kRho = hydro::kSeaWaterDensity_kg_m3;

TEST(ShipModel, MassAndInertiaFromTheParticulars) {
  const engine::ShipConfig ship;
  const double U = hydro::knots_to_m_s(8.0);
  const engine::ShipModel model(ship, {}, U);
  const double mass = kRho * ship.Cb * ship.L_m * ship.B_m * ship.d_m;
  EXPECT_DOUBLE_EQ(model.mass_kg(), mass);
  const double kappa = hydro::kappa_over_B_imo(ship.L_m, ship.B_m, ship.d_m) * ship.B_m;
  EXPECT_NEAR(model.body_inertia_kg_m2().x(), mass * kappa * kappa, 1e-9 * mass * kappa * kappa);
  // Yaw inertia of the body = (I_z - N_rdot) of Matsumura's table: 0.0013 * 0.5 rho L^5.
  EXPECT_NEAR(model.body_inertia_kg_m2().z(), 0.0013 * 0.5 * kRho * std::pow(ship.L_m, 5), 1e3);
  // Heave stiffness rho g Cw L B.
  EXPECT_NEAR(model.heave_stiffness_N_m(), kRho * hydro::kGravity_m_s2 * ship.Cw * ship.L_m * ship.B_m, 1.0);
  // Rudder force per rad = Y_delta' 0.5 rho L^2 U^2 with Y_delta' = -0.0032 (project sign).
  EXPECT_NEAR(model.rudder_force_N_per_rad(), -0.0032 * 0.5 * kRho * ship.L_m * ship.L_m * U * U, 1e-6);
}

TEST(ShipModel, NomotoIndicesFromDerivativesAndFromMotora) {
  engine::ShipConfig ship;
  const double U = hydro::knots_to_m_s(8.0);
  ship.hydro.kind = engine::HydroModelKind::kNomoto;
  ship.hydro.nomoto_source = engine::NomotoSource::kFromDerivatives;
  const engine::ShipModel from_derivatives(ship, {}, U);
  // docs/physics.md#nomoto: K' = 1.110, T' = 2.037 for Matsumura's derivatives.
  EXPECT_NEAR(from_derivatives.nomoto_K_per_s() * ship.L_m / U, 1.110, 0.002);
  EXPECT_NEAR(from_derivatives.nomoto_T_s() * U / ship.L_m, 2.037, 0.002);

  ship.hydro.nomoto_source = engine::NomotoSource::kFromMotoraKn;
  ship.hydro.nomoto_T_s = 150;
  const engine::ShipModel from_motora(ship, {}, U);
  hydro::MotoraRudder rudder;
  rudder.rudder_area_m2 = ship.L_m * ship.d_m / 60.0;
  rudder.lever_m = 0.5 * ship.L_m;
  const double kn = hydro::kn_dimensional(
      hydro::motora_kn_prime(ship.L_m, ship.B_m, ship.d_m, ship.Cb, rudder), ship.L_m, U);
  // K / T = k_n (Motora eq. 10).
  EXPECT_NEAR(from_motora.nomoto_K_per_s() / from_motora.nomoto_T_s(), kn, 1e-12 * kn);
}

TEST(ShipModel, InvalidParticularsNameTheField) {
  engine::ShipConfig ship;
  ship.KG_m = 30;  // above the deck
  try {
    engine::ShipModel model(ship, {}, 4.0);
    FAIL();
  } catch (const engine::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("ship.KG_m"), std::string::npos);
  }
}

// The bank effect in a canal of b/B = 6, h/d = 3: the recorded wall force equals hydro::WallEffect's with the
// width factor a_6/a_4.8 and the depth factor alpha(3)/alpha(7.9) (to rounding), at the recorded offset.
TEST(WallEffect, WidthAndDepthCorrectionsAtTheLocalCanal) {
  engine::ScenarioConfig config = engine_test::matsumura_scenario(0.6);
  config.canal.width_m = 6.0 * engine_test::kB_m;
  config.canal.depth_m = 3.0 * engine_test::kd_m;
  config.run.duration_s = 60;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  hydro::WallEffectSettings settings;
  settings.length_m = engine_test::kL_m;
  settings.beam_m = engine_test::kB_m;
  settings.draft_m = engine_test::kd_m;
  settings.width_over_beam = 6.0;
  settings.depth_over_draft = 3.0;
  const hydro::WallEffect wall(settings);
  ASSERT_GT(result.samples.size(), 10u);
  for (const engine::Sample& sample : result.samples) {
    const hydro::WallForce expected = wall.evaluate(sample.offset_m, 0.0, config.initial.speed_m_s);
    EXPECT_NEAR(sample.wall.fy_N, expected.sway_force_N, 1e-9 * std::abs(expected.sway_force_N) + 1e-6);
    EXPECT_NEAR(sample.wall.mz_N_m, expected.yaw_moment_N_m, 1e-9 * std::abs(expected.yaw_moment_N_m) + 1e-3);
  }
  // Both corrections are far from 1 here (so the test would see a missing one).
  EXPECT_LT(wall.width_factor(), 0.5);
  EXPECT_GT(wall.depth_factor(), 2.0);
}

}  // namespace

namespace {

// A trapezoidal canal (banks 1:2, 300 m at the waterline): the wall effect uses the width at half draft,
// b = 300 - 2 * 2 * d/2 = 262 m, as the effective width of the section the hull sees.
TEST(WallEffect, TrapezoidUsesTheWidthAtHalfDraft) {
  engine::ScenarioConfig config = engine_test::matsumura_scenario(0.6);
  config.canal.width_m = 300;
  config.canal.bank_slope = 2.0;
  config.canal.depth_m = 40;
  config.run.duration_s = 30;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  hydro::WallEffectSettings settings;
  settings.length_m = engine_test::kL_m;
  settings.beam_m = engine_test::kB_m;
  settings.draft_m = engine_test::kd_m;
  settings.width_over_beam = (300 - 2 * 2.0 * 0.5 * engine_test::kd_m) / engine_test::kB_m;
  settings.depth_over_draft = 40 / engine_test::kd_m;
  const hydro::WallEffect wall(settings);
  const engine::Sample& sample = result.samples.back();
  const hydro::WallForce expected = wall.evaluate(sample.offset_m, 0.0, config.initial.speed_m_s);
  EXPECT_NEAR(sample.wall.fy_N, expected.sway_force_N, 1e-9 * std::abs(expected.sway_force_N));
}

}  // namespace
