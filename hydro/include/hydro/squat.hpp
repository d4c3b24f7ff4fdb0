#pragma once
// Squat in shallow and confined water (docs/physics.md#squat: needed for honest grounding checks).
// Sinkage is positive DOWNWARD (the body/earth z axis points down), in metres, at the forward perpendicular
// (bow), midships and the aft perpendicular (stern). The engine applies the midship sinkage as a heave offset
// and the trim pitch_rad() as a pitch offset (theta > 0 bow up).

#include <string>

#include "hydro/particulars.hpp"
#include "hydro/units.hpp"

namespace hydro {

// The ship's particulars: length_m L_pp (m, > 0), beam_m B (m, > 0), draft_m the static draft T (m, > 0),
// block_coefficient C_b in (0, 1]; and the water and the speed.
struct SquatInputs : ShipParticulars {
  double water_depth_m = 0;  // h (m), > T
  double speed_m_s = 0;      // speed through the water V (m/s), >= 0
  // Canal cross-section area A_c (m^2) for the blockage factor S = A_s/A_c with A_s = B T (Barrass: S = b
  // T/(B h) for a rectangular canal). 0 = open water / unknown: Barrass then uses his open-water form.
  double channel_area_m2 = 0;
  double gravity_m_s2 = kGravity_m_s2;  // g (m/s^2) of the depth Froude number, > 0: the scene's
};

struct SquatResult {
  double bow_m = 0;                // sinkage at the forward perpendicular (m, down positive)
  double midship_m = 0;            // sinkage at midships (m, down positive)
  double stern_m = 0;              // sinkage at the aft perpendicular (m, down positive)
  double max_m = 0;                // max(bow, stern) (m)
  double depth_froude_number = 0;  // Fnh = V / sqrt(g h)
  double blockage_factor = 0;      // S = A_s / A_c (0 in open water)
  bool within_validity = true;     // false when any input is outside the formula's stated range
  std::string validity_note;       // which range was left, empty when within_validity
  // Trim as a pitch angle (rad), theta > 0 bow up: (stern - bow) / L_pp.
  double pitch_rad(double length_pp_m) const { return (stern_m - bow_m) / length_pp_m; }
};

// ICORELS / Huuska (PIANC 1997; Huuska 1976): bow squat S_b = C0 (nabla/L_pp^2) Fnh^2 / sqrt(1 - Fnh^2),
// nabla = C_b L_pp B T. C0 = 2.4 (PIANC's recommended value; 2.0 is the variant some guidelines quote
// for open water). Midship sinkage from Tuck's slender-body theory with C_s = 1.46 (same factor), stern from
// rigid-body linear trim: stern = 2 midship - bow. Validity (PIANC): Fnh <= 0.7, C_b 0.6..0.8, B/T 2.19..3.5,
// L/B 5.5..8.5, h/T 1.1..2.5 (flagged, still evaluated while Fnh < 1; Fnh >= 1 throws std::domain_error).
inline constexpr double kIcorelsC0 = 2.4;
inline constexpr double kIcorelsC0OpenWaterVariant = 2.0;
SquatResult squat_icorels(const SquatInputs& inputs, double c0 = kIcorelsC0);

// Barrass (Barrass 2004, "Ship Squat and Interaction"; Barrass & Derrett, "Ship Stability for Masters and
// Mates"): maximum squat S_max = C_b S^0.81 V_k^2.08 / 20 (m, V_k in knots), S = A_s/A_c blockage factor,
// valid for S 0.100..0.265 and h/T 1.1..1.4 (flagged outside). Open water (channel_area_m2 = 0): S_max = C_b
// V_k^2 / 100. Where it acts: at the bow for C_b > 0.7, at the stern for C_b < 0.7, even keel at 0.7; Barrass
// gives no trim for the other end, so this returns S_max at both ends and midships (bodily sinkage,
// conservative for grounding, no trim).
SquatResult squat_barrass(const SquatInputs& inputs);
// Barrass' two simplified forms (m, speed in knots): open water C_b V_k^2 / 100, confined channel C_b V_k^2
// / 50.
double barrass_open_water_max_squat_m(double block_coefficient, double speed_kn);
double barrass_confined_max_squat_m(double block_coefficient, double speed_kn);

}  // namespace hydro
