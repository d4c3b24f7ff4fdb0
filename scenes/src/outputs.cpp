#include "scenes/outputs.hpp"

#include <cmath>
#include <cstdio>

#include "common/file.hpp"
#include "common/format.hpp"
#include "scenes/sweep.hpp"

namespace scenes {

std::string timeseries_csv(const TimeSeries& timeseries) {
  std::string text = csv_line(timeseries.columns) + "\n";
  for (const auto& row : timeseries.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (!std::isfinite(row[i])) {
        // Never "nan" in a number column: an empty cell (the guards keep the state finite; a clearance
        // with nothing to measure against is the only source).
        if (i) text += ",";
        continue;
      }
      if (i) text += ",";
      common::append_g(text, row[i], 10);
    }
    text += "\n";
  }
  return text;
}

void write_run_outputs(const Scene& scene, const RunReport& report, const std::filesystem::path& out_dir) {
  std::filesystem::create_directories(out_dir);
  // A stale summary would make a half-rewritten folder look complete.
  std::filesystem::remove(out_dir / "summary.json");

  // Referenced files travel with the run.
  std::vector<std::pair<std::filesystem::path, std::string>> renames;
  for (const auto& file : scene.referenced_files) {
    const auto inputs = out_dir / "inputs";
    std::filesystem::create_directories(inputs);
    common::copy_file_atomically(file, inputs / file.filename());
    renames.emplace_back(file, "inputs/" + file.filename().string());
  }
  common::write_file_atomically(out_dir / "scene.resolved.yaml", resolved_yaml(scene, renames));
  if (scene.write_timeseries)
    common::write_file_atomically(out_dir / "timeseries.csv", timeseries_csv(report.timeseries));
  if (scene.write_events)
    common::write_file_atomically(out_dir / "events.json", events_json(report).dump(2) + "\n");
  common::write_file_atomically(out_dir / "summary.json", summary_json(report, scene).dump(2) + "\n");
}

}  // namespace scenes
