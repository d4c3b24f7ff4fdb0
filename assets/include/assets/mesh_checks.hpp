#pragma once
// Checks on a TriangleMesh: bounds, vertex welding, watertightness, degenerate triangles, normal orientation,
// and the bounding box against the ship's particulars.
//
// The hull frame H used by every hull mesh in this library (generated or imported):
//   origin on the centreline, at midships (half-way along L), in the design waterplane;
//   x forward, y starboard, z DOWN (docs/conventions.md#mesh-axes), metres.
// So the keel is at z = +d (the design draft), the upper deck at z = d - D, and the still water surface of
// the design condition is z = 0. The body frame B (origin at G) differs by a translation only:
//   p_B = p_H - p_HG_H, with p_HG_H = (LCG from midships, 0, d - KG)   (see to_body_frame()).

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "assets/mesh.hpp"

namespace assets {

// Axis-aligned bounds of the vertices (m, in the mesh's frame).
struct MeshBounds {
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_m() const { return max_m - min_m; }
};
// Throws std::invalid_argument for a mesh without vertices.
MeshBounds bounds(const TriangleMesh& mesh);

// Merges vertices closer than tolerance_m (0: identical positions only), remaps the triangles and drops those
// that collapse (two equal indices). Keeps the first occurrence's position; order of first use is preserved.
TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance_m = 0.0);

// Translates every vertex: p_new = p + offset_m.
TriangleMesh translated(const TriangleMesh& mesh, const Eigen::Vector3d& offset_m);
// The hull-frame mesh expressed in the body frame: p_B = p_H - p_HG_H (G's position in the hull frame, m).
TriangleMesh to_body_frame(const TriangleMesh& mesh_H, const Eigen::Vector3d& p_HG_H_m);

// Appends b's vertices and triangles to a (indices offset). Components stay separate (no welding).
void append(TriangleMesh& a, const TriangleMesh& b);

// Area-weighted vertex normals (unit, outward for an outward-wound mesh). Zero for unused vertices.
std::vector<Eigen::Vector3d> vertex_normals(const TriangleMesh& mesh);

// The topology of an indexed mesh (weld first if its vertices are not shared, e.g. a raw STL).
struct TopologyReport {
  std::size_t triangle_count = 0;
  std::size_t edge_count = 0;
  std::size_t boundary_edges = 0;        // used by one triangle: a hole
  std::size_t non_manifold_edges = 0;    // used by more than two triangles
  std::size_t inconsistent_edges = 0;    // two triangles run the edge the same way: winding flips across it
  std::size_t degenerate_triangles = 0;  // repeated index, or area below the threshold
  std::size_t bad_indices = 0;           // an index beyond the vertex list
  double signed_volume_m3 = 0;           // divergence theorem; > 0 for a closed mesh with outward normals
  // Closed: every edge shared by exactly two triangles running it in opposite directions.
  bool watertight() const {
    return triangle_count > 0 && boundary_edges == 0 && non_manifold_edges == 0 && inconsistent_edges == 0 &&
           bad_indices == 0;
  }
  // Watertight, no degenerate triangles, and wound outward (positive enclosed volume).
  bool sound() const { return watertight() && degenerate_triangles == 0 && signed_volume_m3 > 0; }
  std::string message;  // one line per problem found; empty when sound()
};
// degenerate_area_fraction: a triangle is degenerate when its area is below this times the squared
// bounding-box diagonal.
TopologyReport check_topology(const TriangleMesh& mesh, double degenerate_area_fraction = 1e-14);

// Generalised winding number of the closed mesh about point p (m): ~1 inside, ~0 outside (solid angles,
// Van Oosterom & Strackee 1983). Robust to small holes; O(triangles).
double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p_m);

// Counts triangles whose normal points into the body: a ray from a point a small step along the normal
// crosses the mesh an odd number of times. Needs a closed mesh (orientation of the others does not matter);
// overlapping closed components count as inside each other. Checks every triangle when the mesh has at most
// max_samples triangles, else an evenly spaced sample of max_samples of them. O(samples x triangles).
std::size_t count_inward_triangles(const TriangleMesh& mesh, std::size_t max_samples = 4000);

// Main dimensions a hull mesh should span (m). depth_m = 0: unknown (the z extent is then only checked to
// reach the keel at the draft).
struct HullDimensions {
  double length_m = 0;
  double breadth_m = 0;
  double depth_m = 0;
  double draft_m = 0;
};

// Compares the bounding box of a hull-frame mesh with the particulars: x extent with L, y with B, z with D
// (when known), and the keel (max z) with +d. Returns one warning per quantity beyond tolerance (relative);
// empty when all agree.
std::vector<std::string> check_hull_extents(const TriangleMesh& mesh_H, const HullDimensions& dimensions,
                                            double tolerance = 0.05);

}  // namespace assets
