#pragma once
// Estimators of the roll gyradius kappa (docs/physics.md#kappa-estimators; Nasu 1991). All return kappa/B
// (or (kappa/B)^2 where the name says _sq). kappa includes the added roll inertia, as a rolling test measures
// it. Every function throws std::invalid_argument naming the argument when an input is out of range
// (non-positive dimensions, coefficients outside (0, 1]).

namespace hydro {

// IMO resolution A.562 / 2008 IS Code: kappa/B = 0.373 + 0.023 B/d - 0.00043 L_pp (L_pp in m).
double kappa_over_B_imo(double length_pp_m, double breadth_m, double draft_m);

// Ship types of Kato's formula (Japanese stability rules) and their factor f.
enum class KatoShipType {
  kPassengerCargo,     // f = 0.125
  kTanker,             // f = 0.138
  kBonitoTunaFishing,  // f = 0.200
  kWhaler,             // f = 0.177
};
double kato_factor(KatoShipType type);

struct KatoInputs {
  double length_pp_m = 0;
  double breadth_m = 0;
  double depth_m = 0;                         // moulded depth D (m)
  double draft_m = 0;                         // draft d of the condition (m)
  double block_coefficient = 0;               // C_b at d
  double upper_deck_area_coefficient = 0;     // C_u = upper-deck area / (L_pp B)
  double superstructure_lateral_area_m2 = 0;  // A, lateral projected area of the superstructures (m^2), >= 0
  KatoShipType ship_type = KatoShipType::kPassengerCargo;
};
// Kato: (kappa/B)^2 = f { C_b C_u + 1.10 C_u (1 - C_b)(H/d - 2.20) + (H/B)^2 }, H = D + A/L_pp.
// RECONSTRUCTION: the source's transcription of this formula is garbled; this reading (docs/physics.md) is
// not verified against the rule's text. Throws std::domain_error when the bracket is <= 0 (outside its
// range).
double kappa_over_B_kato_sq(const KatoInputs& inputs);
double kappa_over_B_kato(const KatoInputs& inputs);

// Nasu (4-1), car ferries: (kappa/B)^2 = -0.022 + 0.870 (kappa_h/B)^2 + 0.6835 (kappa_s/B)^2 - 0.0097 B/d,
// d = the draft of the condition (the rolling-test draft when reproducing the thesis).
// Throws std::domain_error if the result is <= 0.
double kappa_over_B_nasu_ferry_sq(double hull_kappa_over_B_sq, double super_kappa_over_B_sq, double breadth_m,
                                  double draft_m);
double kappa_over_B_nasu_ferry(double hull_kappa_over_B_sq, double super_kappa_over_B_sq, double breadth_m,
                               double draft_m);

// Nasu (4-2), passenger ships: (kappa/B)^2 = 0.141 + 0.0164 B/d - 0.0004 L_pp (L_pp in m).
double kappa_over_B_nasu_passenger_sq(double length_pp_m, double breadth_m, double draft_m);
double kappa_over_B_nasu_passenger(double length_pp_m, double breadth_m, double draft_m);

// One part of the ship for Nasu's composition (3-1): its weight (any consistent unit, > 0 for the hull,
// >= 0 for the superstructure), its KG above the keel (m) and its own (kappa/B)^2 about its own centroid.
struct RollInertiaPart {
  double weight = 0;
  double kg_m = 0;
  double kappa_over_B_sq = 0;
};
// Nasu (3-1): (kappa/B)^2 = W_h W_s / W^2 ((KG_s - KG_h)/B)^2 + W_h/W (kappa_h/B)^2 + W_s/W (kappa_s/B)^2.
double kappa_over_B_composed_sq(const RollInertiaPart& hull, const RollInertiaPart& superstructure,
                                double breadth_m);

}  // namespace hydro
