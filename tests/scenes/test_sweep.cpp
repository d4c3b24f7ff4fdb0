// Sweeps: expansion and filter, the expression evaluator, CSV quoting, and the contract that --resume,
// --shard and --jobs give the same merged results as one run, and that an interrupted results.csv is valid.

#include <gtest/gtest.h>

#include <map>

#include "scenes/sweep.hpp"
#include "scenes_test_support.hpp"

namespace {

using scenes_test::scratch;

// 3 rudder angles x 7 depths x (3 + 5 + 8 + 10 + 13) offsets for b/B 4..8 = 819 cases (y/B <= b/2B - 1.4).
TEST(Sweep, NavigableWidthStudyHas819Cases) {
  const auto spec = scenes::load_sweep(scenes_test::scene_path("navigable_width.sweep.yaml"));
  const auto cases = scenes::expand_sweep(spec);
  EXPECT_EQ(cases.size(), 819u);
  std::map<std::string, int> per_width;
  for (const auto& c : cases) {
    if (c.values[0] == "7.5" && c.values[1] == "2") ++per_width[c.values[2]];
  }
  EXPECT_EQ(per_width["4"], 3);
  EXPECT_EQ(per_width["5"], 5);
  EXPECT_EQ(per_width["6"], 8);
  EXPECT_EQ(per_width["7"], 10);
  EXPECT_EQ(per_width["8"], 13);
  EXPECT_EQ(cases.back().index, 818u);
  EXPECT_EQ(cases.back().values.back(), "2.6");  // ranges print without floating-point noise
}

TEST(Sweep, ExpressionEvaluator) {
  const auto vars = [](const std::string& name) -> double {
    if (name == "a.b") return 3;
    throw std::out_of_range(name);
  };
  EXPECT_DOUBLE_EQ(scenes::evaluate_expression("1 + 2 * 3", vars), 7);
  EXPECT_DOUBLE_EQ(scenes::evaluate_expression("(1 + 2) * 3 - a.b / 2", vars), 7.5);
  EXPECT_DOUBLE_EQ(scenes::evaluate_expression("a.b <= 3 && !(a.b > 4)", vars), 1);
  EXPECT_DOUBLE_EQ(scenes::evaluate_expression("-a.b < -4 || 0", vars), 0);
  EXPECT_THROW(scenes::evaluate_expression("a.c + 1", vars), std::invalid_argument);
  EXPECT_THROW(scenes::evaluate_expression("1 +", vars), std::invalid_argument);
}

TEST(Sweep, CsvQuotingRoundTrips) {
  const std::vector<std::string> cells = {"1", "a,b", "say \"x\"", ""};
  EXPECT_EQ(scenes::parse_csv_line(scenes::csv_line(cells)), cells);
}

TEST(Sweep, BadSweepFilesNameTheProblem) {
  const auto dir = scratch("bad_sweep");
  scenes_test::write_file(dir / "s.yaml", "format: 1\nbase: nowhere.yaml\naxes:\n  canal.widht_B: [4, 5]\n");
  try {
    scenes::load_sweep(dir / "s.yaml");
    FAIL();
  } catch (const scenes::SceneError& error) {
    EXPECT_EQ(error.diagnostics().size(), 2u) << error.what();
    EXPECT_NE(std::string(error.what()).find("file not found"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("'canal.widht_B' is not a scene value key"), std::string::npos);
  }
}

// A small sweep (6 offsets x 2 engines = 12 cases, short runs) for the resume/shard/merge contract.
std::filesystem::path small_sweep(const std::filesystem::path& dir) {
  const auto file = dir / "small.sweep.yaml";
  scenes_test::write_file(file,
                          "format: 1\nbase: " + scenes_test::scene_path("matsumura_delta0.yaml").string() +
                              "\naxes:\n  run.engine: [reference, bullet]\n"
                              "  initial.offset_B: {from: 0.2, to: 1.2, step: 0.2}\n"
                              "  run.time_step_s: [1]\n");
  return file;
}

TEST(Sweep, ResumeShardsAndJobsGiveTheSameMergedResults) {
  const auto dir = scratch("resume");
  const auto spec = scenes::load_sweep(small_sweep(dir));
  scenes::SweepOptions options;
  options.quiet = true;
  options.jobs = 2;
  const auto whole = scenes::run_sweep(spec, dir / "whole", options);
  EXPECT_EQ(whole.ran, 12u);
  EXPECT_EQ(whole.invalid + whole.failed, 0u);
  const std::string expected = scenes_test::read_file(dir / "whole/results.csv");

  // One job instead of two: byte-identical.
  options.jobs = 1;
  scenes::run_sweep(spec, dir / "one_job", options);
  EXPECT_EQ(scenes_test::read_file(dir / "one_job/results.csv"), expected);

  // Three shards, merged.
  std::vector<std::filesystem::path> shards;
  for (int k = 0; k < 3; ++k) {
    options.shard_index = k;
    options.shard_count = 3;
    const auto stats = scenes::run_sweep(spec, dir / ("shard" + std::to_string(k)), options);
    EXPECT_EQ(stats.shard_cases, 4u);
    shards.push_back(dir / ("shard" + std::to_string(k)));
  }
  EXPECT_EQ(scenes::merge_results(shards, dir / "merged"), 12u);
  EXPECT_EQ(scenes_test::read_file(dir / "merged/results.csv"), expected);

  // Interrupted after 5 cases, plus a half-written line as a kill mid-write leaves: every complete row
  // parses, and --resume finishes to the same file.
  options.shard_index = 0;
  options.shard_count = 1;
  options.stop_after = 5;
  scenes::run_sweep(spec, dir / "killed", options);
  {
    const auto table = scenes::read_results(dir / "killed/results.csv");
    EXPECT_EQ(table.rows.size(), 5u);
    for (const auto& row : table.rows) EXPECT_EQ(row[table.column("status")], "ok");
  }
  {
    std::ofstream append(dir / "killed/results.csv", std::ios::app);
    append << "7,bullet,0.6,1,ok,bull";  // no newline: a partial row
  }
  EXPECT_EQ(scenes::read_results(dir / "killed/results.csv").rows.size(), 5u);
  options.stop_after = 0;
  options.resume = true;
  const auto resumed = scenes::run_sweep(spec, dir / "killed", options);
  EXPECT_EQ(resumed.skipped, 5u);
  EXPECT_EQ(resumed.ran, 7u);
  EXPECT_EQ(scenes_test::read_file(dir / "killed/results.csv"), expected);
}

TEST(Sweep, ResumeRefusesTheResultsOfAnotherSweep) {
  const auto dir = scratch("other");
  const auto spec = scenes::load_sweep(small_sweep(dir));
  scenes_test::write_file(dir / "out/results.csv", "case,x,status\n");
  scenes::SweepOptions options;
  options.quiet = true;
  options.resume = true;
  std::filesystem::create_directories(dir / "out");
  scenes_test::write_file(dir / "out/results.csv", "case,x,status\n");
  EXPECT_THROW(scenes::run_sweep(spec, dir / "out", options), std::runtime_error);
}

// A case whose axis values make the scene invalid is recorded as invalid with the reason, not a crash.
TEST(Sweep, InvalidCasesAreRecorded) {
  const auto dir = scratch("invalid_case");
  scenes_test::write_file(dir / "s.yaml",
                          "format: 1\nbase: " + scenes_test::scene_path("matsumura_delta0.yaml").string() +
                              "\naxes:\n  initial.offset_B: [0.2, 2.5]\n  run.engine: [reference]\n");
  scenes::SweepOptions options;
  options.quiet = true;
  const auto stats = scenes::run_sweep(scenes::load_sweep(dir / "s.yaml"), dir / "out", options);
  EXPECT_EQ(stats.invalid, 1u);
  const auto table = scenes::read_results(dir / "out/results.csv");
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1][table.column("status")], "invalid");
  EXPECT_NE(table.rows[1][table.column("message")].find("puts the hull"), std::string::npos);
}

}  // namespace
