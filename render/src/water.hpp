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

// Splits a static mesh's uploaded vertices and indices (renderer frame = earth minus origin_m; from `mesh`,
// whose triangles tell whether it is closed and which way it is wound) at the still-water plane
// (split_at_waterline), and keeps the water tint (under_water) only on the pieces below it that the footprint
// covers, to tolerance_m. Returns whether it covers every up-facing one (a closed mesh's winding says which
// side is up; an open surface counts either side): hidden faces, as a bank solid's bottom, may reach beyond.
bool tint_static_mesh(const Mesh& mesh, std::vector<Vertex>& vertices, std::vector<GLuint>& indices,
                      const Footprint& footprint, const Eigen::Vector3d& origin_m, double tolerance_m);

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
