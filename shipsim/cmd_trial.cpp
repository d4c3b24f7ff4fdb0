// shipsim trial turning|zigzag|stopping SCENE: the standard manoeuvres on the scene's ship, in deep open
// water unless --keep-canal, with the IMO MSC.137(76) criteria evaluated; results and pass/fail as JSON on
// stdout.
//
// The trials run the scene's ship on the Bullet engine. Zigzag rudder reversals are triggered by the heading:
// the engine's controllers have no zigzag mode, so the trial replays the run with a rudder schedule, adding
// one reversal at the first step where the heading passes the check angle (the runs are deterministic, so
// each replay reproduces the previous one up to the new reversal): the same as a heading-triggered controller
// evaluated once per step.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "common/format.hpp"
#include "common/math.hpp"
#include "engine/ship_model.hpp"
#include "hydro/surge.hpp"
#include "hydro/units.hpp"
#include "scenes/runner.hpp"
#include "scenes/scene.hpp"
#include "scenes/trial.hpp"

namespace {

using Json = nlohmann::ordered_json;

std::string number_text(double value) { return common::format_g(value, 12); }

struct Track {
  std::vector<double> t, x, y, heading_deg, rudder_deg;
  std::string stop_reason;
};

Track run_track(const std::filesystem::path& file, std::vector<scenes::Override> overrides) {
  const scenes::Scene scene = scenes::load_scene(file, overrides);
  const scenes::RunReport report = scenes::run_scene(scene);
  const auto& columns = report.timeseries.columns;
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  const std::size_t it = index("t_s"), ix = index("x_m"), iy = index("y_m"), ih = index("heading_deg"),
                    ir = index("rudder_deg");
  Track track;
  track.stop_reason = report.summary.stop_reason;
  double unwrap_deg = 0, previous_deg = 0;
  for (std::size_t k = 0; k < report.timeseries.rows.size(); ++k) {
    const auto& row = report.timeseries.rows[k];
    // Heading unwrapped, so a 360 deg turn reads 360.
    double h = row[ih];
    if (k > 0) {
      unwrap_deg += common::wrap_angle_deg(h - previous_deg);
    } else {
      unwrap_deg = h;
    }
    previous_deg = h;
    track.t.push_back(row[it]);
    track.x.push_back(row[ix]);
    track.y.push_back(row[iy]);
    track.heading_deg.push_back(unwrap_deg);
    track.rudder_deg.push_back(row[ir]);
  }
  return track;
}

// The first sample where |heading change| reaches `angle_deg`, interpolated; -1 when never.
double crossing(const Track& track, double angle_deg, std::vector<double> const& of) {
  for (std::size_t k = 1; k < track.t.size(); ++k) {
    const double a = std::abs(track.heading_deg[k - 1] - track.heading_deg[0]);
    const double b = std::abs(track.heading_deg[k] - track.heading_deg[0]);
    if (a < angle_deg && b >= angle_deg) {
      const double f = (angle_deg - a) / (b - a);
      return of[k - 1] + f * (of[k] - of[k - 1]);
    }
  }
  return -1;
}

Json criterion(const std::string& name, double value, double limit, const std::string& unit) {
  Json j;
  j["name"] = name;
  j["value"] = value;
  j["limit"] = limit;
  j["unit"] = unit;
  j["pass"] = value >= 0 && value <= limit;
  return j;
}

// Crash stop (MSC.137(76) 5.3.3, MSC/Circ.1053): full astern from the test speed with the rudder midships,
// on the propulsion surge model (hydro/surge.hpp), until the ship is dead in the water. Track reach: the
// distance along the track from the order to the stop (<= 15 L; an Administration may accept up to 20 L for
// ships of large displacement).
Json stopping_trial(const std::filesystem::path& file, const scenes::Scene& scene, bool keep_canal,
                    std::vector<Json>& criteria) {
  const engine::ShipConfig& ship = scene.config.ship;
  const double L = ship.L_m;
  const double V = scene.config.initial.speed_m_s;
  const engine::PropulsionConfig& pc = ship.propulsion;
  // The engine's own surge parameters (mass, added mass, resistance, thrust) of this ship at this speed.
  const engine::ShipModel model(ship, scene.config.environment, V);
  const hydro::SurgeParameters& sp = model.surge();
  // Long enough for any ship the schema admits: the 1-DOF reference stop time, doubled, plus a margin.
  const hydro::CrashStop reference = hydro::crash_stop_reference(sp, V, 0.05, 1e6);
  const double duration_s = 2 * reference.time_s + 600;
  auto overrides = scenes::trial_overrides(scene, keep_canal, duration_s);
  overrides.push_back({"control.controller", "fixed", "trial"});
  overrides.push_back({"control.rudder_deg", "0", "trial"});
  overrides.push_back({"ship.hydro.surge", "propulsion", "trial"});
  overrides.push_back({"control.full_astern_at_s", "0", "trial"});
  overrides.push_back({"run.stop.when_dead_in_water", "true", "trial"});
  const Track track = run_track(file, overrides);
  double track_reach = 0;
  for (std::size_t k = 1; k < track.t.size(); ++k) {
    track_reach += std::hypot(track.x[k] - track.x[k - 1], track.y[k] - track.y[k - 1]);
  }
  const bool stopped = track.stop_reason == "dead_in_water";
  Json j;
  j["astern_order_s"] = 0;
  j["stopped"] = stopped;
  j["stop_reason"] = track.stop_reason;
  j["time_to_stop_s"] = track.t.empty() ? 0.0 : track.t.back();
  j["track_reach_m"] = track_reach;
  j["track_reach_L"] = track_reach / L;
  j["head_reach_m"] = track.x.empty() ? 0.0 : track.x.back() - track.x.front();
  j["lateral_deviation_m"] = track.y.empty() ? 0.0 : track.y.back() - track.y.front();
  j["final_heading_change_deg"] =
      track.heading_deg.empty() ? 0.0 : track.heading_deg.back() - track.heading_deg.front();
  j["model"] = {{"surge_added_mass_prime", pc.surge_added_mass_prime},
                {"resistance_prime", pc.resistance_prime},
                {"astern_thrust_ratio", pc.astern_thrust_ratio},
                {"reversal_time_s", pc.reversal_time_s},
                {"resistance_at_speed_N", sp.ahead_force_N},
                {"astern_force_N", sp.astern_force_N},
                {"note",
                 "surge model of hydro/surge.hpp: constant astern thrust after a linear reversal ramp; the "
                 "astern ratio and reversal time are assumptions unless the scene gives the ship's own"}};
  j["reference_1dof"] = {{"head_reach_m", reference.head_reach_m}, {"time_to_stop_s", reference.time_s}};
  const hydro::CrashStop instant =
      hydro::crash_stop_instant(sp.surge_mass_kg(), sp.resistance_N_s2_m2, sp.astern_force_N, V);
  j["instant_reversal_closed_form"] = {{"head_reach_m", instant.head_reach_m},
                                       {"time_to_stop_s", instant.time_s}};
  j["extended_limit_L"] = 20;
  criteria.push_back(criterion("stopping: track reach", stopped ? track_reach / L : -1, 15.0, "L"));
  return j;
}

int run_trial(const std::vector<std::string>& arguments) {
  const shipsim::Args args(arguments, {}, {"keep-canal", "quiet"});
  if (args.positional().size() != 2)
    throw shipsim::UsageError("expected: shipsim trial turning|zigzag|stopping SCENE");
  const std::string kind = args.positional()[0];
  if (kind != "turning" && kind != "zigzag" && kind != "stopping") {
    throw shipsim::UsageError("unknown trial '" + kind + "' (expected turning, zigzag or stopping)");
  }
  const std::filesystem::path file = args.positional()[1];
  scenes::Scene scene;
  try {
    scene = scenes::load_scene(file);
  } catch (const scenes::SceneError& error) {
    std::cerr << error.what() << "\n";
    return shipsim::kExitUsage;
  }
  const double L = scene.config.ship.L_m;
  const double V = scene.config.initial.speed_m_s;
  const double max_rudder_deg = hydro::rad_to_deg(scene.config.ship.rudder_actuator.max_angle_rad);
  const bool keep_canal = args.flag("keep-canal");
  Json out;
  out["trial"] = kind;
  out["scene"] = scene.document.text("name");
  out["ship"] = scene.config.ship.name;
  out["standard"] = "IMO MSC.137(76)";
  out["water"] = keep_canal ? "the scene's canal" : "deep open water";
  out["length_m"] = L;
  out["speed_m_s"] = V;
  out["L_over_V_s"] = L / V;

  std::vector<Json> criteria;
  try {
    if (kind == "turning") {
      const double duration_s = std::min(6000.0, 4 * 2 * hydro::kPi * L / V + 300);
      Json sides = Json::object();
      for (const double sign : {1.0, -1.0}) {
        auto overrides = scenes::trial_overrides(scene, keep_canal, duration_s);
        overrides.push_back({"control.controller", "fixed", "trial"});
        overrides.push_back({"control.rudder_deg", number_text(sign * max_rudder_deg), "trial"});
        overrides.push_back({"control.max_command_deg", number_text(max_rudder_deg), "trial"});
        const Track track = run_track(file, overrides);
        // Advance: distance along the approach course (x) from the execute point to 90 deg of heading change;
        // transfer: lateral (y) at 90 deg; tactical diameter: lateral at 180 deg.
        std::vector<double> dx(track.x.size()), dy(track.y.size());
        for (std::size_t k = 0; k < dx.size(); ++k) {
          dx[k] = track.x[k] - track.x[0];
          dy[k] = std::abs(track.y[k] - track.y[0]);
        }
        const double advance = crossing(track, 90, dx);
        const double transfer = crossing(track, 90, dy);
        const double tactical = crossing(track, 180, dy);
        Json side;
        side["rudder_deg"] = sign * max_rudder_deg;
        side["advance_m"] = advance;
        side["advance_L"] = advance / L;
        side["transfer_m"] = transfer;
        side["tactical_diameter_m"] = tactical;
        side["tactical_diameter_L"] = tactical / L;
        side["time_to_180_s"] = crossing(track, 180, track.t);
        const std::string name = sign > 0 ? "starboard" : "port";
        criteria.push_back(criterion(name + ": advance", advance / L, 4.5, "L"));
        criteria.push_back(criterion(name + ": tactical diameter", tactical / L, 5.0, "L"));
        sides[name] = side;
      }
      out["turning"] = sides;
      // Initial turning ability: 10 deg rudder; distance travelled until 10 deg of heading change <= 2.5 L.
      auto overrides = scenes::trial_overrides(scene, keep_canal, std::min(3000.0, 20 * L / V));
      overrides.push_back({"control.controller", "fixed", "trial"});
      overrides.push_back({"control.rudder_deg", "10", "trial"});
      const Track track = run_track(file, overrides);
      std::vector<double> travelled(track.t.size(), 0);
      for (std::size_t k = 1; k < travelled.size(); ++k) {
        travelled[k] =
            travelled[k - 1] + std::hypot(track.x[k] - track.x[k - 1], track.y[k] - track.y[k - 1]);
      }
      const double initial = crossing(track, 10, travelled);
      out["initial_turning"] = {
          {"rudder_deg", 10}, {"distance_to_10_deg_m", initial}, {"distance_L", initial / L}};
      criteria.push_back(
          criterion("initial turning: distance to 10 deg heading change", initial / L, 2.5, "L"));
    } else if (kind == "stopping") {
      out["stopping"] = stopping_trial(file, scene, keep_canal, criteria);
    } else {
      const double lv = L / V;
      Json tests = Json::object();
      for (const double angle : {10.0, 20.0}) {
        // Reversal at the first step where the heading passes +-angle; replays add one reversal each.
        std::vector<std::pair<double, double>> schedule = {{0.0, angle}};
        Track track;
        const double duration_s = std::min(6000.0, 12 * lv + 200);
        for (int reversal = 0; reversal < 5; ++reversal) {
          std::string points = "[";
          for (const auto& [t, d] : schedule) {
            points += (points.size() > 1 ? ", " : "") + std::string("{time_s: ") + number_text(t) +
                      ", rudder_deg: " + number_text(d) + "}";
          }
          points += "]";
          auto overrides = scenes::trial_overrides(scene, keep_canal, duration_s);
          overrides.push_back({"control.controller", "scheduled", "trial"});
          overrides.push_back({"control.schedule.interpolation", "step", "trial"});
          overrides.push_back({"control.schedule.points", points, "trial"});
          track = run_track(file, overrides);
          // The next reversal: heading passes -sign(current rudder) * angle... i.e. the rudder side.
          const double rudder = schedule.back().second;
          const double target = rudder > 0 ? angle : -angle;
          double when = -1;
          for (std::size_t k = 0; k < track.t.size(); ++k) {
            if (track.t[k] <= schedule.back().first) continue;
            if ((rudder > 0 && track.heading_deg[k] >= target) ||
                (rudder < 0 && track.heading_deg[k] <= target)) {
              when = track.t[k];
              break;
            }
          }
          if (when < 0) break;
          schedule.push_back({when, -rudder});
        }
        // Overshoots: the heading beyond the check angle after the 1st and 2nd reversals.
        std::vector<double> overshoots;
        for (std::size_t r = 1; r + 1 <= schedule.size() - 1 && overshoots.size() < 2; ++r) {
          const double start = schedule[r].first;
          const double end = schedule[r + 1].first;
          double extreme = 0;
          for (std::size_t k = 0; k < track.t.size(); ++k) {
            if (track.t[k] < start || track.t[k] > end) continue;
            extreme = schedule[r].second < 0 ? std::max(extreme, track.heading_deg[k])
                                             : std::min(extreme, track.heading_deg[k]);
          }
          overshoots.push_back(std::abs(extreme) - angle);
        }
        Json test;
        test["rudder_deg"] = angle;
        test["check_angle_deg"] = angle;
        Json reversals = Json::array();
        for (std::size_t r = 1; r < schedule.size(); ++r) reversals.push_back(schedule[r].first);
        test["reversal_times_s"] = reversals;
        test["first_overshoot_deg"] = overshoots.size() > 0 ? Json(overshoots[0]) : Json(nullptr);
        test["second_overshoot_deg"] = overshoots.size() > 1 ? Json(overshoots[1]) : Json(nullptr);
        const std::string name = angle == 10 ? "10/10" : "20/20";
        tests[name] = test;
        // MSC.137(76) 5.4.1-5.4.2: limits as functions of L/V (s).
        if (angle == 10) {
          const double first = lv < 10 ? 10 : lv >= 30 ? 20 : 5 + lv / 2;
          const double second = lv < 10 ? 25 : lv >= 30 ? 40 : 17.5 + 0.75 * lv;
          criteria.push_back(criterion("10/10 zigzag: first overshoot",
                                       overshoots.size() > 0 ? overshoots[0] : -1, first, "deg"));
          criteria.push_back(criterion("10/10 zigzag: second overshoot",
                                       overshoots.size() > 1 ? overshoots[1] : -1, second, "deg"));
        } else {
          criteria.push_back(criterion("20/20 zigzag: first overshoot",
                                       overshoots.size() > 0 ? overshoots[0] : -1, 25, "deg"));
        }
      }
      out["zigzag"] = tests;
    }
  } catch (const scenes::SceneError& error) {
    std::cerr << "the trial's scene is invalid:\n" << error.what() << "\n";
    return shipsim::kExitUsage;
  }
  bool pass = true;
  for (const auto& c : criteria) pass = pass && c["pass"].get<bool>();
  out["evaluated"] = true;
  out["criteria"] = criteria;
  out["pass"] = pass;
  std::cout << out.dump(2) << "\n";
  if (!args.flag("quiet")) {
    for (const auto& c : criteria) {
      std::cerr << "  " << (c["pass"].get<bool>() ? "pass" : "FAIL") << "  " << c["name"].get<std::string>()
                << ": " << c["value"].get<double>() << " " << c["unit"].get<std::string>() << " (limit "
                << c["limit"].get<double>() << ")\n";
    }
  }
  return shipsim::kExitOk;
}

const bool registered = shipsim::register_command(
    {"trial", "standard manoeuvres (turning, zigzag, stopping) with the IMO MSC.137(76) criteria",
     "usage: shipsim trial turning|zigzag|stopping SCENE [--keep-canal] [--quiet]\n\n"
     "Runs the standard manoeuvre on the scene's ship at its initial speed on the Bullet engine, in deep "
     "open\n"
     "water (30 km wide, h/d 30, no bank effect) unless --keep-canal, and prints JSON with the results and "
     "the\n"
     "IMO MSC.137(76) criteria:\n"
     "  turning   hard-over both ways: advance <= 4.5 L, tactical diameter <= 5 L; initial turning (10 deg\n"
     "            rudder): distance to 10 deg of heading change <= 2.5 L\n"
     "  zigzag    10/10 and 20/20: first and second overshoot within the limits as functions of L/V\n"
     "  stopping  crash stop: full astern at t = 0, rudder midships, on the propulsion surge model\n"
     "            (ship.propulsion; hydro/surge.hpp) until dead in the water: track reach <= 15 L\n\n"
     "Exit codes: 0 evaluated (see \"pass\"), 2 invalid scene or arguments, 3 the run failed.\n",
     run_trial});

}  // namespace
