#pragma once
// Internal: the water of the 3D views drawn as a tint of what lies below it (renderer.cpp): the static meshes
// split at the still-water plane, the water's footprint in plan, its open faces, and line simplification.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "gl.hpp"
#include "render/snapshot.hpp"

namespace render::detail {

// Cuts indexed triangles at the still-water plane (z = 0 in the renderer frame, whose origin is at z = 0):
// every triangle that crosses it becomes its pieces above and below (a triangle and a quad, fanned), and the
// vertices of the triangles below get under_water = 1, so the water tint can be applied per vertex without a
// triangle straddling the plane. Returns one vertex per triangle corner (indices 0, 1, 2, ...); the windings
// are kept.
std::vector<Vertex> split_at_waterline(const std::vector<Vertex>& v, const std::vector<GLuint>& idx);

// The water's footprint in plan (earth frame, xy): the water mesh's triangles, or the water extent's
// rectangle.
struct Footprint {
  std::vector<Eigen::Vector2d> points_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  static Footprint of(const StaticGeometry& canal);
  // Whether p lies in a triangle or within tolerance_m of one.
  bool contains(const Eigen::Vector2d& p, double tolerance_m) const;
  // The edges of one triangle only: the outline of the water.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boundary() const;
};

// The water's open faces: where the outline of the water crosses the channel (a canal's ends), the vertical
// face of the water under that edge, from the surface down to the static meshes' profile in its plane, so
// that the eye does not look through the end of the trough at the land or sky. Triangles (three vertices
// each, renderer frame = earth minus origin_m) of `colour`, under_water = 1; none where the profile is at
// the surface (an edge along a bank) or the static meshes close the plane (a wall, a solid's end cap).
std::vector<Vertex> open_water_faces(const std::vector<Mesh>& meshes, const Footprint& footprint,
                                     const Eigen::Vector3d& origin_m, const Rgba& colour);

// The polyline without the points that lie within tolerance_m of the straight line through their
// neighbours kept (a straight canal's axis sampled every few metres becomes one segment: every segment drawn
// is two triangles to set up).
std::vector<Eigen::Vector2d> without_collinear_points(const std::vector<Eigen::Vector2d>& points,
                                                      double tolerance_m);

}  // namespace render::detail
