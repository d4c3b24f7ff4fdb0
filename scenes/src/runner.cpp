#include "scenes/runner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hydro/units.hpp"

#include "common/format.hpp"
#include "engine/simulation.hpp"

namespace scenes {

namespace {

using hydro::rad_to_deg;

void wall_flag_warnings(const hydro::WallRangeFlags& flags, std::vector<std::string>& warnings) {
  if (flags.offset_beyond_table) {
    warnings.push_back("wall table: |y/B| > 1.4 reached, Schoenherr (y/B)^2 extension used");
  }
  if (flags.beta_beyond_table) warnings.push_back("wall table: |beta| > 6 deg reached, clamped to 6 deg");
  if (flags.width_outside_table) warnings.push_back("wall width factor: b/B outside 2..8, clamped");
  if (flags.depth_outside_table) warnings.push_back("wall depth factor: h/d outside 1.2..7.9, clamped");
}

std::string number_text(double value) { return std::isnan(value) ? "nan" : common::format_g(value, 6); }

RunReport run_reference_engine(const Scene& scene, const RunOptions& options) {
  const ReferenceSetup setup = reference_setup(scene);
  const hydro::ReferenceModel model(setup.model, setup.speed_m_s);
  hydro::ReferenceRunSettings run = setup.run;
  const std::size_t output_every = run.record_every;
  // Every step is kept for the clearance minima; the time series is decimated afterwards.
  run.record_every = 1;
  if (options.progress) options.progress(0, run.max_time_s);
  const hydro::ReferenceRunResult result = hydro::run_reference(model, run);
  if (options.progress) options.progress(result.stop_time_s, run.max_time_s);

  const auto& config = scene.config;
  const double L = config.ship.L_m, B = config.ship.B_m;
  const double half_width_m = config.canal.width_m / 2;
  RunReport report;
  RunSummary& s = report.summary;
  s.engine = "reference";
  s.stop_reason = hydro::to_string(result.stop_reason);
  s.duration_s = result.stop_time_s;
  s.stop_station_m = config.initial.station_m + result.stop_x_m;
  s.stop_offset_m = result.stop_y_m;
  s.stop_heading_deg = rad_to_deg(result.stop_heading_rad);
  s.max_sway_m = result.max_sway_m;
  s.max_sway_station_m = result.max_sway_x_m;
  s.max_sway_x_over_L = result.max_sway_x_m / L;
  s.sway_band_m = result.sway_band_m;
  s.steering_percent = 100 * result.steering_fraction;
  s.limit_line_crossed = result.stop_reason == hydro::StopReason::kLimitLine;
  if (result.stop_reason == hydro::StopReason::kNonFinite) {
    s.status = "failed";
    RunFailure failure;
    failure.reason = "non_finite";
    failure.quantity = "state";
    failure.time_s = result.stop_time_s;
    failure.value = std::numeric_limits<double>::quiet_NaN();
    failure.bound = std::numeric_limits<double>::infinity();
    failure.detail = "the reference integrator's state became non-finite";
    s.failure = failure;
  }
  // Static under-keel clearance: the reference model has no heave, pitch or squat.
  s.min_ukc_m = config.canal.depth_m - config.ship.d_m;
  s.grounding = s.min_ukc_m <= 0;
  s.min_bank_clearance_m = std::numeric_limits<double>::infinity();

  if (options.record_timeseries) {
    report.timeseries.columns = {"t_s",
                                 "x_m",
                                 "y_m",
                                 "offset_B",
                                 "heading_deg",
                                 "u_m_s",
                                 "v_m_s",
                                 "r_deg_s",
                                 "rudder_deg",
                                 "wall_force_N",
                                 "wall_moment_N_m",
                                 "port_clearance_m",
                                 "starboard_clearance_m"};
  }
  double collision_time_s = -1;
  const auto& trajectory = result.trajectory;
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const auto& p = trajectory[i];
    // A box hull: the lateral half extent at heading psi relative to the (straight) axis.
    const double extent_m =
        L / 2 * std::abs(std::sin(p.heading_rad)) + B / 2 * std::abs(std::cos(p.heading_rad));
    const double port_m = half_width_m + p.y_m - extent_m;
    const double starboard_m = half_width_m - p.y_m - extent_m;
    s.min_bank_clearance_m = std::min({s.min_bank_clearance_m, port_m, starboard_m});
    if (std::min(port_m, starboard_m) < 0 && collision_time_s < 0) {
      collision_time_s = p.t_s;
      report.events.push_back({p.t_s, "collision", config.initial.station_m + p.x_m, p.y_m,
                               std::string("box hull reaches the ") +
                                   (port_m < starboard_m ? "port" : "starboard") +
                                   " bank (geometric check; the reference engine has no contact physics)"});
    }
    s.max_abs_rudder_deg = std::max(s.max_abs_rudder_deg, std::abs(rad_to_deg(p.rudder_rad)));
    const bool last = i + 1 == trajectory.size();
    if (options.record_timeseries && output_every > 0 && (i % output_every == 0 || last)) {
      report.timeseries.rows.push_back({p.t_s, p.x_m, p.y_m, p.y_m / B, rad_to_deg(p.heading_rad),
                                        p.surge_m_s, p.sway_m_s, rad_to_deg(p.yaw_rate_rad_s),
                                        rad_to_deg(p.rudder_rad), p.wall_force_N, p.wall_moment_N_m, port_m,
                                        starboard_m});
    }
  }
  s.collision = collision_time_s >= 0;
  if (s.grounding) {
    report.events.insert(report.events.begin(),
                         {0.0, "grounding", config.initial.station_m, config.initial.offset_m,
                          "draft >= depth (static; the reference engine has no contact physics)"});
  }
  if (s.limit_line_crossed) {
    report.events.push_back({result.stop_time_s, "limit_line", s.stop_station_m, s.stop_offset_m,
                             "|y| > b/2 - B = " + std::to_string(model.limit_line_m()) + " m"});
  }
  std::stable_sort(report.events.begin(), report.events.end(),
                   [](const RunEvent& a, const RunEvent& b) { return a.time_s < b.time_s; });
  wall_flag_warnings(result.wall_flags, report.warnings);
  return report;
}

RunReport run_bullet_engine(const Scene& scene, const RunOptions& options) {
  engine::ScenarioConfig config = scene.config;
  engine::Simulation simulation(config);
  const double limit_s = config.run.duration_s;
  std::size_t steps = 0;
  bool interrupted = false;
  while (simulation.step() == engine::StepStatus::kRunning) {
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) {
      interrupted = true;
      break;
    }
    if (options.progress && ++steps % 200 == 0) options.progress(simulation.time_s(), limit_s);
  }
  if (options.progress) options.progress(simulation.time_s(), limit_s);
  const engine::RunResult& result = simulation.result();
  const engine::RunSummary& r = result.summary;

  RunReport report;
  RunSummary& s = report.summary;
  s.engine = "bullet";
  s.stop_reason = engine::to_string(r.stop_reason);
  s.duration_s = r.stop_time_s;
  s.stop_station_m = r.stop_station_m;
  s.stop_offset_m = r.stop_offset_m;
  if (interrupted) {
    s.status = "interrupted";
    s.stop_reason = "interrupted";
    s.duration_s = simulation.time_s();
    s.stop_station_m = simulation.state().station_m;
    s.stop_offset_m = simulation.state().offset_m;
  }
  s.stop_heading_deg = rad_to_deg(simulation.state().heading_rel_axis_rad);
  s.max_sway_m = r.max_sway_m;
  s.max_sway_station_m = r.max_sway_station_m;
  s.max_sway_x_over_L = r.x0_over_L;
  s.sway_band_m = r.sway_band_m;
  s.steering_percent = 100 * r.steering_fraction;
  s.min_ukc_m = r.min_ukc_m;
  s.min_bank_clearance_m = std::min(r.min_port_clearance_m, r.min_starboard_clearance_m);
  s.max_abs_roll_deg = 0;
  for (const auto& e : result.events) {
    const char* kind = engine::to_string(e.kind);
    std::string detail = std::string(engine::to_string(e.surface));
    if (e.kind == engine::EventKind::kLimitLine) {
      detail = "|y| > b/2 - B = " + std::to_string(config.canal.width_m / 2 - config.ship.B_m) + " m";
    } else {
      char buffer[200];
      std::snprintf(
          buffer, sizeof buffer,
          "%s, %s %s; closing speed %.3f m/s, max penetration %.3f m, impulse %.4g N s, until t = %.2f s",
          detail.c_str(), e.bow ? "bow" : "stern", e.starboard ? "starboard" : "port", e.normal_speed_m_s,
          e.max_penetration_m, e.impulse_N_s, e.end_time_s);
      detail = buffer;
    }
    report.events.push_back({e.time_s, kind, e.station_m, e.offset_m, detail});
    if (e.kind == engine::EventKind::kCollision) s.collision = true;
    if (e.kind == engine::EventKind::kGrounding) s.grounding = true;
    if (e.kind == engine::EventKind::kLimitLine) s.limit_line_crossed = true;
  }
  if (r.stop_reason == engine::StopReason::kLimitLine) s.limit_line_crossed = true;
  if (r.fault) {
    const engine::Fault& f = *r.fault;
    RunFailure failure;
    failure.reason = engine::to_string(r.stop_reason);
    failure.quantity = f.quantity;
    failure.step = f.step;
    failure.time_s = f.time_s;
    failure.value = f.value;
    failure.bound = f.bound;
    failure.detail = f.detail;
    failure.last_good = f.last_good;
    s.status = "failed";
    s.failure = failure;
    report.events.push_back(
        {f.time_s, failure.reason, f.last_good.station_m, f.last_good.offset_m, failure_text(failure)});
  }
  if (options.record_timeseries) {
    report.timeseries.columns = {"t_s",
                                 "x_m",
                                 "y_m",
                                 "z_m",
                                 "station_m",
                                 "offset_m",
                                 "offset_B",
                                 "heading_deg",
                                 "heading_rel_axis_deg",
                                 "roll_deg",
                                 "pitch_deg",
                                 "u_m_s",
                                 "v_m_s",
                                 "w_m_s",
                                 "p_deg_s",
                                 "q_deg_s",
                                 "r_deg_s",
                                 "rudder_deg",
                                 "rudder_command_deg",
                                 "wall_force_N",
                                 "wall_moment_N_m",
                                 "rudder_force_N",
                                 "squat_sinkage_m",
                                 "ukc_m",
                                 "port_clearance_m",
                                 "starboard_clearance_m"};
  }
  for (const auto& p : result.samples) {
    s.max_abs_rudder_deg = std::max(s.max_abs_rudder_deg, std::abs(rad_to_deg(p.rudder_rad)));
    s.max_abs_roll_deg = std::max(s.max_abs_roll_deg, std::abs(rad_to_deg(p.roll_rad)));
    if (!options.record_timeseries) continue;
    report.timeseries.rows.push_back({p.time_s,
                                      p.x_m,
                                      p.y_m,
                                      p.z_m,
                                      p.station_m,
                                      p.offset_m,
                                      p.offset_over_B,
                                      rad_to_deg(p.heading_rad),
                                      rad_to_deg(p.heading_rel_axis_rad),
                                      rad_to_deg(p.roll_rad),
                                      rad_to_deg(p.pitch_rad),
                                      p.u_m_s,
                                      p.v_m_s,
                                      p.w_m_s,
                                      rad_to_deg(p.p_rad_s),
                                      rad_to_deg(p.q_rad_s),
                                      rad_to_deg(p.r_rad_s),
                                      rad_to_deg(p.rudder_rad),
                                      rad_to_deg(p.rudder_command_rad),
                                      p.wall.fy_N,
                                      p.wall.mz_N_m,
                                      p.rudder.fy_N,
                                      p.squat_sinkage_m,
                                      p.ukc_m,
                                      p.port_clearance_m,
                                      p.starboard_clearance_m});
  }
  if (result.samples.empty()) s.max_abs_roll_deg = std::numeric_limits<double>::quiet_NaN();
  wall_flag_warnings(r.wall_flags, report.warnings);
  if (r.squat_outside_validity) report.warnings.push_back("squat: " + r.squat_validity_note);
  return report;
}

std::string fixed(double value, int decimals) {
  if (std::isnan(value)) return "";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::string text = common::format_fixed(value, decimals);
  if (text == "-0" || text.find_first_not_of("-0.") == std::string::npos) {
    // "-0.000" -> "0.000": the sign of a rounded zero is noise.
    if (text[0] == '-') text = text.substr(1);
  }
  return text;
}

nlohmann::ordered_json number_or_null(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

nlohmann::ordered_json number_or_text(double value) {
  if (!std::isfinite(value)) return number_text(value);
  return value;
}

nlohmann::ordered_json failure_json(const RunFailure& f) {
  const engine::ShipState& g = f.last_good;
  nlohmann::ordered_json last;
  last["t_s"] = g.time_s;
  last["x_m"] = g.x_m;
  last["y_m"] = g.y_m;
  last["z_m"] = g.z_m;
  last["station_m"] = g.station_m;
  last["offset_m"] = g.offset_m;
  last["heading_deg"] = rad_to_deg(g.heading_rad);
  last["heading_rel_axis_deg"] = rad_to_deg(g.heading_rel_axis_rad);
  last["roll_deg"] = rad_to_deg(g.roll_rad);
  last["pitch_deg"] = rad_to_deg(g.pitch_rad);
  last["u_m_s"] = g.u_m_s;
  last["v_m_s"] = g.v_m_s;
  last["w_m_s"] = g.w_m_s;
  last["p_deg_s"] = rad_to_deg(g.p_rad_s);
  last["q_deg_s"] = rad_to_deg(g.q_rad_s);
  last["r_deg_s"] = rad_to_deg(g.r_rad_s);
  last["rudder_deg"] = rad_to_deg(g.rudder_rad);
  nlohmann::ordered_json j;
  j["reason"] = f.reason;
  j["quantity"] = f.quantity;
  j["step"] = f.step;
  j["time_s"] = f.time_s;
  j["value"] = number_or_text(f.value);
  j["bound"] = number_or_text(f.bound);
  j["detail"] = f.detail;
  j["last_good_state"] = last;
  return j;
}

}  // namespace

std::string failure_text(const RunFailure& f) {
  const engine::ShipState& g = f.last_good;
  char last[320];
  std::snprintf(last, sizeof last,
                "last good state at t = %.6g s: x %.9g m, y %.6g m, station %.9g m, offset %.6g m, heading "
                "%.6g deg, u %.6g m/s, v %.6g m/s, r %.6g deg/s, roll %.6g deg",
                g.time_s, g.x_m, g.y_m, g.station_m, g.offset_m, rad_to_deg(g.heading_rad), g.u_m_s, g.v_m_s,
                rad_to_deg(g.r_rad_s), rad_to_deg(g.roll_rad));
  char head[160];
  std::snprintf(head, sizeof head, "step %zu (t = %.6g s): ", f.step, f.time_s);
  return head + f.quantity + " = " + number_text(f.value) +
         (std::isfinite(f.bound) ? " beyond the bound " + number_text(f.bound) : " (not finite)") + ": " +
         f.detail + "; " + last;
}

RunReport run_scene(const Scene& scene, const RunOptions& options) {
  RunReport report = scene.engine == EngineKind::kReference ? run_reference_engine(scene, options)
                                                            : run_bullet_engine(scene, options);
  report.warnings.insert(report.warnings.begin(), scene.warnings.begin(), scene.warnings.end());
  return report;
}

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> columns = {
      "engine",        "stop_reason",          "duration_s",       "stop_station_m",
      "stop_offset_m", "stop_heading_deg",     "max_sway_m",       "x0_m",
      "x0_over_L",     "sway_band_m",          "steering_percent", "max_abs_rudder_deg",
      "min_ukc_m",     "min_bank_clearance_m", "limit_line",       "collision",
      "grounding"};
  return columns;
}

std::vector<std::string> summary_values(const RunSummary& s) {
  return {s.engine,
          s.stop_reason,
          fixed(s.duration_s, 3),
          fixed(s.stop_station_m, 3),
          fixed(s.stop_offset_m, 4),
          fixed(s.stop_heading_deg, 4),
          fixed(s.max_sway_m, 4),
          fixed(s.max_sway_station_m, 3),
          fixed(s.max_sway_x_over_L, 4),
          fixed(s.sway_band_m, 4),
          fixed(s.steering_percent, 2),
          fixed(s.max_abs_rudder_deg, 3),
          fixed(s.min_ukc_m, 4),
          fixed(s.min_bank_clearance_m, 4),
          s.limit_line_crossed ? "1" : "0",
          s.collision ? "1" : "0",
          s.grounding ? "1" : "0"};
}

nlohmann::ordered_json summary_json(const RunReport& report, const Scene& scene) {
  const RunSummary& s = report.summary;
  nlohmann::ordered_json j;
  j["scene"] = scene.document.text("name");
  j["scene_file"] = scene.document.source_name;
  j["engine"] = s.engine;
  j["status"] = s.status;
  if (s.failure) j["failure"] = failure_json(*s.failure);
  j["stop_reason"] = s.stop_reason;
  j["duration_s"] = s.duration_s;
  j["stop_station_m"] = s.stop_station_m;
  j["stop_offset_m"] = s.stop_offset_m;
  j["stop_heading_deg"] = s.stop_heading_deg;
  j["max_sway_m"] = s.max_sway_m;
  j["x0_m"] = s.max_sway_station_m;
  j["x0_over_L"] = s.max_sway_x_over_L;
  j["sway_band_m"] = s.sway_band_m;
  j["steering_percent"] = s.steering_percent;
  j["max_abs_rudder_deg"] = s.max_abs_rudder_deg;
  j["max_abs_roll_deg"] = number_or_null(s.max_abs_roll_deg);
  j["min_ukc_m"] = number_or_null(s.min_ukc_m);
  j["min_bank_clearance_m"] = number_or_null(s.min_bank_clearance_m);
  j["limit_line_crossed"] = s.limit_line_crossed;
  j["collision"] = s.collision;
  j["grounding"] = s.grounding;
  j["event_count"] = report.events.size();
  j["warnings"] = report.warnings;
  return j;
}

nlohmann::ordered_json events_json(const RunReport& report) {
  nlohmann::ordered_json events = nlohmann::ordered_json::array();
  for (const auto& e : report.events) {
    events.push_back({{"time_s", e.time_s},
                      {"kind", e.kind},
                      {"station_m", e.station_m},
                      {"offset_m", e.offset_m},
                      {"detail", e.detail}});
    // The failure's event carries the failure block.
    const auto& failure = report.summary.failure;
    if (failure && e.kind == failure->reason && e.time_s == failure->time_s) {
      events.back()["failure"] = failure_json(*failure);
    }
  }
  return events;
}

}  // namespace scenes
