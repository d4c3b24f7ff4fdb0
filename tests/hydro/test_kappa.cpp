// Kappa estimators (Nasu 1991; docs/physics.md#kappa-estimators): the regression (4-1) over the thesis'
// 22 car ferries, the closed forms at hand-computed points, Kato's f scaling and limits, Nasu's composition.
#include "hydro/kappa.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hydro/csv.hpp"

namespace hydro {
namespace {

const std::string kFerries = std::string(SHIPSIM_HYDRO_DATA_DIR) + "/nasu_car_ferries.csv";

TEST(KappaImo, MatchesTheFormulaAtAHandComputedShip) {
  // L 100 m, B 16 m, d 6 m: 0.373 + 0.023 * 16/6 - 0.00043 * 100 = 0.391333...
  EXPECT_NEAR(kappa_over_B_imo(100.0, 16.0, 6.0), 0.3913333, 1e-6);
  EXPECT_THROW(kappa_over_B_imo(100.0, 16.0, 0.0), std::invalid_argument);
}

TEST(KappaNasu, FerryRegressionReproducesTheThesisAccuracyWithTheTestDraft) {
  const CsvTable table = CsvTable::read_file(kFerries);
  ASSERT_EQ(table.row_count(), 22u);
  const auto col = [&table](const char* name) { return table.require_column(name); };
  double sum = 0, worst = 0;
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    const double estimate = kappa_over_B_nasu_ferry_sq(
        table.number(row, col("hull_kappa_over_B_sq")), table.number(row, col("super_kappa_over_B_sq")),
        table.number(row, col("B_m")), table.number(row, col("test_d_m")));
    const double error = std::abs(estimate / table.number(row, col("kappa_over_B_sq")) - 1.0);
    sum += error;
    worst = std::max(worst, error);
    EXPECT_NEAR(kappa_over_B_nasu_ferry(table.number(row, col("hull_kappa_over_B_sq")),
                                        table.number(row, col("super_kappa_over_B_sq")),
                                        table.number(row, col("B_m")), table.number(row, col("test_d_m"))),
                std::sqrt(estimate), 1e-12);
  }
  // The thesis: mean |error| 3.36 %, max 8.6 % in (kappa/B)^2 (its rounded table gives 3.28 % and 8.63 %).
  EXPECT_NEAR(100.0 * sum / 22.0, 3.3, 0.1);
  EXPECT_NEAR(100.0 * worst, 8.6, 0.1);
}

TEST(KappaNasu, PassengerRegressionAtAHandComputedShip) {
  // L 120 m, B 20 m, d 5 m: 0.141 + 0.0164 * 4 - 0.0004 * 120 = 0.1586.
  EXPECT_NEAR(kappa_over_B_nasu_passenger_sq(120.0, 20.0, 5.0), 0.1586, 1e-12);
  EXPECT_NEAR(kappa_over_B_nasu_passenger(120.0, 20.0, 5.0), std::sqrt(0.1586), 1e-12);
  // Ferry (4-1) at a hand point: -0.022 + 0.870*0.11 + 0.6835*0.25 - 0.0097*5 = 0.196075.
  EXPECT_NEAR(kappa_over_B_nasu_ferry_sq(0.11, 0.25, 12.0, 2.4), 0.196075, 1e-12);
  // A negative (kappa/B)^2 is an error, not a NaN.
  EXPECT_THROW(kappa_over_B_nasu_ferry(0.01, 0.0, 20.0, 1.0), std::domain_error);
}

KatoInputs kato_ship() {
  KatoInputs in;
  in.length_pp_m = 100;
  in.breadth_m = 16;
  in.depth_m = 9;
  in.draft_m = 6;
  in.block_coefficient = 0.7;
  in.upper_deck_area_coefficient = 0.85;
  in.superstructure_lateral_area_m2 = 400;
  return in;
}

TEST(KappaKato, ScalesWithTheShipTypeFactor) {
  KatoInputs in = kato_ship();
  const double passenger = kappa_over_B_kato_sq(in);
  // H = 9 + 400/100 = 13: bracket = 0.7*0.85 + 1.10*0.85*0.3*(13/6 - 2.2) + (13/16)^2.
  const double bracket = 0.595 + 0.2805 * (13.0 / 6.0 - 2.2) + (13.0 / 16.0) * (13.0 / 16.0);
  EXPECT_NEAR(passenger, 0.125 * bracket, 1e-12);
  in.ship_type = KatoShipType::kTanker;
  EXPECT_NEAR(kappa_over_B_kato_sq(in) / passenger, 0.138 / 0.125, 1e-12);
  in.ship_type = KatoShipType::kBonitoTunaFishing;
  EXPECT_NEAR(kappa_over_B_kato_sq(in) / passenger, 0.200 / 0.125, 1e-12);
  in.ship_type = KatoShipType::kWhaler;
  EXPECT_NEAR(kappa_over_B_kato(in), std::sqrt(0.177 * bracket), 1e-12);
}

TEST(KappaKato, LimitsOfTheReconstruction) {
  // Superstructure area only enters through H = D + A/L: A is equivalent to a deeper hull.
  KatoInputs with_area = kato_ship();
  KatoInputs deeper = kato_ship();
  deeper.depth_m += deeper.superstructure_lateral_area_m2 / deeper.length_pp_m;
  deeper.superstructure_lateral_area_m2 = 0;
  EXPECT_NEAR(kappa_over_B_kato_sq(with_area), kappa_over_B_kato_sq(deeper), 1e-12);
  // A box (C_b = 1) loses the depth/draft term: (kappa/B)^2 = f (C_u + (H/B)^2).
  KatoInputs box = kato_ship();
  box.block_coefficient = 1.0;
  EXPECT_NEAR(kappa_over_B_kato_sq(box), 0.125 * (0.85 + (13.0 / 16.0) * (13.0 / 16.0)), 1e-12);
  // A non-positive bracket is outside the formula: domain_error, never NaN.
  KatoInputs odd = kato_ship();
  odd.block_coefficient = 0.3;
  odd.upper_deck_area_coefficient = 1.0;
  odd.depth_m = 6;
  odd.superstructure_lateral_area_m2 = 0;
  odd.breadth_m = 60;
  EXPECT_THROW(kappa_over_B_kato(odd), std::domain_error);
  odd.upper_deck_area_coefficient = 0;
  EXPECT_THROW(kappa_over_B_kato(odd), std::invalid_argument);
}

TEST(KappaComposition, IsTheParallelAxisTheoremAboutTheCommonCentre) {
  const double breadth_m = 10;
  const RollInertiaPart hull{3.0, 2.0, 0.10};
  const RollInertiaPart superstructure{1.0, 6.0, 0.20};
  // Direct: I about the common G, W = 4, KG = (3*2 + 1*6)/4 = 3.
  const double i_direct = 3.0 * (0.10 * 100 + 1.0) + 1.0 * (0.20 * 100 + 9.0);
  EXPECT_NEAR(kappa_over_B_composed_sq(hull, superstructure, breadth_m), i_direct / (4.0 * 100.0), 1e-12);
  // No superstructure: the hull's own value.
  EXPECT_NEAR(kappa_over_B_composed_sq(hull, {0.0, 6.0, 0.20}, breadth_m), 0.10, 1e-12);
  EXPECT_THROW(kappa_over_B_composed_sq({0.0, 2.0, 0.1}, superstructure, breadth_m), std::invalid_argument);
}

}  // namespace
}  // namespace hydro
