// `shipsim kappa` end to end: runs the built executable and checks its JSON for Nasu's worked example
// (fig. 3-7), the fleet summary line over the thesis' 22 car ferries, and exit code 2 on bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include "common/math.hpp"
#include "test_support/cli.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

const std::string kFerries = std::string(SHIPSIM_HYDRO_DATA_DIR) + "/nasu_car_ferries.csv";
using common::kPi;

using shipsim_test::CliRun;
using shipsim_test::run_shipsim;

std::string last_line(const std::string& text) {
  std::string line, last;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// Parses "mean_abs_rel_error=A max_abs_rel_error=B".
bool parse_summary(const std::string& line, double& mean, double& max) {
  return std::sscanf(line.c_str(), "mean_abs_rel_error=%lf max_abs_rel_error=%lf", &mean, &max) == 2;
}

const std::string kFig37 = "--L 53.0 --B 9.50 --D 4.00 --d 2.72 --Cb .540 --Cw .757 --Cm .886";

TEST(CliKappa, HullShellJsonForNasusWorkedExample) {
  const CliRun run = run_shipsim("kappa --method hull-shell " + kFig37 + " --GM 0.8 --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  // Fig. 3-7, printed to three figures (n, B_bt, C_wb carry the thesis' rounding of C_wD, C_mD, C_bD).
  EXPECT_NEAR(j.at("C_wD").get<double>(), 0.884, 0.0005);
  EXPECT_NEAR(j.at("C_mD").get<double>(), 0.922, 0.0005);
  EXPECT_NEAR(j.at("C_bD").get<double>(), 0.631, 0.0005);
  EXPECT_NEAR(j.at("n").get<double>(), 7.62, 0.01);
  EXPECT_NEAR(j.at("B_bt_m").get<double>(), 8.02, 0.01);
  EXPECT_NEAR(j.at("C_wb").get<double>(), 0.448, 0.002);
  EXPECT_NEAR(j.at("r").get<double>(), 0.81, 0.005);
  EXPECT_TRUE(j.at("form_valid").get<bool>());
  // The thin shell of this hull (our converged integral): (kappa_h/B)^2 0.1127, KG_h 2.445 m.
  const double k2 = j.at("kappa_h_over_B_sq").get<double>();
  EXPECT_NEAR(k2, 0.1127, 0.0001);
  EXPECT_NEAR(j.at("KG_h_m").get<double>(), 2.445, 0.001);
  EXPECT_NEAR(j.at("kappa_over_B").get<double>(), std::sqrt(k2), 1e-12);
  const double kappa_m = j.at("kappa_m").get<double>();
  EXPECT_NEAR(kappa_m, 9.5 * std::sqrt(k2), 1e-9);
  EXPECT_NEAR(j.at("roll_period_s").get<double>(), 2 * kPi * kappa_m / std::sqrt(9.81 * 0.8), 1e-9);
}

TEST(CliKappa, ImoJsonAndNoPeriodWithoutGm) {
  const CliRun run = run_shipsim("kappa --method imo --L 100 --B 16 --d 6 --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(run.output);
  EXPECT_NEAR(j.at("kappa_over_B").get<double>(), 0.373 + 0.023 * 16 / 6 - 0.043, 1e-12);
  EXPECT_NEAR(j.at("kappa_m").get<double>(), 16 * j.at("kappa_over_B").get<double>(), 1e-12);
  EXPECT_TRUE(j.at("roll_period_s").is_null());
}

TEST(CliKappa, FleetSummaryReproducesTheThesisAccuracy) {
  const CliRun run = run_shipsim("kappa --csv '" + kFerries + "' --method nasu-ferry");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  double mean = 0, max = 0;
  ASSERT_TRUE(parse_summary(last_line(run.output), mean, max)) << last_line(run.output);
  EXPECT_NEAR(100 * mean, 3.3, 0.1);
  EXPECT_NEAR(100 * max, 8.6, 0.1);
  // Header + 22 ships + summary.
  std::istringstream in(run.output);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 24);
  // --out writes the same text to a file (via a temporary file and rename).
  const std::string out_path = testing::TempDir() + "/kappa_fleet.csv";
  std::filesystem::remove(out_path);
  const CliRun to_file =
      run_shipsim("kappa --csv '" + kFerries + "' --method nasu-ferry --out '" + out_path + "'");
  ASSERT_EQ(to_file.exit_code, 0);
  std::ifstream file(out_path);
  std::stringstream contents;
  contents << file.rdbuf();
  EXPECT_EQ(contents.str(), run.output);
  // The hull-shell fleet: mean |error| against hull_kappa_over_B_sq 6.65 %, max 9.17 % (see test_nasu_hull).
  const CliRun shell = run_shipsim("kappa --csv '" + kFerries + "' --method hull-shell");
  ASSERT_EQ(shell.exit_code, 0);
  ASSERT_TRUE(parse_summary(last_line(shell.output), mean, max));
  EXPECT_NEAR(100 * mean, 6.65, 0.1);
  EXPECT_NEAR(100 * max, 9.17, 0.1);
}

TEST(CliKappa, BadOptionsExitWithTwoNamingTheOption) {
  CliRun run = run_shipsim("kappa --method imo --L 100 --B abc --d 6", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--B"), std::string::npos) << run.output;
  run = run_shipsim("kappa --method imo --L 100 --B 16", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--d"), std::string::npos) << run.output;
  run = run_shipsim("kappa --method sideways --L 100", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--method"), std::string::npos) << run.output;
  run = run_shipsim("kappa --method imo --L 100 --B 16 --d -6", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--d"), std::string::npos) << run.output;
  run = run_shipsim("kappa --method hull-shell --L 53 --B 9.5 --D 4 --d 2.72 --Cb 1.4 --Cw .757 --Cm .886",
                    true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("block_coefficient"), std::string::npos) << run.output;
  run = run_shipsim("kappa --method imo --colour blue", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("--colour"), std::string::npos) << run.output;
}

TEST(CliKappa, BadCsvExitsWithTwoNamingFileLineAndColumn) {
  const std::string dir = testing::TempDir();
  const std::string missing = dir + "/kappa_missing_column.csv";
  const std::string malformed = dir + "/kappa_malformed.csv";
  std::ofstream(missing) << "no,L_m,D_m,d_m\n1,50,4,3\n";
  std::ofstream(malformed) << "# a comment\nno,L_m,B_m,d_m\n1,50,10,3\n2,60,wide,3\n";
  const std::string out_path = dir + "/kappa_never_written.csv";
  std::filesystem::remove(out_path);

  CliRun run = run_shipsim("kappa --method imo --csv '" + missing + "' --out '" + out_path + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find(missing), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("'B_m'"), std::string::npos) << run.output;

  run = run_shipsim("kappa --method imo --csv '" + malformed + "' --out '" + out_path + "'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find(malformed + ":4"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("'B_m'"), std::string::npos) << run.output;
  // Nothing is written when the input is bad.
  EXPECT_FALSE(std::filesystem::exists(out_path));

  run = run_shipsim("kappa --method imo --csv '" + dir + "/no_such_file.csv'", true);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("no_such_file.csv"), std::string::npos) << run.output;
}

}  // namespace
