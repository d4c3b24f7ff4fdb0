// Mesh checks: watertightness, winding, degenerate triangles and welding, each shown to catch its defect.

#include <gtest/gtest.h>

#include "assets/hull_generator.hpp"
#include "assets/mesh_checks.hpp"

namespace {

assets::TriangleMesh unit_box() { return assets::box_mesh({2.0, 1.0, 1.0, 0.0, 0.0, 0.5}); }

TEST(MeshChecks, BoxIsSoundWithItsVolume) {
  const auto report = assets::check_topology(unit_box());
  EXPECT_TRUE(report.sound()) << report.message;
  EXPECT_EQ(report.edge_count, 18u);
  EXPECT_NEAR(report.signed_volume_m3, 2.0, 1e-12);
  EXPECT_EQ(assets::count_inward_triangles(unit_box()), 0u);
  EXPECT_NEAR(assets::winding_number(unit_box(), {0.0, 0.0, 0.0}), 1.0, 1e-9);
  EXPECT_NEAR(assets::winding_number(unit_box(), {5.0, 0.0, 0.0}), 0.0, 1e-9);
}

TEST(MeshChecks, MissingTriangleIsAHole) {
  auto mesh = unit_box();
  mesh.triangles.pop_back();
  const auto report = assets::check_topology(mesh);
  EXPECT_FALSE(report.watertight());
  EXPECT_EQ(report.boundary_edges, 3u);
  EXPECT_NE(report.message.find("boundary edges"), std::string::npos);
}

TEST(MeshChecks, FlippedTriangleIsFoundByEdgesAndByWindingNumber) {
  auto mesh = unit_box();
  std::swap(mesh.triangles[3][1], mesh.triangles[3][2]);
  const auto report = assets::check_topology(mesh);
  EXPECT_FALSE(report.watertight());
  EXPECT_EQ(report.inconsistent_edges, 3u);
  EXPECT_EQ(assets::count_inward_triangles(mesh), 1u);
}

TEST(MeshChecks, InsideOutMeshHasNegativeVolume) {
  auto mesh = unit_box();
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  const auto report = assets::check_topology(mesh);
  EXPECT_TRUE(report.watertight());
  EXPECT_FALSE(report.sound());
  EXPECT_NEAR(report.signed_volume_m3, -2.0, 1e-12);
  EXPECT_EQ(assets::count_inward_triangles(mesh), mesh.triangle_count());
}

TEST(MeshChecks, DegenerateTriangleIsCounted) {
  auto mesh = unit_box();
  mesh.vertices_m.push_back({0.3, 0.0, 0.0});
  mesh.vertices_m.push_back({0.6, 0.0, 0.0});
  mesh.vertices_m.push_back({0.9, 0.0, 0.0});  // collinear: zero area
  mesh.triangles.push_back({8, 9, 10});
  EXPECT_EQ(assets::check_topology(mesh).degenerate_triangles, 1u);
}

TEST(MeshChecks, WeldingATriangleSoupRestoresTheClosedMesh) {
  // As an STL stores it: three fresh vertices per triangle.
  const auto box = unit_box();
  assets::TriangleMesh soup;
  for (std::size_t k = 0; k < box.triangles.size(); ++k) {
    const auto base = static_cast<std::uint32_t>(soup.vertices_m.size());
    // Odd triangles' copies jittered by 1e-7 m (as float rounding might).
    for (const auto i : box.triangles[k])
      soup.vertices_m.push_back(box.vertices_m[i] + Eigen::Vector3d(1e-7 * static_cast<double>(k % 2), 0, 0));
    soup.triangles.push_back({base, base + 1, base + 2});
  }
  EXPECT_FALSE(assets::check_topology(soup).watertight());
  EXPECT_GT(assets::weld_vertices(soup).vertex_count(), 8u);  // the jitter keeps exact copies apart
  const auto welded = assets::weld_vertices(soup, 1e-6);
  EXPECT_EQ(welded.vertex_count(), 8u);
  EXPECT_TRUE(assets::check_topology(welded).sound());
}

TEST(MeshChecks, ExtentsAgainstParticularsWarnBeyondFivePercent) {
  const auto p = assets::preset_particulars("ferry");
  assets::HullMeshOptions options;
  options.stations = 24;
  const auto mesh = assets::generate_hull(p, options).mesh_H;
  const assets::HullDimensions dims{p.length_pp_m, p.breadth_m, p.depth_m, p.draft_m};
  EXPECT_TRUE(assets::check_hull_extents(mesh, dims).empty());
  auto longer = dims;
  longer.length_m *= 1.06;  // 6 % longer than the mesh
  const auto warnings = assets::check_hull_extents(mesh, longer);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("length"), std::string::npos) << warnings[0];
  longer.length_m = dims.length_m * 1.04;  // inside 5 %
  EXPECT_TRUE(assets::check_hull_extents(mesh, longer).empty());
}

TEST(MeshChecks, BodyFrameIsATranslationToG) {
  const auto box = unit_box();
  const Eigen::Vector3d p_HG_H(1.0, 0.0, -0.2);
  const auto body = assets::to_body_frame(box, p_HG_H);
  EXPECT_TRUE((body.vertices_m[0] - (box.vertices_m[0] - p_HG_H)).norm() < 1e-15);
}

}  // namespace
