#include "scenes/sweep.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "common/file.hpp"
#include "common/format.hpp"
#include "hydro/csv.hpp"
#include "scenes/progress.hpp"
#include "scenes/runner.hpp"
#include "scenes/scene.hpp"
#include "scenes/schema.hpp"

namespace scenes {

namespace {

// ---- A small recursive-descent evaluator for the `where` filter.
class Expression {
 public:
  Expression(const std::string& text, const std::function<double(const std::string&)>& variable)
      : text_(text), variable_(variable) {}

  double evaluate() {
    const double value = parse_or();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected '" + text_.substr(pos_, 1) + "'");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw std::invalid_argument("in \"" + text_ + "\" at character " + std::to_string(pos_ + 1) + ": " +
                                message);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(const std::string& token) {
    skip_space();
    if (text_.compare(pos_, token.size(), token) == 0) {
      pos_ += token.size();
      return true;
    }
    return false;
  }
  double parse_or() {
    double value = parse_and();
    while (accept("||")) value = (parse_and() != 0 || value != 0) ? 1 : 0;
    return value;
  }
  double parse_and() {
    double value = parse_comparison();
    while (accept("&&")) value = (parse_comparison() != 0 && value != 0) ? 1 : 0;
    return value;
  }
  double parse_comparison() {
    const double left = parse_sum();
    if (accept("<=")) return left <= parse_sum() ? 1 : 0;
    if (accept(">=")) return left >= parse_sum() ? 1 : 0;
    if (accept("==")) return left == parse_sum() ? 1 : 0;
    if (accept("!=")) return left != parse_sum() ? 1 : 0;
    if (accept("<")) return left < parse_sum() ? 1 : 0;
    if (accept(">")) return left > parse_sum() ? 1 : 0;
    return left;
  }
  double parse_sum() {
    double value = parse_product();
    for (;;) {
      if (accept("+"))
        value += parse_product();
      else if (accept("-"))
        value -= parse_product();
      else
        return value;
    }
  }
  double parse_product() {
    double value = parse_unary();
    for (;;) {
      if (accept("*"))
        value *= parse_unary();
      else if (accept("/"))
        value /= parse_unary();
      else
        return value;
    }
  }
  double parse_unary() {
    if (accept("-")) return -parse_unary();
    if (accept("!")) return parse_unary() == 0 ? 1 : 0;
    if (accept("(")) {
      const double value = parse_or();
      if (!accept(")")) fail("expected ')'");
      return value;
    }
    skip_space();
    if (pos_ >= text_.size()) fail("expected a number or a key");
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      double value = 0;
      const auto result = std::from_chars(text_.data() + pos_, text_.data() + text_.size(), value);
      if (result.ec != std::errc()) fail("bad number");
      pos_ = static_cast<std::size_t>(result.ptr - text_.data());
      return value;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < text_.size() &&
             (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_' ||
              text_[pos_] == '.' || text_[pos_] == '[' || text_[pos_] == ']')) {
        ++pos_;
      }
      const std::string name = text_.substr(start, pos_ - start);
      try {
        return variable_(name);
      } catch (const std::out_of_range&) {
        pos_ = start;
        fail("'" + name + "' is not an axis of this sweep");
      }
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& text_;
  const std::function<double(const std::string&)>& variable_;
  std::size_t pos_ = 0;
};

bool parse_number_text(const std::string& text, double& value) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size() && std::isfinite(value);
}

Diagnostic at(const std::string& file, const YAML::Node& node, const std::string& key,
              const std::string& message) {
  const auto mark = node.Mark();
  return {file, mark.line >= 0 ? mark.line + 1 : 0, mark.column >= 0 ? mark.column + 1 : 0, key, message};
}

// A results.csv (common/file.hpp; the CSV inputs' cap).
std::string read_text(const std::filesystem::path& path) {
  return common::read_file(path, hydro::kMaxCsvFileBytes);
}

}  // namespace

double evaluate_expression(const std::string& expression,
                           const std::function<double(const std::string&)>& variable) {
  return Expression(expression, variable).evaluate();
}

SweepSpec load_sweep(const std::filesystem::path& path) {
  return parse_sweep(read_scene_text(path, "sweep file"), path.string(), path.parent_path());
}

SweepSpec parse_sweep(const std::string& text, const std::string& source_name,
                      const std::filesystem::path& directory) {
  SweepSpec spec;
  spec.file = source_name;
  std::vector<Diagnostic> errors;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw SceneError(
        {{source_name, error.mark.line + 1, error.mark.column + 1, "", "YAML syntax error: " + error.msg}});
  }
  if (!root.IsMap())
    throw SceneError({{source_name, 0, 0, "", "expected a mapping with format, base and axes"}});
  const std::set<std::string> known = {"format", "base", "axes", "where", "description", "name"};
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (!known.count(key)) {
      std::string best;
      std::size_t best_distance = 99;
      for (const auto& k : known) {
        if (edit_distance(key, k) < best_distance) best_distance = edit_distance(key, k), best = k;
      }
      errors.push_back(at(source_name, it->first, key,
                          "unknown key '" + key + "'" +
                              (best_distance <= 2 ? " (did you mean '" + best + "'?)" : "") +
                              "; a sweep file has format, name, description, base, axes, where"));
    }
  }
  if (!root["format"] || root["format"].Scalar() != "1") {
    errors.push_back(
        at(source_name, root["format"] ? root["format"] : root, "format", "expected 'format: 1'"));
  }
  if (!root["base"] || !root["base"].IsScalar()) {
    errors.push_back(at(source_name, root, "base", "missing 'base': the scene file the sweep varies"));
  } else {
    std::filesystem::path base(root["base"].Scalar());
    if (base.is_relative()) base = directory / base;
    spec.base_scene = base.lexically_normal();
    if (!std::filesystem::is_regular_file(spec.base_scene)) {
      errors.push_back(at(source_name, root["base"], "base", "file not found: " + spec.base_scene.string()));
    }
  }
  if (root["where"]) spec.where = root["where"].Scalar();
  const YAML::Node axes = root["axes"];
  if (!axes || !axes.IsMap() || axes.size() == 0) {
    errors.push_back(
        at(source_name, axes ? axes : root, "axes", "expected a mapping of scene keys to values"));
  } else {
    for (auto it = axes.begin(); it != axes.end(); ++it) {
      SweepAxis axis;
      axis.key = it->first.Scalar();
      const std::string key_path = "axes." + axis.key;
      const KeySpec* key_spec = find_key(scene_schema(), axis.key);
      if (!key_spec || key_spec->kind == KeyKind::kSection || key_spec->kind == KeyKind::kSectionList) {
        errors.push_back(at(source_name, it->first, key_path, "'" + axis.key + "' is not a scene value key"));
        continue;
      }
      const YAML::Node values = it->second;
      if (values.IsSequence()) {
        for (const auto& value : values) {
          if (!value.IsScalar()) {
            errors.push_back(at(source_name, value, key_path, "expected a list of plain values"));
            continue;
          }
          axis.values.push_back(value.Scalar());
        }
      } else if (values.IsMap() && values["from"] && values["to"] && values["step"]) {
        double from = 0, to = 0, step = 0;
        if (!parse_number_text(values["from"].Scalar(), from) ||
            !parse_number_text(values["to"].Scalar(), to) ||
            !parse_number_text(values["step"].Scalar(), step) || step <= 0 || to < from) {
          errors.push_back(
              at(source_name, values, key_path,
                 "a range needs numbers from <= to and step > 0, e.g. {from: 0.2, to: 3.0, step: 0.2}"));
          continue;
        }
        const double count = std::floor((to - from) / step + 1e-9) + 1;
        if (count > 1e6) {
          errors.push_back(at(source_name, values, key_path, "the range has more than 1e6 values"));
          continue;
        }
        // 10 significant digits remove the floating-point noise of from + i * step.
        for (int i = 0; i < static_cast<int>(count); ++i)
          axis.values.push_back(common::format_g(from + i * step, 10));
      } else {
        errors.push_back(at(source_name, values, key_path,
                            "expected a list [a, b, ...] or a range {from: a, to: b, step: s}"));
        continue;
      }
      if (axis.values.empty()) {
        errors.push_back(at(source_name, values, key_path, "the axis has no values"));
        continue;
      }
      spec.axes.push_back(axis);
    }
  }
  if (!errors.empty()) throw SceneError(errors);
  // A bad filter shows up at once, not at the first case.
  if (!spec.where.empty()) {
    try {
      std::map<std::string, double> probe;
      for (const auto& axis : spec.axes) {
        double value = 0;
        probe[axis.key] = parse_number_text(axis.values.front(), value) ? value : 0;
      }
      evaluate_expression(spec.where, [&](const std::string& name) { return probe.at(name); });
    } catch (const std::exception& error) {
      throw SceneError({at(source_name, root["where"], "where", error.what())});
    }
  }
  return spec;
}

std::vector<SweepCase> expand_sweep(const SweepSpec& spec) {
  std::vector<SweepCase> cases;
  std::vector<std::size_t> position(spec.axes.size(), 0);
  if (spec.axes.empty()) return cases;
  for (;;) {
    SweepCase sweep_case;
    std::map<std::string, double> numbers;
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      sweep_case.values.push_back(spec.axes[a].values[position[a]]);
      double value = 0;
      if (parse_number_text(sweep_case.values.back(), value)) numbers[spec.axes[a].key] = value;
    }
    bool keep = true;
    if (!spec.where.empty()) {
      try {
        keep =
            evaluate_expression(spec.where, [&](const std::string& name) { return numbers.at(name); }) != 0;
      } catch (const std::invalid_argument& error) {
        throw SceneError({{spec.file.string(), 0, 0, "where", error.what()}});
      }
    }
    if (keep) {
      sweep_case.index = cases.size();
      cases.push_back(std::move(sweep_case));
    }
    // Odometer: the last axis varies fastest.
    std::size_t a = spec.axes.size();
    while (a > 0) {
      --a;
      if (++position[a] < spec.axes[a].values.size()) break;
      position[a] = 0;
      if (a == 0) return cases;
    }
  }
}

std::vector<Override> case_overrides(const SweepSpec& spec, const SweepCase& sweep_case) {
  std::vector<Override> overrides;
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    overrides.push_back({spec.axes[a].key, sweep_case.values[a],
                         spec.file.string() + ": axis " + spec.axes[a].key + " = " + sweep_case.values[a]});
  }
  return overrides;
}

std::vector<std::string> results_header(const SweepSpec& spec) {
  std::vector<std::string> header = {"case"};
  for (const auto& axis : spec.axes) header.push_back(axis.key);
  header.push_back("status");
  for (const auto& column : summary_columns()) header.push_back(column);
  header.push_back("message");
  return header;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ",";
    const std::string& cell = cells[i];
    if (cell.find_first_of(",\"\n\r") == std::string::npos) {
      line += cell;
    } else {
      line += "\"";
      for (char c : cell) {
        if (c == '"')
          line += "\"\"";
        else if (c == '\n' || c == '\r')
          line += ' ';
        else
          line += c;
      }
      line += "\"";
    }
  }
  return line;
}

std::vector<std::string> parse_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cells.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

std::size_t ResultsTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error("results.csv has no column '" + name + "'");
  return static_cast<std::size_t>(it - header.begin());
}

ResultsTable read_results(const std::filesystem::path& csv_path) {
  ResultsTable table;
  const std::string text = read_text(csv_path);
  std::size_t start = 0;
  bool first = true;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    if (end == std::string::npos) break;  // a trailing partial line: a case killed mid-write
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    auto cells = parse_csv_line(line);
    if (first) {
      table.header = std::move(cells);
      first = false;
    } else if (cells.size() == table.header.size()) {
      table.rows.push_back(std::move(cells));
    } else {
      throw std::runtime_error(csv_path.string() + ": a row has " + std::to_string(cells.size()) +
                               " cells, the header " + std::to_string(table.header.size()));
    }
  }
  return table;
}

namespace {

std::string table_text(const std::vector<std::string>& header, std::vector<std::vector<std::string>> rows) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return std::stoull(a.at(0)) < std::stoull(b.at(0)); });
  std::string text = csv_line(header) + "\n";
  for (const auto& row : rows) text += csv_line(row) + "\n";
  return text;
}

// Drops a trailing partial line (a kill mid-write) from an appended results file.
void truncate_partial_line(const std::filesystem::path& path) {
  const std::string text = read_text(path);
  const auto last = text.rfind('\n');
  const std::size_t keep = last == std::string::npos ? 0 : last + 1;
  if (keep != text.size()) std::filesystem::resize_file(path, keep);
}

}  // namespace

SweepStats run_sweep(const SweepSpec& spec, const std::filesystem::path& out_dir,
                     const SweepOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 || options.shard_index >= options.shard_count) {
    throw std::invalid_argument("bad shard " + std::to_string(options.shard_index) + "/" +
                                std::to_string(options.shard_count));
  }
  const auto start_time = std::chrono::steady_clock::now();
  const auto cases = expand_sweep(spec);
  const auto header = results_header(spec);
  SweepStats stats;
  stats.total_cases = cases.size();

  std::filesystem::create_directories(out_dir);
  const auto results_path = out_dir / "results.csv";
  std::set<std::size_t> done;
  if (options.resume && std::filesystem::exists(results_path)) {
    truncate_partial_line(results_path);
    const auto existing = read_results(results_path);
    if (existing.header != header) {
      throw std::runtime_error(results_path.string() +
                               " is from another sweep (its header differs); "
                               "use a fresh --out folder or drop --resume");
    }
    for (const auto& row : existing.rows) done.insert(std::stoull(row[0]));
  } else {
    common::write_file_atomically(results_path, csv_line(header) + "\n");
  }
  {
    nlohmann::ordered_json manifest;
    manifest["sweep_file"] = spec.file.string();
    manifest["base_scene"] = spec.base_scene.string();
    manifest["where"] = spec.where;
    for (const auto& axis : spec.axes) manifest["axes"][axis.key] = axis.values;
    manifest["total_cases"] = cases.size();
    manifest["shard"] = std::to_string(options.shard_index + 1) + "/" + std::to_string(options.shard_count);
    common::write_file_atomically(out_dir / "sweep.json", manifest.dump(2) + "\n");
  }

  std::vector<const SweepCase*> todo;
  for (const auto& sweep_case : cases) {
    if (sweep_case.index % static_cast<std::size_t>(options.shard_count) !=
        static_cast<std::size_t>(options.shard_index)) {
      continue;
    }
    ++stats.shard_cases;
    if (done.count(sweep_case.index)) {
      ++stats.skipped;
      continue;
    }
    todo.push_back(&sweep_case);
  }

  // Append-only results: one write(2) of a whole line per case, O_APPEND, so a kill leaves whole rows.
  // Never through a link (results.csv is the regular file written above).
  const int fd = ::open(results_path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error("cannot append to " + results_path.string() + ": " + std::strerror(errno));
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> finished{0};
  std::atomic<bool> stop{false};
  std::string write_error;
  Progress progress("sweep", todo.size(), options.quiet);

  const auto worker = [&] {
    for (;;) {
      if (stop.load()) return;
      if (options.cancel != nullptr && options.cancel->load()) {
        stop = true;
        return;
      }
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) return;
      const SweepCase& sweep_case = *todo[k];
      std::vector<std::string> row = {std::to_string(sweep_case.index)};
      row.insert(row.end(), sweep_case.values.begin(), sweep_case.values.end());
      std::string status = "ok";
      std::string message;
      std::vector<std::string> values(summary_columns().size());
      bool event = false;
      try {
        const Scene scene = load_scene(spec.base_scene, case_overrides(spec, sweep_case));
        RunOptions run_options;
        run_options.record_timeseries = false;
        run_options.cancel = options.cancel;
        const RunReport report = run_scene(scene, run_options);
        if (report.summary.status == RunStatus::kInterrupted) {
          stop = true;  // not finished: not recorded, --resume runs it again
          return;
        }
        values = summary_values(report.summary);
        event = report.summary.any_event();
        if (report.summary.failure) {
          status = "failed";
          message = failure_text(*report.summary.failure);
        }
      } catch (const SceneError& error) {
        status = "invalid";
        message = error.what();
      } catch (const std::exception& error) {
        status = "failed";
        message = error.what();
      }
      row.push_back(status);
      row.insert(row.end(), values.begin(), values.end());
      row.push_back(message);
      const std::string line = csv_line(row) + "\n";
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (options.stop_after > 0 && stats.ran >= options.stop_after) {
          stop = true;
          return;
        }
        const auto written = ::write(fd, line.data(), line.size());
        if (written != static_cast<ssize_t>(line.size())) {
          write_error = "cannot append to " + results_path.string() + ": " +
                        (written < 0 ? std::string(std::strerror(errno)) : "a short write (disk full?)");
          stop = true;
          return;
        }
        ++stats.ran;
        if (status == "invalid") ++stats.invalid;
        if (status == "failed") ++stats.failed;
        if (event) ++stats.with_event;
      }
      progress.update(finished.fetch_add(1) + 1);
    }
  };
  const int jobs =
      std::max(1, std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(1, todo.size()))));
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  ::close(fd);
  progress.finish();
  if (!write_error.empty()) throw std::runtime_error(write_error);

  stats.interrupted = options.cancel != nullptr && options.cancel->load();
  // A complete shard: rewrite sorted by case, through a temporary file.
  if (!stop.load()) {
    const auto table = read_results(results_path);
    common::write_file_atomically(results_path, table_text(table.header, table.rows));
  }
  stats.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return stats;
}

std::size_t merge_results(const std::vector<std::filesystem::path>& inputs,
                          const std::filesystem::path& out_dir) {
  if (inputs.empty()) throw std::invalid_argument("nothing to merge");
  std::vector<std::string> header;
  std::map<std::size_t, std::vector<std::string>> rows;
  for (const auto& input : inputs) {
    const auto csv = std::filesystem::is_directory(input) ? input / "results.csv" : input;
    const auto table = read_results(csv);
    if (table.header.empty()) throw std::runtime_error(csv.string() + ": empty (no header)");
    if (header.empty()) header = table.header;
    if (table.header != header) {
      throw std::runtime_error(csv.string() + ": its header differs from " + inputs.front().string() +
                               " (results of different sweeps cannot be merged)");
    }
    for (const auto& row : table.rows) {
      const std::size_t index = std::stoull(row.at(0));
      if (auto it = rows.find(index); it != rows.end() && it->second != row) {
        throw std::runtime_error(csv.string() + ": case " + row[0] +
                                 " differs from the same case in another input");
      }
      rows[index] = row;
    }
  }
  std::vector<std::vector<std::string>> sorted;
  for (auto& [index, row] : rows) sorted.push_back(row);
  std::filesystem::create_directories(out_dir);
  common::write_file_atomically(out_dir / "results.csv", table_text(header, sorted));
  return sorted.size();
}

}  // namespace scenes
