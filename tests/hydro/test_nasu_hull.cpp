// Nasu's parametric main hull and thin-shell model (Nasu 1991, section 3.2) and the thin-plate superstructure
// (section 3.3): the worked example of fig. 3-7, analytic surfaces, the breakdown fallback, and the
// thin-shell (kappa_h/B)^2 and KG_h against the thesis' columns for its 22 car ferries.
#include "hydro/nasu_hull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hydro/csv.hpp"
#include "hydro/kappa.hpp"

namespace hydro {
namespace {

const std::string kFerries = std::string(SHIPSIM_HYDRO_DATA_DIR) + "/nasu_car_ferries.csv";

// Fig. 3-7: L 53.0, B 9.50, D 4.00, d 2.72, C_b .540, C_m .886, C_w .757.
NasuHullParticulars fig_3_7() { return {53.0, 9.50, 4.00, 2.72, 0.540, 0.757, 0.886}; }

bool all_finite(const NasuShellProperties& s) {
  for (double v :
       {s.side_area_m2, s.deck_area_m2, s.bottom_area_m2, s.total_area_m2, s.side_inertia_m4,
        s.deck_inertia_m4, s.bottom_inertia_m4, s.inertia_deck_axis_m4, s.og_m, s.kg_m, s.kappa_over_B_sq}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

TEST(NasuHull, WorkedExampleFig37DeckCoefficientsToThePrintedDigits) {
  const NasuHullForm form = NasuHullForm::from_particulars(fig_3_7());
  EXPECT_TRUE(form.validity().ok()) << form.validity().message;
  // Printed to three decimals: half a unit of the last digit.
  EXPECT_NEAR(form.vertical_prismatic_coefficient(), 0.713, 0.0005);
  EXPECT_NEAR(form.waterplane_coefficient_deck(), 0.884, 0.0005);
  EXPECT_NEAR(form.midship_coefficient_deck(), 0.922, 0.0005);
  EXPECT_NEAR(form.block_coefficient_deck(), 0.631, 0.0005);
}

TEST(NasuHull, WorkedExampleFig37ShapeFromTheRoundedCoefficients) {
  // The thesis carries the rounded C_wD .884, C_mD .922, C_bD .631 into the next steps; from those the
  // printed n, B_bt, C_wb and r follow to their printed digits.
  const NasuHullForm form = NasuHullForm::from_deck_coefficients(53.0, 9.50, 4.00, 0.631, 0.884, 0.922);
  EXPECT_TRUE(form.validity().ok());
  EXPECT_NEAR(form.deck_exponent_n(), 7.62, 0.005);
  EXPECT_NEAR(form.keel_breadth_m(), 8.02, 0.005);
  EXPECT_NEAR(form.bottom_coefficient(), 0.448, 0.0005);
  EXPECT_NEAR(form.bottom_exponent_r(), 0.81, 0.005);
  // Unrounded, the same quantities differ only by the propagated rounding (n 7.613, B_bt 8.027, C_wb 0.4463).
  const NasuHullForm exact = NasuHullForm::from_particulars(fig_3_7());
  EXPECT_NEAR(exact.deck_exponent_n(), 7.62, 0.01);
  EXPECT_NEAR(exact.keel_breadth_m(), 8.02, 0.01);
  EXPECT_NEAR(exact.bottom_coefficient(), 0.448, 0.002);
  EXPECT_NEAR(exact.bottom_exponent_r(), 0.81, 0.005);
}

TEST(NasuHull, HalfBreadthsFollowTheDeckAndKeelLines) {
  const NasuHullForm form = NasuHullForm::from_particulars(fig_3_7());
  const double b_bt = form.keel_breadth_m();
  EXPECT_DOUBLE_EQ(form.half_breadth_at_deck(0.0), 4.75);
  EXPECT_DOUBLE_EQ(form.half_breadth_at_keel(0.0), 0.5 * b_bt);
  EXPECT_DOUBLE_EQ(form.half_breadth_at_deck(26.5), 0.0);
  EXPECT_DOUBLE_EQ(form.half_breadth_at_keel(-30.0), 0.0);
  // Fig. 3-7's deck line at X = 13.25 m (x = 1/2): 4.75 (1 - 0.5^n).
  EXPECT_NEAR(form.half_breadth_at_deck(13.25), 4.75 * (1 - std::pow(0.5, form.deck_exponent_n())), 1e-12);
  EXPECT_DOUBLE_EQ(form.half_breadth_at_deck(-13.25), form.half_breadth_at_deck(13.25));
  // Trapezoid: linear in height between keel (0) and deck (D); below/above are clamped.
  const double x = 10.0;
  const double mid = 0.5 * (form.half_breadth_at_deck(x) + form.half_breadth_at_keel(x));
  EXPECT_NEAR(form.half_breadth(x, 2.0), mid, 1e-12);
  EXPECT_NEAR(form.half_breadth_below_deck(x, 2.0), mid, 1e-12);
  EXPECT_DOUBLE_EQ(form.half_breadth(x, 4.0), form.half_breadth_at_deck(x));
  EXPECT_DOUBLE_EQ(form.half_breadth(x, -1.0), form.half_breadth_at_keel(x));
  // The volume of the surface (midpoint rule over the half-breadth) is C_bD L B D, the fitting condition.
  const int nx = 4000, nz = 40;
  double volume_m3 = 0;
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nz; ++k) {
      volume_m3 += form.half_breadth((i + 0.5) * 26.5 / nx, (k + 0.5) * 4.0 / nz);
    }
  }
  volume_m3 *= 4.0 * (26.5 / nx) * (4.0 / nz);
  const double expected_m3 = form.block_coefficient_deck() * 53.0 * 9.5 * 4.0;
  EXPECT_NEAR(volume_m3, expected_m3, 1e-3 * expected_m3);
  EXPECT_NEAR(form.volume_to_deck_m3(), expected_m3, 1e-9 * expected_m3);
}

TEST(NasuShell, VerticalStraightSidesGiveTheClosedForm) {
  // n = r = 1 and B_bt = B: each quarter side is a vertical rectangle D x sqrt((L/2)^2 + (B/2)^2).
  const double L = 40, B = 10, D = 5;
  const NasuHullForm form = NasuHullForm::from_deck_coefficients(L, B, D, 0.5, 0.5, 1.0);
  ASSERT_NEAR(form.deck_exponent_n(), 1.0, 1e-12);
  ASSERT_NEAR(form.bottom_exponent_r(), 1.0, 1e-12);
  const NasuShellProperties s = nasu_thin_shell(form);
  const double slant = std::hypot(L / 2, B / 2);
  EXPECT_NEAR(s.side_area_m2, 4 * D * slant, 1e-9 * s.side_area_m2);
  // I_sd = 4 D slant (D^2/3 + B^2/12): Z^2 over the depth, Y = (B/2)(1 - x) along the side.
  EXPECT_NEAR(s.side_inertia_m4, 4 * D * slant * (D * D / 3 + B * B / 12), 1e-9 * s.side_inertia_m4);
  // Deck: a rhombus L x B, I = L B^3 / 48 about its long axis, matching (L B^3/4)(1/2 - 2/3 + 1/4).
  EXPECT_NEAR(s.deck_area_m2, 0.5 * L * B, 1e-12);
  EXPECT_NEAR(s.deck_inertia_m4, L * B * B * B / 48, 1e-9);
  EXPECT_NEAR(s.bottom_inertia_m4, L * B * B * B / 48, 1e-9);
  // Two equal plates D apart and a side centred at D/2: the centroid is at D/2.
  EXPECT_NEAR(s.og_m, 0.5 * D, 1e-12);
  EXPECT_NEAR(s.kg_m, 0.5 * D, 1e-12);
}

TEST(NasuShell, SingularSlopeAtMidshipsIsIntegratedAccurately) {
  // n = r = 2/3 (C_wD = C_wb = 0.4) and B_bt = B: vertical sides along y = (B/2)(1 - x^(2/3)), whose slope is
  // infinite at midships. Reference: the arc length written as an integral over y, which is regular.
  const double L = 60, B = 12, D = 4;
  const NasuHullForm form = NasuHullForm::from_deck_coefficients(L, B, D, 0.4, 0.4, 1.0);
  ASSERT_NEAR(form.bottom_exponent_r(), 2.0 / 3.0, 1e-12);
  const int steps = 200000;
  double arc_m = 0;
  for (int i = 0; i < steps; ++i) {
    const double y = (i + 0.5) * (B / 2) / steps;
    // X(y) = (L/2)(1 - 2y/B)^(3/2), dX/dy = -(3L/(2B)) (1 - 2y/B)^(1/2).
    const double dxdy = 1.5 * L / B * std::sqrt(1 - 2 * y / B);
    arc_m += std::sqrt(1 + dxdy * dxdy) * (B / 2) / steps;
  }
  const NasuShellProperties s = nasu_thin_shell(form);
  EXPECT_NEAR(s.side_area_m2, 4 * D * arc_m, 1e-6 * s.side_area_m2);
}

TEST(NasuShell, DeckInertiaClosedFormMatchesANumericalSum) {
  const NasuHullForm form = NasuHullForm::from_particulars(fig_3_7());
  const NasuShellProperties s = nasu_thin_shell(form);
  // 4 * integral over X of Y_dk^3 / 3 (a strip of half-breadth Y about the centreline).
  const int steps = 200000;
  double inertia_m4 = 0, area_m2 = 0;
  for (int i = 0; i < steps; ++i) {
    const double x = (i + 0.5) * 26.5 / steps;
    const double y = form.half_breadth_at_deck(x);
    inertia_m4 += 4 * y * y * y / 3 * 26.5 / steps;
    area_m2 += 4 * y * 26.5 / steps;
  }
  EXPECT_NEAR(s.deck_inertia_m4, inertia_m4, 1e-6 * inertia_m4);
  EXPECT_NEAR(s.deck_area_m2, area_m2, 1e-6 * area_m2);
  EXPECT_TRUE(all_finite(s));
}

TEST(NasuShell, FerriesAgreeWithTheThesisColumns) {
  // Thin-shell model at each ferry's designed draft and coefficients against the printed
  // hull_kappa_over_B_sq and hull_KG_m. The bar is 15 % for every ship. Reached: (kappa_h/B)^2 is low by
  // 3.2 .. 9.2 % (mean |error| 6.65 %) and KG_h high by 0.8 .. 8.4 % (mean 4.66 %), with the same sign for
  // all 22 ships: a systematic difference, not scatter. The thesis' printed area column shows the same bias
  // (its shell is 2 .. 15 % larger than the model's S_h/4). The model here is the thesis' equations as
  // written, integrated to convergence; the thesis integrated a coarse Simpson grid, and its deck for the
  // five ships with C_wD >= 1 (nos. 1, 2, 4, 8, 19) cannot have come from eq. 3-3 (we clamp C_wD to 0.99
  // there).
  const CsvTable table = CsvTable::read_file(kFerries);
  const auto col = [&table](const char* name) { return table.require_column(name); };
  double sum_kappa = 0, worst_kappa = 0, sum_kg = 0, worst_kg = 0;
  int clamped = 0;
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    const NasuHullParticulars p{table.number(row, col("L_m")), table.number(row, col("B_m")),
                                table.number(row, col("D_m")), table.number(row, col("d_m")),
                                table.number(row, col("Cb")),  table.number(row, col("Cw")),
                                table.number(row, col("Cm"))};
    const NasuHullForm form = NasuHullForm::from_particulars(p);
    if (!form.validity().ok()) ++clamped;
    const NasuShellProperties s = nasu_thin_shell(form);
    ASSERT_TRUE(all_finite(s)) << "ship " << row + 1;
    const double e_kappa = s.kappa_over_B_sq / table.number(row, col("hull_kappa_over_B_sq")) - 1.0;
    const double e_kg = s.kg_m / table.number(row, col("hull_KG_m")) - 1.0;
    EXPECT_LT(std::abs(e_kappa), 0.15) << "ship " << row + 1;
    EXPECT_LT(std::abs(e_kg), 0.15) << "ship " << row + 1;
    EXPECT_LT(e_kappa, -0.03) << "ship " << row + 1;  // the systematic sign
    EXPECT_GT(e_kg, 0.005) << "ship " << row + 1;
    sum_kappa += std::abs(e_kappa);
    worst_kappa = std::max(worst_kappa, std::abs(e_kappa));
    sum_kg += std::abs(e_kg);
    worst_kg = std::max(worst_kg, std::abs(e_kg));
  }
  EXPECT_EQ(clamped, 5);
  EXPECT_NEAR(100 * sum_kappa / 22, 6.65, 0.1);
  EXPECT_LT(100 * worst_kappa, 9.3);
  EXPECT_NEAR(100 * sum_kg / 22, 4.66, 0.1);
  EXPECT_LT(100 * worst_kg, 8.5);
}

TEST(NasuHull, BreakdownIsFlaggedWithAFiniteFallbackNeverNaN) {
  // Ferry 19: C_w .950 extrapolates to C_wD = 1.13 at the deck.
  const NasuHullForm full = NasuHullForm::from_particulars({40.6, 10.9, 3.7, 2.77, 0.590, 0.950, 0.920});
  EXPECT_GT(full.waterplane_coefficient_deck_raw(), 1.0);
  EXPECT_TRUE(full.validity().deck_waterplane_clamped);
  EXPECT_FALSE(full.validity().keel_breadth_clamped);
  EXPECT_NE(full.validity().message.find("C_wD"), std::string::npos) << full.validity().message;
  EXPECT_DOUBLE_EQ(full.waterplane_coefficient_deck(), 0.99);
  EXPECT_NEAR(full.deck_exponent_n(), 99.0, 1e-9);
  EXPECT_TRUE(all_finite(nasu_thin_shell(full)));
  // C_wb <= 0: a bottom finer than nothing.
  const NasuHullForm fine = NasuHullForm::from_deck_coefficients(50, 10, 4, 0.30, 0.80, 0.90);
  EXPECT_LE(fine.bottom_coefficient_raw(), 0.0);
  EXPECT_TRUE(fine.validity().bottom_coefficient_clamped);
  EXPECT_NE(fine.validity().message.find("C_wb"), std::string::npos);
  EXPECT_TRUE(all_finite(nasu_thin_shell(fine)));
  // C_wb >= 1: a bottom fuller than a rectangle.
  const NasuHullForm box = NasuHullForm::from_deck_coefficients(50, 10, 4, 0.95, 0.90, 0.95);
  EXPECT_GE(box.bottom_coefficient_raw(), 1.0);
  EXPECT_TRUE(box.validity().bottom_coefficient_clamped);
  EXPECT_TRUE(std::isfinite(box.bottom_exponent_r()));
  EXPECT_TRUE(all_finite(nasu_thin_shell(box)));
  // C_mD < 1/2 (B_bt < 0): a deep V section; clamped to a knife-edge keel, the bottom has no area.
  const NasuHullForm vee = NasuHullForm::from_particulars({30, 8, 4, 4, 0.30, 0.60, 0.40});
  EXPECT_TRUE(vee.validity().keel_breadth_clamped);
  EXPECT_NE(vee.validity().message.find("B_bt"), std::string::npos);
  EXPECT_DOUBLE_EQ(vee.keel_breadth_m(), 0.0);
  const NasuShellProperties vs = nasu_thin_shell(vee);
  EXPECT_TRUE(all_finite(vs));
  EXPECT_DOUBLE_EQ(vs.bottom_area_m2, 0.0);
  EXPECT_TRUE(std::isfinite(vee.half_breadth(5.0, 1.0)));
}

TEST(NasuHull, RejectsBadParticularsNamingTheField) {
  NasuHullParticulars p = fig_3_7();
  p.draft_m = 5.0;  // deeper than the deck
  try {
    (void)NasuHullForm::from_particulars(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("draft_m"), std::string::npos) << e.what();
  }
  p = fig_3_7();
  p.block_coefficient = 1.2;
  EXPECT_THROW((void)NasuHullForm::from_particulars(p), std::invalid_argument);
  p = fig_3_7();
  p.waterplane_coefficient = 0.5;  // below C_b
  EXPECT_THROW((void)NasuHullForm::from_particulars(p), std::invalid_argument);
}

// Second moment of the box plates about the baseline's longitudinal axis by brute-force summation of small
// patches, integral of (y^2 + z^2) dA (z above the keel), and the plates' first moment and area.
struct PlateSums {
  double area = 0, first = 0, second = 0;
};
PlateSums sum_box_plates(const SuperstructureBox& box) {
  PlateSums s;
  const int n = 400;
  const double l = box.length_m, b = box.breadth_m, h = box.height_m, z0 = box.base_above_keel_m;
  // Roof: y over the breadth, at z0 + h, times l.
  for (int i = 0; i < n; ++i) {
    const double y = -b / 2 + (i + 0.5) * b / n, z = z0 + h, da = l * b / n;
    s.area += da;
    s.first += z * da;
    s.second += (y * y + z * z) * da;
  }
  for (int i = 0; i < n; ++i) {
    const double z = z0 + (i + 0.5) * h / n;
    // Two longitudinal walls at y = +-b/2: strips l * dz.
    const double da_long = 2 * l * h / n;
    s.area += da_long;
    s.first += z * da_long;
    s.second += (b * b / 4 + z * z) * da_long;
    // Two transverse walls: a grid over y.
    for (int j = 0; j < n; ++j) {
      const double y = -b / 2 + (j + 0.5) * b / n, da = 2 * (b / n) * (h / n);
      s.area += da;
      s.first += z * da;
      s.second += (y * y + z * z) * da;
    }
  }
  return s;
}

TEST(NasuSuperstructure, ThinPlateBoxesMatchABruteForcePlateSum) {
  const std::vector<SuperstructureBox> boxes = {{30.0, 9.0, 2.6, 4.0}, {12.0, 7.0, 2.4, 6.6}};
  const SuperstructureProperties s = superstructure_thin_plate(boxes, 10.0);
  PlateSums total;
  for (const auto& box : boxes) {
    const PlateSums one = sum_box_plates(box);
    total.area += one.area;
    total.first += one.first;
    total.second += one.second;
  }
  EXPECT_NEAR(s.horizontal_area_m2, 30 * 9 + 12 * 7, 1e-9);
  EXPECT_NEAR(s.vertical_area_m2, 2 * 2.6 * 39 + 2 * 2.4 * 19, 1e-9);
  EXPECT_NEAR(s.horizontal_area_m2 + s.vertical_area_m2, total.area, 1e-9 * total.area);
  EXPECT_NEAR(s.kg_m, total.first / total.area, 1e-9);
  EXPECT_NEAR(s.inertia_baseline_m4, total.second, 1e-5 * total.second);
  const double kg = total.first / total.area;
  EXPECT_NEAR(s.kappa_over_B_sq, total.second / (100 * total.area) - kg * kg / 100, 1e-5);
  EXPECT_THROW(superstructure_thin_plate({}, 10.0), std::invalid_argument);
  EXPECT_THROW(superstructure_thin_plate({{10, 0, 2, 4}}, 10.0), std::invalid_argument);
}

TEST(NasuComposition, HullShellPlusSuperstructureEqualsTheWholeThinPlateStructure) {
  // (3-1) with weights = plate areas (uniform density) is the whole structure's radius of gyration.
  const NasuShellProperties hull = nasu_thin_shell(NasuHullForm::from_particulars(fig_3_7()));
  const SuperstructureProperties sup = superstructure_thin_plate({{20.0, 8.0, 2.5, 4.0}}, 9.5);
  const double a_sup = sup.horizontal_area_m2 + sup.vertical_area_m2;
  const double composed = kappa_over_B_composed_sq({hull.total_area_m2, hull.kg_m, hull.kappa_over_B_sq},
                                                   {a_sup, sup.kg_m, sup.kappa_over_B_sq}, 9.5);
  // Direct: both second moments about the baseline, then about the common centroid.
  const double hull_baseline =
      hull.total_area_m2 * (hull.kappa_over_B_sq * 9.5 * 9.5 + hull.kg_m * hull.kg_m);
  const double area = hull.total_area_m2 + a_sup;
  const double kg = (hull.total_area_m2 * hull.kg_m + a_sup * sup.kg_m) / area;
  const double direct =
      (hull_baseline + sup.inertia_baseline_m4) / (area * 9.5 * 9.5) - kg * kg / (9.5 * 9.5);
  EXPECT_NEAR(composed, direct, 1e-12);
}

}  // namespace
}  // namespace hydro
