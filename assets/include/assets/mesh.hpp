#pragma once
// The plain triangle mesh shared by the hull generator, the importers, the canal builder and the collision
// shapes.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace assets {

// An indexed triangle mesh. Positions are in metres in the frame the owner documents (for hulls: the body
// frame, docs/conventions.md: x forward, y starboard, z down, origin at G unless stated). Triangles wind so
// that the right-hand rule (b - a) x (c - a) gives the OUTWARD normal. Generated and imported hulls come in
// the hull frame H (origin at midships on the design waterline; see assets/mesh_checks.hpp), and
// assets::to_body_frame() moves them to G.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_m;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  std::size_t vertex_count() const { return vertices_m.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
};

}  // namespace assets
