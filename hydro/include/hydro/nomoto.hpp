#pragma once
// Nomoto's first- and second-order models and Motora's relations (Motora 1958; docs/physics.md#nomoto).
//
//   first order:  T r' + r = K delta
//   second order: T1 T2 r'' + (T1 + T2) r' + r = K delta + K T3 delta'
//
// Every function here works in one consistent unit system, chosen by its inputs: either SI (K in 1/s, T in s,
// rates in rad/s) or prime (time unit L/U: K' = K L/U, T' = T U/L, r' = r L/U). Signs: r and delta positive
// to starboard, so K > 0 for a normal ship.

#include "hydro/derivatives.hpp"

namespace hydro {

// The sway-yaw model as a 2x2 state space x' = A x + b delta with x = (v, r) (docs/physics.md#nomoto):
//   a11 = Y_v/(m-Y_vdot), a12 = (Y_r-mu)/(m-Y_vdot), b1 = Y_delta/(m-Y_vdot),
//   a21 = N_v/(I_z-N_rdot), a22 = N_r/(I_z-N_rdot), b2 = N_delta/(I_z-N_rdot).
// SI: a11 1/s, a12 m/s, b1 m/s^2 per rad, a21 1/(m s), a22 1/s, b2 1/s^2 per rad. Prime: all nondimensional.
struct SwayYawCoefficients {
  double a11 = 0, a12 = 0, b1 = 0;
  double a21 = 0, a22 = 0, b2 = 0;
};

SwayYawCoefficients sway_yaw_coefficients(const PrimeDerivatives& prime);              // prime system
SwayYawCoefficients sway_yaw_coefficients(const DimensionalDerivatives& dimensional);  // SI

// Nomoto indices in one unit system (SI: K 1/s, T* s, C 1/s^2; or prime).
struct NomotoIndices {
  double K = 0;           // gain (steady yaw rate per rudder angle)
  double T = 0;           // first-order time constant T = T1 + T2 - T3
  double T1 = 0, T2 = 0;  // second-order time constants, T1 >= T2 (NaN when complex, see real_time_constants)
  double T3 = 0;          // second-order lead time constant
  double T1_plus_T2 = 0;  // = -(a11 + a22)/C
  double T1_times_T2 = 0;           // = 1/C
  double C = 0;                     // stability discriminant a11 a22 - a12 a21; C > 0 <=> course-stable
  bool real_time_constants = true;  // false when T1, T2 are a complex pair (T1, T2 then NaN)
  bool course_stable() const { return C > 0; }
};

// Indices from the sway-yaw state space (the derivation in docs/physics.md, not Motora 1958 eq. 2):
//   T1 T2 = 1/C, T1 + T2 = -(a11 + a22)/C, K = (a21 b1 - a11 b2)/C, K T3 = b2/C.
// Precondition: C != 0 (a marginally stable ship has no finite indices; returns infinities then).
NomotoIndices nomoto_indices(const SwayYawCoefficients& coefficients);
inline NomotoIndices nomoto_indices(const PrimeDerivatives& prime) {
  return nomoto_indices(sway_yaw_coefficients(prime));
}

// Prime indices to SI for ship length L (m) and speed U (m/s): K = K' U/L (1/s), T = T' L/U (s), C = C'
// (U/L)^2.
NomotoIndices dimensional_indices(const NomotoIndices& prime, double length_m, double speed_m_s);
// SI indices to prime: the inverse of dimensional_indices.
NomotoIndices prime_indices(const NomotoIndices& dimensional, double length_m, double speed_m_s);

// ---- First-order step responses (Motora 1958 eqs. 17-19, 21-23), rudder step delta at t = 0 from r = 0.
// ---- Yaw rate r(t) = K delta (1 - exp(-t/T)) (eq. 17).
double first_order_step_yaw_rate(double K, double T, double delta_rad, double t);
// Heading psi(t) = K delta [t - T (1 - exp(-t/T))] (eq. 18), psi(0) = 0.
double first_order_step_heading(double K, double T, double delta_rad, double t);
// Early heading psi ~ 0.5 (K delta / T) t^2 (eq. 19), valid for t << T.
double first_order_early_heading(double K, double T, double delta_rad, double t);
// Rudder back to midships at t = 0 from steady turning at r = K delta: r(t) = K delta exp(-t/T) (eq. 21).
double first_order_release_yaw_rate(double K, double T, double delta_rad, double t);
// Extra heading turned after the release: K delta T (1 - exp(-t/T)) (eq. 22); its limit K delta T is eq. 23.
double first_order_release_heading(double K, double T, double delta_rad, double t);

// ---- Second-order step responses: rudder step delta at t = 0 (delta' an impulse), r(0) = psi(0) = 0. ----
// r(t) = K delta [1 - (T1-T3)/(T1-T2) e^(-t/T1) - (T2-T3)/(T2-T1) e^(-t/T2)] (repeated-root limit when T1 =
// T2). Precondition: real_time_constants.
double second_order_step_yaw_rate(const NomotoIndices& indices, double delta_rad, double t);
// psi(t) = integral of r; tends to K delta (t - T) with T = T1 + T2 - T3.
double second_order_step_heading(const NomotoIndices& indices, double delta_rad, double t);

// ---- Numerical integration of the models (classical RK4), for tests and for Nomoto-mode ships. ----
struct YawState {
  double yaw_rate = 0;          // r (rad/s, or prime)
  double yaw_acceleration = 0;  // r' (second-order model only)
  double heading = 0;           // psi (rad)
};
// One RK4 step of T r' + r = K delta, psi' = r, with delta held over the step.
YawState rk4_first_order(const YawState& state, double K, double T, double delta_rad, double dt);
// One RK4 step of the second-order model with delta and its rate delta_rate held over the step.
YawState rk4_second_order(const YawState& state, const NomotoIndices& indices, double delta_rad,
                          double delta_rate, double dt);
// The state just after a rudder step delta applied at rest: r = 0, r' = K T3 delta / (T1 T2) (the impulse of
// K T3 delta'), psi = 0. Start rk4_second_order from here with delta_rate = 0 to integrate a step response.
YawState second_order_state_after_step(const NomotoIndices& indices, double delta_rad);

// ---- Motora's relations. ----
// Rudder and hull data for Motora's k_n = K'/T' (eq. 11).
struct MotoraRudder {
  double rudder_area_m2 = 0;                    // A_R, m^2
  double lever_m = 0;                           // GR, G to the rudder's centre of pressure, m
  double normal_force_slope_per_rad = 2.05;     // C_n/delta behind the hull, 1/rad (Motora's value)
  double yaw_gyradius_over_length = 1.0 / 3.0;  // kappa_z/L including added inertia (Motora's value)
};
// k_n' = K'/T' = (L/(2 C_b B)) (C_n/delta) (A_R/(L d)) (GR/L) / (kappa_z/L)^2 cos(delta)  (eq. 11),
// nondimensional. Preconditions: L, B, d, C_b > 0.
double motora_kn_prime(double length_m, double beam_m, double draft_m, double block_coefficient,
                       const MotoraRudder& rudder, double delta_rad = 0);
// k_n in SI (1/s^2 per rad): k_n' (U/L)^2.
double kn_dimensional(double kn_prime, double length_m, double speed_m_s);

// Indices from a steady turning trial (eqs. 13-16): K_s = V/(R delta), K_s' = L/(R delta), T_s = K_s/k_n.
struct SteadyTurnIndices {
  double K_s_per_s = 0;  // 1/s
  double K_s_prime = 0;
  double T_s_s = 0;  // s
  double T_s_prime = 0;
};
// radius_m: steady turning radius R (m) at rudder delta_rad (> 0) and speed V (m/s); kn_prime from
// motora_kn_prime.
SteadyTurnIndices steady_turn_indices(double speed_m_s, double radius_m, double delta_rad, double length_m,
                                      double kn_prime);

// Pivot point (eqs. 5-10): sway velocity v = -l_p r (m/s) for a pivot l_p (m) forward of G and yaw rate r
// (rad/s).
inline double pivot_sway_velocity(double pivot_forward_of_G_m, double yaw_rate_rad_s) {
  return -pivot_forward_of_G_m * yaw_rate_rad_s;
}
// l_p = -v/r (m forward of G). Precondition: r != 0.
inline double pivot_point_forward_of_G(double sway_velocity_m_s, double yaw_rate_rad_s) {
  return -sway_velocity_m_s / yaw_rate_rad_s;
}

}  // namespace hydro
