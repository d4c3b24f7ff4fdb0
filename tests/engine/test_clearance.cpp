// Issue 20: one limit line (CanalGeometry::limit_line_offset_m) and clearances from the real hull
// (engine/clearance.hpp): the line's defaults and options, the hull's nearest point above and below the
// water, and the invariant that a contact never comes with a positive clearance.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <random>
#include <utility>
#include <vector>

#include "engine/canal.hpp"
#include "engine/clearance.hpp"
#include "engine/ship_model.hpp"
#include "engine/simulation.hpp"
#include "hydro/units.hpp"

namespace {

engine::CanalConfig trapezoid() {
  engine::CanalConfig c;
  c.width_m = 160;
  c.depth_m = 16;
  c.bank_slope = 3;
  c.length_m = 3000;
  return c;
}

TEST(LimitLine, VerticalWallsGiveMatsumurasLineAtEveryReference) {
  engine::CanalConfig c;
  c.width_m = 240;
  for (const auto reference : {engine::LimitLineReference::half_draft, engine::LimitLineReference::waterline,
                               engine::LimitLineReference::keel}) {
    c.limit_line.reference = reference;
    const engine::CanalGeometry canal(c);
    EXPECT_EQ(canal.limit_line_offset_m(engine::BankSide::starboard, 100, 19, 50), 240.0 / 2 - 50.0);
    EXPECT_EQ(canal.limit_line_offset_m(engine::BankSide::port, 100, 19, 50), -(240.0 / 2 - 50.0));
  }
}

TEST(LimitLine, SlopedBanksMeasureAtTheReferenceWithTheMarginOrAGivenOffsetPerSide) {
  engine::CanalConfig c = trapezoid();
  const auto starboard = [&](const engine::CanalConfig& config) {
    return engine::CanalGeometry(config).limit_line_offset_m(engine::BankSide::starboard, 500, 12, 32);
  };
  EXPECT_NEAR(starboard(c), 80 - 3 * 6 - 32, 1e-12);  // default: half draft, 1 B
  c.limit_line.reference = engine::LimitLineReference::waterline;
  EXPECT_NEAR(starboard(c), 80 - 32, 1e-12);
  c.limit_line.reference = engine::LimitLineReference::keel;
  EXPECT_NEAR(starboard(c), 80 - 3 * 12 - 32, 1e-12);
  c.limit_line.starboard.margin_B = 0.5;
  EXPECT_NEAR(starboard(c), 80 - 3 * 12 - 16, 1e-12);
  c.limit_line.starboard.offset_m = 21;
  EXPECT_EQ(starboard(c), 21);
  EXPECT_NEAR(engine::CanalGeometry(c).limit_line_offset_m(engine::BankSide::port, 500, 12, 32),
              -(80 - 36 - 32), 1e-12);
  c.limit_line.port.margin_B = -1;
  EXPECT_TRUE(engine::validate(c).has_value());
}

// A 200 m ship (B 32 m, d 12 m, deck 8 m above the water) with a flared bow, yawed 4 deg to starboard, her
// G 20 m from the axis of a canal whose starboard bank is given.
struct Probe {
  engine::CanalGeometry canal;
  engine::ShipModel model;
  engine::ShipClearance clearance;
};
Probe probe(double bank_slope, double flare_deg, double offset_m, double half_width_m = 60,
            double depth_m = 20) {
  engine::CanalConfig c;
  c.width_m = 2 * half_width_m;
  c.depth_m = depth_m;
  c.bank_slope = bank_slope;
  c.freeboard_m = 5;
  c.length_m = 2000;
  engine::ShipConfig ship;
  ship.L_m = 200, ship.B_m = 32, ship.d_m = 12, ship.D_m = 20, ship.KG_m = 10, ship.GM_m = 1.5;
  ship.Cb = 0.65, ship.Cw = 0.78, ship.Cm = 0.98;
  ship.bow_flare_deg = flare_deg;
  Probe p{engine::CanalGeometry(c), engine::ShipModel(ship, {}, 4.0), {}};
  const engine::ClearanceProbe clearance(p.canal, p.model.hull_points_B_m(), 0.02, ship.KG_m);
  const double psi = 4.0 * std::acos(-1.0) / 180;
  Eigen::Matrix3d R;
  R << std::cos(psi), -std::sin(psi), 0, std::sin(psi), std::cos(psi), 0, 0, 0, 1;
  const Eigen::Vector3d g(1000, offset_m, ship.d_m - ship.KG_m);
  std::size_t hint = 0;
  p.clearance = clearance.measure(g, R, p.canal.locate(g.head<2>(), hint), hint);
  return p;
}

TEST(Clearance, AFlaredBowBesideAQuayWallOrASteepSlopeIsNearestAboveTheWaterline) {
  // (A slope steeper than the flare: 1 m run per 10 m rise.)
  for (const double slope : {0.0, 0.1}) {
    const Probe wall_sided = probe(slope, 0, 20);
    const Probe flared = probe(slope, 35, 20);
    const engine::SurfaceClearance& c = flared.clearance.starboard;
    const double waterline_z_B = 10 - 12;
    EXPECT_LT(c.hull_point_B_m.z(), waterline_z_B)
        << "slope " << slope << ": the nearest point is not above water";
    EXPECT_GT(c.hull_point_B_m.x(), 0.25 * 200)
        << "slope " << slope << ": the nearest point is not the bow's";
    // The flare brings the bow's topsides nearer than the wall-sided hull's nearest point.
    EXPECT_LT(c.distance_m, wall_sided.clearance.starboard.distance_m - 0.5) << "slope " << slope;
    EXPECT_LT(c.surface_z_m, 0.0) << "the bank's nearest point is under water";
  }
}

TEST(Clearance, BesideA1To3SlopeTheKeelIsNearestEvenWithAFlare) {
  // The slope recedes 3 m per metre up: the flare never reaches it before the keel does.
  const Probe flared = probe(3.0, 35, 2, 80, 16);
  EXPECT_EQ(flared.clearance.starboard.hull_point_B_m.z(), 10.0);  // the keel
  EXPECT_GT(flared.clearance.starboard.surface_z_m, 0.0);
  // The distance from the keel corner to the slope, by hand: the keel's half-breadth there, rotated.
  EXPECT_GT(flared.clearance.starboard.distance_m, 0.0);
  EXPECT_LT(flared.clearance.starboard.distance_m, 80 - 2 - 3 * 12);
  // The UKC: the keel's depth below the bed, upright and even keel.
  EXPECT_NEAR(flared.clearance.bed.distance_m, 16 - 12, 1e-9);
}

// The flared ship set sideways against the quay wall: Bullet's first contact is above the waterline, and the
// clearance says the same: <= 0 at the contact's step, from a hull point above the water.
TEST(Clearance, AContactNeverComesWithAPositiveClearanceAndTheFlareTouchesFirst) {
  engine::ScenarioConfig c;
  c.ship.L_m = 200, c.ship.B_m = 32, c.ship.d_m = 12, c.ship.D_m = 20, c.ship.KG_m = 10, c.ship.GM_m = 1.5;
  c.ship.Cb = 0.65, c.ship.Cw = 0.78, c.ship.Cm = 0.98;
  c.ship.bow_flare_deg = 35;
  c.ship.hydro.wall_effect = false;
  c.canal.width_m = 120;
  c.canal.depth_m = 20;
  c.canal.length_m = 3000;
  c.initial.station_m = 600;
  c.initial.offset_m = 22;
  c.initial.heading_rad = 4.0 * std::acos(-1.0) / 180;
  c.initial.speed_m_s = hydro::knots_to_m_s(4);
  c.initial.sway_m_s = 0.3;
  c.run.duration_s = 120;
  c.run.time_step_s = 0.1;
  c.run.substeps = 4;
  c.run.stop.at_limit_line = false;
  c.run.stop.on_collision = false;
  c.recorder.output_interval_s = 0.1;  // every step
  engine::Simulation simulation(c);
  const engine::RunResult& result = simulation.run();
  std::size_t checked = 0;
  bool first = true;
  for (const engine::Event& e : result.events) {
    if (e.kind != engine::EventKind::kCollision) continue;
    if (first) {
      EXPECT_EQ(e.surface, engine::ContactSurface::kStarboardBank);
      EXPECT_LT(e.point_z_m, 10 - 12) << "the first contact is not above the waterline";
      first = false;
    }
    for (const engine::Sample& s : result.samples) {
      if (s.time_s >= e.time_s && s.time_s < e.time_s + c.run.time_step_s - 1e-9) {
        const double clearance_m =
            e.surface == engine::ContactSurface::kPortBank ? s.port_clearance_m : s.starboard_clearance_m;
        EXPECT_LE(clearance_m, 0.0) << "contact at t = " << e.time_s << " s with a positive clearance";
        ++checked;
      }
    }
  }
  ASSERT_FALSE(first) << "the ship never touched the wall";
  EXPECT_GT(checked, 0u);
  const engine::RunSummary& summary = result.summary;
  EXPECT_LE(summary.min_starboard_clearance_m, 0.0);
  EXPECT_LT(summary.min_starboard_where.hull_point_B_m.z(), 10 - 12);
}

// measure() packs the points' coordinates, leaves out planes and points that cannot change the result and
// computes stations only where they are reported; measure_reference() is the plain loop over points. Their
// results must be the same bits, over poses in and beside the banks, upright (ties between points) and
// heeled, in uniform, sloped, platform, surveyed, varying and curved canals.
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
::testing::AssertionResult same_surface(const engine::SurfaceClearance& a,
                                        const engine::SurfaceClearance& b) {
  const double fa[] = {a.distance_m,        a.hull_point_B_m.x(), a.hull_point_B_m.y(), a.hull_point_B_m.z(),
                       a.surface_station_m, a.surface_offset_m,   a.surface_z_m};
  const double fb[] = {b.distance_m,        b.hull_point_B_m.x(), b.hull_point_B_m.y(), b.hull_point_B_m.z(),
                       b.surface_station_m, b.surface_offset_m,   b.surface_z_m};
  for (int k = 0; k < 7; ++k) {
    if (!same_bits(fa[k], fb[k]))
      return ::testing::AssertionFailure()
             << "field " << k << ": " << std::setprecision(17) << fa[k] << " vs " << fb[k];
  }
  return ::testing::AssertionSuccess();
}

TEST(Clearance, PackedMeasurementGivesTheReferencesBits) {
  engine::ShipConfig ship;
  ship.L_m = 200, ship.B_m = 32, ship.d_m = 12, ship.D_m = 20, ship.KG_m = 10, ship.GM_m = 1.5;
  ship.Cb = 0.65, ship.Cw = 0.78, ship.Cm = 0.98;
  ship.bow_flare_deg = 20;
  const engine::ShipModel model(ship, {}, 4.0);

  std::vector<std::pair<const char*, engine::CanalConfig>> canals;
  engine::CanalConfig walls;
  walls.width_m = 120, walls.depth_m = 20, walls.length_m = 3000;
  canals.emplace_back("vertical walls", walls);
  engine::CanalConfig berm = walls;
  berm.bank_slope = 2, berm.berm_depth_m = 6, berm.berm_width_m = 15, berm.width_m = 160;
  canals.emplace_back("slopes with a berm", berm);
  engine::CanalConfig platform = walls;
  platform.stations.push_back({0.0, hydro::CrossSection{20, hydro::platform_bank(70, 3, 8, 12, 0, 20, 4),
                                                        hydro::vertical_bank(55, 20, 3)}});
  canals.emplace_back("platform and quay", platform);
  engine::CanalConfig varying = walls;
  varying.stations.push_back(
      {500.0, hydro::CrossSection{20, hydro::vertical_bank(60, 20, 5), hydro::sloped_bank(50, 2, 20, 5)}});
  varying.stations.push_back(
      {2500.0, hydro::CrossSection{16, hydro::sloped_bank(45, 3, 16, 5), hydro::vertical_bank(70, 16, 5)}});
  canals.emplace_back("varying section", varying);
  // A surveyed bank rounded into the water (a quadratic curve of 13 points): its solid's hull has more planes
  // than measure() leaves out among (the plain bound loop).
  engine::CanalConfig surveyed = walls;
  hydro::BankProfile rounded;
  for (int k = 0; k <= 12; ++k) {
    const double t = k / 12.0;
    rounded.points_m.emplace_back(40 + 30 * t * t, 20 * (1 - t) * (1 - t) - 8 * t * (1 - t) - 4 * t * t);
  }
  surveyed.stations.push_back({0.0, hydro::CrossSection{20, hydro::vertical_bank(60, 20, 4), rounded}});
  canals.emplace_back("surveyed rounded bank", surveyed);
  engine::CanalConfig bend = walls;
  bend.length_m = 0;
  bend.segments.push_back(engine::CanalSegment::straight(800));
  bend.segments.push_back(engine::CanalSegment::arc(900, 0.6));
  bend.segments.push_back(engine::CanalSegment::straight(800));
  canals.emplace_back("bend", bend);

  std::mt19937_64 random(20261218);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const auto& [name, config] : canals) {
    const engine::CanalGeometry canal(config);
    const engine::ClearanceProbe probe(canal, model.hull_points_B_m(), 0.02, ship.KG_m);
    std::size_t hint = 0, reference_hint = 0;
    for (int pose = 0; pose < 600; ++pose) {
      // Every third pose upright and square to the axis (points tie), the rest heeled, trimmed and yawed;
      // G from the axis out to 12 m into either bank and from afloat down to 2 m into the bed.
      const bool square = pose % 3 == 0;
      const double station = 300 + 2000 * (0.5 + 0.5 * unit(random));
      const engine::CanalLocation axis = canal.locate(canal.axis_point_m(station), hint);
      const double roll = square ? 0.0 : 0.08 * unit(random), pitch = square ? 0.0 : 0.02 * unit(random);
      const double yaw = square ? 0.0 : (pose % 2 ? 0.05 : 0.6) * unit(random);
      const double offset = (pose % 5 == 0 ? 58.0 : 50.0) * unit(random);
      const double z = ship.d_m - ship.KG_m + (pose % 7 == 0 ? 9.0 : 1.0) * (0.5 + 0.5 * unit(random));
      const double psi = axis.axis_heading_rad + yaw;
      const Eigen::Vector2d xy =
          canal.axis_point_m(station) +
          offset * Eigen::Vector2d(-std::sin(axis.axis_heading_rad), std::cos(axis.axis_heading_rad));
      Eigen::Matrix3d R = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                           Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
      const Eigen::Vector3d g(xy.x(), xy.y(), z);
      const engine::CanalLocation at = canal.locate(xy, hint);
      const engine::ClearanceProbe::Surfaces which{pose % 4 != 1, pose % 4 != 2, pose % 4 != 3};
      const engine::ShipClearance packed = probe.measure(g, R, at, hint, which);
      const engine::ShipClearance reference = probe.measure_reference(g, R, at, reference_hint, which);
      EXPECT_TRUE(same_surface(packed.port, reference.port)) << name << ", pose " << pose << ": port";
      EXPECT_TRUE(same_surface(packed.starboard, reference.starboard))
          << name << ", pose " << pose << ": starboard";
      EXPECT_TRUE(same_surface(packed.bed, reference.bed)) << name << ", pose " << pose << ": bed";
    }
  }
}

}  // namespace
