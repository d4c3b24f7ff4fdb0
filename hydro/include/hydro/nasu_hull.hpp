#pragma once
// Nasu's parametric hull (Nasu 1991, section 3.2; docs/physics.md#nasu-hull) and thin-plate superstructure
// (section 3.3).
//
// The hull below the upper deck: length L, breadth B, depth D; a flat deck and a flat bottom; every cross
// section a trapezoid joining the deck half-breadth Y_dk(X) (at the deck) to the keel half-breadth Y_bt(X)
// (at the bottom). X is measured from midships (fore and aft symmetric, |X| <= L/2):
//   Y_dk(X) = (B/2)(1 - |2X/L|^n),       n = 1/(1 - C_wD) - 1          (3-5)
//   Y_bt(X) = (B_bt/2)(1 - |2X/L|^r),    r = 1/(1 - C_wb) - 1          (3-6)
//   B_bt = B (2 C_mD - 1),  C_wb = (2 C_bD - C_wD)/(2 C_mD - 1)
// with the coefficients at draft D extrapolated from those at the designed draft d (3-2..3-4):
//   C_vp = C_b/C_w, p = 1/C_vp - 1, C_bD = C_b (D/d)^p, C_wD = C_w (D/d)^p, C_mD = 1 - d (1 - C_m)/D.
//
// Breakdown: for full waterlines C_wD >= 1 (no finite n); C_wb <= 0 or >= 1 (no positive finite r);
// C_mD < 1/2 (B_bt < 0). These are detected, named in validity().message, and a documented fallback is used
// (each coefficient clamped into its valid range, see NasuHullOptions) with the matching flag set. The form
// never returns NaN.

#include <string>
#include <vector>

namespace hydro {

// Main particulars at the designed draft.
struct NasuHullParticulars {
  double length_pp_m = 0;             // L (m), > 0
  double breadth_m = 0;               // moulded breadth B (m), > 0
  double depth_m = 0;                 // moulded depth D to the upper deck (m), > 0
  double draft_m = 0;                 // designed draft d (m), 0 < d <= D
  double block_coefficient = 0;       // C_b at d, in (0, 1]
  double waterplane_coefficient = 0;  // C_w at d, in (0, 1], C_w >= C_b
  double midship_coefficient = 0;     // C_m at d, in (0, 1]
};

// Limits used by the fallback when the extrapolated form breaks down (all dimensionless).
struct NasuHullOptions {
  double max_deck_waterplane_coefficient = 0.99;  // C_wD is clamped to this (n = 99) when C_wD >= it
  double min_midship_coefficient = 0.5;           // C_mD is clamped up to this (B_bt = 0) when below
  double min_bottom_coefficient = 0.01;           // C_wb is clamped into [min, max]
  double max_bottom_coefficient = 0.99;
};

// Which fallback was used. ok() when none.
struct NasuHullValidity {
  bool deck_waterplane_clamped = false;     // C_wD >= max_deck_waterplane_coefficient (incl. C_wD >= 1)
  bool keel_breadth_clamped = false;        // C_mD < 1/2, i.e. B_bt < 0
  bool bottom_coefficient_clamped = false;  // C_wb <= 0 or >= 1 (or outside the option limits)
  std::string message;                      // names each condition and the raw value; empty when ok()
  bool ok() const { return !deck_waterplane_clamped && !keel_breadth_clamped && !bottom_coefficient_clamped; }
};

// The fitted form. A value type; all lengths in metres.
class NasuHullForm {
 public:
  // From the particulars at the designed draft (3-2..3-4). Throws std::invalid_argument naming the field when
  // an input is out of range (non-positive, d > D, coefficient outside (0, 1], C_w < C_b).
  static NasuHullForm from_particulars(const NasuHullParticulars& particulars,
                                       const NasuHullOptions& options = {});
  // From the coefficients already at the deck (C_bD, C_wD, C_mD): lets a caller reproduce a hand computation
  // with rounded coefficients (Nasu's fig. 3-7). Same validation and fallback.
  static NasuHullForm from_deck_coefficients(double length_pp_m, double breadth_m, double depth_m,
                                             double block_coefficient_deck,
                                             double waterplane_coefficient_deck,
                                             double midship_coefficient_deck,
                                             const NasuHullOptions& options = {});

  double length_pp_m() const { return length_m_; }
  double breadth_m() const { return breadth_m_; }
  double depth_m() const { return depth_m_; }
  // Raw extrapolated coefficients (before any clamp) and the values used (after the fallback).
  double vertical_prismatic_coefficient() const {
    return c_vp_;
  }                                         // C_vp = C_b/C_w (0 if built from deck coefficients)
  double exponent_p() const { return p_; }  // p = 1/C_vp - 1
  double block_coefficient_deck() const { return c_bd_; }  // C_bD
  double waterplane_coefficient_deck_raw() const { return c_wd_raw_; }
  double waterplane_coefficient_deck() const { return c_wd_; }  // C_wD used
  double midship_coefficient_deck_raw() const { return c_md_raw_; }
  double midship_coefficient_deck() const { return c_md_; }  // C_mD used
  double bottom_coefficient_raw() const { return c_wb_raw_; }
  double bottom_coefficient() const { return c_wb_; }  // C_wb used
  double deck_exponent_n() const { return n_; }
  double bottom_exponent_r() const { return r_; }
  double keel_breadth_m() const { return b_bt_; }  // B_bt (m), full flat-bottom breadth at midships
  const NasuHullValidity& validity() const { return validity_; }

  // Deck half-breadth Y_dk (m) at x_m from midships (positive forward or aft; 0 beyond |x| > L/2).
  double half_breadth_at_deck(double x_m) const;
  // Keel (flat bottom) half-breadth Y_bt (m) at x_m from midships (0 beyond |x| > L/2).
  double half_breadth_at_keel(double x_m) const;
  // Half-breadth (m) of the trapezoidal section at x_m from midships and height_above_keel_m above the
  // baseline (0 = keel, D = deck; clamped into [0, D]). The waterline of the designed draft is at height d.
  double half_breadth(double x_m, double height_above_keel_m) const;
  // The same at depth_below_deck_m below the deck (Nasu's Z: 0 = deck, D = keel), Y_sd = Y_dk + (Y_bt - Y_dk)
  // Z/D.
  double half_breadth_below_deck(double x_m, double depth_below_deck_m) const;
  // Volume of the model below the deck C_bD L B D (m^3) (with the coefficients used).
  double volume_to_deck_m3() const;

 private:
  NasuHullForm() = default;
  static NasuHullForm build(double length_m, double breadth_m, double depth_m, double c_bd, double c_wd_raw,
                            double c_md_raw, const NasuHullOptions& options);
  double length_m_ = 0, breadth_m_ = 0, depth_m_ = 0;
  double c_vp_ = 0, p_ = 0, c_bd_ = 0, c_wd_raw_ = 0, c_wd_ = 0, c_md_raw_ = 0, c_md_ = 0, c_wb_raw_ = 0,
         c_wb_ = 0;
  double n_ = 0, r_ = 0, b_bt_ = 0;
  NasuHullValidity validity_;
};

// Thin shell of uniform surface density (Nasu 1991, section 3.2.2). Areas in m^2, second moments of area
// about the longitudinal axis in m^4 (multiply by the surface density kg/m^2 for kg m^2).
struct NasuShellProperties {
  double side_area_m2 = 0;          // S_sd, both sides, full length (3-8)
  double deck_area_m2 = 0;          // S_dk = C_wD L B
  double bottom_area_m2 = 0;        // S_bt = C_wb L B_bt
  double total_area_m2 = 0;         // S_h
  double side_inertia_m4 = 0;       // I_sd about the deck-level centreline X axis (3-9)
  double deck_inertia_m4 = 0;       // I_dk = (L B^3/4)(n/(n+1) - 2n/(2n+1) + n/(3n+1))
  double bottom_inertia_m4 = 0;     // I_bt about the bottom's own centreline (same form with B_bt, r)
  double inertia_deck_axis_m4 = 0;  // I_x = I_sd + I_dk + I_bt + D^2 S_bt
  double og_m = 0;                  // OG, the shell centroid below the deck (m)
  double kg_m = 0;                  // KG_h = D - OG, above the keel (m)
  double kappa_over_B_sq = 0;       // (kappa_h/B)^2 = I_x/(S_h B^2) - (OG/B)^2
};
// Evaluates the shell integrals. The side integrals use Gauss-Legendre in Z and, in X, a substitution that
// removes the integrable singularity of the slope term at midships (r < 1) and at the ends (n, r < 1).
NasuShellProperties nasu_thin_shell(const NasuHullForm& form);

// One superstructure block (a deckhouse or a forecastle replaced by a box, section 3.3): a roof and four
// walls, no floor (the deck belongs to the hull). Lengths in metres.
struct SuperstructureBox {
  double length_m = 0;           // l, fore-and-aft (m), > 0
  double breadth_m = 0;          // b, athwartships (m), > 0
  double height_m = 0;           // h, wall height (m), > 0
  double base_above_keel_m = 0;  // height of the box's floor above the baseline (m), >= 0
};
struct SuperstructureProperties {
  double horizontal_area_m2 = 0;   // A_h = sum l b (roofs)
  double vertical_area_m2 = 0;     // A_v = sum 2 h (l + b) (walls)
  double kg_m = 0;                 // KG_s above the keel (m)
  double inertia_baseline_m4 = 0;  // I_h + I_v about the baseline (m^4)
  double kappa_over_B_sq = 0;      // (kappa_s/B)^2 = (I_h + I_v)/(B^2 (A_h + A_v)) - (KG_s/B)^2
};
// Nasu's thin-plate superstructure. Throws std::invalid_argument for an empty list or a bad box (index
// named).
SuperstructureProperties superstructure_thin_plate(const std::vector<SuperstructureBox>& boxes,
                                                   double ship_breadth_m);

}  // namespace hydro
