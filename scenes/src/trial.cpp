#include "scenes/trial.hpp"

#include "common/format.hpp"

namespace scenes {

std::vector<Override> trial_overrides(const Scene& scene, bool keep_canal, double duration_s,
                                      const std::string& origin) {
  std::vector<Override> o;
  const auto add = [&](const std::string& key, const std::string& value) {
    o.push_back({key, value, origin});
  };
  if (!keep_canal) {
    add("canal.centreline", "[]");
    add("canal.length_m", "60000");
    add("canal.width_m", "30000");
    add("canal.depth_over_draft", "30");
    add("canal.bank_slope", "0");
    add("canal.berm_width_m", "0");
    add("canal.wall_effect.enabled", "false");
    add("canal.start_heading_deg", "0");
    add("initial.station_m", "20000");
    add("initial.offset_m", "0");
  }
  add("initial.heading_deg", "0");
  add("initial.yaw_rate_deg_s", "0");
  add("initial.rudder_deg", "0");
  add("run.engine", "bullet");
  add("run.duration_s", common::format_g(duration_s, 12));
  add("run.stop.at_limit_line", "false");
  add("run.stop.max_yaw_rate_deg_s", "0");
  add("run.stop.max_distance_m", "0");
  add("run.stop.at_canal_end", "false");
  add("outputs.interval_s", scene.document.text("run.time_step_s"));
  add("outputs.timeseries", "true");
  return o;
}

}  // namespace scenes
