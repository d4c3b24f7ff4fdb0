#include "hydro/nomoto.hpp"

#include <cmath>
#include <limits>

namespace hydro {

SwayYawCoefficients sway_yaw_coefficients(const PrimeDerivatives& p) {
  SwayYawCoefficients c;
  c.a11 = p.Y_v / p.m_minus_Yvdot;
  c.a12 = p.Y_r_minus_mu / p.m_minus_Yvdot;
  c.b1 = p.Y_delta / p.m_minus_Yvdot;
  c.a21 = p.N_v / p.Iz_minus_Nrdot;
  c.a22 = p.N_r / p.Iz_minus_Nrdot;
  c.b2 = p.N_delta / p.Iz_minus_Nrdot;
  return c;
}

SwayYawCoefficients sway_yaw_coefficients(const DimensionalDerivatives& d) {
  SwayYawCoefficients c;
  c.a11 = d.Y_v_N_s_per_m / d.m_minus_Yvdot_kg;
  c.a12 = d.Y_r_minus_mu_N_s / d.m_minus_Yvdot_kg;
  c.b1 = d.Y_delta_N_per_rad / d.m_minus_Yvdot_kg;
  c.a21 = d.N_v_N_s / d.Iz_minus_Nrdot_kg_m2;
  c.a22 = d.N_r_N_m_s / d.Iz_minus_Nrdot_kg_m2;
  c.b2 = d.N_delta_N_m_per_rad / d.Iz_minus_Nrdot_kg_m2;
  return c;
}

NomotoIndices nomoto_indices(const SwayYawCoefficients& a) {
  NomotoIndices n;
  // Transfer function r/delta = (b2 s + a21 b1 - a11 b2) / (s^2 - (a11 + a22) s + C), normalised by C.
  n.C = a.a11 * a.a22 - a.a12 * a.a21;
  n.T1_times_T2 = 1.0 / n.C;
  n.T1_plus_T2 = -(a.a11 + a.a22) / n.C;
  n.K = (a.a21 * a.b1 - a.a11 * a.b2) / n.C;
  n.T3 = (a.b2 / n.C) / n.K;
  n.T = n.T1_plus_T2 - n.T3;
  // T1, T2: roots of x^2 - (T1 + T2) x + T1 T2 = 0.
  const double discriminant = n.T1_plus_T2 * n.T1_plus_T2 - 4.0 * n.T1_times_T2;
  if (discriminant >= 0) {
    const double root = std::sqrt(discriminant);
    n.T1 = 0.5 * (n.T1_plus_T2 + root);
    n.T2 = 0.5 * (n.T1_plus_T2 - root);
    n.real_time_constants = true;
  } else {
    n.T1 = n.T2 = std::numeric_limits<double>::quiet_NaN();
    n.real_time_constants = false;
  }
  return n;
}

NomotoIndices dimensional_indices(const NomotoIndices& prime, double length_m, double speed_m_s) {
  const double time_unit_s = length_m / speed_m_s;  // one prime time unit
  NomotoIndices d = prime;
  d.K = prime.K / time_unit_s;
  d.T = prime.T * time_unit_s;
  d.T1 = prime.T1 * time_unit_s;
  d.T2 = prime.T2 * time_unit_s;
  d.T3 = prime.T3 * time_unit_s;
  d.T1_plus_T2 = prime.T1_plus_T2 * time_unit_s;
  d.T1_times_T2 = prime.T1_times_T2 * time_unit_s * time_unit_s;
  d.C = prime.C / (time_unit_s * time_unit_s);
  return d;
}

NomotoIndices prime_indices(const NomotoIndices& dimensional, double length_m, double speed_m_s) {
  // The inverse scaling is dimensional_indices with the reciprocal time unit.
  return dimensional_indices(dimensional, speed_m_s, length_m);
}

double first_order_step_yaw_rate(double K, double T, double delta_rad, double t) {
  return K * delta_rad * (1.0 - std::exp(-t / T));
}

double first_order_step_heading(double K, double T, double delta_rad, double t) {
  return K * delta_rad * (t - T * (1.0 - std::exp(-t / T)));
}

double first_order_early_heading(double K, double T, double delta_rad, double t) {
  return 0.5 * (K * delta_rad / T) * t * t;
}

double first_order_release_yaw_rate(double K, double T, double delta_rad, double t) {
  return K * delta_rad * std::exp(-t / T);
}

double first_order_release_heading(double K, double T, double delta_rad, double t) {
  return K * delta_rad * T * (1.0 - std::exp(-t / T));
}

namespace {
// True when T1 and T2 are so close that the distinct-root formula loses its digits.
bool repeated_roots(const NomotoIndices& n) { return std::abs(n.T1 - n.T2) <= 1e-6 * std::abs(n.T1 + n.T2); }
}  // namespace

double second_order_step_yaw_rate(const NomotoIndices& n, double delta_rad, double t) {
  const double gain = n.K * delta_rad;
  if (repeated_roots(n)) {
    const double tau = 0.5 * (n.T1 + n.T2);
    const double e = std::exp(-t / tau);
    return gain * (1.0 - e * (1.0 + t / tau) + n.T3 * t / (tau * tau) * e);
  }
  const double c1 = (n.T1 - n.T3) / (n.T1 - n.T2);
  const double c2 = (n.T2 - n.T3) / (n.T2 - n.T1);
  return gain * (1.0 - c1 * std::exp(-t / n.T1) - c2 * std::exp(-t / n.T2));
}

double second_order_step_heading(const NomotoIndices& n, double delta_rad, double t) {
  const double gain = n.K * delta_rad;
  if (repeated_roots(n)) {
    const double tau = 0.5 * (n.T1 + n.T2);
    const double e = std::exp(-t / tau);
    return gain * (t - 2.0 * tau + e * (2.0 * tau + t) + n.T3 * (1.0 - e * (1.0 + t / tau)));
  }
  const double c1 = (n.T1 - n.T3) / (n.T1 - n.T2);
  const double c2 = (n.T2 - n.T3) / (n.T2 - n.T1);
  return gain * (t - c1 * n.T1 * (1.0 - std::exp(-t / n.T1)) - c2 * n.T2 * (1.0 - std::exp(-t / n.T2)));
}

YawState rk4_first_order(const YawState& s, double K, double T, double delta_rad, double dt) {
  // State (r, psi): r' = (K delta - r)/T, psi' = r.
  const auto rdot = [&](double r) { return (K * delta_rad - r) / T; };
  const double k1r = rdot(s.yaw_rate), k1p = s.yaw_rate;
  const double r2 = s.yaw_rate + 0.5 * dt * k1r;
  const double k2r = rdot(r2), k2p = r2;
  const double r3 = s.yaw_rate + 0.5 * dt * k2r;
  const double k3r = rdot(r3), k3p = r3;
  const double r4 = s.yaw_rate + dt * k3r;
  const double k4r = rdot(r4), k4p = r4;
  YawState out;
  out.yaw_rate = s.yaw_rate + dt / 6.0 * (k1r + 2 * k2r + 2 * k3r + k4r);
  out.heading = s.heading + dt / 6.0 * (k1p + 2 * k2p + 2 * k3p + k4p);
  out.yaw_acceleration = rdot(out.yaw_rate);
  return out;
}

YawState rk4_second_order(const YawState& s, const NomotoIndices& n, double delta_rad, double delta_rate,
                          double dt) {
  // State (r, r', psi): r'' = (K delta + K T3 delta' - (T1 + T2) r' - r) / (T1 T2).
  const double forcing = n.K * delta_rad + n.K * n.T3 * delta_rate;
  const auto accel = [&](double r, double rd) { return (forcing - n.T1_plus_T2 * rd - r) / n.T1_times_T2; };
  struct D {
    double r, rd, psi;
  };
  const auto f = [&](double r, double rd) { return D{rd, accel(r, rd), r}; };
  const D k1 = f(s.yaw_rate, s.yaw_acceleration);
  const D k2 = f(s.yaw_rate + 0.5 * dt * k1.r, s.yaw_acceleration + 0.5 * dt * k1.rd);
  const D k3 = f(s.yaw_rate + 0.5 * dt * k2.r, s.yaw_acceleration + 0.5 * dt * k2.rd);
  const D k4 = f(s.yaw_rate + dt * k3.r, s.yaw_acceleration + dt * k3.rd);
  YawState out;
  out.yaw_rate = s.yaw_rate + dt / 6.0 * (k1.r + 2 * k2.r + 2 * k3.r + k4.r);
  out.yaw_acceleration = s.yaw_acceleration + dt / 6.0 * (k1.rd + 2 * k2.rd + 2 * k3.rd + k4.rd);
  out.heading = s.heading + dt / 6.0 * (k1.psi + 2 * k2.psi + 2 * k3.psi + k4.psi);
  return out;
}

YawState second_order_state_after_step(const NomotoIndices& n, double delta_rad) {
  YawState s;
  s.yaw_acceleration = n.K * n.T3 * delta_rad / n.T1_times_T2;
  return s;
}

double motora_kn_prime(double length_m, double beam_m, double draft_m, double block_coefficient,
                       const MotoraRudder& rudder, double delta_rad) {
  // Motora 1958 eq. 11.
  const double kappa = rudder.yaw_gyradius_over_length;
  return (length_m / (2.0 * block_coefficient * beam_m)) * rudder.normal_force_slope_per_rad *
         (rudder.rudder_area_m2 / (length_m * draft_m)) * (rudder.lever_m / length_m) / (kappa * kappa) *
         std::cos(delta_rad);
}

double kn_dimensional(double kn_prime, double length_m, double speed_m_s) {
  const double rate = speed_m_s / length_m;
  return kn_prime * rate * rate;
}

SteadyTurnIndices steady_turn_indices(double speed_m_s, double radius_m, double delta_rad, double length_m,
                                      double kn_prime) {
  // Motora 1958 eqs. 13-16.
  SteadyTurnIndices s;
  s.K_s_per_s = speed_m_s / (radius_m * delta_rad);
  s.K_s_prime = length_m / (radius_m * delta_rad);
  s.T_s_prime = s.K_s_prime / kn_prime;
  s.T_s_s = s.T_s_prime * length_m / speed_m_s;
  return s;
}

}  // namespace hydro
