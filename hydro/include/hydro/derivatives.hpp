#pragma once
// Linear sway-yaw derivatives (Matsumura 1977, section 3-1 and table 3-1; docs/physics.md#sway-yaw-model).
//
// Sign convention of EVERY value held in these types: the project's (docs/conventions.md): body x forward,
// y starboard, yaw rate r and moment N positive bow-to-starboard, rudder angle delta > 0 turns the bow to
// starboard. Tables using the opposite rudder sign (Matsumura's: positive = rudder to port) are converted
// once, at load time, by flipping the sign of Y_delta and N_delta.
//
// Prime system (Matsumura, SNAME): force / (0.5 rho L^2 U^2), moment / (0.5 rho L^3 U^2),
// mass / (0.5 rho L^3), inertia / (0.5 rho L^5). A velocity derivative carries one U, a rate derivative one
// L more, a rudder derivative U^2.

#include <optional>
#include <string>

#include "hydro/csv.hpp"
#include "hydro/particulars.hpp"

namespace hydro {

// Which rudder deflection a derivative table calls positive.
enum class RudderSign {
  kStarboardPositive,  // delta > 0 turns the bow to starboard (this code base)
  kPortPositive,       // delta > 0 turns the bow to port (Matsumura's table 3-1)
};

// Prime (nondimensional) linear derivatives of the sway-yaw model, project sign convention.
//   (m - Y_vdot) vdot = Y_v v + (Y_r - m u) r + Y_delta delta + Y_w
//   (I_z - N_rdot) rdot = N_v v + N_r r + N_delta delta + N_w
struct PrimeDerivatives {
  double m_minus_Yvdot = 0;   // (m - Y_vdot)'   mass + added mass / (0.5 rho L^3)
  double Y_v = 0;             // Y_v'            / (0.5 rho L^2 U)
  double Y_r_minus_mu = 0;    // (Y_r - m u)'    / (0.5 rho L^3 U)
  double Y_delta = 0;         // Y_delta'        / (0.5 rho L^2 U^2), per rad
  double Iz_minus_Nrdot = 0;  // (I_z - N_rdot)' yaw inertia + added inertia / (0.5 rho L^5)
  double N_v = 0;             // N_v'            / (0.5 rho L^3 U)
  double N_r = 0;             // N_r'            / (0.5 rho L^4 U)
  double N_delta = 0;         // N_delta'        / (0.5 rho L^3 U^2), per rad
};

// The same derivatives in SI units at one forward speed U (the combined (Y_r - m u) term depends on it).
struct DimensionalDerivatives {
  double m_minus_Yvdot_kg = 0;      // kg
  double Y_v_N_s_per_m = 0;         // N per (m/s) of sway velocity
  double Y_r_minus_mu_N_s = 0;      // N per (rad/s) of yaw rate
  double Y_delta_N_per_rad = 0;     // N per rad of rudder
  double Iz_minus_Nrdot_kg_m2 = 0;  // kg m^2
  double N_v_N_s = 0;               // N m per (m/s) of sway velocity
  double N_r_N_m_s = 0;             // N m per (rad/s) of yaw rate
  double N_delta_N_m_per_rad = 0;   // N m per rad of rudder
  double speed_m_s = 0;             // the U they were dimensionalised at, m/s
  double length_m = 0;              // the L they were dimensionalised with, m
};

// A ship described by its main particulars (length_m, beam_m, draft_m are the ones used) and its prime
// derivatives.
struct SwayYawShip : ShipParticulars {
  PrimeDerivatives derivatives;
};

// Matsumura's full-scale tanker (L 300 m, B 50 m, d 19 m) with the derivatives of table 3-1 ("Deri's-1"),
// already converted to the project's rudder sign (Y_delta' = -0.0032, N_delta' = +0.0015). Needs no file.
SwayYawShip matsumura_tanker();

// SI derivatives for water density rho (kg/m^3), length L (m) and forward speed U (m/s). Preconditions: all >
// 0.
DimensionalDerivatives dimensionalise(const PrimeDerivatives& prime, double density_kg_m3, double length_m,
                                      double speed_m_s);

// Converts between rudder conventions: flips Y_delta and N_delta when `from` differs from `to`.
PrimeDerivatives convert_rudder_sign(const PrimeDerivatives& prime, RudderSign from,
                                     RudderSign to = RudderSign::kStarboardPositive);

// The rudder sign a derivative file states in a comment line of the form
//   "# SOURCE SIGN CONVENTION: positive rudder angle = rudder to port ..."   (or "... to starboard ...").
// Returns nullopt when the text states none.
std::optional<RudderSign> stated_rudder_sign(const std::string& csv_text);

// A derivative table as read from a file, with the rudder sign that was applied.
struct LoadedDerivatives {
  PrimeDerivatives prime;            // in the project's convention
  RudderSign source_sign;            // the convention of the file's numbers
  bool sign_stated_in_file = false;  // true when the file's header stated source_sign
};

// Parses a table with the columns of hydro/data/matsumura_derivatives.csv: name,value[,dimensionalised_as]
// with exactly the eight names m_minus_Yvdot, Y_v, Y_r_minus_mu, Y_delta, Iz_minus_Nrdot, N_v, N_r, N_delta.
// source_sign: the convention of the file's numbers; nullopt = use the one the header states (error if none).
// An explicit source_sign overrides the header. Throws CsvError naming file and line for a missing, unknown
// or repeated name, a non-number, or a dimensionalised_as entry that differs from the prime system above.
LoadedDerivatives parse_derivatives(const std::string& csv_text, const std::string& source_name,
                                    std::optional<RudderSign> source_sign = std::nullopt);
LoadedDerivatives load_derivatives(const std::string& path,
                                   std::optional<RudderSign> source_sign = std::nullopt);

// Matsumura's counter-rudder criterion |Y_delta' / N_delta'| (eqs. 17-19): with counter-rudder the ship moves
// away from the near wall iff |Y_w' / N_w'| < this ratio (2.13 for table 3-1). Both ratios are in the same
// prime system, so wall coefficients C_L / C_N may be compared directly.
double counter_rudder_ratio(const PrimeDerivatives& prime);

}  // namespace hydro
