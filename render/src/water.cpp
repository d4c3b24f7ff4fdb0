// The water of the 3D views drawn as a tint (water.hpp).
#include "water.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>

namespace render::detail {

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The point where the segment a-b crosses z = 0 (a.z and b.z of opposite signs), with the normal and colour
// interpolated.
Vertex waterline_point(const Vertex& a, const Vertex& b) {
  const float s = a.position[2] / (a.position[2] - b.position[2]);
  Vertex v = a;
  for (int k = 0; k < 3; ++k) {
    v.position[k] = a.position[k] + s * (b.position[k] - a.position[k]);
    v.normal[k] = a.normal[k] + s * (b.normal[k] - a.normal[k]);
  }
  for (int k = 0; k < 4; ++k) v.colour[k] = a.colour[k] + s * (b.colour[k] - a.colour[k]);
  v.position[2] = 0.0f;
  return v;
}

// How many triangles use each edge (vertex index pairs, smaller first).
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_uses(
    const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const auto& t : triangles) {
    for (std::size_t e = 0; e < 3; ++e) {
      const std::uint32_t i = t[e], j = t[(e + 1) % 3];
      ++uses[{std::min(i, j), std::max(i, j)}];
    }
  }
  return uses;
}

}  // namespace

std::vector<Vertex> split_at_waterline(const std::vector<Vertex>& v, const std::vector<GLuint>& idx) {
  constexpr float kOnPlane_m = 1e-4f;  // points this close to z = 0 belong to both sides
  std::vector<Vertex> out;
  out.reserve(idx.size() + idx.size() / 4);
  auto emit = [&](const std::array<Vertex, 4>& poly, int count, float under) {
    for (int k = 1; k + 1 < count; ++k) {
      for (int c : {0, k, k + 1}) {
        out.push_back(poly[static_cast<std::size_t>(c)]);
        out.back().under_water = under;
      }
    }
  };
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    const std::array<const Vertex*, 3> tri{&v[idx[t]], &v[idx[t + 1]], &v[idx[t + 2]]};
    int below = 0, above = 0;  // below the plane: z > 0 (earth z is down)
    for (const Vertex* p : tri) {
      below += p->position[2] > kOnPlane_m ? 1 : 0;
      above += p->position[2] < -kOnPlane_m ? 1 : 0;
    }
    if (below == 0 || above == 0) {
      emit({*tri[0], *tri[1], *tri[2], {}}, 3, below > 0 ? 1.0f : 0.0f);
      continue;
    }
    // Sutherland-Hodgman against each side of the plane: the corners on that side (or on the plane) and
    // the crossings of the edges that change side.
    for (const float side : {1.0f, -1.0f}) {
      std::array<Vertex, 4> poly{};
      int count = 0;
      for (int e = 0; e < 3; ++e) {
        const Vertex& a = *tri[static_cast<std::size_t>(e)];
        const Vertex& b = *tri[static_cast<std::size_t>((e + 1) % 3)];
        const float da = side * a.position[2], db = side * b.position[2];
        if (da >= -kOnPlane_m) poly[static_cast<std::size_t>(count++)] = a;
        if ((da > kOnPlane_m && db < -kOnPlane_m) || (da < -kOnPlane_m && db > kOnPlane_m)) {
          poly[static_cast<std::size_t>(count++)] = waterline_point(a, b);
        }
      }
      emit(poly, count, side > 0.0f ? 1.0f : 0.0f);
    }
  }
  return out;
}

bool tint_static_mesh(const Mesh& mesh, std::vector<Vertex>& vertices, std::vector<GLuint>& indices,
                      const Footprint& footprint, const Vector3d& origin_m, double tolerance_m) {
  // Which side is up for the coverage: a closed mesh's winding tells its outside (outward, or inward when its
  // signed volume is negative); an open surface may be seen from either side.
  int outside = 0;  // +1 wound outward, -1 inward, 0 open
  {
    const auto uses = edge_uses(mesh.triangles);
    double volume6 = 0.0;
    for (const auto& t : mesh.triangles) {
      volume6 += mesh.positions_m[t[0]].dot(mesh.positions_m[t[1]].cross(mesh.positions_m[t[2]]));
    }
    const bool closed =
        !uses.empty() && std::all_of(uses.begin(), uses.end(), [](const auto& u) { return u.second == 2; });
    if (closed && volume6 != 0.0) outside = volume6 > 0.0 ? 1 : -1;
  }
  vertices = split_at_waterline(vertices, indices);
  indices.resize(vertices.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<GLuint>(i);
  bool covered_all = true;
  for (std::size_t t = 0; t + 2 < vertices.size(); t += 3) {
    if (vertices[t].under_water == 0.0f) continue;
    auto at = [&](std::size_t k) {
      const float* q = vertices[t + k].position;
      return Vector3d(q[0], q[1], q[2]);
    };
    bool covered = true;
    for (std::size_t k = 0; k < 3 && covered; ++k) {
      covered = footprint.contains(at(k).head<2>() + origin_m.head<2>(), tolerance_m);
    }
    if (covered) continue;
    for (std::size_t k = 0; k < 3; ++k) vertices[t + k].under_water = 0.0f;
    const Vector3d face = (at(1) - at(0)).cross(at(2) - at(0));
    const bool up_facing = outside != 0 ? outside * face.z() < -0.1 * face.norm()  // earth z is down
                                        : std::abs(face.z()) > 0.1 * face.norm();
    if (up_facing) covered_all = false;
  }
  return covered_all;
}

Footprint Footprint::of(const StaticGeometry& canal) {
  Footprint f;
  if (!canal.water_mesh.triangles.empty()) {
    for (const Vector3d& p : canal.water_mesh.positions_m) f.points_m.push_back(p.head<2>());
    f.triangles = canal.water_mesh.triangles;
  } else if (canal.water.x_max_m > canal.water.x_min_m && canal.water.y_max_m > canal.water.y_min_m) {
    const WaterExtent& w = canal.water;
    f.points_m = {
        {w.x_min_m, w.y_min_m}, {w.x_max_m, w.y_min_m}, {w.x_max_m, w.y_max_m}, {w.x_min_m, w.y_max_m}};
    f.triangles = {{0, 1, 2}, {0, 2, 3}};
  }
  return f;
}

bool Footprint::contains(const Vector2d& p, double tolerance_m) const {
  for (const auto& t : triangles) {
    const Vector2d &a = points_m[t[0]], &b = points_m[t[1]], &c = points_m[t[2]];
    if (p.x() < std::min({a.x(), b.x(), c.x()}) - tolerance_m ||
        p.x() > std::max({a.x(), b.x(), c.x()}) + tolerance_m ||
        p.y() < std::min({a.y(), b.y(), c.y()}) - tolerance_m ||
        p.y() > std::max({a.y(), b.y(), c.y()}) + tolerance_m) {
      continue;
    }
    // Signed distances to the edges (either winding).
    auto edge = [&](const Vector2d& u, const Vector2d& v) {
      const Vector2d d = v - u;
      const double len = d.norm();
      return len > 0.0 ? (d.x() * (p.y() - u.y()) - d.y() * (p.x() - u.x())) / len : 0.0;
    };
    const double e0 = edge(a, b), e1 = edge(b, c), e2 = edge(c, a);
    if ((e0 >= -tolerance_m && e1 >= -tolerance_m && e2 >= -tolerance_m) ||
        (e0 <= tolerance_m && e1 <= tolerance_m && e2 <= tolerance_m)) {
      return true;
    }
  }
  return false;
}

std::vector<std::pair<Vector2d, Vector2d>> Footprint::boundary() const {
  std::vector<std::pair<Vector2d, Vector2d>> out;
  for (const auto& [edge, count] : edge_uses(triangles)) {
    if (count == 1) out.emplace_back(points_m[edge.first], points_m[edge.second]);
  }
  return out;
}

std::vector<Vertex> open_water_faces(const std::vector<Mesh>& meshes, const Footprint& footprint,
                                     const Vector3d& origin_m, const Rgba& colour) {
  constexpr double kOnPlane_m = 1e-6;
  constexpr double kMinDepth_m =
      0.05;  // thinner water columns (a bank's waterline between stations) are left out
  std::vector<Vertex> out;
  for (const auto& [a, b] : footprint.boundary()) {
    const Vector2d along = b - a;
    const double length = along.norm();
    if (!(length > 0.0)) continue;
    const Vector2d u = along / length, n(-u.y(), u.x());
    const Vector3d normal(n.x(), n.y(), 0.0);
    // The static triangles in the edge's plane (a vertical wall at the water's edge, a solid's end cap), in
    // plane coordinates (s along the edge, z): the face is left out where they already close the water.
    std::vector<std::array<Vector2d, 3>> in_plane;
    for (const Mesh& mesh : meshes) {
      for (const auto& t : mesh.triangles) {
        std::array<Vector2d, 3> q;
        bool coplanar = true;
        for (std::size_t k = 0; k < 3 && coplanar; ++k) {
          const Vector3d& p = mesh.positions_m[t[k]];
          coplanar = std::abs(n.dot(p.head<2>() - a)) <= kOnPlane_m;
          q[k] = Vector2d(u.dot(p.head<2>() - a), p.z());
        }
        if (coplanar) in_plane.push_back(q);
      }
    }
    auto closed = [&](const Vector2d& c) {
      for (const auto& q : in_plane) {
        const double d0 = (q[1] - q[0]).x() * (c - q[0]).y() - (q[1] - q[0]).y() * (c - q[0]).x();
        const double d1 = (q[2] - q[1]).x() * (c - q[1]).y() - (q[2] - q[1]).y() * (c - q[1]).x();
        const double d2 = (q[0] - q[2]).x() * (c - q[2]).y() - (q[0] - q[2]).y() * (c - q[2]).x();
        if ((d0 >= 0.0 && d1 >= 0.0 && d2 >= 0.0) || (d0 <= 0.0 && d1 <= 0.0 && d2 <= 0.0)) return true;
      }
      return false;
    };
    for (const Mesh& mesh : meshes) {
      for (const auto& t : mesh.triangles) {
        const std::array<Vector3d, 3> p{mesh.positions_m[t[0]], mesh.positions_m[t[1]],
                                        mesh.positions_m[t[2]]};
        std::array<double, 3> d{};
        for (std::size_t k = 0; k < 3; ++k) d[k] = n.dot(p[k].head<2>() - a);
        // The triangle's trace in the edge's vertical plane: its corners on the plane and its edges'
        // crossings (a triangle in the plane has no trace: it is an end cap).
        std::array<Vector3d, 3> hits;
        int count = 0;
        for (std::size_t k = 0; k < 3 && count < 3; ++k) {
          const std::size_t l = (k + 1) % 3;
          if (std::abs(d[k]) <= kOnPlane_m) hits[static_cast<std::size_t>(count++)] = p[k];
          if ((d[k] > kOnPlane_m && d[l] < -kOnPlane_m) || (d[k] < -kOnPlane_m && d[l] > kOnPlane_m)) {
            if (count < 3)
              hits[static_cast<std::size_t>(count++)] = p[k] + d[k] / (d[k] - d[l]) * (p[l] - p[k]);
          }
        }
        if (count != 2) continue;
        // Clip the trace to the edge's span (s in [0, length]) and to below the surface (z >= 0).
        Vector3d q0 = hits[0], q1 = hits[1];
        auto clip = [&](double f0, double f1) {  // keeps the part with f >= 0
          if (f0 < 0.0 && f1 < 0.0) return false;
          if (f0 < 0.0) q0 = q0 + f0 / (f0 - f1) * (q1 - q0), f0 = 0.0;
          if (f1 < 0.0) q1 = q1 + f1 / (f1 - f0) * (q0 - q1);
          return true;
        };
        auto s = [&](const Vector3d& q) { return u.dot(q.head<2>() - a); };
        if (!clip(s(q0), s(q1)) || !clip(length - s(q0), length - s(q1)) || !clip(q0.z(), q1.z())) continue;
        if (std::max(q0.z(), q1.z()) < kMinDepth_m || (q1 - q0).head<2>().norm() < kOnPlane_m) continue;
        if (closed(Vector2d(0.5 * (s(q0) + s(q1)), 0.25 * (q0.z() + q1.z())))) continue;
        const Vector3d s0(q0.x(), q0.y(), 0.0), s1(q1.x(), q1.y(), 0.0);
        for (const Vector3d* c : std::array<const Vector3d*, 6>{&q0, &q1, &s1, &q0, &s1, &s0}) {
          Vertex v{};
          for (Eigen::Index k = 0; k < 3; ++k) {
            v.position[k] = static_cast<float>((*c - origin_m)[k]);
            v.normal[k] = static_cast<float>(normal[k]);
          }
          v.colour[0] = colour.r, v.colour[1] = colour.g, v.colour[2] = colour.b, v.colour[3] = colour.a;
          v.under_water = 1.0f;
          out.push_back(v);
        }
      }
    }
  }
  return out;
}

std::vector<Vector2d> without_collinear_points(const std::vector<Vector2d>& points, double tolerance_m) {
  if (points.size() < 3) return points;
  std::vector<Vector2d> kept{points.front()};
  std::size_t start = 0;
  for (std::size_t end = 2; end < points.size(); ++end) {
    // Can the chord start..end stand for every point between them?
    const Vector2d chord = points[end] - points[start];
    const double length = chord.norm();
    bool straight = length > 0.0;
    for (std::size_t k = start + 1; straight && k < end; ++k) {
      const Vector2d r = points[k] - points[start];
      const double along = r.dot(chord) / (length * length);
      straight = along >= 0.0 && along <= 1.0 &&
                 std::abs(chord.x() * r.y() - chord.y() * r.x()) / length <= tolerance_m;
    }
    if (!straight) {
      start = end - 1;
      kept.push_back(points[start]);
    }
  }
  kept.push_back(points.back());
  return kept;
}

}  // namespace render::detail
