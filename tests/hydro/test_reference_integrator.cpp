#include "hydro/reference_integrator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#include "hydro/nomoto.hpp"

// Counts heap allocations so the tests can assert the per-step paths allocate nothing.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace hydro {
namespace {

constexpr double kL = 300.0;  // Matsumura's tanker
constexpr double kB = 50.0;

ReferenceRunResult run_from(double start_y_over_B, double speed_kn, SteeringMode mode = SteeringMode::kFixed,
                            double dt_s = 1.0, IntegrationScheme scheme = IntegrationScheme::kPaperEuler,
                            double passage_L = 50.0) {
  const ReferenceModel model(ReferenceModelSettings{}, knots_to_m_s(speed_kn));
  ReferenceRunSettings s;
  s.start_offset_m = start_y_over_B * kB;
  s.time_step_s = dt_s;
  s.scheme = scheme;
  s.steering.mode = mode;
  s.max_time_s = passage_L * kL / knots_to_m_s(speed_kn);
  return run_reference(model, s);
}

// y (m) at station x (m), linear between samples.
double y_at_x(const std::vector<TrajectorySample>& trajectory, double x_m) {
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    if (trajectory[i].x_m >= x_m) {
      const TrajectorySample& a = trajectory[i - 1];
      const TrajectorySample& b = trajectory[i];
      const double t = (x_m - a.x_m) / (b.x_m - a.x_m);
      return a.y_m + t * (b.y_m - a.y_m);
    }
  }
  return std::nan("");
}

const TrajectorySample& first_at_x(const std::vector<TrajectorySample>& trajectory, double x_m) {
  for (const auto& sample : trajectory) {
    if (sample.x_m >= x_m) return sample;
  }
  return trajectory.back();
}

// Matsumura section 3-3-1: delta = 0, b/B 4.8, h/d 7.9, Euler dt 1 s, 8 kn.
TEST(ReferenceIntegrator, EveryStartReachesTheLimitLineWithin4To11L) {
  for (const double y0 : {0.2, 0.4, 0.6, 0.8, 1.0, 1.2}) {
    const ReferenceRunResult r = run_from(y0, 8.0);
    EXPECT_EQ(r.stop_reason, StopReason::kLimitLine) << "y0/B = " << y0;
    EXPECT_GE(r.stop_x_m / kL, 4.0) << "y0/B = " << y0;
    EXPECT_LE(r.stop_x_m / kL, 11.0) << "y0/B = " << y0;
    EXPECT_NEAR(std::abs(r.stop_y_m), 1.4 * kB, 0.05 * kB);  // the limit line b/2 - B = 1.4 B
    // Which wall: from 0.2 B the ship sways across and back and ends at the near wall; from 0.4 ... 1.2 B at
    // the far wall. (The paper says the 0.4 B run also swings back to the right half before it diverges; this
    // model goes straight on to the far wall from 0.4 B: see the report.)
    if (y0 < 0.3) {
      EXPECT_GT(r.stop_y_m, 0.0);
    } else {
      EXPECT_LT(r.stop_y_m, 0.0) << "y0/B = " << y0;
    }
  }
}

TEST(ReferenceIntegrator, FromNearTheWallSuckedInWhileTheBowSwingsAway) {
  // y0/B = 1.0, 1.2: after one ship length the ship has moved toward the near (starboard) wall while its bow
  // has turned to port, away from it; it then crosses to the far wall (section 3-3-1).
  for (const double y0 : {1.0, 1.2}) {
    const ReferenceRunResult r = run_from(y0, 8.0);
    const TrajectorySample& early = first_at_x(r.trajectory, kL);
    EXPECT_GT(early.y_m - y0 * kB, 0.5) << "y0/B = " << y0;  // m toward the near wall
    EXPECT_LT(early.heading_rad, deg_to_rad(-0.2)) << "y0/B = " << y0;
    EXPECT_LT(r.stop_y_m, 0.0) << "y0/B = " << y0;  // ends at the far (port) wall
  }
  // From 0.2 ... 0.8 the ship moves away from the near wall from the start.
  for (const double y0 : {0.2, 0.4, 0.6, 0.8}) {
    const ReferenceRunResult r = run_from(y0, 8.0);
    const TrajectorySample& early = first_at_x(r.trajectory, kL);
    EXPECT_LT(early.y_m - y0 * kB, 0.0) << "y0/B = " << y0;
    EXPECT_LT(early.heading_rad, 0.0) << "y0/B = " << y0;
  }
}

TEST(ReferenceIntegrator, SmallOffsetsSwayAcrossTheAxis) {
  // y0/B = 0.2: the paper reads "about 30 m (0.6 B)" of maximum lateral displacement for x0 = 1..6 L off its
  // plot; this model gives 0.70 B (tolerance: the paper's figure is read by eye). The ship crosses the axis
  // and returns, reaching the near-side limit line after about 10.7 L.
  const ReferenceRunResult r = run_from(0.2, 8.0);
  double max_sway = 0;
  bool crossed = false;
  for (const auto& p : r.trajectory) {
    if (p.x_m <= 6 * kL) max_sway = std::max(max_sway, std::abs(p.y_m - 0.2 * kB));
    crossed = crossed || p.y_m < 0;
  }
  EXPECT_TRUE(crossed);
  EXPECT_GT(max_sway / kB, 0.55);
  EXPECT_LT(max_sway / kB, 0.80);
  EXPECT_GT(r.stop_y_m, 0.0);
  EXPECT_NEAR(r.stop_x_m / kL, 10.7, 0.1);
}

TEST(ReferenceIntegrator, CounterRudderDriftsToTheCentreFromModerateOffsets) {
  // Section 3-3-2, eq. 16: from 0.4 ... 0.8 B toward the centre, from 1.0 and 1.2 B into the near wall.
  const double ratio = counter_rudder_ratio(matsumura_tanker().derivatives);
  for (const double y0 : {0.4, 0.6, 0.8}) {
    const ReferenceRunResult r =
        run_from(y0, 8.0, SteeringMode::kCounterRudder, 1.0, IntegrationScheme::kPaperEuler, 300.0);
    EXPECT_EQ(r.stop_reason, StopReason::kDuration) << "y0/B = " << y0;
    EXPECT_LT(std::abs(r.stop_y_m), y0 * kB - 5.0) << "y0/B = " << y0;
    EXPECT_NEAR(r.stop_heading_rad, 0.0, 1e-12);  // the counter-rudder holds r = 0 exactly
    // It settles where the wall's |C_L / C_N| equals the rudder's |Y_delta'/N_delta'| = 2.13 (eqs. 17-19),
    // at about 0.22 B in this table.
    const WallCoefficients c = matsumura_wall_coefficients(r.stop_y_m / kB, 0.0);
    EXPECT_NEAR(std::abs(c.C_L / c.C_N), ratio, 0.02 * ratio) << "y0/B = " << y0;
    EXPECT_NEAR(r.stop_y_m / kB, 0.22, 0.01);
  }
  for (const double y0 : {1.0, 1.2}) {
    const ReferenceRunResult r = run_from(y0, 8.0, SteeringMode::kCounterRudder);
    EXPECT_EQ(r.stop_reason, StopReason::kLimitLine) << "y0/B = " << y0;
    EXPECT_GT(r.stop_y_m, 0.0) << "y0/B = " << y0;  // the near wall
  }
}

TEST(ReferenceIntegrator, TrajectoriesInSpaceDoNotDependOnSpeed) {
  // Prime-system scaling: with dt U held fixed the discrete trajectories coincide (to rounding) at 4, 8, 12
  // kn.
  for (const double y0 : {0.4, 1.0, 1.2}) {
    const ReferenceRunResult r8 = run_from(y0, 8.0, SteeringMode::kFixed, 1.0);
    for (const double kn : {4.0, 12.0}) {
      const ReferenceRunResult r = run_from(y0, kn, SteeringMode::kFixed, 8.0 / kn);
      ASSERT_EQ(r.trajectory.size(), r8.trajectory.size()) << kn << " kn";
      for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
        ASSERT_NEAR(r.trajectory[i].x_m, r8.trajectory[i].x_m, 1e-6) << kn << " kn, step " << i;
        ASSERT_NEAR(r.trajectory[i].y_m, r8.trajectory[i].y_m, 1e-6) << kn << " kn, step " << i;
        ASSERT_NEAR(r.trajectory[i].heading_rad, r8.trajectory[i].heading_rad, 1e-10)
            << kn << " kn, step " << i;
      }
    }
  }
  // With a fine RK4 step at each speed the tracks agree to integration tolerance (0.05 m, far below B).
  const ReferenceRunResult fine8 = run_from(1.2, 8.0, SteeringMode::kFixed, 0.05, IntegrationScheme::kRk4);
  for (const double kn : {4.0, 12.0}) {
    const ReferenceRunResult fine = run_from(1.2, kn, SteeringMode::kFixed, 0.05, IntegrationScheme::kRk4);
    for (const double x_over_L : {1.0, 2.0, 3.0, 4.0}) {
      EXPECT_NEAR(y_at_x(fine.trajectory, x_over_L * kL), y_at_x(fine8.trajectory, x_over_L * kL), 0.05)
          << kn << " kn at x = " << x_over_L << " L";
    }
    EXPECT_NEAR(fine.stop_x_m, fine8.stop_x_m, 1.0);
  }
}

TEST(ReferenceIntegrator, PaperStepAtThreeSpeeds) {
  // The paper's fixed dt = 1 s at 4, 8, 12 kn (dt U differs): the tracks still agree to 0.02 B at 2 L and 4 L
  // from 0.2 ... 1.0 B. From 1.2 B the suction carries the ship to 1.39 B, a hair inside the 1.4 B limit
  // line, so at 12 kn the coarser dimensionless step crosses the line there (at 2.2 L) while 4 and 8 kn go on
  // to the far wall.
  for (const double y0 : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const ReferenceRunResult r8 = run_from(y0, 8.0);
    for (const double kn : {4.0, 12.0}) {
      const ReferenceRunResult r = run_from(y0, kn);
      for (const double x_over_L : {2.0, 4.0}) {
        EXPECT_NEAR(y_at_x(r.trajectory, x_over_L * kL), y_at_x(r8.trajectory, x_over_L * kL), 0.02 * kB)
            << "y0/B = " << y0 << ", " << kn << " kn, x = " << x_over_L << " L";
      }
    }
  }
  const ReferenceRunResult near8 = run_from(1.2, 8.0);
  double y_max = 0;
  for (const auto& p : near8.trajectory) y_max = std::max(y_max, p.y_m);
  EXPECT_NEAR(y_max / kB, 1.39, 0.01);
  EXPECT_GT(run_from(1.2, 12.0).stop_y_m, 0.0);
}

TEST(ReferenceIntegrator, SchemesConverge) {
  // RK4 at 0.5 s and 0.05 s agree to centimetres; the paper's Euler at 1 s is within 1 % of the stop station.
  const ReferenceRunResult rk_fine = run_from(0.8, 8.0, SteeringMode::kFixed, 0.05, IntegrationScheme::kRk4);
  const ReferenceRunResult rk_coarse = run_from(0.8, 8.0, SteeringMode::kFixed, 0.5, IntegrationScheme::kRk4);
  const ReferenceRunResult euler = run_from(0.8, 8.0);
  const ReferenceRunResult forward =
      run_from(0.8, 8.0, SteeringMode::kFixed, 1.0, IntegrationScheme::kForwardEuler);
  for (const double x_over_L : {1.0, 2.0, 3.0, 4.0}) {
    const double x = x_over_L * kL;
    EXPECT_NEAR(y_at_x(rk_coarse.trajectory, x), y_at_x(rk_fine.trajectory, x), 0.02);
    EXPECT_NEAR(y_at_x(euler.trajectory, x), y_at_x(rk_fine.trajectory, x), 1.0);
    EXPECT_NEAR(y_at_x(forward.trajectory, x), y_at_x(rk_fine.trajectory, x), 1.5);
  }
  EXPECT_NEAR(euler.stop_x_m / rk_fine.stop_x_m, 1.0, 0.01);
}

TEST(ReferenceIntegrator, OpenWaterTurnMatchesNomoto) {
  // No walls, fixed starboard rudder: the steady yaw rate is K delta with K from the Nomoto indices.
  ReferenceModelSettings ms;
  ms.wall_forces = false;
  const double U = knots_to_m_s(8.0);
  const ReferenceModel model(ms, U);
  ReferenceRunSettings s;
  s.steering.fixed_rudder_rad = deg_to_rad(5.0);
  s.stop_at_limit_line = false;
  s.scheme = IntegrationScheme::kRk4;
  s.time_step_s = 0.25;
  s.max_time_s = 2000.0;  // 13 T
  s.max_yaw_rate_rad_s = 1.0;
  const ReferenceRunResult r = run_reference(model, s);
  const NomotoIndices n = dimensional_indices(nomoto_indices(ms.ship.derivatives), kL, U);
  const TrajectorySample& end = r.trajectory.back();
  EXPECT_GT(end.yaw_rate_rad_s, 0.0);  // starboard rudder, bow to starboard
  EXPECT_NEAR(end.yaw_rate_rad_s, n.K * deg_to_rad(5.0), 1e-4 * n.K * deg_to_rad(5.0));
  // The stern swings out: v < 0 with r > 0, a pivot point forward of G.
  EXPECT_GT(pivot_point_forward_of_G(end.sway_m_s, end.yaw_rate_rad_s), 0.0);
}

TEST(ReferenceIntegrator, BangBangSteeringHoldsTheTrackNear0_6B) {
  // Section 4-2, delta_s = 7.5 deg: the maximum sway is "about 0.6 B". The model gives 0.57 ... 0.66 B from
  // starts 0.4 ... 1.0 B; from 1.2 B the suction wins and the ship reaches the limit line.
  for (const double y0 : {0.4, 0.6, 0.8, 1.0}) {
    const ReferenceRunResult r = run_from(y0, 8.0, SteeringMode::kBangBang);
    EXPECT_EQ(r.stop_reason, StopReason::kDuration) << "y0/B = " << y0;
    EXPECT_GT(r.max_sway_m / kB, 0.5) << "y0/B = " << y0;
    EXPECT_LT(r.max_sway_m / kB, 0.7) << "y0/B = " << y0;
    EXPECT_GT(r.steering_fraction, 0.1) << "y0/B = " << y0;
    EXPECT_LT(r.steering_fraction, 0.9) << "y0/B = " << y0;
    EXPECT_GE(r.sway_band_m, r.max_sway_m);
  }
  EXPECT_EQ(run_from(1.2, 8.0, SteeringMode::kBangBang).stop_reason, StopReason::kLimitLine);
}

TEST(ReferenceIntegrator, BangBangMaxSwayAbout0_6BInCanals4To8B) {
  // Section 4-2: "for every b/B = 4.0 ... 8.0 the maximum sway is about 0.6 B" under STEER with 7.5 deg.
  for (const double width : {4.0, 4.8, 5.0, 6.0, 7.0, 8.0}) {
    ReferenceModelSettings ms;
    ms.width_over_beam = width;
    const ReferenceModel model(ms, knots_to_m_s(8.0));
    ReferenceRunSettings s;
    s.start_offset_m = 0.6 * kB;
    s.steering.mode = SteeringMode::kBangBang;
    s.max_distance_m = 50.0 * kL;
    s.max_time_s = std::numeric_limits<double>::infinity();
    s.record_every = 0;
    const ReferenceRunResult r = run_reference(model, s);
    EXPECT_EQ(r.stop_reason, StopReason::kMaxDistance) << "b/B = " << width;
    EXPECT_NEAR(r.max_sway_m / kB, 0.6, 0.05) << "b/B = " << width;
  }
}

TEST(ReferenceIntegrator, CounterRudderNavigableLimitIs0_8B) {
  // Section 3-3-2: with counter-rudder the navigable limit of the b/B 4.8 canal is about y/B = 0.8 (grid 0.2
  // B).
  const ReferenceModel model(ReferenceModelSettings{}, knots_to_m_s(8.0));
  ReferenceRunSettings s;
  s.steering.mode = SteeringMode::kCounterRudder;
  s.max_distance_m = 50.0 * kL;
  s.max_time_s = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(navigable_offset_m(model, s, 0.2 * kB), 0.8 * kB, 1e-9);
  // Without steering no offset is navigable for 50 L, not even the centre line's neighbours.
  s.steering.mode = SteeringMode::kFixed;
  EXPECT_NEAR(navigable_offset_m(model, s, 0.2 * kB), 0.0, 1e-9);
}

TEST(ReferenceIntegrator, SteerRuleHeadingFirstThenDisplacement) {
  const ReferenceModel model(ReferenceModelSettings{}, knots_to_m_s(8.0));
  SteeringSettings steer;
  steer.mode = SteeringMode::kBangBang;
  steer.bang_bang_rudder_rad = deg_to_rad(15.0);
  const WallForce none{};
  ReferenceState s;
  s.y_m = 30.0;  // y0 = 0: displaced 0.6 B to starboard
  s.heading_rad = deg_to_rad(-1.5);
  EXPECT_DOUBLE_EQ(steering_rudder_rad(model, steer, s, none, 0.0), deg_to_rad(15.0));  // heading rule wins
  s.heading_rad = deg_to_rad(0.5);
  EXPECT_DOUBLE_EQ(steering_rudder_rad(model, steer, s, none, 0.0),
                   deg_to_rad(-15.0));  // oppose displacement
  s.y_m = 20.0;                         // 0.4 B: inside the band
  EXPECT_DOUBLE_EQ(steering_rudder_rad(model, steer, s, none, 0.0), 0.0);
  s.heading_rad = deg_to_rad(1.0);  // |psi| >= 1 deg: oppose it
  EXPECT_DOUBLE_EQ(steering_rudder_rad(model, steer, s, none, 0.0), deg_to_rad(-15.0));
  // Counter-rudder clamp.
  steer.mode = SteeringMode::kCounterRudder;
  steer.max_rudder_rad = deg_to_rad(10.0);
  s.yaw_rate_rad_s = 0.01;
  // Eq. 16 holds the present yaw rate: the rudder replaces the yaw damping N_r r < 0 with a starboard moment.
  const double unclamped = model.counter_rudder_rad(s, none);
  const DimensionalDerivatives& d = model.derivatives();
  EXPECT_DOUBLE_EQ(unclamped, -(d.N_r_N_m_s * 0.01) / d.N_delta_N_m_per_rad);
  EXPECT_GT(unclamped, deg_to_rad(10.0));
  EXPECT_DOUBLE_EQ(steering_rudder_rad(model, steer, s, none, 0.0), deg_to_rad(10.0));
}

TEST(ReferenceIntegrator, StopRulesAndFlags) {
  const ReferenceModel model(ReferenceModelSettings{}, knots_to_m_s(8.0));
  ReferenceRunSettings s;
  s.start_offset_m = 0.4 * kB;
  s.max_distance_m = 2.0 * kL;
  ReferenceRunResult r = run_reference(model, s);
  EXPECT_EQ(r.stop_reason, StopReason::kMaxDistance);
  EXPECT_GT(r.stop_x_m, 2.0 * kL);
  EXPECT_LT(r.stop_x_m, 2.0 * kL + 5.0);
  s.max_distance_m = std::numeric_limits<double>::infinity();
  s.max_yaw_rate_rad_s = deg_to_rad(0.02);
  r = run_reference(model, s);
  EXPECT_EQ(r.stop_reason, StopReason::kYawRateLimit);
  EXPECT_GT(std::abs(r.trajectory.back().yaw_rate_rad_s), deg_to_rad(0.02));
  // A wide canal: the limit line at 3 B lies beyond the table's 1.4 B, so the run reports the extension.
  ReferenceModelSettings wide;
  wide.width_over_beam = 8.0;
  const ReferenceModel wide_model(wide, knots_to_m_s(8.0));
  EXPECT_NEAR(wide_model.limit_line_m(), 3.0 * kB, 1e-12);
  s.max_yaw_rate_rad_s = deg_to_rad(6.0);
  s.start_offset_m = 1.3 * kB;
  r = run_reference(wide_model, s);
  EXPECT_TRUE(r.wall_flags.offset_beyond_table);
  ReferenceRunSettings bad;
  bad.time_step_s = 0.0;
  EXPECT_THROW((void)run_reference(model, bad), std::invalid_argument);
}

TEST(ReferenceIntegrator, NoAllocationPerStep) {
  const ReferenceModel model(ReferenceModelSettings{}, knots_to_m_s(8.0));
  ReferenceRunSettings s;
  s.start_offset_m = 0.6 * kB;
  s.record_every = 0;
  long before = g_allocations.load();
  const ReferenceRunResult quiet = run_reference(model, s);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(quiet.steps, 300u);
  EXPECT_TRUE(quiet.trajectory.empty());
  // Recording: one allocation (the reserved buffer), however long the run.
  s.record_every = 1;
  before = g_allocations.load();
  const ReferenceRunResult recorded = run_reference(model, s);
  EXPECT_EQ(g_allocations.load() - before, 1);
  EXPECT_EQ(recorded.trajectory.size(), recorded.steps + 1);
  // Decimated: every 10th step plus the last.
  s.record_every = 10;
  const ReferenceRunResult decimated = run_reference(model, s);
  EXPECT_EQ(decimated.trajectory.size(), recorded.steps / 10 + 1 + (recorded.steps % 10 != 0 ? 1 : 0));
  // The wall force and a step allocate nothing.
  ReferenceState state;
  state.y_m = 40.0;
  state.surge_m_s = model.speed_m_s();
  before = g_allocations.load();
  for (int i = 0; i < 1000; ++i) {
    const WallForce w = model.wall_force(state);
    state = reference_step(model, state, 0.0, w, 0.5, IntegrationScheme::kRk4);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(std::isfinite(state.y_m));
}

}  // namespace
}  // namespace hydro
