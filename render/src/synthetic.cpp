// A synthetic run for tests, benchmarks and demos: trapezoidal canal, parametric hull, a drifting passage.
#include "render/synthetic.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "common/math.hpp"

namespace render {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

using common::kPi;

// Canal particulars (earth frame, metres).
constexpr double kCanalLength_m = 3000.0;
constexpr double kHalfWidth_m = 120.0;  // at the water line
constexpr double kDepth_m = 25.0;
constexpr double kSlope = 2.0;       // horizontal per vertical
constexpr double kBankTop_m = -5.0;  // earth z of the bank top (5 m above the water)
constexpr double kLandHalfWidth_m = 200.0;

// Ship particulars.
constexpr double kL_m = 300.0, kB_m = 50.0, kd_m = 19.0, kD_m = 27.0;
constexpr double kKG_m =
    15.0;  // G above the keel: body z of the keel is +(kKG_m), waterline z_B = kKG_m - kd_m
constexpr double kPassage_s = 120.0;
constexpr double kSpeed_m_s = 8.0 * 1852.0 / 3600.0;

// The passage: x along the canal, y drifting from 0.4 B toward the starboard bank, heading following the
// drift.
struct PathPoint {
  double x_m, y_m, psi_rad;
};
PathPoint path(double t_s) {
  const double s = std::clamp(t_s / kPassage_s, 0.0, 1.0);
  const double x = 1000.0 + kSpeed_m_s * t_s;
  const double y = 0.4 * kB_m + 40.0 * s * s;
  const double dy_dx = 80.0 * s / (kPassage_s * kSpeed_m_s);
  return {x, y, std::atan(dy_dx)};
}

// An extruded profile (y, z) along x in `segments` pieces, as a flat-shaded mesh.
Mesh extrude(const std::string& name, const std::vector<Vector2d>& profile, int segments,
             const Rgba& colour) {
  Mesh m;
  m.name = name;
  m.colour = colour;
  m.flat_shaded = true;
  const auto n = static_cast<std::uint32_t>(profile.size());
  for (int i = 0; i <= segments; ++i) {
    const double x = kCanalLength_m * i / segments;
    for (const Vector2d& p : profile) m.positions_m.emplace_back(x, p.x(), p.y());
  }
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(segments); ++i) {
    for (std::uint32_t j = 0; j + 1 < n; ++j) {
      const std::uint32_t a = i * n + j, b = a + 1, c = a + n, d = c + 1;
      m.triangles.push_back({a, c, b});
      m.triangles.push_back({b, c, d});
    }
  }
  return m;
}

}  // namespace

Mesh synthetic_hull_mesh(double length_m, double breadth_m, double draft_m, double depth_m,
                         int hull_triangles) {
  // Stations along x and points around each section, sized so that 5 ns^2 ~ hull_triangles.
  const int ns = std::max(8, static_cast<int>(std::lround(std::sqrt(std::max(hull_triangles, 200) / 5.0))));
  const int nx = std::max(6, static_cast<int>(std::lround(2.5 * ns)));
  const double keel_z = kKG_m * draft_m / kd_m;  // body z of the keel
  const double deck_z = keel_z - depth_m;
  const double waterline_z = keel_z - draft_m;
  const Rgba bottom{0.62f, 0.13f, 0.10f, 1.0f}, topside{0.15f, 0.17f, 0.21f, 1.0f};
  const Rgba deck_colour{0.52f, 0.30f, 0.24f, 1.0f}, house{0.92f, 0.92f, 0.90f, 1.0f};
  Mesh m;
  m.name = "hull";
  auto half_breadth = [&](double X) {
    const double u = std::min(std::abs(2.0 * X / length_m), 1.0);
    return 0.5 * breadth_m * std::max(1.0 - std::pow(u, 5.0), 0.015);
  };
  auto keel_at = [&](double X) {
    const double u = std::abs(2.0 * X / length_m);
    return u > 0.85 ? keel_z - (u - 0.85) / 0.15 * 0.35 * draft_m : keel_z;
  };
  // Sides: section points from the starboard deck edge round the keel to the port deck edge.
  for (int i = 0; i < nx; ++i) {
    const double X = -0.5 * length_m + length_m * i / (nx - 1);
    const double b = half_breadth(X), k = keel_at(X);
    for (int j = 0; j <= ns; ++j) {
      const double a = kPi * j / ns;
      const double c = std::cos(a), s = std::sin(a);
      const double y = b * std::copysign(std::pow(std::abs(c), 0.22), c);
      const double z = deck_z + (k - deck_z) * std::pow(std::abs(s), 0.22);
      m.positions_m.emplace_back(X, y, z);
      m.vertex_colours.push_back(z > waterline_z - 0.5 ? bottom : topside);
    }
  }
  const auto row = static_cast<std::uint32_t>(ns + 1);
  for (std::uint32_t i = 0; i + 1 < static_cast<std::uint32_t>(nx); ++i) {
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(ns); ++j) {
      const std::uint32_t a = i * row + j, b = a + 1, c = a + row, d = c + 1;
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({b, d, c});
    }
  }
  // Deck: its own vertices (a sharp edge and its own colour).
  const auto deck0 = static_cast<std::uint32_t>(m.positions_m.size());
  for (int i = 0; i < nx; ++i) {
    const double X = -0.5 * length_m + length_m * i / (nx - 1);
    const double b = half_breadth(X);
    m.positions_m.emplace_back(X, b, deck_z);
    m.positions_m.emplace_back(X, -b, deck_z);
    m.vertex_colours.push_back(deck_colour);
    m.vertex_colours.push_back(deck_colour);
  }
  for (std::uint32_t i = 0; i + 1 < static_cast<std::uint32_t>(nx); ++i) {
    const std::uint32_t s0 = deck0 + 2 * i, p0 = s0 + 1, s1 = s0 + 2, p1 = s0 + 3;
    m.triangles.push_back({s0, s1, p0});
    m.triangles.push_back({p0, s1, p1});
  }
  // Transom and stem: fans closing the end sections.
  for (int end = 0; end < 2; ++end) {
    const std::uint32_t first = end == 0 ? 0 : static_cast<std::uint32_t>(nx - 1) * row;
    const double X = end == 0 ? -0.5 * length_m : 0.5 * length_m;
    const auto centre = static_cast<std::uint32_t>(m.positions_m.size());
    m.positions_m.emplace_back(X, 0.0, 0.5 * (deck_z + keel_at(X)));
    m.vertex_colours.push_back(topside);
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(ns); ++j) {
      m.triangles.push_back({centre, first + j + 1, first + j});
    }
  }
  // Bridge house aft: a box on the deck.
  const double hx0 = -0.45 * length_m, hx1 = -0.36 * length_m, hy = 0.4 * breadth_m, hz = deck_z - 16.0;
  // Four vertices per face, so the smooth normals come out flat.
  auto corner = [&](int c) {
    return Vector3d((c & 1) ? hx1 : hx0, (c & 2) ? hy : -hy, (c & 4) ? hz : deck_z);
  };
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    const auto q = static_cast<std::uint32_t>(m.positions_m.size());
    for (int c : f) {
      m.positions_m.push_back(corner(c));
      m.vertex_colours.push_back(house);
    }
    m.triangles.push_back({q, q + 1, q + 2});
    m.triangles.push_back({q, q + 2, q + 3});
  }
  // Wind every triangle outward (assets::TriangleMesh's convention): its normal points away from a reference
  // inside the solid (the house's centre, or the hull's axis at mid-depth near that station).
  const std::size_t house_first = m.triangles.size() - 12;
  const Vector3d house_centre(0.5 * (hx0 + hx1), 0.0, 0.5 * (hz + deck_z));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    auto& tri = m.triangles[t];
    const Vector3d a = m.positions_m[tri[0]], b = m.positions_m[tri[1]], c = m.positions_m[tri[2]];
    const Vector3d centroid = (a + b + c) / 3.0;
    const Vector3d inside = t >= house_first
                                ? house_centre
                                : Vector3d(std::clamp(centroid.x(), -0.45 * length_m, 0.45 * length_m), 0.0,
                                           0.5 * (deck_z + keel_z));
    if ((b - a).cross(c - a).dot(centroid - inside) < 0.0) std::swap(tri[1], tri[2]);
  }
  return m;
}

RunHistory synthetic_run(int hull_triangles) {
  RunHistory run;
  const Rgba bank{0.70f, 0.63f, 0.45f, 1.0f}, bed{0.52f, 0.48f, 0.37f, 1.0f};
  const double toe = kHalfWidth_m - kSlope * kDepth_m;      // bed half-width
  const double crest = kHalfWidth_m - kSlope * kBankTop_m;  // bank-top edge (|y|)
  run.canal.meshes.push_back(extrude(
      "port bank", {{-kLandHalfWidth_m, kBankTop_m}, {-crest, kBankTop_m}, {-toe, kDepth_m}}, 30, bank));
  run.canal.meshes.push_back(extrude("bed", {{-toe, kDepth_m}, {toe, kDepth_m}}, 30, bed));
  run.canal.meshes.push_back(extrude(
      "starboard bank", {{toe, kDepth_m}, {crest, kBankTop_m}, {kLandHalfWidth_m, kBankTop_m}}, 30, bank));
  run.canal.centreline = {
      "centreline", {{0.0, 0.0}, {kCanalLength_m, 0.0}}, {0.95f, 0.95f, 0.95f, 1.0f}, 1.5};
  const double limit = kHalfWidth_m - kB_m;  // Matsumura's stop line: b/2 - B from the axis
  run.canal.limit_lines.push_back(
      {"port limit", {{0.0, -limit}, {kCanalLength_m, -limit}}, {1.0f, 0.8f, 0.1f, 1.0f}, 2.0});
  run.canal.limit_lines.push_back(
      {"starboard limit", {{0.0, limit}, {kCanalLength_m, limit}}, {1.0f, 0.8f, 0.1f, 1.0f}, 2.0});
  run.canal.water = {0.0, kCanalLength_m, -crest, crest};
  run.canal.depth_m = kDepth_m;
  run.hull.mesh = synthetic_hull_mesh(kL_m, kB_m, kd_m, kD_m, hull_triangles);
  run.hull.length_m = kL_m;
  run.hull.breadth_m = kB_m;
  run.hull.draft_m = kd_m;
  for (int k = 0; k <= static_cast<int>(kPassage_s); ++k) {
    const PathPoint p = path(k);
    run.track.push_back({static_cast<double>(k), p.x_m, p.y_m});
  }
  const PathPoint touch = path(0.9 * kPassage_s);
  run.events.push_back({0.9 * kPassage_s, Vector3d(touch.x_m, touch.y_m + 0.5 * kB_m, 0.0),
                        EventKind::kBankContact, "contact"});
  return run;
}

std::vector<FrameState> synthetic_states(const RunHistory& run, int count, double dt_s) {
  std::vector<FrameState> states;
  const double B = run.hull.breadth_m, L = run.hull.length_m;
  for (int k = 0; k < count; ++k) {
    const double t = k * dt_s;
    const double s = std::clamp(t / kPassage_s, 0.0, 1.0);
    const PathPoint p = path(t);
    FrameState f;
    f.time_s = t;
    const double squat_m = 0.6 * s;
    f.pose.position_m = Vector3d(p.x_m, p.y_m, (kd_m - kKG_m) + squat_m);
    f.pose.roll_rad = (1.0 + 3.0 * s) * kPi / 180.0;
    f.pose.pitch_rad = -0.1 * s * kPi / 180.0;
    f.pose.yaw_rad = p.psi_rad;
    f.speed_m_s = kSpeed_m_s;
    f.heading_rad = p.psi_rad;
    f.rudder_rad = -(5.0 + 10.0 * s) * kPi / 180.0;
    f.offset_over_B = p.y_m / B;
    f.ukc_m = kDepth_m - (kd_m + squat_m);
    f.bank_clearance_port_m = (p.y_m - 0.5 * B) + kHalfWidth_m;
    f.bank_clearance_stbd_m = kHalfWidth_m - (p.y_m + 0.5 * B);
    if (f.bank_clearance_stbd_m < 45.0) f.event_text = "bank clearance under 45 m";
    const Vector3d g = f.pose.position_m;
    f.forces.push_back({g, Vector3d(0.0, 2.0e6 * (0.3 + s), 0.0), "wall suction", {1.0f, 0.85f, 0.1f, 1.0f}});
    const Vector3d stern = g - 0.48 * L * Vector3d(std::cos(p.psi_rad), std::sin(p.psi_rad), 0.0);
    f.forces.push_back({stern, Vector3d(0.0, -1.2e6, 0.0), "rudder", {0.3f, 0.9f, 1.0f, 1.0f}});
    states.push_back(std::move(f));
  }
  return states;
}

}  // namespace render
