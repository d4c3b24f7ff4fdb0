#include "hydro/derivatives.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hydro {
namespace {

const std::string kDataDir = SHIPSIM_HYDRO_DATA_DIR;

// The eight rows of a valid table in Matsumura's layout; tests break one at a time.
std::string table_text(const std::string& header,
                       const std::string& y_delta_row = "Y_delta,0.0032,0.5*rho*L^2*U^2") {
  return header +
         "name,value,dimensionalised_as\n"
         "m_minus_Yvdot,0.0196,0.5*rho*L^3\n"
         "Y_v,-0.0165,0.5*rho*L^2*U\n"
         "Y_r_minus_mu,-0.0049,0.5*rho*L^3*U\n" +
         y_delta_row +
         "\n"
         "Iz_minus_Nrdot,0.0013,0.5*rho*L^5\n"
         "N_v,-0.0071,0.5*rho*L^3*U\n"
         "N_r,-0.0047,0.5*rho*L^4*U\n"
         "N_delta,-0.0015,0.5*rho*L^3*U^2\n";
}
const std::string kPortHeader =
    "# SOURCE SIGN CONVENTION: positive rudder angle = rudder to port (turns the bow to port)\n";

std::string error_of(const std::string& text, const std::string& name = "t.csv") {
  try {
    (void)parse_derivatives(text, name);
  } catch (const CsvError& error) {
    return error.what();
  }
  return "";
}

TEST(Derivatives, MatsumuraTankerInOurRudderSign) {
  const SwayYawShip ship = matsumura_tanker();
  EXPECT_DOUBLE_EQ(ship.length_m, 300.0);
  EXPECT_DOUBLE_EQ(ship.beam_m, 50.0);
  EXPECT_DOUBLE_EQ(ship.draft_m, 19.0);
  // Table 3-1 prints Y_delta' = +0.0032, N_delta' = -0.0015 for port rudder; ours is starboard-positive.
  EXPECT_DOUBLE_EQ(ship.derivatives.Y_delta, -0.0032);
  EXPECT_DOUBLE_EQ(ship.derivatives.N_delta, 0.0015);
  EXPECT_DOUBLE_EQ(ship.derivatives.N_r, -0.0047);
}

TEST(Derivatives, DataFileEqualsBuiltInAndStatesPortSign) {
  const LoadedDerivatives loaded = load_derivatives(kDataDir + "/matsumura_derivatives.csv");
  EXPECT_TRUE(loaded.sign_stated_in_file);
  EXPECT_EQ(loaded.source_sign, RudderSign::kPortPositive);
  const PrimeDerivatives expected = matsumura_tanker().derivatives;
  EXPECT_DOUBLE_EQ(loaded.prime.m_minus_Yvdot, expected.m_minus_Yvdot);
  EXPECT_DOUBLE_EQ(loaded.prime.Y_v, expected.Y_v);
  EXPECT_DOUBLE_EQ(loaded.prime.Y_r_minus_mu, expected.Y_r_minus_mu);
  EXPECT_DOUBLE_EQ(loaded.prime.Y_delta, expected.Y_delta);
  EXPECT_DOUBLE_EQ(loaded.prime.Iz_minus_Nrdot, expected.Iz_minus_Nrdot);
  EXPECT_DOUBLE_EQ(loaded.prime.N_v, expected.N_v);
  EXPECT_DOUBLE_EQ(loaded.prime.N_r, expected.N_r);
  EXPECT_DOUBLE_EQ(loaded.prime.N_delta, expected.N_delta);
}

TEST(Derivatives, ExplicitSignOverridesTheHeader) {
  const auto as_starboard =
      parse_derivatives(table_text(kPortHeader), "t.csv", RudderSign::kStarboardPositive);
  EXPECT_EQ(as_starboard.source_sign, RudderSign::kStarboardPositive);
  EXPECT_DOUBLE_EQ(as_starboard.prime.Y_delta, 0.0032);
  EXPECT_DOUBLE_EQ(as_starboard.prime.N_delta, -0.0015);
  const auto stated_starboard = parse_derivatives(
      table_text("# Sign convention: positive rudder angle = rudder to starboard\n"), "t.csv");
  EXPECT_EQ(stated_starboard.source_sign, RudderSign::kStarboardPositive);
  EXPECT_DOUBLE_EQ(stated_starboard.prime.N_delta, -0.0015);
}

TEST(Derivatives, BadTablesNameFileLineAndExpectation) {
  EXPECT_EQ(error_of(table_text("")),
            "t.csv: the file states no rudder sign convention (a comment '# SOURCE SIGN CONVENTION: positive "
            "rudder "
            "angle = rudder to port|starboard') and none was given");
  // The Y_delta row is line 6 (header comment, column names, three rows before it).
  EXPECT_EQ(error_of(table_text(kPortHeader, "Y_dleta,0.0032,0.5*rho*L^2*U^2"))
                .rfind("t.csv:6: unknown derivative 'Y_dleta'", 0),
            0u);
  EXPECT_EQ(error_of(table_text(kPortHeader, "Y_delta,0.0032,0.5*rho*L^2*U")),
            "t.csv:6: derivative 'Y_delta': dimensionalised_as '0.5*rho*L^2*U', expected '0.5*rho*L^2*U^2' "
            "(the prime "
            "system)");
  EXPECT_EQ(error_of(table_text(kPortHeader, "Y_delta,big,0.5*rho*L^2*U^2")),
            "t.csv:6: column 'value': expected a number, got 'big'");
  EXPECT_EQ(error_of(table_text(kPortHeader, "Y_v,-0.0165,0.5*rho*L^2*U")),
            "t.csv:6: derivative 'Y_v' given twice (first on line 4)");
  EXPECT_EQ(error_of(kPortHeader + "name,value\nY_v,-0.0165\n"),
            "t.csv: missing derivative 'm_minus_Yvdot' (a row name,m_minus_Yvdot,VALUE)");
  EXPECT_THROW((void)load_derivatives("/nonexistent/derivatives.csv"), CsvError);
}

TEST(Derivatives, DimensionalisationFollowsThePrimeSystem) {
  // L 300 m, U 8 kn, rho 1025: 0.5 rho L^2 U = 512.5 * 90000 * 4.115556 = 1.8983e8 N s/m.
  const double U = 8.0 * 1852.0 / 3600.0;
  const DimensionalDerivatives d = dimensionalise(matsumura_tanker().derivatives, 1025.0, 300.0, U);
  const double q2 = 0.5 * 1025.0 * 300.0 * 300.0;  // 0.5 rho L^2
  EXPECT_NEAR(d.Y_v_N_s_per_m, -0.0165 * 1.8983e8, 1e-5 * 0.0165 * 1.8983e8);
  EXPECT_DOUBLE_EQ(d.m_minus_Yvdot_kg, 0.0196 * q2 * 300.0);                      // mass: L^3
  EXPECT_DOUBLE_EQ(d.Iz_minus_Nrdot_kg_m2, 0.0013 * q2 * 300.0 * 300.0 * 300.0);  // inertia: L^5
  EXPECT_DOUBLE_EQ(d.Y_r_minus_mu_N_s, -0.0049 * q2 * 300.0 * U);                 // rate: one L more
  EXPECT_DOUBLE_EQ(d.N_r_N_m_s, -0.0047 * q2 * 300.0 * 300.0 * U);
  EXPECT_DOUBLE_EQ(d.Y_delta_N_per_rad, -0.0032 * q2 * U * U);  // rudder: U^2
  EXPECT_DOUBLE_EQ(d.N_delta_N_m_per_rad, 0.0015 * q2 * 300.0 * U * U);
  // The tanker's mass from (m - Y_vdot)' is about 2.7e8 kg (a 300 m VLCC with its added mass).
  EXPECT_NEAR(d.m_minus_Yvdot_kg, 2.7122e8, 0.0001e8);
}

TEST(Derivatives, CounterRudderCriterionIs2_13) {
  // Matsumura eqs. 17-19: |Y_delta' / N_delta'| = 0.0032 / 0.0015 = 2.13.
  EXPECT_NEAR(counter_rudder_ratio(matsumura_tanker().derivatives), 2.13, 0.005);
  EXPECT_DOUBLE_EQ(counter_rudder_ratio(matsumura_tanker().derivatives), 0.0032 / 0.0015);
}

}  // namespace
}  // namespace hydro
