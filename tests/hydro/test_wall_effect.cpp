#include "hydro/wall_effect.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "hydro/csv.hpp"

namespace hydro {
namespace {

const std::string kDataDir = SHIPSIM_HYDRO_DATA_DIR;
// Interpolation at a node reproduces it up to the rounding of (y/B)/0.2.
constexpr double kNodeTolerance = 1e-12;

TEST(WallTable, EmbeddedTableEqualsTheCsv) {
  const CsvTable table = CsvTable::read_file(kDataDir + "/matsumura_wall_forces.csv");
  ASSERT_EQ(table.row_count(), static_cast<std::size_t>(kWallTableBetaCount * kWallTableOffsetCount));
  const auto beta = table.require_column("beta_deg");
  const auto y = table.require_column("y_over_B");
  const auto cl = table.require_column("CL");
  const auto cn = table.require_column("CN");
  int seen = 0;
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    const int i = static_cast<int>(std::lround((table.number(row, beta) + 6.0) / 2.0));
    const int j = static_cast<int>(std::lround(table.number(row, y) / 0.2));
    ASSERT_GE(i, 0);
    ASSERT_LT(i, kWallTableBetaCount);
    ASSERT_GE(j, 0);
    ASSERT_LT(j, kWallTableOffsetCount);
    EXPECT_DOUBLE_EQ(wall_table_beta_deg(i), table.number(row, beta)) << "line " << table.line_of(row);
    EXPECT_NEAR(wall_table_offset_over_beam(j), table.number(row, y), 1e-15) << "line " << table.line_of(row);
    EXPECT_DOUBLE_EQ(wall_table_C_L(i, j), table.number(row, cl)) << "line " << table.line_of(row);
    EXPECT_DOUBLE_EQ(wall_table_C_N(i, j), table.number(row, cn)) << "line " << table.line_of(row);
    ++seen;
  }
  EXPECT_EQ(seen, 56);
}

TEST(WallTable, InterpolationIsExactAtNodes) {
  for (int i = 0; i < kWallTableBetaCount; ++i) {
    for (int j = 0; j < kWallTableOffsetCount; ++j) {
      const WallCoefficients c =
          matsumura_wall_coefficients(wall_table_offset_over_beam(j), deg_to_rad(wall_table_beta_deg(i)));
      EXPECT_NEAR(c.C_L, wall_table_C_L(i, j), kNodeTolerance) << i << "," << j;
      EXPECT_NEAR(c.C_N, wall_table_C_N(i, j), kNodeTolerance) << i << "," << j;
      EXPECT_FALSE(c.flags.any());
    }
  }
  // The bank effect at beta = 0 (table 2-1): suction toward the near wall, bow turned away.
  EXPECT_NEAR(matsumura_wall_coefficients(1.4, 0.0).C_L, 0.037, kNodeTolerance);
  EXPECT_NEAR(matsumura_wall_coefficients(0.8, 0.0).C_N, -0.0022, kNodeTolerance);
}

TEST(WallTable, MirrorSymmetry) {
  for (const double y : {0.0, 0.13, 0.5, 0.97, 1.4, 1.9}) {
    for (const double beta_deg : {-5.5, -2.0, 0.0, 1.3, 4.0, 6.0}) {
      if (y == 0.0)
        continue;  // y = 0 belongs to the measured side (its beta rows are not exactly antisymmetric)
      const WallCoefficients plus = matsumura_wall_coefficients(y, deg_to_rad(beta_deg));
      const WallCoefficients minus = matsumura_wall_coefficients(-y, deg_to_rad(-beta_deg));
      EXPECT_DOUBLE_EQ(minus.C_L, -plus.C_L) << y << " " << beta_deg;
      EXPECT_DOUBLE_EQ(minus.C_N, -plus.C_N) << y << " " << beta_deg;
    }
  }
}

TEST(WallTable, MidpointsAreMeansOfNeighbours) {
  // Bilinear: halfway along an edge = mean of its two nodes; the cell centre = mean of its four corners.
  for (int i = 0; i + 1 < kWallTableBetaCount; ++i) {
    for (int j = 0; j + 1 < kWallTableOffsetCount; ++j) {
      const double y_mid = 0.5 * (wall_table_offset_over_beam(j) + wall_table_offset_over_beam(j + 1));
      const double b_mid = deg_to_rad(0.5 * (wall_table_beta_deg(i) + wall_table_beta_deg(i + 1)));
      const double b_i = deg_to_rad(wall_table_beta_deg(i));
      const double y_j = wall_table_offset_over_beam(j);
      EXPECT_NEAR(matsumura_wall_coefficients(y_mid, b_i).C_L,
                  0.5 * (wall_table_C_L(i, j) + wall_table_C_L(i, j + 1)), kNodeTolerance);
      EXPECT_NEAR(matsumura_wall_coefficients(y_j, b_mid).C_N,
                  0.5 * (wall_table_C_N(i, j) + wall_table_C_N(i + 1, j)), kNodeTolerance);
      const double corners_cl = 0.25 * (wall_table_C_L(i, j) + wall_table_C_L(i, j + 1) +
                                        wall_table_C_L(i + 1, j) + wall_table_C_L(i + 1, j + 1));
      EXPECT_NEAR(matsumura_wall_coefficients(y_mid, b_mid).C_L, corners_cl, kNodeTolerance);
    }
  }
}

TEST(WallTable, SchoenherrExtensionBeyond1_4B) {
  // Continuous at 1.4 B, flagged beyond, and quadratic in y/B for the beta = 0 row (C(0, 0) = 0).
  const double eps = 1e-9;
  for (const double beta_deg : {-6.0, -3.0, 0.0, 2.0, 6.0}) {
    const WallCoefficients in = matsumura_wall_coefficients(1.4 - eps, deg_to_rad(beta_deg));
    const WallCoefficients out = matsumura_wall_coefficients(1.4 + eps, deg_to_rad(beta_deg));
    EXPECT_NEAR(in.C_L, out.C_L, 1e-8);
    EXPECT_NEAR(in.C_N, out.C_N, 1e-8);
    EXPECT_FALSE(in.flags.offset_beyond_table);
    EXPECT_TRUE(out.flags.offset_beyond_table);
  }
  EXPECT_NEAR(matsumura_wall_coefficients(2.8, 0.0).C_L, 4.0 * 0.037, 1e-12);
  EXPECT_NEAR(matsumura_wall_coefficients(2.1, 0.0).C_N, 2.25 * -0.0010, 1e-12);
  // With beta: the wall part C(y) - C(0) grows, the drift part C(0) stays.
  const double b6 = deg_to_rad(6.0);
  EXPECT_NEAR(matsumura_wall_coefficients(2.8, b6).C_L, 0.045 + 4.0 * (0.087 - 0.045), 1e-12);
}

TEST(WallTable, BetaBeyondSixDegreesIsClampedAndFlagged) {
  const WallCoefficients at6 = matsumura_wall_coefficients(0.9, deg_to_rad(6.0));
  const WallCoefficients at9 = matsumura_wall_coefficients(0.9, deg_to_rad(9.0));
  EXPECT_DOUBLE_EQ(at9.C_L, at6.C_L);
  EXPECT_DOUBLE_EQ(at9.C_N, at6.C_N);
  EXPECT_TRUE(at9.flags.beta_beyond_table);
  EXPECT_FALSE(at6.flags.beta_beyond_table);
}

TEST(WidthFactor, ExactAtListedWidthsAndClampedOutside) {
  const CsvTable table = CsvTable::read_file(kDataDir + "/schoenherr_width_factor.csv");
  const auto width = table.require_column("b_over_B");
  const auto ratio = table.require_column("ratio_to_4_8");
  const auto a_n = table.require_column("a_n");
  ASSERT_EQ(table.row_count(), 8u);
  const double a_ref = table.number(3, a_n);  // b/B = 4.8
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    bool outside = true;
    const double expected = table.number(row, ratio);
    EXPECT_DOUBLE_EQ(width_factor(table.number(row, width), &outside), expected)
        << "line " << table.line_of(row);
    EXPECT_FALSE(outside);
    // The printed ratio and the printed a_n / a_4.8 agree to 0.13 % (the paper's rounding).
    EXPECT_NEAR(table.number(row, a_n) / a_ref / expected, 1.0, 1.5e-3) << "line " << table.line_of(row);
  }
  EXPECT_DOUBLE_EQ(width_factor(4.8), 1.0);
  // Between listed widths: log-linear, so the geometric mean at the midpoint, and monotone.
  EXPECT_NEAR(width_factor(2.5), std::sqrt(16.500026 * 4.148167), 1e-9);
  double previous = width_factor(2.0);
  for (double n = 2.05; n <= 8.0; n += 0.05) {
    const double f = width_factor(n);
    EXPECT_LT(f, previous) << "b/B = " << n;
    previous = f;
  }
  bool outside = false;
  EXPECT_DOUBLE_EQ(width_factor(1.5, &outside), 16.500026);
  EXPECT_TRUE(outside);
  EXPECT_DOUBLE_EQ(width_factor(10.0, &outside), 0.156002);
  EXPECT_TRUE(outside);
}

TEST(DepthFactor, ReproducesTable4_2) {
  // Every row of table 4-2 to its printed digits: alpha to half a unit of the 4th decimal, except h/d = 1.4,
  // where the paper prints 0.9740 and the formula gives 0.97388 (1.2 units). The printed ratios are the
  // printed alphas divided by 0.2555, to one unit of the 4th decimal (some rows are truncated, not rounded),
  // so the unrounded factor alpha(h/d)/alpha(7.9) may differ from them by up to 3.5e-4 relative (0.2555 vs
  // 0.25555: 1.9e-4, plus the rounding of alpha(h/d)).
  const CsvTable table = CsvTable::read_file(kDataDir + "/depth_factor.csv");
  const auto hd = table.require_column("h_over_d");
  const auto alpha = table.require_column("alpha");
  const auto ratio = table.require_column("ratio_to_7_9");
  ASSERT_EQ(table.row_count(), 12u);
  for (std::size_t row = 0; row < table.row_count(); ++row) {
    const double x = table.number(row, hd);
    EXPECT_NEAR(depth_alpha(x), table.number(row, alpha), x == 1.4 ? 1.5e-4 : 0.5e-4)
        << "line " << table.line_of(row);
    EXPECT_NEAR(table.number(row, alpha) / 0.2555, table.number(row, ratio), 1e-4)
        << "line " << table.line_of(row);
    bool outside = true;
    const double factor = depth_factor(x, &outside);
    EXPECT_FALSE(outside);
    EXPECT_NEAR(factor / table.number(row, ratio), 1.0, 3.5e-4) << "line " << table.line_of(row);
  }
  EXPECT_NEAR(depth_alpha(7.9), 0.2555, 0.5e-4);
  EXPECT_DOUBLE_EQ(depth_factor(7.9), 1.0);
  bool outside = false;
  EXPECT_DOUBLE_EQ(depth_factor(1.0, &outside), depth_factor(1.2));
  EXPECT_TRUE(outside);
  EXPECT_DOUBLE_EQ(depth_factor(20.0, &outside), 1.0);
  EXPECT_TRUE(outside);
}

WallEffectSettings tanker_settings() {
  WallEffectSettings s;
  s.length_m = 300.0;
  s.beam_m = 50.0;
  s.draft_m = 19.0;
  return s;
}

TEST(WallEffect, ForcesInOurFrame) {
  const WallEffect wall(tanker_settings());
  const double U = knots_to_m_s(8.0);
  // y = +1.2 B: near wall to starboard; C_L(1.2, 0) = 0.007 pulls to starboard.
  // Y = 0.007 * 0.5 * 1025 * 300 * 19 * U^2 = 0.007 * 2921250 * 16.93780 = 346,354 N.
  const WallForce f = wall.evaluate(60.0, 0.0, U);
  EXPECT_NEAR(f.sway_force_N, 346354.0, 5.0);
  EXPECT_NEAR(f.yaw_moment_N_m, 0.0004 * 2921250.0 * 300.0 * U * U, 1e-3);
  // y = +0.8 B: bow pushed to port, away from the starboard wall.
  const WallForce g = wall.evaluate(40.0, 0.0, U);
  EXPECT_GT(g.sway_force_N, 0.0);
  EXPECT_LT(g.yaw_moment_N_m, 0.0);
  // The mirror image at -0.8 B (near wall to port): pulled to port, bow pushed to starboard.
  const WallForce h = wall.evaluate(-40.0, 0.0, U);
  EXPECT_DOUBLE_EQ(h.sway_force_N, -g.sway_force_N);
  EXPECT_DOUBLE_EQ(h.yaw_moment_N_m, -g.yaw_moment_N_m);
  // The paper's mode ignores the heading.
  EXPECT_DOUBLE_EQ(wall.evaluate(40.0, deg_to_rad(4.0), U).sway_force_N, g.sway_force_N);
  // Forces scale with U^2.
  EXPECT_NEAR(wall.evaluate(40.0, 0.0, 2.0 * U).sway_force_N, 4.0 * g.sway_force_N, 1e-6);
}

TEST(WallEffect, WallIncrementMode) {
  WallEffectSettings s = tanker_settings();
  s.mode = WallForceMode::kWallIncrement;
  const WallEffect wall(s);
  for (const double beta_deg : {-6.0, -1.0, 0.0, 3.0, 5.0}) {
    const WallCoefficients axis = wall.coefficients(0.0, deg_to_rad(beta_deg));
    EXPECT_DOUBLE_EQ(axis.C_L, 0.0);
    EXPECT_DOUBLE_EQ(axis.C_N, 0.0);
  }
  // At beta = 0 the increment is the beta = 0 row.
  EXPECT_NEAR(wall.coefficients(1.4, 0.0).C_L, 0.037, kNodeTolerance);
  // At beta = 4 deg, y = 1.0: 0.052 - 0.027.
  EXPECT_NEAR(wall.coefficients(1.0, deg_to_rad(4.0)).C_L, 0.025, kNodeTolerance);
  EXPECT_NEAR(wall.coefficients(1.0, deg_to_rad(4.0)).C_N, 0.0102 - 0.0109, kNodeTolerance);
  // Mirror: -1.0 B with the bow 4 deg to port (toward the port wall) is the mirror image.
  EXPECT_NEAR(wall.coefficients(-1.0, deg_to_rad(-4.0)).C_L, -0.025, kNodeTolerance);
  // The free function gives the same increment, continuous through the axis from both sides.
  for (const double beta_deg : {-5.0, 2.0, 6.0}) {
    const double b = deg_to_rad(beta_deg);
    EXPECT_DOUBLE_EQ(matsumura_wall_increment(0.7, b).C_L, wall.coefficients(0.7, b).C_L);
    EXPECT_NEAR(matsumura_wall_increment(1e-9, b).C_L, 0.0, 1e-9);
    EXPECT_NEAR(matsumura_wall_increment(-1e-9, b).C_L, 0.0, 1e-9);
    EXPECT_NEAR(matsumura_wall_increment(-1e-9, b).C_N, 0.0, 1e-9);
    EXPECT_DOUBLE_EQ(matsumura_wall_increment(-0.7, -b).C_N, -matsumura_wall_increment(0.7, b).C_N);
  }
}

TEST(WallEffect, WidthAndDepthFactorsScaleTheForces) {
  WallEffectSettings s = tanker_settings();
  s.width_over_beam = 6.0;
  s.depth_over_draft = 2.0;
  const WallEffect wall(s);
  const WallEffect base(tanker_settings());
  EXPECT_DOUBLE_EQ(wall.width_factor(), 0.366721);
  EXPECT_NEAR(wall.depth_factor(), 3.1358, 3.1358 * 2e-4);
  EXPECT_NEAR(wall.coefficients(1.0, 0.0).C_L,
              base.coefficients(1.0, 0.0).C_L * wall.width_factor() * wall.depth_factor(), 1e-15);
  EXPECT_FALSE(wall.setup_flags().any());
  s.width_over_beam = 9.0;
  const WallEffect wide(s);
  EXPECT_TRUE(wide.setup_flags().width_outside_table);
  EXPECT_TRUE(wide.evaluate(10.0, 0.0, 4.0).coefficients.flags.width_outside_table);
}

TEST(WallEffect, RejectsBadSettings) {
  WallEffectSettings s = tanker_settings();
  s.beam_m = 0.0;
  try {
    WallEffect wall(s);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("WallEffectSettings.beam_m must be a finite number > 0", 0),
              0u);
  }
  s = tanker_settings();
  s.depth_over_draft = std::nan("");
  EXPECT_THROW(WallEffect{s}, std::invalid_argument);
}

}  // namespace
}  // namespace hydro
