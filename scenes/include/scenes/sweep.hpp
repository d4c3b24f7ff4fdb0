#pragma once
// Sweeps: a base scene and axes (any scene key, a list of values or a range), run in parallel, results
// appended to results.csv one whole line per finished case, resumable, shardable, mergeable.
//
// Sweep file (format 1):
//   format: 1
//   base: matsumura_bang_bang.yaml          # relative to the sweep file
//   axes:                                   # first axis varies slowest; case index = row-major position
//     control.bang_bang.rudder_deg: [7.5, 15, 35]
//     canal.width_B: {from: 4, to: 8, step: 1}
//   where: "initial.offset_B <= canal.width_B / 2 - 1.4"   # optional filter on the axis values
// Cases the filter drops are not numbered: case indices run 0 .. N-1 over the cases that remain.

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scenes/diagnostics.hpp"
#include "scenes/document.hpp"

namespace scenes {

struct SweepAxis {
  std::string key;                  // scene key path
  std::vector<std::string> values;  // YAML text of each value
};

struct SweepSpec {
  std::filesystem::path file;
  std::filesystem::path base_scene;  // absolute
  std::vector<SweepAxis> axes;
  std::string where;  // filter expression; empty = keep every case
};

struct SweepCase {
  std::size_t index = 0;
  std::vector<std::string> values;  // one per axis
};

// Reads and validates a sweep file (every axis key must name a scene key). Throws SceneError.
SweepSpec load_sweep(const std::filesystem::path& path);
SweepSpec parse_sweep(const std::string& text, const std::string& source_name,
                      const std::filesystem::path& directory);

// Every case, filtered by `where`, numbered 0..N-1. Throws SceneError for a bad expression.
std::vector<SweepCase> expand_sweep(const SweepSpec& spec);
// The overrides of one case.
std::vector<Override> case_overrides(const SweepSpec& spec, const SweepCase& sweep_case);

// Evaluates a filter expression: numbers, variables (dotted key paths), + - * / ( ), comparisons
// < <= > >= == !=, && || !. A comparison is 1 or 0. Throws std::invalid_argument for a syntax error or an
// unknown variable.
double evaluate_expression(const std::string& expression,
                           const std::function<double(const std::string&)>& variable);

// results.csv: "case", the axis keys, "status", the summary columns, "message".
std::vector<std::string> results_header(const SweepSpec& spec);

// One finished case as a CSV line (no newline). status: "ok", "invalid" (the case's scene is invalid; the
// message says why) or "failed" (the run threw, or a numerical guard stopped it: the message is
// failure_text()).
std::string csv_line(const std::vector<std::string>& cells);
std::vector<std::string> parse_csv_line(const std::string& line);

struct SweepOptions {
  int jobs = 1;
  bool resume = false;
  int shard_index = 0;  // 0-based; runs cases with index % shard_count == shard_index
  int shard_count = 1;
  bool quiet = false;
  // Test hook: stop after this many newly finished cases (0 = run all), as if killed.
  std::size_t stop_after = 0;
  // When set and it becomes true (a SIGINT/SIGTERM handler): no new case starts, the running cases are
  // cancelled (RunOptions::cancel) and NOT recorded, and results.csv keeps the whole lines of the cases that
  // finished (unsorted), so --resume runs exactly the cases that are missing.
  const std::atomic<bool>* cancel = nullptr;
};

struct SweepStats {
  std::size_t total_cases = 0;  // in the whole sweep
  std::size_t shard_cases = 0;  // in this shard
  std::size_t skipped = 0;      // already in results.csv (resume)
  std::size_t ran = 0;          // run now
  std::size_t invalid = 0;      // of those, invalid scenes
  std::size_t failed = 0;       // of those, runs that threw or failed (a numerical fault, run.guards)
  bool interrupted = false;     // SweepOptions::cancel stopped the sweep before every case was run
  std::size_t with_event = 0;   // of those, runs with a limit-line crossing, collision or grounding
  double elapsed_s = 0;         // wall clock (reporting only)
};

// Runs a sweep into out_dir (created): results.csv (appended as cases finish, then rewritten sorted by case
// when the shard completes) and sweep.json (what was run). Throws std::runtime_error for an output problem or
// a results.csv of another sweep when resuming.
SweepStats run_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir,
                     const SweepOptions& options);

// Reads results.csv files (each from a sweep or shard folder, or a CSV path), checks they have one header,
// drops a trailing partial line, removes duplicate cases, sorts by case and writes out_dir/results.csv.
// Returns the number of rows. Throws std::runtime_error for mismatched headers or unreadable files.
std::size_t merge_results(const std::vector<std::filesystem::path>& inputs,
                          const std::filesystem::path& out_dir);

// Reads a results.csv: header and rows, the trailing partial line (no newline) dropped.
struct ResultsTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const;  // throws std::runtime_error when absent
};
ResultsTable read_results(const std::filesystem::path& csv_path);

}  // namespace scenes
