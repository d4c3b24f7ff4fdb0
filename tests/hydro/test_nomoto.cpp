#include "hydro/nomoto.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hydro/units.hpp"

namespace hydro {
namespace {

// Half a unit in the last digit docs/physics.md#nomoto prints (three decimals).
constexpr double kPrinted3 = 0.0005;

TEST(Nomoto, IndicesOfMatsumurasDerivatives) {
  const NomotoIndices n = nomoto_indices(matsumura_tanker().derivatives);
  EXPECT_NEAR(n.C, 1.678, kPrinted3);
  EXPECT_NEAR(n.K, 1.110, kPrinted3);
  EXPECT_NEAR(n.T1_plus_T2, 2.656, kPrinted3);
  EXPECT_NEAR(n.T3, 0.619, kPrinted3);
  EXPECT_NEAR(n.T, 2.037, kPrinted3);
  EXPECT_TRUE(n.course_stable());
  ASSERT_TRUE(n.real_time_constants);
  // T1, T2 are the roots: their sum and product reproduce the invariants.
  EXPECT_NEAR(n.T1 + n.T2, n.T1_plus_T2, 1e-12);
  EXPECT_NEAR(n.T1 * n.T2, 1.0 / n.C, 1e-12);
  EXPECT_GT(n.T1, n.T2);
  EXPECT_GT(n.K, 0.0);  // starboard rudder turns the bow to starboard
}

TEST(Nomoto, UnstableShipHasNegativeC) {
  PrimeDerivatives p = matsumura_tanker().derivatives;
  p.N_v = -0.02;  // a large destabilising Munk moment
  const NomotoIndices n = nomoto_indices(p);
  EXPECT_LT(n.C, 0.0);
  EXPECT_FALSE(n.course_stable());
  EXPECT_LT(n.T1 * n.T2, 0.0);  // one negative time constant: a divergent mode
}

TEST(Nomoto, DimensionalIndicesAgreeWithDimensionalDerivatives) {
  // Two routes to the SI indices: scale the prime indices, or build them from SI derivatives.
  const SwayYawShip ship = matsumura_tanker();
  const double U = knots_to_m_s(8.0);
  const NomotoIndices prime = nomoto_indices(ship.derivatives);
  const NomotoIndices scaled = dimensional_indices(prime, ship.length_m, U);
  const NomotoIndices direct =
      nomoto_indices(sway_yaw_coefficients(dimensionalise(ship.derivatives, 1025.0, ship.length_m, U)));
  EXPECT_NEAR(direct.K / scaled.K, 1.0, 1e-12);
  EXPECT_NEAR(direct.T / scaled.T, 1.0, 1e-12);
  EXPECT_NEAR(direct.T1 / scaled.T1, 1.0, 1e-12);
  EXPECT_NEAR(direct.T2 / scaled.T2, 1.0, 1e-12);
  EXPECT_NEAR(direct.T3 / scaled.T3, 1.0, 1e-12);
  EXPECT_NEAR(direct.C / scaled.C, 1.0, 1e-12);
  // L/U = 300 / 4.1156 = 72.89 s: T = 2.037 * 72.89 = 148.5 s, K = 1.110 / 72.89 = 0.01523 1/s.
  EXPECT_NEAR(scaled.T, 148.5, 0.1);
  EXPECT_NEAR(scaled.K, 0.01523, 0.00001);
  const NomotoIndices back = prime_indices(scaled, ship.length_m, U);
  EXPECT_NEAR(back.T, prime.T, 1e-12);
  EXPECT_NEAR(back.K, prime.K, 1e-12);
}

TEST(Nomoto, FirstOrderStepResponseMatchesRk4) {
  const double K = 0.05, T = 30.0, delta = deg_to_rad(10.0), dt = 0.1;
  YawState s;
  for (int i = 1; i <= 3000; ++i) {
    s = rk4_first_order(s, K, T, delta, dt);
    const double t = i * dt;
    // RK4 local error ~ (dt/T)^5: far below 1e-10 rad/s here.
    ASSERT_NEAR(s.yaw_rate, first_order_step_yaw_rate(K, T, delta, t), 1e-10) << "t = " << t;
    ASSERT_NEAR(s.heading, first_order_step_heading(K, T, delta, t), 1e-9) << "t = " << t;
  }
  // Steady state r = K delta; final heading lag K delta T behind K delta t.
  EXPECT_NEAR(first_order_step_yaw_rate(K, T, delta, 1e4), K * delta, 1e-15);
  EXPECT_NEAR(K * delta * 1e4 - first_order_step_heading(K, T, delta, 1e4), K * delta * T, 1e-9);
}

TEST(Nomoto, EarlyHeadingIsQuadratic) {
  // Eq. 19 vs eq. 18: psi = K delta [t^2/(2T) - t^3/(6T^2) + ...], relative error ~ t/(3T).
  const double K = 0.05, T = 30.0, delta = 0.1;
  for (const double t : {0.3, 1.0, 3.0}) {
    const double exact = first_order_step_heading(K, T, delta, t);
    const double early = first_order_early_heading(K, T, delta, t);
    EXPECT_NEAR(early / exact - 1.0, t / (3.0 * T), 0.2 * t / (3.0 * T)) << "t = " << t;
  }
}

TEST(Nomoto, ReleaseFromSteadyTurnMatchesRk4) {
  const double K = 0.05, T = 30.0, delta = deg_to_rad(20.0), dt = 0.1;
  YawState s;
  s.yaw_rate = K * delta;  // steady turning, then rudder to midships
  for (int i = 1; i <= 3000; ++i) {
    s = rk4_first_order(s, K, T, 0.0, dt);
    const double t = i * dt;
    ASSERT_NEAR(s.yaw_rate, first_order_release_yaw_rate(K, T, delta, t), 1e-10);
    ASSERT_NEAR(s.heading, first_order_release_heading(K, T, delta, t), 1e-9);
  }
  // Eq. 23: the extra heading after release tends to K delta T.
  EXPECT_NEAR(first_order_release_heading(K, T, delta, 1e4), K * delta * T, 1e-12);
}

TEST(Nomoto, SecondOrderStepResponseMatchesRk4) {
  const NomotoIndices n = nomoto_indices(matsumura_tanker().derivatives);  // prime units
  const double delta = deg_to_rad(10.0), dt = 0.001;
  YawState s = second_order_state_after_step(n, delta);
  EXPECT_NEAR(second_order_step_yaw_rate(n, delta, 0.0), 0.0, 1e-15);
  for (int i = 1; i <= 20000; ++i) {
    s = rk4_second_order(s, n, delta, 0.0, dt);
    const double t = i * dt;
    ASSERT_NEAR(s.yaw_rate, second_order_step_yaw_rate(n, delta, t), 1e-11) << "t' = " << t;
    ASSERT_NEAR(s.heading, second_order_step_heading(n, delta, t), 1e-11) << "t' = " << t;
  }
  // Long-time limit: r -> K delta, psi -> K delta (t - T) with T = T1 + T2 - T3.
  const double t_long = 200.0;
  EXPECT_NEAR(second_order_step_yaw_rate(n, delta, t_long), n.K * delta, 1e-12);
  EXPECT_NEAR(second_order_step_heading(n, delta, t_long), n.K * delta * (t_long - n.T), 1e-10);
}

TEST(Nomoto, SecondOrderModelEqualsTheSwayYawModel) {
  // Integrating the 2x2 sway-yaw system (v, r) for a rudder step must give the second-order Nomoto r(t):
  // this checks the derivation of K, T1, T2, T3 (the sign of K's numerator especially).
  const SwayYawCoefficients a = sway_yaw_coefficients(matsumura_tanker().derivatives);
  const NomotoIndices n = nomoto_indices(a);
  const double delta = deg_to_rad(-15.0), dt = 0.001;
  double v = 0, r = 0;
  const auto f = [&](double vv, double rr, double& dv, double& dr) {
    dv = a.a11 * vv + a.a12 * rr + a.b1 * delta;
    dr = a.a21 * vv + a.a22 * rr + a.b2 * delta;
  };
  for (int i = 1; i <= 15000; ++i) {
    double k1v, k1r, k2v, k2r, k3v, k3r, k4v, k4r;
    f(v, r, k1v, k1r);
    f(v + 0.5 * dt * k1v, r + 0.5 * dt * k1r, k2v, k2r);
    f(v + 0.5 * dt * k2v, r + 0.5 * dt * k2r, k3v, k3r);
    f(v + dt * k3v, r + dt * k3r, k4v, k4r);
    v += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    r += dt / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    ASSERT_NEAR(r, second_order_step_yaw_rate(n, delta, i * dt), 1e-11) << "t' = " << i * dt;
  }
}

TEST(Nomoto, RepeatedTimeConstantsUseTheLimit) {
  NomotoIndices n;
  n.K = 0.8;
  n.T1 = n.T2 = 2.0;
  n.T3 = 0.5;
  n.T1_plus_T2 = 4.0;
  n.T1_times_T2 = 4.0;
  n.T = 3.5;
  n.C = 0.25;
  const double delta = 0.2, dt = 0.001;
  YawState s = second_order_state_after_step(n, delta);
  for (int i = 1; i <= 10000; ++i) {
    s = rk4_second_order(s, n, delta, 0.0, dt);
    ASSERT_NEAR(s.yaw_rate, second_order_step_yaw_rate(n, delta, i * dt), 1e-11);
    ASSERT_NEAR(s.heading, second_order_step_heading(n, delta, i * dt), 1e-11);
  }
}

TEST(Nomoto, MotoraKnFromShipAndRudder) {
  // L 100, B 15, d 6, C_b 0.7, A_R = L d / 60 = 10 m^2, GR = L/2, Motora's C_n/delta 2.05 and kappa_z/L 1/3:
  // k_n' = (100 / 21) * 2.05 * (1/60) * 0.5 * 9 = 0.732143.
  MotoraRudder rudder;
  rudder.rudder_area_m2 = 10.0;
  rudder.lever_m = 50.0;
  EXPECT_NEAR(motora_kn_prime(100.0, 15.0, 6.0, 0.7, rudder), 0.732143, 1e-6);
  EXPECT_NEAR(motora_kn_prime(100.0, 15.0, 6.0, 0.7, rudder, deg_to_rad(35.0)),
              0.732143 * std::cos(deg_to_rad(35.0)), 1e-6);
  // SI: k_n = k_n' (U/L)^2 (1/s^2).
  EXPECT_NEAR(kn_dimensional(0.732143, 100.0, 5.0), 0.732143 * 0.0025, 1e-12);
}

TEST(Nomoto, SteadyTurnIndices) {
  // V 8 m/s, R 600 m, delta 0.2 rad, L 150 m: K_s = 8/120 = 0.0667 1/s, K_s' = 1.25; k_n' 0.7 -> T_s'
  // = 1.786, T_s = 1.786 * 150/8 = 33.48 s.
  const SteadyTurnIndices s = steady_turn_indices(8.0, 600.0, 0.2, 150.0, 0.7);
  EXPECT_NEAR(s.K_s_per_s, 8.0 / 120.0, 1e-12);
  EXPECT_NEAR(s.K_s_prime, 1.25, 1e-12);
  EXPECT_NEAR(s.T_s_prime, 1.25 / 0.7, 1e-12);
  EXPECT_NEAR(s.T_s_s, 33.482, 0.001);
  // T_s = K_s / k_n in SI as well.
  EXPECT_NEAR(s.T_s_s, s.K_s_per_s / kn_dimensional(0.7, 150.0, 8.0), 1e-9);
}

TEST(Nomoto, PivotPoint) {
  // Pivot 0.4 L forward of G on a 200 m ship turning at 0.01 rad/s: v = -0.8 m/s (the stern swings out).
  EXPECT_DOUBLE_EQ(pivot_sway_velocity(80.0, 0.01), -0.8);
  EXPECT_DOUBLE_EQ(pivot_point_forward_of_G(-0.8, 0.01), 80.0);
}

}  // namespace
}  // namespace hydro
