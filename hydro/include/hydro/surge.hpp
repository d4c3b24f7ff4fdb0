#pragma once
// Surge with resistance and propeller thrust, and the crash stop (full astern) it makes possible.
//
// The source papers hold the surge speed (docs/physics.md#sway-yaw-model: X = 0), so they give no surge
// model; this one is ours (docs/physics.md#surge), a 1-DOF form of the MMG standard method's surge equation
// (Yasukawa & Yoshimura 2015, "Introduction of MMG standard method for ship maneuvering predictions",
// J. Mar. Sci. Technol. 20:37-52):
//
//   (m + m_x) u' = (m + m_y) v r - R(u) + X_P(t)        body frame, N
//   R(u) = R_0' (1/2 rho L d) u |u|                     straight-ahead resistance, N
//   X_P  = R(U0) before the astern order                self-propulsion: the ship holds U0 on a straight
//   course X_P  = ramp from R(U0) to -a R(U0) over t_rev       after the order (a = astern thrust ratio),
//   then -a R(U0)
//
// Prime system of the MMG method: m_x' = m_x / (1/2 rho L^2 d), R_0' = R / (1/2 rho L d U^2). The defaults
// are the MMG paper's KVLCC2 tanker values (m_x' = 0.022, R_0' = 0.022, model scale) — a full-form tanker
// like Matsumura's. The astern thrust ratio and the reversal time are NOT from any of the project's sources:
// a = 0.5 (the astern force half the ahead self-propulsion force) and t_rev = 60 s (order to full astern
// thrust) are assumptions, to be replaced by a ship's own data when it has them. R(u) uses the one
// resistance coefficient at every speed (no Reynolds-number change of the friction), and the astern thrust is
// constant (no four-quadrant propeller model): with instantaneous reversal the head reach then has a closed
// form, crash_stop_instant().

#include <cstddef>

namespace hydro {

// The MMG paper's KVLCC2 values (model scale, prime system above).
inline constexpr double kKvlcc2SurgeAddedMassPrime = 0.022;  // m_x'
inline constexpr double kKvlcc2ResistancePrime = 0.022;      // R_0'
// Project assumptions (see the header comment).
inline constexpr double kDefaultAsternThrustRatio = 0.5;  // |X_P astern| / X_P ahead at self-propulsion
inline constexpr double kDefaultReversalTime_s = 60.0;    // order to full astern thrust (s)

struct SurgeParameters {
  double mass_kg = 0;             // m (kg)
  double added_mass_kg = 0;       // m_x (kg)
  double resistance_N_s2_m2 = 0;  // k in R(u) = k u |u| (N s^2/m^2)
  double ahead_force_N = 0;       // X_P before the order (N); k U0^2 for self-propulsion at U0
  double astern_force_N = 0;      // |X_P| at full astern (N, > 0)
  double reversal_time_s = 0;     // linear ramp from ahead to full astern (s, >= 0)
  double surge_mass_kg() const { return mass_kg + added_mass_kg; }  // m + m_x (kg)
};

// Dimensional parameters from the prime ones, self-propelled at U0 (m/s): k = R_0' rho L d / 2, ahead
// force k U0^2, astern force a k U0^2. Throws std::invalid_argument naming the field for a non-positive or
// non-finite input (reversal time and added mass may be 0).
SurgeParameters surge_parameters(double mass_kg, double density_kg_m3, double length_m, double draft_m,
                                 double speed_m_s, double added_mass_prime, double resistance_prime,
                                 double astern_thrust_ratio, double reversal_time_s);

// The propeller's surge force X_P (N, + forward) at `time_since_order_s` after the full-astern order
// (negative: before the order, ahead force).
double propulsive_force_N(const SurgeParameters& p, double time_since_order_s) noexcept;

// Straight-ahead resistance R(u) = k u |u| (N, opposing u).
double resistance_N(const SurgeParameters& p, double u_m_s) noexcept;

struct CrashStop {
  double head_reach_m = 0;  // distance run from the order until u = 0 (m); straight track: = track reach
  double time_s = 0;        // from the order until u = 0 (s)
};

// Closed form for instantaneous reversal (t_rev = 0) from speed U0 against constant astern force F and
// resistance k u^2:  (m + m_x) u' = -F - k u^2  gives
//   s = (m + m_x)/(2 k) ln(1 + k U0^2 / F),   t = (m + m_x)/sqrt(k F) atan(U0 sqrt(k / F)).
// Precondition: surge mass, k, F and U0 > 0.
CrashStop crash_stop_instant(double surge_mass_kg, double resistance_N_s2_m2, double astern_force_N,
                             double speed_m_s) noexcept;

// The plain reference integration of the straight crash stop (RK4 at dt_s, the order at t = 0, from u = U0),
// with the end interpolated to u = 0 within the last step: the engine's test oracle. Throws
// std::invalid_argument for dt <= 0 or U0 <= 0, std::runtime_error when the ship has not stopped within
// max_time_s (astern force too small).
CrashStop crash_stop_reference(const SurgeParameters& p, double speed_m_s, double dt_s,
                               double max_time_s = 7200.0);

}  // namespace hydro
