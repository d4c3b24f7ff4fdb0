// `shipsim hull` end to end: runs the built executable, generates the tanker preset's hull (Matsumura's 300 x
// 50 x 19 m, C_b 0.82, C_w 0.90) to .glb and .stl, checks the --json hydrostatics against the particulars
// (volume C_b L B d, waterplane area C_w L B), re-reads each exported file with --in (the same volume), and
// checks exit code 2 with the offending option or file named for bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include "test_support/cli.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace {

// The tanker preset's particulars (cmd_hull.cpp's usage text, assets::preset_particulars("tanker")).
constexpr double kL_m = 300.0, kB_m = 50.0, kd_m = 19.0;
constexpr double kCb = 0.82, kCw = 0.90;

using shipsim_test::CliRun;
using shipsim_test::run_shipsim;

// A folder of this process's own (tests may run in parallel under CTest).
class CliHull : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("shipsim_test_cli_hull_" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

// Generates the tanker to `file`, checks the hydrostatics, then re-checks the written file with --in.
void generate_and_recheck(const std::filesystem::path& file) {
  const CliRun generated = run_shipsim("hull --form tanker --out '" + file.string() + "' --json");
  ASSERT_EQ(generated.exit_code, 0) << generated.output;
  ASSERT_TRUE(std::filesystem::exists(file));
  const nlohmann::json g = nlohmann::json::parse(generated.output);
  EXPECT_TRUE(g.at("watertight").get<bool>());
  const nlohmann::json& h = g.at("hydrostatics");
  EXPECT_DOUBLE_EQ(h.at("draft_m").get<double>(), kd_m);
  const double volume_m3 = h.at("volume_m3").get<double>();
  const double expected_volume_m3 = kCb * kL_m * kB_m * kd_m;  // 233700 m^3
  EXPECT_NEAR(volume_m3 / expected_volume_m3, 1.0, 0.01) << volume_m3;
  const double area_m2 = h.at("waterplane_area_m2").get<double>();
  EXPECT_NEAR(area_m2 / (kCw * kL_m * kB_m), 1.0, 0.01) << area_m2;

  const CliRun checked = run_shipsim("hull --in '" + file.string() + "' --L 300 --B 50 --d 19 --json");
  ASSERT_EQ(checked.exit_code, 0) << checked.output;
  const nlohmann::json c = nlohmann::json::parse(checked.output);
  EXPECT_TRUE(c.at("watertight").get<bool>());
  EXPECT_EQ(c.at("triangles").get<std::size_t>(), g.at("triangles").get<std::size_t>());
  ASSERT_TRUE(c.contains("hydrostatics")) << checked.output;
  const double reread_m3 = c.at("hydrostatics").at("volume_m3").get<double>();
  EXPECT_NEAR(reread_m3 / volume_m3, 1.0, 1e-6) << reread_m3 << " vs " << volume_m3;
}

TEST_F(CliHull, TankerGlbHydrostaticsAndRecheck) { generate_and_recheck(dir_ / "tanker.glb"); }

TEST_F(CliHull, TankerStlHydrostaticsAndRecheck) { generate_and_recheck(dir_ / "tanker.stl"); }

TEST_F(CliHull, BadOptionValueIsExitTwoNamingTheOption) {
  const CliRun not_number = run_shipsim("hull --form tanker --L abc --json", true);
  EXPECT_EQ(not_number.exit_code, 2) << not_number.output;
  EXPECT_NE(not_number.output.find("--L"), std::string::npos) << not_number.output;

  const CliRun negative = run_shipsim("hull --form tanker --Cb -0.5 --json", true);
  EXPECT_EQ(negative.exit_code, 2) << negative.output;
  EXPECT_NE(negative.output.find("--Cb"), std::string::npos) << negative.output;

  const CliRun resolution = run_shipsim("hull --form tanker --resolution 3 --json", true);
  EXPECT_EQ(resolution.exit_code, 2) << resolution.output;
  EXPECT_NE(resolution.output.find("--resolution"), std::string::npos) << resolution.output;

  const CliRun form = run_shipsim("hull --form dinghy --json", true);
  EXPECT_EQ(form.exit_code, 2) << form.output;
  EXPECT_NE(form.output.find("--form"), std::string::npos) << form.output;
}

TEST_F(CliHull, MissingInputFileIsExitTwoNamingTheFile) {
  const std::filesystem::path missing = dir_ / "no_such_hull.stl";
  const CliRun run = run_shipsim("hull --in '" + missing.string() + "' --L 300 --B 50 --d 19 --json", true);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find(missing.string()), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(missing));
}

}  // namespace
