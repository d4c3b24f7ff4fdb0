// The fleet kappa processing (hydro/kappa_fleet.hpp) called directly: Nasu's regression (4-1) and the
// thin-shell hull over the thesis' 22 car ferries to the accuracy the README states, one ship's estimate
// against the closed forms, and the errors for missing columns, bad cells and measured values.
#include "hydro/kappa_fleet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "hydro/csv.hpp"
#include "hydro/kappa.hpp"

namespace hydro {
namespace {

const std::string kFerries = std::string(SHIPSIM_HYDRO_DATA_DIR) + "/nasu_car_ferries.csv";

// The regression (4-1) with the measured hull and superstructure (kappa/B)^2 at the rolling-test draft:
// the thesis prints mean |error| 3.36 %, max 8.6 %; its rounded table gives 3.28 % and 8.63 % (README).
TEST(KappaFleet, NasuFerryRegressionOverTheThesisFleet) {
  const FleetKappa fleet = estimate_fleet_kappa(CsvTable::read_file(kFerries), KappaMethod::kNasuFerry);
  ASSERT_EQ(fleet.ships.size(), 22u);
  EXPECT_EQ(fleet.measured_column, "kappa_over_B_sq");
  EXPECT_TRUE(fleet.has_measured);
  ASSERT_TRUE(fleet.mean_abs_rel_error && fleet.max_abs_rel_error);
  EXPECT_NEAR(100 * *fleet.mean_abs_rel_error, 3.28, 0.005);
  EXPECT_NEAR(100 * *fleet.max_abs_rel_error, 8.63, 0.005);
  // Each ship's error is its estimate against its measured value; the estimate is (4-1) itself.
  const CsvTable table = CsvTable::read_file(kFerries);
  const auto col = [&table](const char* name) { return table.require_column(name); };
  double sum = 0;
  for (std::size_t row = 0; row < fleet.ships.size(); ++row) {
    const FleetShip& ship = fleet.ships[row];
    EXPECT_EQ(ship.id, table.cell(row, col("no")));
    const double expected = kappa_over_B_nasu_ferry_sq(
        table.number(row, col("hull_kappa_over_B_sq")), table.number(row, col("super_kappa_over_B_sq")),
        table.number(row, col("B_m")), table.number(row, col("test_d_m")));
    EXPECT_DOUBLE_EQ(ship.estimate.kappa_over_B_sq, expected);
    EXPECT_FALSE(ship.estimate.form.has_value());  // the hull's (kappa_h/B)^2 is given: no shell computed
    ASSERT_TRUE(ship.measured_kappa_over_B_sq && ship.rel_error);
    EXPECT_DOUBLE_EQ(*ship.measured_kappa_over_B_sq, table.number(row, col("kappa_over_B_sq")));
    EXPECT_DOUBLE_EQ(*ship.rel_error, expected / *ship.measured_kappa_over_B_sq - 1);
    sum += std::abs(*ship.rel_error);
  }
  EXPECT_DOUBLE_EQ(*fleet.mean_abs_rel_error, sum / 22);
}

// Nasu's thin shell against the printed hull (kappa_h/B)^2: mean |error| 6.65 %, max 9.17 % (test_nasu_hull).
TEST(KappaFleet, HullShellAgainstThePrintedHullValues) {
  const FleetKappa fleet = estimate_fleet_kappa(CsvTable::read_file(kFerries), KappaMethod::kHullShell);
  ASSERT_EQ(fleet.ships.size(), 22u);
  EXPECT_EQ(fleet.measured_column, "hull_kappa_over_B_sq");
  ASSERT_TRUE(fleet.mean_abs_rel_error && fleet.max_abs_rel_error);
  EXPECT_NEAR(100 * *fleet.mean_abs_rel_error, 6.65, 0.01);
  EXPECT_NEAR(100 * *fleet.max_abs_rel_error, 9.17, 0.01);
  for (const FleetShip& ship : fleet.ships) {
    ASSERT_TRUE(ship.estimate.form && ship.estimate.shell) << ship.id;
    EXPECT_DOUBLE_EQ(ship.estimate.kappa_over_B_sq, ship.estimate.shell->kappa_over_B_sq);
    EXPECT_LT(*ship.rel_error, 0)
        << ship.id;  // all low: the systematic difference of hydro/src/nasu_hull.cpp
  }
}

// One ship: IMO's closed form, with the test draft taking the designed draft's place when given.
TEST(KappaEstimate, OneShipByTheClosedFormAtTheConditionDraft) {
  KappaValues ship;
  ship.set(KappaInput::kLength, 100).set(KappaInput::kBreadth, 16).set(KappaInput::kDraft, 6);
  const KappaEstimate designed = estimate_kappa(KappaMethod::kImo, ship);
  EXPECT_DOUBLE_EQ(designed.kappa_over_B_sq, std::pow(kappa_over_B_imo(100, 16, 6), 2));
  EXPECT_EQ(designed.breadth_m, 16);
  EXPECT_FALSE(designed.form.has_value());
  ship.set(KappaInput::kTestDraft, 4);
  EXPECT_DOUBLE_EQ(estimate_kappa(KappaMethod::kImo, ship).kappa_over_B_sq,
                   std::pow(kappa_over_B_imo(100, 16, 4), 2));
  EXPECT_DOUBLE_EQ(estimate_kappa(KappaMethod::kNasuPassenger, ship).kappa_over_B_sq,
                   kappa_over_B_nasu_passenger_sq(100, 16, 4));
}

// Nasu's worked example (fig. 3-7) through the hull-shell method: the form and shell are returned.
TEST(KappaEstimate, HullShellReturnsTheFormAndShell) {
  KappaValues ship;
  ship.set(KappaInput::kLength, 53.0)
      .set(KappaInput::kBreadth, 9.5)
      .set(KappaInput::kDepth, 4.0)
      .set(KappaInput::kDraft, 2.72)
      .set(KappaInput::kBlockCoefficient, 0.540)
      .set(KappaInput::kWaterplaneCoefficient, 0.757)
      .set(KappaInput::kMidshipCoefficient, 0.886);
  const KappaEstimate e = estimate_kappa(KappaMethod::kHullShell, ship);
  ASSERT_TRUE(e.form && e.shell);
  EXPECT_NEAR(e.form->deck_exponent_n(), 7.62, 0.01);
  EXPECT_NEAR(e.kappa_over_B_sq, 0.1127, 0.0001);  // as test_cli_kappa's converged integral
}

// The first input the method needs and lacks is named; out-of-range particulars are hydro's errors.
TEST(KappaEstimate, MissingAndOutOfRangeInputs) {
  KappaValues ship;
  ship.set(KappaInput::kBreadth, 16);
  try {
    (void)estimate_kappa(KappaMethod::kImo, ship);
    FAIL() << "no throw";
  } catch (const KappaInputMissing& missing) {
    EXPECT_EQ(missing.input(), KappaInput::kDraft);
    EXPECT_EQ(missing.method(), KappaMethod::kImo);
  }
  KappaValues no_breadth;
  try {
    (void)estimate_kappa(KappaMethod::kKato, no_breadth);
    FAIL() << "no throw";
  } catch (const KappaInputMissing& missing) {
    EXPECT_EQ(missing.input(), KappaInput::kBreadth);  // every method needs B first
  }
  ship.set(KappaInput::kLength, 100).set(KappaInput::kDraft, -6);
  EXPECT_THROW((void)estimate_kappa(KappaMethod::kImo, ship), std::invalid_argument);
}

TEST(KappaFleet, TableErrorsNameTheFileLineAndColumn) {
  const auto message = [](const std::string& text, KappaMethod method) -> std::string {
    try {
      (void)estimate_fleet_kappa(CsvTable::parse(text, "fleet.csv"), method);
    } catch (const CsvError& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_EQ(message("no,L_m,d_m\n1,50,3\n", KappaMethod::kImo),
            "fleet.csv: missing column 'B_m' (needed by --method imo)");
  EXPECT_EQ(message("no,L_m,B_m,d_m\n1,50,10,-3\n", KappaMethod::kImo).rfind("fleet.csv:2: ", 0), 0u);
  EXPECT_EQ(message("no,L_m,B_m,d_m,kappa_over_B_sq\n1,50,10,3,0\n", KappaMethod::kImo),
            "fleet.csv:2: column 'kappa_over_B_sq': expected a number > 0, got '0'");
  EXPECT_NE(message("no,L_m,B_m,d_m\n1,50,wide,3\n", KappaMethod::kImo).find("'B_m'"), std::string::npos);
  // A column the method does not read may hold anything; without a measured column there is no error.
  const FleetKappa fleet =
      estimate_fleet_kappa(CsvTable::parse("L_m,B_m,d_m,Cb\n100,16,6,n/a\n", "fleet.csv"), KappaMethod::kImo);
  ASSERT_EQ(fleet.ships.size(), 1u);
  EXPECT_EQ(fleet.ships[0].id, "1");
  EXPECT_FALSE(fleet.has_measured);
  EXPECT_FALSE(fleet.mean_abs_rel_error.has_value());
  EXPECT_FALSE(fleet.ships[0].rel_error.has_value());
}

}  // namespace
}  // namespace hydro
