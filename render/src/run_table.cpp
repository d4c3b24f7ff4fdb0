// Frame states from a named-column table (shipsim's timeseries.csv layout).
#include "render/run_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace render {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string_view kind_words(EventKind kind) {
  switch (kind) {
    case EventKind::kBankContact:
      return "bank contact";
    case EventKind::kGrounding:
      return "grounding";
    case EventKind::kLimitLineCrossed:
      return "limit line crossed";
    case EventKind::kOther:
      break;
  }
  return "event";
}

}  // namespace

const std::vector<std::string_view>& recognised_columns() {
  static const std::vector<std::string_view> names = {"t_s",
                                                      "x_m",
                                                      "y_m",
                                                      "z_m",
                                                      "roll_deg",
                                                      "pitch_deg",
                                                      "heading_deg",
                                                      "u_m_s",
                                                      "v_m_s",
                                                      "rudder_deg",
                                                      "offset_B",
                                                      "ukc_m",
                                                      "port_clearance_m",
                                                      "starboard_clearance_m",
                                                      "wall_force_N",
                                                      "rudder_force_N"};
  return names;
}

TableFrames frames_from_table(const ColumnTable& table, double ship_length_m) {
  auto find = [&](std::string_view name) -> std::optional<std::size_t> {
    // Only the listed names are read (tests check them against shipsim's time-series table).
    const auto& known = recognised_columns();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      throw std::logic_error("render: column '" + std::string(name) + "' is not in recognised_columns()");
    }
    const auto it = std::find(table.columns.begin(), table.columns.end(), name);
    if (it == table.columns.end()) return std::nullopt;
    return static_cast<std::size_t>(it - table.columns.begin());
  };
  auto require = [&](std::string_view name) {
    const auto c = find(name);
    if (!c) {
      throw std::invalid_argument("render: time series has no column '" + std::string(name) +
                                  "' (t_s, x_m and y_m are required)");
    }
    return *c;
  };
  const std::size_t t = require("t_s"), x = require("x_m"), y = require("y_m");
  const auto z = find("z_m"), roll = find("roll_deg"), pitch = find("pitch_deg"),
             heading = find("heading_deg");
  const auto u = find("u_m_s"), v = find("v_m_s"), rudder = find("rudder_deg"), offset = find("offset_B");
  const auto ukc = find("ukc_m"), port = find("port_clearance_m"), stbd = find("starboard_clearance_m");
  const auto wall = find("wall_force_N"), rudder_force = find("rudder_force_N");
  TableFrames out;
  out.frames.reserve(table.rows.size());
  out.track.reserve(table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const std::vector<double>& row = table.rows[i];
    if (row.size() != table.columns.size()) {
      throw std::invalid_argument("render: time-series row " + std::to_string(i + 1) + " has " +
                                  std::to_string(row.size()) + " values, expected " +
                                  std::to_string(table.columns.size()));
    }
    auto get = [&](const std::optional<std::size_t>& c, double missing) { return c ? row[*c] : missing; };
    FrameState f;
    f.time_s = row[t];
    f.pose.position_m = Eigen::Vector3d(row[x], row[y], get(z, 0.0));
    f.pose.roll_rad = get(roll, 0.0) * kDeg;
    f.pose.pitch_rad = get(pitch, 0.0) * kDeg;
    f.pose.yaw_rad = get(heading, 0.0) * kDeg;
    f.heading_rad = f.pose.yaw_rad;
    f.speed_m_s = std::hypot(get(u, 0.0), get(v, 0.0));
    f.rudder_rad = get(rudder, 0.0) * kDeg;
    f.offset_over_B = get(offset, kNaN);
    f.ukc_m = get(ukc, kNaN);
    f.bank_clearance_port_m = get(port, kNaN);
    f.bank_clearance_stbd_m = get(stbd, kNaN);
    // Body-y forces as arrows on the water: the wall force abeam G, the rudder force at the stern.
    const double psi = f.pose.yaw_rad;
    const Eigen::Vector3d ahead(std::cos(psi), std::sin(psi), 0.0),
        starboard(-std::sin(psi), std::cos(psi), 0.0);
    const Eigen::Vector3d g_water(row[x], row[y], 0.0);
    if (wall && row[*wall] != 0.0) {
      f.forces.push_back({g_water, row[*wall] * starboard, "wall force", {1.0f, 0.85f, 0.1f, 1.0f}});
    }
    if (rudder_force && row[*rudder_force] != 0.0) {
      f.forces.push_back({g_water - 0.5 * ship_length_m * ahead,
                          row[*rudder_force] * starboard,
                          "rudder force",
                          {0.3f, 0.9f, 1.0f, 1.0f}});
    }
    f.track_count = i + 1;
    out.frames.push_back(std::move(f));
    out.track.push_back({row[t], row[x], row[y]});
  }
  return out;
}

EventKind event_kind_from_name(std::string_view name) {
  if (name == "collision") return EventKind::kBankContact;
  if (name == "grounding") return EventKind::kGrounding;
  if (name == "limit_line") return EventKind::kLimitLineCrossed;
  return EventKind::kOther;
}

void annotate_events(std::vector<FrameState>& frames, const std::vector<EventMarker>& events, double hold_s) {
  for (FrameState& f : frames) {
    const EventMarker* latest = nullptr;
    for (const EventMarker& e : events) {
      if (e.time_s <= f.time_s && e.time_s >= f.time_s - hold_s && (!latest || e.time_s >= latest->time_s)) {
        latest = &e;
      }
    }
    f.event_text = latest == nullptr       ? std::string()
                   : latest->label.empty() ? std::string(kind_words(latest->kind))
                                           : latest->label;
  }
}

}  // namespace render
