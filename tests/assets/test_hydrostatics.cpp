// Hydrostatics of meshes against closed forms: a box barge (KB = d/2, BM = B^2/(12 d)) and a half-immersed
// sphere-like prism, independent of where the mesh frame's origin is.

#include <gtest/gtest.h>

#include "assets/hull_generator.hpp"
#include "assets/hydrostatics.hpp"
#include "assets/mesh_checks.hpp"

namespace {

// A box barge L x B x D floating at draft d in the hull frame (keel at z = +d, deck at z = d - D).
assets::TriangleMesh barge(double length_m, double breadth_m, double depth_m, double draft_m) {
  return assets::box_mesh({length_m, breadth_m, depth_m, 0.0, 0.0, draft_m});
}

TEST(Hydrostatics, BoxBargeMatchesClosedForms) {
  const double L = 120, B = 22, D = 9, d = 5.5;
  const auto mesh = barge(L, B, D, d);
  ASSERT_TRUE(assets::check_topology(mesh).sound());
  const auto h = assets::compute_hydrostatics(mesh, 0.0);
  // Closed forms; the tolerance 0.1 % is the bar (the computation is exact up to rounding).
  EXPECT_NEAR(h.volume_m3, L * B * d, 1e-3 * L * B * d);
  EXPECT_NEAR(h.kb_m, d / 2, 1e-3 * d / 2);
  EXPECT_NEAR(h.bm_transverse_m, B * B / (12 * d), 1e-3 * B * B / (12 * d));
  EXPECT_NEAR(h.bm_longitudinal_m, L * L / (12 * d), 1e-3 * L * L / (12 * d));
  EXPECT_NEAR(h.km_transverse_m, d / 2 + B * B / (12 * d), 1e-3 * (d / 2 + B * B / (12 * d)));
  EXPECT_NEAR(h.waterplane_area_m2, L * B, 1e-9 * L * B);
  EXPECT_NEAR(h.section_area_m2, B * d, 1e-9 * B * d);
  EXPECT_NEAR(h.draft_m, d, 1e-12);
  EXPECT_NEAR(h.lcb_m, 0.0, 1e-9);
  EXPECT_NEAR(h.waterline_length_m, L, 1e-9);
  EXPECT_NEAR(h.waterline_breadth_m, B, 1e-9);
  const auto c = assets::form_coefficients(h, L, B, d);
  EXPECT_NEAR(c.block, 1.0, 1e-9);
  EXPECT_NEAR(c.waterplane, 1.0, 1e-9);
  EXPECT_NEAR(c.midship, 1.0, 1e-9);
}

TEST(Hydrostatics, DeeperWaterplaneAndShiftedFrameGiveTheSameBarge) {
  // The same barge 10 m further down and 7 m aft, cut 2 m deeper: draft d - 2.
  const double L = 80, B = 16, D = 8, d = 6;
  const auto mesh = assets::translated(barge(L, B, D, d), {-7.0, 0.0, 10.0});
  const auto h = assets::compute_hydrostatics(mesh, 12.0, -7.0);
  const double draft = d - 2;
  EXPECT_NEAR(h.draft_m, draft, 1e-12);
  EXPECT_NEAR(h.volume_m3, L * B * draft, 1e-9 * L * B * draft);
  EXPECT_NEAR(h.kb_m, draft / 2, 1e-9);
  EXPECT_NEAR(h.bm_transverse_m, B * B / (12 * draft), 1e-9);
  EXPECT_NEAR(h.lcb_m, -7.0, 1e-9);
  EXPECT_NEAR(h.centre_of_flotation_m.x(), -7.0, 1e-9);
  EXPECT_NEAR(h.section_area_m2, B * draft, 1e-9);
}

TEST(Hydrostatics, TriangularPrismMatchesClosedForms) {
  // A V-section prism (apex down at the keel, half-breadth b at the waterline): V = L b d, KB = 2d/3,
  // I_T = L (2b)^3/12, BM = I_T/V = 2 b^2/(3 d).
  const double L = 50, b = 4, d = 3;
  assets::TriangleMesh m;
  m.vertices_m = {{-L / 2, 0, d}, {-L / 2, b, 0}, {-L / 2, -b, 0},
                  {L / 2, 0, d},  {L / 2, b, 0},  {L / 2, -b, 0}};
  m.triangles = {{0, 1, 2}, {3, 5, 4},   // ends (aft faces -x, fore faces +x)
                 {0, 4, 1}, {0, 3, 4},   // starboard
                 {0, 5, 3}, {0, 2, 5},   // port
                 {1, 5, 2}, {1, 4, 5}};  // deck at the waterline (faces -z)
  const auto topology = assets::check_topology(m);
  ASSERT_TRUE(topology.sound()) << topology.message;
  const auto h = assets::compute_hydrostatics(m, 0.0);
  EXPECT_NEAR(h.volume_m3, L * b * d, 1e-9 * L * b * d);
  EXPECT_NEAR(h.kb_m, 2 * d / 3, 1e-9);
  EXPECT_NEAR(h.bm_transverse_m, 2 * b * b / (3 * d), 1e-9);
  EXPECT_NEAR(h.section_area_m2, b * d, 1e-9);
}

TEST(Hydrostatics, ComparisonWarnsOnlyBeyondTolerance) {
  const double L = 100, B = 20, D = 8, d = 5;
  const auto h = assets::compute_hydrostatics(barge(L, B, D, d));
  assets::StatedParticulars stated{{L, B, d, D, 1.0, 1.0, 1.0}, d / 2, 0.0, true};
  EXPECT_TRUE(assets::compare_hydrostatics(h, stated).empty());
  stated.ship.block_coefficient = 0.8;  // the barge's 1.0 is 25 % above
  const auto warnings = assets::compare_hydrostatics(h, stated);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("C_b"), std::string::npos) << warnings[0];
}

TEST(Hydrostatics, NothingImmersedIsAnError) {
  EXPECT_THROW(assets::compute_hydrostatics(barge(10, 2, 2, 1), 5.0), std::invalid_argument);
}

}  // namespace
