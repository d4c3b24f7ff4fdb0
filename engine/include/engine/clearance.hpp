#pragma once
// Clearances from the real hull (docs/conventions.md#clearances): the shortest distance between the ship's
// collision hull (every vertex of its convex hull or of its collision mesh's parts, above the water as well
// as below: flare, overhangs, the deck edge) and each bank's surface (the section's profile from the toe up
// to the bank top and across the top), and the under-keel clearance from the hull's lowest point over the
// local bed, in the ship's actual pose (heel, trim, squat). Each with where it occurs: the hull point in the
// body frame and the surface point in canal coordinates.
//
// The distance is measured in the canal's cross-section plane of each hull point (the banks are prisms along
// the axis, surfaces of revolution in a bend): from each hull vertex to the bank's surface polyline, and from
// each convex corner of the bank (a slope's top edge, a platform's edge) to the hull's silhouette in that
// plane (the convex hull of the vertices' section coordinates). Bank clearances are between the collision
// surfaces: the hull's collision margin is subtracted, so a clearance <= 0 is where Bullet's contact begins.

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "engine/canal.hpp"

namespace engine {

// One surface's clearance and where it occurs.
struct SurfaceClearance {
  double distance_m = std::numeric_limits<double>::infinity();  // m; < 0 = overlap (depth into the surface)
  Eigen::Vector3d hull_point_B_m = Eigen::Vector3d::Zero();     // the hull's nearest point, body frame (m)
  // The surface's nearest point: station along the axis (m), offset from the axis (m, + starboard), z (m,
  // down; the bed's depth for the UKC).
  double surface_station_m = 0, surface_offset_m = 0, surface_z_m = 0;
};

struct ShipClearance {
  SurfaceClearance port, starboard, bed;  // bed: the UKC, depth - z of the hull's lowest point
  // By index, as ClearanceProbe::Surfaces and the contact arrays: 0 port, 1 starboard, 2 bed.
  SurfaceClearance& surface(std::size_t i) { return i == 0 ? port : i == 1 ? starboard : bed; }
};

// The probe of one hull in one canal. measure() is allocation-free after construction (its scratch is the
// object's: one probe per simulation, not shared between threads).
class ClearanceProbe {
 public:
  // points_B_m: the collision hull's vertices, body frame (m); margin_m: Bullet's collision margin of the
  // hull (subtracted from the bank distances). keel_z_B_m: the body z of keel points that the collision
  // shape raised by the margin (so that its bottom is the keel, Simulation): their margin along a direction
  // u (z down) is margin (1 - u_z); infinity: none raised. Requires at least one point.
  ClearanceProbe(const CanalGeometry& canal, std::vector<Eigen::Vector3d> points_B_m, double margin_m,
                 double keel_z_B_m = std::numeric_limits<double>::infinity());

  // Which surfaces measure() evaluates: port, starboard, bed (ShipClearance's order).
  using Surfaces = std::array<bool, 3>;
  static constexpr Surfaces kAllSurfaces{true, true, true};

  // The clearances of the hull with G at g_m (earth, m) and body-to-earth rotation R, G located at
  // g_location (CanalGeometry::locate). hint: the caller's segment hint for locate(). Only the surfaces in
  // `which` are measured (each exactly as when all are: the surfaces do not depend on each other); the others
  // are left at their defaults (distance infinity).
  ShipClearance measure(const Eigen::Vector3d& g_m, const Eigen::Matrix3d& R, const CanalLocation& g_location,
                        std::size_t& hint, const Surfaces& which = kAllSurfaces) const;

  // The same measurement done point by point in the plainest way (the test oracle of measure(), which packs
  // the points' coordinates, skips work that cannot change the result and must give the same bits).
  ShipClearance measure_reference(const Eigen::Vector3d& g_m, const Eigen::Matrix3d& R,
                                  const CanalLocation& g_location, std::size_t& hint,
                                  const Surfaces& which = kAllSurfaces) const;

  // Lower bounds (m) of measure()'s port, starboard and bed clearances for the same pose, from the hull's
  // bounding box (a few dozen flops); -infinity where no bound is known (a bend, a varying section). A step
  // whose bounds exceed the run's minima cannot set a new minimum: the engine measures it only if recorded.
  std::array<double, 3> lower_bounds(const Eigen::Vector3d& g_m, const Eigen::Matrix3d& R,
                                     const CanalLocation& g_location) const;

  const std::vector<Eigen::Vector3d>& points_B_m() const { return points_B_m_; }

 private:
  struct Bank {
    // The surface in (outward distance from the axis, z): the top's outer edge, the top point, down the
    // profile to the toe on the bed.
    std::vector<Eigen::Vector2d> surface;
    // Half-planes n . p <= c of the convex hull of the solid (a lower bound of the distance to it).
    std::vector<Eigen::Vector3d> hull_planes;
    std::vector<Eigen::Vector2d> corners;  // the solid's convex corners facing the water
    double toe_w_m = 0, top_z_m = 0, bottom_z_m = 0;
  };
  Bank bank_at(BankSide side, double station_m) const;
  // Signed distance (m) from (w, z) to a bank's surface and the nearest surface point; negative inside.
  double bank_distance(const Bank& bank, BankSide side, double station_m, const Eigen::Vector2d& p,
                       Eigen::Vector2d& nearest) const;

  // A straight segment's frame about G (clearance.cpp): a point's station, offset and z from its body
  // coordinates.
  struct AxisFrame;
  // The smallest and largest offset and z (m) of the points in the scratch arrays.
  struct PointsBox {
    double offset_min_m = 0, offset_max_m = 0, z_min_m = 0, z_max_m = 0;
  };
  // One bank's clearance from the points' coordinates in the scratch arrays (measure()). frame: where the
  // stations were not computed (null: station_m_ holds them).
  void measure_bank(int side_index, const Bank& bank, double s_g, const AxisFrame* frame,
                    const PointsBox& box, SurfaceClearance& result) const;
  // A bank distance's margin: the hull's collision margin along the direction from the hull point `from` to
  // the surface point `to` (d: the distance, negative inside); a raised keel point's is smaller towards a
  // surface below it (1 - u_z of it, z down).
  double margin_along(bool keel, const Eigen::Vector2d& from, const Eigen::Vector2d& to, double d) const;
  double station_of(const AxisFrame* frame, std::size_t i) const;

  const CanalGeometry* canal_;
  std::vector<Eigen::Vector3d> points_B_m_;
  std::vector<double> x_B_m_, y_B_m_, z_B_m_;  // points_B_m_ as three arrays (measure()'s packed loops)
  double margin_m_;
  double keel_z_B_m_;
  double reach_m_ = 0;  // the largest horizontal distance of a hull point from G (m)
  Eigen::Vector3d box_centre_B_m_ = Eigen::Vector3d::Zero(), box_half_B_m_ = Eigen::Vector3d::Zero();
  // True when G's segment is straight and the hull within it (measure()'s rotation about G applies).
  bool affine_at(const CanalLocation& g_location) const;
  bool uniform_ = true;
  std::array<Bank, 2> banks_;  // port, starboard (a uniform section's)
  // Scratch per point: station, offset from the axis, z (m); a lower bound of its distance to one bank (or
  // its gap over a varying bed); (w, z) as points (a corner inside the silhouette).
  mutable std::vector<double> station_m_, offset_m_, z_m_, lower_bound_;
  mutable std::vector<Eigen::Vector2d> section_;
};

}  // namespace engine
