// Generated hulls against their particulars: the mesh's own hydrostatics at the draft reproduce C_b L B d,
// C_w L B and C_m B d within 1 % (the bar), the mesh is watertight with every normal outward, and
// breakdowns of the form fall back to a sound mesh with a message.

#include <cstdio>

#include <gtest/gtest.h>

#include "assets/hull_generator.hpp"
#include "assets/hydrostatics.hpp"
#include "assets/mesh_checks.hpp"

namespace {

struct Case {
  const char* name;
  hydro::NasuHullParticulars particulars;
};

// Nasu's fig. 3-7 ship and the three presets.
std::vector<Case> cases() {
  return {{"nasu-fig-3-7", {53.0, 9.5, 4.0, 2.72, 0.540, 0.757, 0.886}},
          {"tanker", assets::preset_particulars("tanker")},
          {"container", assets::preset_particulars("container")},
          {"ferry", assets::preset_particulars("ferry")}};
}

void expect_reproduces(const hydro::NasuHullParticulars& p, const assets::TriangleMesh& mesh,
                       const char* name, double tolerance) {
  const auto h = assets::compute_hydrostatics(mesh, 0.0, 0.0);
  const auto c = assets::form_coefficients(h, p.length_pp_m, p.breadth_m, p.draft_m);
  std::printf("%-14s C_b %.4f (%.4f)  C_w %.4f (%.4f)  C_m %.4f (%.4f)  KB %.3f m  BM %.3f m\n", name,
              c.block, p.block_coefficient, c.waterplane, p.waterplane_coefficient, c.midship,
              p.midship_coefficient, h.kb_m, h.bm_transverse_m);
  EXPECT_NEAR(c.block / p.block_coefficient, 1.0, tolerance) << name;
  EXPECT_NEAR(c.waterplane / p.waterplane_coefficient, 1.0, tolerance) << name;
  EXPECT_NEAR(c.midship / p.midship_coefficient, 1.0, tolerance) << name;
  EXPECT_NEAR(h.draft_m, p.draft_m, 1e-9) << name;
  EXPECT_NEAR(h.lcb_m, 0.0, 1e-6 * p.length_pp_m) << name;  // fore-aft symmetric form
}

TEST(HullGenerator, CalibratedNasuFormReproducesTheCoefficientsAtTheDraft) {
  for (const auto& [name, p] : cases()) {
    const auto hull = assets::generate_hull(p);
    EXPECT_EQ(hull.form_used, assets::HullForm::kNasuCalibrated) << name;
    EXPECT_TRUE(hull.warnings.empty()) << name << ": " << (hull.warnings.empty() ? "" : hull.warnings[0]);
    expect_reproduces(p, hull.mesh_H, name, 0.01);
  }
}

TEST(HullGenerator, KbAndBmAgreeWithTheFormsOwnIntegrals) {
  // Independent of the mesh: integrate the form's half-breadth y(x, h) directly (x by the midpoint rule on
  // 20000 strips, h by Simpson's rule, exact for the trapezoid's linear y in h):
  //   V = int int 2 y dh dx,  KB = int int 2 y h dh dx / V,  I_T = int (2/3) y(x, d)^3 dx.
  // The 120-station mesh under-fills the convex lines slightly: agreement within 0.3 %.
  for (const auto& [name, p] : cases()) {
    const auto hull = assets::generate_hull(p);
    const auto h = assets::compute_hydrostatics(hull.mesh_H);
    const int strips = 20000;
    double volume = 0, moment = 0, inertia = 0;
    for (int i = 0; i < strips; ++i) {
      const double x = -0.5 * p.length_pp_m + (i + 0.5) * p.length_pp_m / strips;
      const double dx = p.length_pp_m / strips;
      const double y0 = hull.form.half_breadth(x, 0.0), ym = hull.form.half_breadth(x, 0.5 * p.draft_m),
                   y1 = hull.form.half_breadth(x, p.draft_m);
      volume += dx * 2 * p.draft_m / 6 * (y0 + 4 * ym + y1);
      moment += dx * 2 * p.draft_m / 6 * (0 + 4 * ym * 0.5 * p.draft_m + y1 * p.draft_m);
      inertia += dx * 2.0 / 3.0 * y1 * y1 * y1;
    }
    std::printf("%-14s KB %.4f (form %.4f) m, BM %.4f (form %.4f) m\n", name, h.kb_m, moment / volume,
                h.bm_transverse_m, inertia / volume);
    EXPECT_NEAR(h.kb_m / (moment / volume), 1.0, 3e-3) << name;
    EXPECT_NEAR(h.bm_transverse_m / (inertia / volume), 1.0, 3e-3) << name;
  }
}

TEST(HullGenerator, MeshIsWatertightWithOutwardNormalsAndSpansTheParticulars) {
  for (const auto& [name, p] : cases()) {
    assets::HullMeshOptions options;
    options.stations = 60;  // the O(n^2) winding test on every triangle
    const auto hull = assets::generate_hull(p, options);
    const auto topology = assets::check_topology(hull.mesh_H);
    EXPECT_TRUE(topology.sound()) << name << ": " << topology.message;
    EXPECT_EQ(assets::count_inward_triangles(hull.mesh_H, 100000), 0u) << name;
    const auto b = assets::bounds(hull.mesh_H);
    EXPECT_NEAR(b.extent_m().x(), p.length_pp_m, 1e-9) << name;
    EXPECT_NEAR(b.extent_m().y(), p.breadth_m, 1e-9) << name;
    EXPECT_NEAR(b.max_m.z(), p.draft_m, 1e-12) << name;              // keel at +d
    EXPECT_NEAR(b.min_m.z(), p.draft_m - p.depth_m, 1e-12) << name;  // deck at d - D
    EXPECT_TRUE(
        assets::check_hull_extents(hull.mesh_H, {p.length_pp_m, p.breadth_m, p.depth_m, p.draft_m}).empty())
        << name;
  }
}

TEST(HullGenerator, ResolutionConvergesOnTheForm) {
  // The piecewise-linear stations under-fill the convex deck and keel lines: the error falls with resolution.
  const auto p = assets::preset_particulars("container");
  double previous_error = 1;
  for (int stations : {16, 48, 160}) {
    assets::HullMeshOptions options;
    options.stations = stations;
    const auto h = assets::compute_hydrostatics(assets::generate_hull(p, options).mesh_H);
    const double error =
        std::abs(h.volume_m3 / (p.block_coefficient * p.length_pp_m * p.breadth_m * p.draft_m) - 1);
    EXPECT_LT(error, previous_error) << stations;
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-3);
}

TEST(HullGenerator, NasuPaperFormIsExactAtTheDeckOnly) {
  // Nasu's own extrapolation reproduces C_bD L B D at depth D (his identities) but not C_m at d: for the
  // fig. 3-7 ship the trapezoid gives C_m(d) = 1 - (2t - t^2)(1 - C_m) = 0.8977 against 0.886 (t = d/D).
  const hydro::NasuHullParticulars p{53.0, 9.5, 4.0, 2.72, 0.540, 0.757, 0.886};
  assets::HullMeshOptions options;
  options.form = assets::HullForm::kNasuPaper;
  options.stations = 200;
  const auto hull = assets::generate_hull(p, options);
  ASSERT_EQ(hull.form_used, assets::HullForm::kNasuPaper);
  const auto at_deck = assets::compute_hydrostatics(hull.mesh_H, p.draft_m - p.depth_m + 1e-9);
  EXPECT_NEAR(at_deck.volume_m3 / hull.form.volume_to_deck_m3(), 1.0, 2e-3);
  const auto h = assets::compute_hydrostatics(hull.mesh_H);
  const double t = p.draft_m / p.depth_m;
  EXPECT_NEAR(h.section_area_m2 / (p.breadth_m * p.draft_m), 1 - (2 * t - t * t) * (1 - 0.886), 1e-3);
  std::printf("nasu-paper at d: C_b %.4f C_w %.4f C_m %.4f\n",
              h.volume_m3 / (p.length_pp_m * p.breadth_m * p.draft_m),
              h.waterplane_area_m2 / (p.length_pp_m * p.breadth_m),
              h.section_area_m2 / (p.breadth_m * p.draft_m));
}

TEST(HullGenerator, BreakdownFallsBackToTheWallSidedFormAndSaysSo) {
  // A fine ship with a deep hull: C_wD = 2 (C_w - C_b)/t + 2 C_b - C_w = 1.55 >= 1, no finite n.
  const hydro::NasuHullParticulars p{100.0, 16.0, 10.0, 5.0, 0.50, 0.85, 0.80};
  const auto hull = assets::generate_hull(p);
  EXPECT_EQ(hull.form_used, assets::HullForm::kWallSided);
  ASSERT_FALSE(hull.warnings.empty());
  EXPECT_NE(hull.warnings[0].find("C_wD"), std::string::npos) << hull.warnings[0];
  EXPECT_TRUE(assets::check_topology(hull.mesh_H).sound());
  expect_reproduces(p, hull.mesh_H, "wall-sided", 0.01);
}

TEST(HullGenerator, NegativeKeelBreadthIsClampedToASoundVSection) {
  // C_m < 1/2 has no trapezoid with a non-negative keel breadth: clamped to a sharp keel, said so.
  const hydro::NasuHullParticulars p{60.0, 10.0, 6.0, 4.0, 0.35, 0.70, 0.45};
  const auto hull = assets::generate_hull(p);
  EXPECT_EQ(hull.form_used, assets::HullForm::kWallSided);
  ASSERT_GE(hull.warnings.size(), 2u);
  EXPECT_NE(hull.warnings[1].find("clamped"), std::string::npos) << hull.warnings[1];
  const auto topology = assets::check_topology(hull.mesh_H);
  EXPECT_TRUE(topology.sound()) << topology.message;
  assets::HullMeshOptions coarse;
  coarse.stations = 40;
  EXPECT_EQ(assets::count_inward_triangles(assets::generate_hull(p, coarse).mesh_H, 100000), 0u);
  // The sharp keel: V sections, C_m = 1/2 at d.
  const auto h = assets::compute_hydrostatics(hull.mesh_H);
  EXPECT_NEAR(h.section_area_m2 / (p.breadth_m * p.draft_m), 0.5, 1e-6);
}

TEST(HullGenerator, BadParticularsAreRefusedWithTheFieldNamed) {
  hydro::NasuHullParticulars p = assets::preset_particulars("ferry");
  p.draft_m = 9.0;  // > D
  try {
    assets::generate_hull(p);
    FAIL() << "accepted d > D";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("draft_m"), std::string::npos) << e.what();
  }
  assets::HullMeshOptions options;
  options.stations = 2;
  EXPECT_THROW(assets::generate_hull(assets::preset_particulars("ferry"), options), std::invalid_argument);
  EXPECT_THROW(assets::preset_particulars("yacht"), std::invalid_argument);
  EXPECT_THROW(assets::parse_hull_form("round"), std::invalid_argument);
}

TEST(HullGenerator, SuperstructureBoxesAreClosedAndHaveTheirVolume) {
  const auto p = assets::preset_particulars("tanker");
  const auto blocks = assets::default_superstructure(p);
  const auto mesh = assets::superstructure_mesh(blocks);
  const auto topology = assets::check_topology(mesh);
  EXPECT_TRUE(topology.sound()) << topology.message;
  double volume = 0;
  for (const auto& b : blocks) volume += b.length_m * b.breadth_m * b.height_m;
  EXPECT_NEAR(topology.signed_volume_m3, volume, 1e-9 * volume);
  // Stacked boxes touch (a probe off the house's roof is inside the bridge): check each box alone.
  for (const auto& b : blocks) EXPECT_EQ(assets::count_inward_triangles(assets::box_mesh(b)), 0u);
  // Every block stands on or above the deck (z <= d - D, z down).
  EXPECT_LE(assets::bounds(mesh).max_m.z(), p.draft_m - p.depth_m + 1e-12);
  EXPECT_THROW(assets::superstructure_mesh({{0.0, 1.0, 1.0}}), std::invalid_argument);
}

}  // namespace
