#pragma once
// Frame states from a table of named columns: the layout of shipsim's timeseries.csv (scenes/outputs.hpp), so
// `shipsim render RUN_DIR` is a CSV read plus these calls. Plain data in, plain data out.

#include <string>
#include <string_view>
#include <vector>

#include "render/snapshot.hpp"

namespace render {

// A numeric table: column names (units in the names) and rows of equal length.
struct ColumnTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};

struct TableFrames {
  std::vector<FrameState> frames;  // one per row; track_count = the rows up to and including it
  std::vector<TrackPoint> track;   // (t, x, y) of every row, for RunHistory::track
};

// Recognised columns: t_s, x_m, y_m (required; earth frame, G); optional z_m, roll_deg, pitch_deg,
// heading_deg, u_m_s, v_m_s (speed = hypot(u, v)), rudder_deg, offset_B, ukc_m, port_clearance_m,
// starboard_clearance_m, wall_force_N and rudder_force_N (body-y forces, N: drawn as arrows on the water
// abeam G and at the stern, x_B = -L/2). A missing angle or velocity reads 0; a missing offset, UKC or
// clearance is NaN (its HUD line is hidden). Other columns are ignored. Throws std::invalid_argument naming a
// missing required column or a row of the wrong length.
TableFrames frames_from_table(const ColumnTable& table, double ship_length_m);
// The column names frames_from_table reads (above), each a column of shipsim's time-series table
// (scenes/timeseries.hpp; render cannot see it, test_render checks the names against it).
const std::vector<std::string_view>& recognised_columns();

// shipsim's event names (events.json "kind"): "collision" -> kBankContact, "grounding" -> kGrounding,
// "limit_line" -> kLimitLineCrossed, anything else -> kOther.
EventKind event_kind_from_name(std::string_view name);

// Sets each frame's event_text to the latest event at most hold_s before it (its label, or its kind in words
// when the label is empty); frames with no such event get "".
void annotate_events(std::vector<FrameState>& frames, const std::vector<EventMarker>& events,
                     double hold_s = 15.0);

}  // namespace render
