// Unit tests of the water tint's geometry (render/src/water.hpp): the split at the still-water plane, the
// footprint and its open faces, the line simplification.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "water.hpp"

namespace {

using render::detail::Vertex;

Vertex at(double x, double y, double z) {
  Vertex v{};
  v.position[0] = static_cast<float>(x), v.position[1] = static_cast<float>(y),
  v.position[2] = static_cast<float>(z);
  v.colour[3] = 1.0f;
  return v;
}

// |area| of triangle k of an unindexed list, and its signed normal z (winding).
double area(const std::vector<Vertex>& v, std::size_t k, double* normal_z = nullptr) {
  const Eigen::Vector3d a(v[k].position[0], v[k].position[1], v[k].position[2]);
  const Eigen::Vector3d b(v[k + 1].position[0], v[k + 1].position[1], v[k + 1].position[2]);
  const Eigen::Vector3d c(v[k + 2].position[0], v[k + 2].position[1], v[k + 2].position[2]);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  if (normal_z != nullptr) *normal_z = n.z();
  return 0.5 * n.norm();
}

// A triangle through the plane becomes pieces on either side that tile it: the same area, the same winding,
// none straddling z = 0, the ones below marked under_water.
TEST(WaterSplit, PiecesTileTheTriangleOnEitherSide) {
  const std::vector<Vertex> v{at(0, 0, -3), at(10, 0, 5), at(0, 10, 1)};
  const std::vector<Vertex> pieces = render::detail::split_at_waterline(v, {0, 1, 2});
  ASSERT_EQ(pieces.size() % 3, 0u);
  EXPECT_EQ(pieces.size(), 9u);  // a triangle above, a quad (two triangles) below
  double whole_z = 0.0;
  const double whole = area(v, 0, &whole_z);
  double sum = 0.0;
  int below = 0;
  for (std::size_t k = 0; k < pieces.size(); k += 3) {
    double z = 0.0;
    sum += area(pieces, k, &z);
    EXPECT_GT(z * whole_z, 0.0);  // winding kept
    const bool under = pieces[k].under_water > 0.0f;
    below += under ? 1 : 0;
    for (std::size_t c = k; c < k + 3; ++c) {
      EXPECT_EQ(pieces[c].under_water, pieces[k].under_water);
      if (under) {
        EXPECT_GE(pieces[c].position[2], 0.0f);
      } else {
        EXPECT_LE(pieces[c].position[2], 0.0f);
      }
    }
  }
  EXPECT_NEAR(sum, whole, 1e-4 * whole);
  EXPECT_EQ(below, 2);
  // Wholly on one side, or touching the plane at a corner: kept whole.
  EXPECT_EQ(render::detail::split_at_waterline({at(0, 0, 1), at(1, 0, 2), at(0, 1, 0)}, {0, 1, 2}).size(),
            3u);
  EXPECT_EQ(
      render::detail::split_at_waterline({at(0, 0, -1), at(1, 0, -2), at(0, 1, 0)}, {0, 1, 2})[0].under_water,
      0.0f);
}

// The footprint of a water rectangle, its outline, and the open faces of a trough under it: the ends only
// (the banks rise through the surface at its long edges), from the surface down to the bed.
TEST(WaterFootprint, AnOpenTroughHasFacesAtItsEndsOnly) {
  render::StaticGeometry canal;
  canal.water = {0.0, 1000.0, -60.0, 60.0};
  const auto footprint = render::detail::Footprint::of(canal);
  EXPECT_TRUE(footprint.contains({500.0, 0.0}, 0.0));
  EXPECT_TRUE(footprint.contains({1000.2, 60.2}, 0.5));
  EXPECT_FALSE(footprint.contains({500.0, 61.0}, 0.5));
  EXPECT_EQ(footprint.boundary().size(), 4u);
  // A trapezoidal trough (banks 1:2 from y = +-60 at the surface to +-20 on the bed at z = 20), open at x = 0
  // and x = 1000.
  render::Mesh trough;
  for (double x : {0.0, 1000.0}) {
    for (const auto& [y, z] :
         std::vector<std::pair<double, double>>{{-80, -10}, {-20, 20}, {20, 20}, {80, -10}}) {
      trough.positions_m.emplace_back(x, y, z);
    }
  }
  for (std::uint32_t j = 0; j < 3; ++j) {
    trough.triangles.push_back({j, j + 4, j + 1});
    trough.triangles.push_back({j + 1, j + 4, j + 5});
  }
  const std::vector<Vertex> faces = render::detail::open_water_faces(
      {trough}, footprint, Eigen::Vector3d::Zero(), {0.1f, 0.2f, 0.3f, 1.0f});
  ASSERT_FALSE(faces.empty());
  double total = 0.0;
  for (std::size_t k = 0; k < faces.size(); k += 3) {
    total += area(faces, k);
    for (std::size_t c = k; c < k + 3; ++c) {
      EXPECT_TRUE(faces[c].position[0] == 0.0f || faces[c].position[0] == 1000.0f);  // at the ends only
      EXPECT_GE(faces[c].position[2], 0.0f);
      EXPECT_EQ(faces[c].under_water, 1.0f);
    }
  }
  // Each end: the water's trapezoid, 120 m wide at the surface, 40 m on the bed, 20 m deep: 1600 m^2.
  EXPECT_NEAR(total, 2 * 1600.0, 1e-3);
}

// Points on a straight line between their neighbours go; bends stay.
TEST(WaterLines, CollinearPointsAreDropped) {
  std::vector<Eigen::Vector2d> axis;
  for (int i = 0; i <= 100; ++i) axis.emplace_back(25.0 * i, 0.0);
  EXPECT_EQ(render::detail::without_collinear_points(axis, 0.01).size(), 2u);
  axis.emplace_back(2500.0, 25.0);  // a right-angle turn at the end
  EXPECT_EQ(render::detail::without_collinear_points(axis, 0.01).size(), 3u);
  std::vector<Eigen::Vector2d> arc;
  for (int i = 0; i <= 30; ++i)
    arc.emplace_back(1000.0 * std::sin(0.01 * i), 1000.0 * (1.0 - std::cos(0.01 * i)));
  EXPECT_EQ(render::detail::without_collinear_points(arc, 0.01).size(),
            arc.size());  // sagitta 0.0125 m > 0.01
}

}  // namespace
