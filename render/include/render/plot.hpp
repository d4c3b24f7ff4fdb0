#pragma once
// Track plots over the canal plan (Matsumura 1977, fig. 3-2 style) and time-series panels, to PNG and SVG.
// Plain input: per run, arrays of (t, x, y, psi, v, r, delta); the canal as polylines in the earth frame.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "render/image.hpp"
#include "render/snapshot.hpp"

namespace render {

// One run's time series (earth frame, SI). t_s, x_m, y_m are required and of equal length; the others may be
// empty (their panel is then left out) or of the same length.
struct PlotRun {
  std::string label;  // legend text, e.g. "y0/B = 0.4"
  std::vector<double> t_s;
  std::vector<double> x_m;        // along the canal
  std::vector<double> y_m;        // to starboard of the axis
  std::vector<double> psi_rad;    // heading
  std::vector<double> v_m_s;      // sway velocity
  std::vector<double> r_rad_s;    // yaw rate
  std::vector<double> delta_rad;  // rudder angle
  std::optional<Rgba> colour;     // none: the next palette colour
};

// The canal plan: walls (bank lines at the water), limit lines and the axis, in the earth frame.
struct CanalPlan {
  std::vector<Polyline> walls;
  std::vector<Polyline> limit_lines;
  std::optional<Polyline> centreline;
};

// Track plot layout. With ship particulars the axes read x/L and y/B (the papers' axes); without, metres.
struct TrackPlotSettings {
  int width_px = 1400;
  int height_px = 520;
  double ship_length_m = 0.0;          // L; > 0 with breadth: axes in x/L, y/B and ship outlines
  double ship_breadth_m = 0.0;         // B
  double outline_every_lengths = 1.0;  // ship outline every so many L of x travelled; 0: none
  std::string title;
};

// Time-series layout: one panel per quantity present (y, psi, v, r, delta) against t.
struct TimeSeriesSettings {
  int width_px = 1000;
  int height_px = 900;
  double ship_breadth_m = 0.0;  // > 0: the y panel reads y/B
  std::string title;
};

// The affine map a track plot uses from earth (x, y) metres to pixels (top-left origin): px = a + b * x,
// py = c + d * y. Exposed for tests and annotations.
struct PlotMapping {
  double a = 0.0, b = 1.0, c = 0.0, d = 1.0;
  Eigen::Vector2d to_pixel(double x_m, double y_m) const { return {a + b * x_m, c + d * y_m}; }
};

// Track plot: canal plan, one path per run (SVG class "track"), ship outlines, axes, legend.
// Throws std::invalid_argument for a run with unequal array lengths or no points.
Image track_plot_image(const CanalPlan& canal, const std::vector<PlotRun>& runs, const TrackPlotSettings& s);
std::string track_plot_svg(const CanalPlan& canal, const std::vector<PlotRun>& runs,
                           const TrackPlotSettings& s);
PlotMapping track_plot_mapping(const CanalPlan& canal, const std::vector<PlotRun>& runs,
                               const TrackPlotSettings& s);

// Time-series panels; each run is one path per panel (SVG class "series").
Image timeseries_image(const std::vector<PlotRun>& runs, const TimeSeriesSettings& s);
std::string timeseries_svg(const std::vector<PlotRun>& runs, const TimeSeriesSettings& s);

// Writes text whole (temporary file + rename). Throws std::runtime_error naming the path.
void write_text_file(const std::string& text, const std::filesystem::path& path);

}  // namespace render
