// shipsim indices, run as a user runs it: the JSON numbers for Matsumura's derivatives and the usage exit
// code.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "test_support/cli.hpp"

namespace {

const std::string kExe = SHIPSIM_EXE;
const std::string kData = SHIPSIM_HYDRO_DATA_DIR;

using Result = shipsim_test::CliRun;

// Runs a shell command line as written (its own redirections) and returns its exit code and stdout.
Result run(const std::string& command_line) { return shipsim_test::run_command_line(command_line); }

const std::string kMatsumura = "'" + kData + "/matsumura_derivatives.csv'";

TEST(ShipsimIndices, JsonForMatsumurasTanker) {
  const Result r = run("'" + kExe + "' indices --derivatives " + kMatsumura + " --L 300 --U-kn 8 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  // docs/physics.md#nomoto: K' 1.110, T1 + T2 2.656, T3 0.619, T' 2.037 (half a unit of the 3rd decimal).
  EXPECT_NEAR(j.at("K_prime").get<double>(), 1.110, 0.0005);
  EXPECT_NEAR(j.at("T_prime").get<double>(), 2.037, 0.0005);
  EXPECT_NEAR(j.at("T1_prime").get<double>() + j.at("T2_prime").get<double>(), 2.656, 0.0005);
  EXPECT_NEAR(j.at("T3_prime").get<double>(), 0.619, 0.0005);
  EXPECT_TRUE(j.at("course_stable").get<bool>());
  EXPECT_EQ(j.at("source_rudder_sign").get<std::string>(), "port");
  // Dimensional at L 300 m, 8 kn: L/U = 72.894 s.
  const double time_unit_s = 300.0 / (8.0 * 1852.0 / 3600.0);
  EXPECT_NEAR(j.at("T_s").get<double>(), j.at("T_prime").get<double>() * time_unit_s, 1e-9);
  EXPECT_NEAR(j.at("K_per_s").get<double>(), j.at("K_prime").get<double>() / time_unit_s, 1e-12);
  EXPECT_NEAR(j.at("T1_s").get<double>(), j.at("T1_prime").get<double>() * time_unit_s, 1e-9);
  EXPECT_NEAR(j.at("T2_s").get<double>(), j.at("T2_prime").get<double>() * time_unit_s, 1e-9);
  EXPECT_NEAR(j.at("T3_s").get<double>(), j.at("T3_prime").get<double>() * time_unit_s, 1e-9);
  EXPECT_NEAR(j.at("T_s").get<double>(), 148.5, 0.1);
}

TEST(ShipsimIndices, ExplicitRudderSignOverridesTheHeader) {
  // Reading Matsumura's numbers as starboard-positive flips the rudder: K' becomes -1.110, T' is unchanged.
  const Result r = run("'" + kExe + "' indices --derivatives " + kMatsumura +
                       " --L 300 --U-kn 8 --json --source-rudder-sign starboard");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_NEAR(j.at("K_prime").get<double>(), -1.110, 0.0005);
  EXPECT_NEAR(j.at("T_prime").get<double>(), 2.037, 0.0005);
}

TEST(ShipsimIndices, TextOutputNamesStability) {
  const Result r = run("'" + kExe + "' indices --derivatives " + kMatsumura + " --L 300 --U-kn 8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("course-stable (C > 0)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("K       1.1101"), std::string::npos) << r.output;
}

TEST(ShipsimIndices, BadArgumentsExit2WithOneLineNamingTheOption) {
  Result r = run("'" + kExe + "' indices --derivatives " + kMatsumura + " --L 300 --U-kn fast 2>&1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "shipsim indices: option --U-kn expects a finite number, got 'fast'\n");
  r = run("'" + kExe + "' indices --derivatives " + kMatsumura +
          " --L 300 --U-kn 8 --source-rudder-sign up 2>&1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output,
            "shipsim indices: option --source-rudder-sign expects 'port' or 'starboard', got 'up'\n");
  r = run("'" + kExe + "' indices --derivatives " + kMatsumura + " --U-kn 8 2>&1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--L"), std::string::npos) << r.output;
  r = run("'" + kExe + "' indices --derivatives /nonexistent.csv --L 300 --U-kn 8 2>&1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "shipsim indices: --derivatives: /nonexistent.csv: cannot open file\n");
  r = run("'" + kExe + "' indices --L -3 --U-kn 8 --derivatives " + kMatsumura + " 2>&1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.output, "shipsim indices: option --L expects a number > 0, got '-3'\n");
}

}  // namespace
