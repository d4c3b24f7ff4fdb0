#include "assets/mesh_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include <Eigen/Geometry>

#include "common/format.hpp"
#include "common/math.hpp"

namespace assets {

namespace {

using common::kPi;

std::string format_m(double value_m) { return common::format_fixed(value_m, value_m < 10 ? 3 : 2); }

// Quantised key of a position for welding with a tolerance.
struct CellKey {
  std::int64_t x, y, z;
  bool operator<(const CellKey& o) const { return std::tie(x, y, z) < std::tie(o.x, o.y, o.z); }
};

}  // namespace

MeshBounds bounds(const TriangleMesh& mesh) {
  if (mesh.vertices_m.empty()) throw std::invalid_argument("bounds: the mesh has no vertices");
  MeshBounds b;
  b.min_m = b.max_m = mesh.vertices_m.front();
  for (const auto& v : mesh.vertices_m) {
    b.min_m = b.min_m.cwiseMin(v);
    b.max_m = b.max_m.cwiseMax(v);
  }
  return b;
}

TriangleMesh weld_vertices(const TriangleMesh& mesh, double tolerance_m) {
  TriangleMesh out;
  std::vector<std::uint32_t> remap(mesh.vertices_m.size());
  if (tolerance_m <= 0) {
    // Exact positions: a hash map on the coordinates' bit patterns (+0 and -0 made equal first).
    struct Key {
      std::array<std::uint64_t, 3> bits;
      bool operator==(const Key& o) const { return bits == o.bits; }
    };
    struct KeyHash {
      std::size_t operator()(const Key& k) const {
        std::uint64_t h = 0x9E3779B97F4A7C15ull;
        for (const auto b : k.bits) h = (h ^ b) * 0x100000001B3ull + (h >> 29);
        return static_cast<std::size_t>(h);
      }
    };
    const auto bits_of = [](double x) {
      const double y = x + 0.0;  // -0 -> +0
      std::uint64_t b = 0;
      std::memcpy(&b, &y, sizeof b);
      return b;
    };
    std::unordered_map<Key, std::uint32_t, KeyHash> index;
    index.reserve(mesh.vertices_m.size());
    for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
      const auto& v = mesh.vertices_m[i];
      auto [it, inserted] = index.try_emplace(Key{{bits_of(v.x()), bits_of(v.y()), bits_of(v.z())}},
                                              static_cast<std::uint32_t>(out.vertices_m.size()));
      if (inserted) out.vertices_m.push_back(v);
      remap[i] = it->second;
    }
  } else {
    // Grid cells of the tolerance; a vertex joins the first earlier vertex within tolerance in the 27 cells.
    std::map<CellKey, std::vector<std::uint32_t>> grid;
    for (std::size_t i = 0; i < mesh.vertices_m.size(); ++i) {
      const auto& v = mesh.vertices_m[i];
      const CellKey c{static_cast<std::int64_t>(std::floor(v.x() / tolerance_m)),
                      static_cast<std::int64_t>(std::floor(v.y() / tolerance_m)),
                      static_cast<std::int64_t>(std::floor(v.z() / tolerance_m))};
      std::int64_t found = -1;
      for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx)
        for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy)
          for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
            const auto it = grid.find({c.x + dx, c.y + dy, c.z + dz});
            if (it == grid.end()) continue;
            for (const auto j : it->second)
              if ((out.vertices_m[j] - v).norm() <= tolerance_m) {
                found = j;
                break;
              }
          }
      if (found < 0) {
        found = static_cast<std::int64_t>(out.vertices_m.size());
        out.vertices_m.push_back(v);
        grid[c].push_back(static_cast<std::uint32_t>(found));
      }
      remap[i] = static_cast<std::uint32_t>(found);
    }
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> r{remap.at(t[0]), remap.at(t[1]), remap.at(t[2])};
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;
    out.triangles.push_back(r);
  }
  return out;
}

TriangleMesh translated(const TriangleMesh& mesh, const Eigen::Vector3d& offset_m) {
  TriangleMesh out = mesh;
  for (auto& v : out.vertices_m) v += offset_m;
  return out;
}

TriangleMesh to_body_frame(const TriangleMesh& mesh_H, const Eigen::Vector3d& p_HG_H_m) {
  return translated(mesh_H, -p_HG_H_m);
}

void append(TriangleMesh& a, const TriangleMesh& b) {
  const auto base = static_cast<std::uint32_t>(a.vertices_m.size());
  a.vertices_m.insert(a.vertices_m.end(), b.vertices_m.begin(), b.vertices_m.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

std::vector<Eigen::Vector3d> vertex_normals(const TriangleMesh& mesh) {
  std::vector<Eigen::Vector3d> normals(mesh.vertices_m.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d n = (mesh.vertices_m[t[1]] - a).cross(mesh.vertices_m[t[2]] - a);  // 2 x area
    for (const auto i : t) normals[i] += n;
  }
  for (auto& n : normals) {
    const double length = n.norm();
    if (length > 0) n /= length;
  }
  return normals;
}

TopologyReport check_topology(const TriangleMesh& mesh, double degenerate_area_fraction) {
  TopologyReport report;
  report.triangle_count = mesh.triangles.size();
  const std::size_t nv = mesh.vertices_m.size();
  double diagonal_m = 0;
  if (nv > 0) diagonal_m = bounds(mesh).extent_m().norm();
  const double min_area_m2 = degenerate_area_fraction * diagonal_m * diagonal_m;

  // Each undirected edge: how many triangles use it, and the sum of directions (+1 low->high, -1 high->low).
  struct EdgeUse {
    int count = 0;
    int direction_sum = 0;
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(mesh.triangles.size() * 2);
  double volume6 = 0;
  for (const auto& t : mesh.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
      ++report.bad_indices;
      continue;
    }
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_m[t[1]];
    const Eigen::Vector3d& c = mesh.vertices_m[t[2]];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    if (repeated || 0.5 * (b - a).cross(c - a).norm() <= min_area_m2) ++report.degenerate_triangles;
    volume6 += a.dot(b.cross(c));
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = t[k], j = t[(k + 1) % 3];
      if (i == j) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(i, j)) << 32) | std::max(i, j);
      auto& use = edges[key];
      ++use.count;
      use.direction_sum += i < j ? 1 : -1;
    }
  }
  report.signed_volume_m3 = volume6 / 6.0;
  report.edge_count = edges.size();
  for (const auto& [key, use] : edges) {
    if (use.count == 1)
      ++report.boundary_edges;
    else if (use.count > 2)
      ++report.non_manifold_edges;
    else if (use.direction_sum != 0)
      ++report.inconsistent_edges;
  }

  std::ostringstream msg;
  if (report.triangle_count == 0) msg << "the mesh has no triangles\n";
  if (report.bad_indices) msg << report.bad_indices << " triangles index beyond the " << nv << " vertices\n";
  if (report.boundary_edges)
    msg << report.boundary_edges << " boundary edges (holes: the mesh is not watertight)\n";
  if (report.non_manifold_edges)
    msg << report.non_manifold_edges << " non-manifold edges (shared by more than two triangles)\n";
  if (report.inconsistent_edges)
    msg << report.inconsistent_edges << " edges where the winding flips (inconsistent normals)\n";
  if (report.degenerate_triangles) msg << report.degenerate_triangles << " degenerate triangles\n";
  if (report.triangle_count > 0 && report.signed_volume_m3 <= 0)
    msg << "enclosed volume " << report.signed_volume_m3
        << " m^3 is not positive: the normals point inward (winding reversed)\n";
  report.message = msg.str();
  return report;
}

double winding_number(const TriangleMesh& mesh, const Eigen::Vector3d& p_m) {
  double omega = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices_m[t[0]] - p_m;
    const Eigen::Vector3d b = mesh.vertices_m[t[1]] - p_m;
    const Eigen::Vector3d c = mesh.vertices_m[t[2]] - p_m;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    omega += 2.0 * std::atan2(numerator, denominator);
  }
  return omega / (4.0 * kPi);
}

std::size_t count_inward_triangles(const TriangleMesh& mesh, std::size_t max_samples) {
  if (mesh.triangles.empty()) return 0;
  const double diagonal_m = bounds(mesh).extent_m().norm();
  const std::size_t n = mesh.triangles.size();
  const std::size_t samples = std::min(n, std::max<std::size_t>(1, max_samples));
  std::size_t inward = 0;
  for (std::size_t s = 0; s < samples; ++s) {
    const std::size_t k = s * n / samples;
    const auto& t = mesh.triangles[k];
    const Eigen::Vector3d& a = mesh.vertices_m[t[0]];
    const Eigen::Vector3d& b = mesh.vertices_m[t[1]];
    const Eigen::Vector3d& c = mesh.vertices_m[t[2]];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() == 0) continue;
    // A probe a small step along the normal, and a ray from it onward (slightly tilted off the mesh's axes so
    // it does not run along edges): an odd number of crossings means the probe is inside, the normal inward.
    // Parity, unlike the winding number, does not depend on the orientation of the other triangles.
    const double size_m = std::min({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double step_m = std::min(1e-4 * diagonal_m, 0.01 * size_m);
    const Eigen::Vector3d origin = (a + b + c) / 3.0 + step_m * normal.normalized();
    const Eigen::Vector3d dir = (normal.normalized() + Eigen::Vector3d(0.0123, 0.0271, 0.0389)).normalized();
    std::size_t crossings = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k) continue;
      const auto& u = mesh.triangles[j];
      // Moller-Trumbore ray-triangle intersection.
      const Eigen::Vector3d& p0 = mesh.vertices_m[u[0]];
      const Eigen::Vector3d e1 = mesh.vertices_m[u[1]] - p0, e2 = mesh.vertices_m[u[2]] - p0;
      const Eigen::Vector3d h = dir.cross(e2);
      const double det = e1.dot(h);
      if (det == 0) continue;
      const double inv = 1.0 / det;
      const Eigen::Vector3d sv = origin - p0;
      const double bu = inv * sv.dot(h);
      if (bu < 0 || bu > 1) continue;
      const Eigen::Vector3d q = sv.cross(e1);
      const double bv = inv * dir.dot(q);
      if (bv < 0 || bu + bv > 1) continue;
      if (inv * e2.dot(q) > 0) ++crossings;
    }
    if (crossings % 2 == 1) ++inward;
  }
  return inward;
}

std::vector<std::string> check_hull_extents(const TriangleMesh& mesh_H, const HullDimensions& dimensions,
                                            double tolerance) {
  std::vector<std::string> warnings;
  const MeshBounds b = bounds(mesh_H);
  const Eigen::Vector3d e = b.extent_m();
  const auto check = [&](double actual_m, double expected_m, const char* what, const char* name) {
    if (expected_m <= 0) return;
    const double relative = (actual_m - expected_m) / expected_m;
    if (std::abs(relative) > tolerance) {
      std::ostringstream msg;
      msg << "mesh " << what << " " << format_m(actual_m) << " m differs from " << name << " = "
          << format_m(expected_m) << " m by " << std::setprecision(3) << 100.0 * relative << " % (limit "
          << 100.0 * tolerance << " %)";
      warnings.push_back(msg.str());
    }
  };
  check(e.x(), dimensions.length_m, "length (x extent, forward)", "L");
  check(e.y(), dimensions.breadth_m, "breadth (y extent, starboard)", "B");
  check(e.z(), dimensions.depth_m, "depth (z extent, down)", "D");
  check(b.max_m.z(), dimensions.draft_m, "keel depth below the hull-frame waterplane (max z)", "d");
  return warnings;
}

}  // namespace assets
