// Events from Bullet's contact manifolds: grounding on the bed where the keel first reaches it, collisions
// with the bank on the correct side and end, and the limit-line event.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "assets/hull_generator.hpp"
#include "assets/mesh_checks.hpp"
#include "engine_test_support.hpp"
#include "hydro/squat.hpp"

namespace {

using engine_test::kd_m;
using engine_test::kL_m;

// A coarse Nasu hull of the ship's particulars (assets' generator), moved to the body frame at G.
assets::TriangleMesh tanker_mesh_B(const engine::ShipConfig& ship) {
  const hydro::NasuHullParticulars particulars = engine::hull_particulars(ship);
  const assets::GeneratedHull hull = assets::generate_hull(particulars, assets::coarse_hull_options());
  return assets::to_body_frame(hull.mesh_H, Eigen::Vector3d(0, 0, ship.d_m - ship.KG_m));
}

// Step response of a damped oscillator y'' + 2 zeta w y' + w^2 y = w^2 from rest: y(t).
double step_response(double omega_rad_s, double zeta, double t_s) {
  const double omega_d = omega_rad_s * std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * omega_rad_s * t_s) *
                 (std::cos(omega_d * t_s) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(omega_d * t_s));
}

// A canal shallower than draft + squat (h = d + 0.5 m; ICORELS at 8 kn: bow squat ~0.57 m, midship ~0.35 m
// (0.41 m at the heave overshoot), so only the bow part of the keel can reach the bed): the run records a
// grounding, hull-bed contact at the keel in the bow half, at the station where the keel first reaches the
// bed as predicted independently from the squat formula and the heave/pitch step responses (within 0.5 L).
TEST(Events, GroundingWhereTheKeelFirstReachesTheBed) {
  engine::ScenarioConfig config = engine_test::matsumura_scenario(0.0);
  const double depth_m = kd_m + 0.5;
  config.canal.depth_m = depth_m;
  config.run.stop.on_grounding = true;
  config.run.duration_s = 600;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  ASSERT_EQ(result.summary.stop_reason, engine::StopReason::kGrounding);
  ASSERT_TRUE(result.summary.first_event.has_value());
  const engine::Event& event = result.events[*result.summary.first_event];
  EXPECT_EQ(event.kind, engine::EventKind::kGrounding);
  EXPECT_EQ(event.surface, engine::ContactSurface::kBed);
  EXPECT_NEAR(event.point_z_m, config.ship.KG_m, 0.1) << "contact at the keel";
  EXPECT_TRUE(event.bow) << "Cb 0.8 > 0.7 squats by the bow";
  EXPECT_GE(event.normal_speed_m_s, 0);

  // Independent prediction: ICORELS sinkage and trim, linear heave and pitch step responses from rest.
  const engine::ShipModel& model = simulation.model();
  hydro::SquatInputs inputs;
  inputs.length_m = config.ship.L_m;
  inputs.beam_m = config.ship.B_m;
  inputs.draft_m = config.ship.d_m;
  inputs.block_coefficient = config.ship.Cb;
  inputs.water_depth_m = depth_m;
  inputs.speed_m_s = config.initial.speed_m_s;
  inputs.channel_area_m2 = config.canal.width_m * depth_m;
  const hydro::SquatResult squat = hydro::squat_icorels(inputs);
  const double trim_rad = squat.pitch_rad(config.ship.L_m);
  const double omega_heave = std::sqrt(model.heave_stiffness_N_m() / model.heave_mass_kg());
  const double omega_pitch = std::sqrt(model.pitch_stiffness_N_m() / model.pitch_inertia_kg_m2());
  const double margin_m = 0.02;  // the hull shape's collision margin
  double predicted_t_s = -1;
  for (double t = 0; t < 300; t += 0.01) {
    const double z =
        model.static_G_depth_m() +
        squat.midship_m * step_response(omega_heave, config.ship.vertical.heave_damping_ratio, t);
    const double theta = trim_rad * step_response(omega_pitch, config.ship.vertical.pitch_damping_ratio, t);
    const double bow_keel_z =
        z + config.ship.KG_m * std::cos(theta) - 0.5 * config.ship.L_m * std::sin(theta);
    if (bow_keel_z + margin_m >= depth_m) {
      predicted_t_s = t;
      break;
    }
  }
  ASSERT_GT(predicted_t_s, 0);
  const double predicted_station_m = config.initial.station_m + config.initial.speed_m_s * predicted_t_s;
  RecordProperty("grounding_station_error_m", std::to_string(event.station_m - predicted_station_m));
  EXPECT_NEAR(event.station_m, predicted_station_m, 0.5 * kL_m);
  // The running minimum of the under-keel clearance saw the contact.
  EXPECT_LT(result.summary.min_ukc_m, 0.05);
}

// Steered into a bank (fixed rudder 10 deg, Matsumura's canal): a collision with the bank on the side the
// ship turns to, bow first.
void expect_bank_collision(double rudder_rad, engine::ContactSurface expected_surface,
                           bool mesh_hull = false) {
  engine::ScenarioConfig config = engine_test::matsumura_scenario(0.0);
  if (mesh_hull) config.ship.collision_mesh_B = tanker_mesh_B(config.ship);
  config.control.mode = engine::ControlMode::fixed;
  config.control.fixed_rudder_rad = rudder_rad;
  config.run.stop.at_limit_line = false;
  config.run.stop.max_yaw_rate_rad_s = 0;
  config.run.stop.on_collision = true;
  config.run.duration_s = 1200;
  engine::Simulation simulation(config);
  const engine::RunResult& result = simulation.run();
  ASSERT_EQ(result.summary.stop_reason, engine::StopReason::kCollision);
  ASSERT_GE(result.events.size(), 1u);
  const engine::Event& event = result.events.back();
  EXPECT_EQ(event.kind, engine::EventKind::kCollision);
  EXPECT_EQ(event.surface, expected_surface);
  const bool starboard = expected_surface == engine::ContactSurface::kStarboardBank;
  EXPECT_EQ(event.starboard, starboard);
  EXPECT_TRUE(event.bow);
  EXPECT_GT(event.point_x_m, 0.3 * kL_m) << "near the bow";
  EXPECT_GT(event.normal_speed_m_s, 0);
  EXPECT_GT(event.impulse_N_s, 0);
}

TEST(Events, StarboardRudderHitsTheStarboardBankBowFirst) {
  expect_bank_collision(hydro::deg_to_rad(10.0), engine::ContactSurface::kStarboardBank);
}

TEST(Events, PortRudderHitsThePortBankBowFirst) {
  expect_bank_collision(hydro::deg_to_rad(-10.0), engine::ContactSurface::kPortBank);
}

// The same with the collision shape from a generated Nasu hull mesh (engine::HullShape, convex hull) instead
// of the particulars' point hull.
TEST(Events, MeshHullHitsTheStarboardBankBowFirst) {
  expect_bank_collision(hydro::deg_to_rad(10.0), engine::ContactSurface::kStarboardBank, true);
}

}  // namespace
