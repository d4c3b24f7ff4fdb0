// Collision shapes from hull meshes: a hull touching a bank reports the contact at the mesh's true first
// point of contact (within 0.5 m, the bar), and a convex decomposition keeps a concavity open that
// the single convex hull bridges.

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <btBulletCollisionCommon.h>
#include <gtest/gtest.h>

#include "assets/hull_generator.hpp"
#include "assets/mesh_checks.hpp"
#include "engine/hull_shape.hpp"

namespace {

// A minimal Bullet collision world holding two objects; returns the deepest contact, if any.
struct Contact {
  bool found = false;
  btVector3 on_hull{0, 0, 0};  // world frame
  double distance_m = 0;       // negative when penetrating
};

Contact deepest_contact(btCollisionShape* hull_shape, const btTransform& hull_pose,
                        btCollisionShape* bank_shape, const btTransform& bank_pose) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  btCollisionObject hull, bank;
  hull.setCollisionShape(hull_shape);
  hull.setWorldTransform(hull_pose);
  bank.setCollisionShape(bank_shape);
  bank.setWorldTransform(bank_pose);
  world.addCollisionObject(&hull);
  world.addCollisionObject(&bank);
  world.performDiscreteCollisionDetection();
  Contact best;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const bool hull_is_a = manifold->getBody0() == &hull;
    for (int c = 0; c < manifold->getNumContacts(); ++c) {
      const btManifoldPoint& p = manifold->getContactPoint(c);
      if (p.getDistance() > 0) continue;
      if (!best.found || p.getDistance() < best.distance_m) {
        best.found = true;
        best.distance_m = p.getDistance();
        best.on_hull = hull_is_a ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
      }
    }
  }
  world.removeCollisionObject(&bank);
  world.removeCollisionObject(&hull);
  return best;
}

assets::TriangleMesh coarse_hull() {
  return assets::generate_hull(assets::preset_particulars("ferry"), assets::coarse_hull_options()).mesh_H;
}

// The hull yawed 10 deg (bow to starboard) with its starboard side 1 cm into a bank wall y = const.
void expect_contact_at_true_point(engine::CollisionShapeKind kind) {
  const auto mesh = coarse_hull();
  engine::CollisionShapeSettings settings;
  settings.kind = kind;
  settings.margin_m = 0.0;
  const auto shape = engine::HullShape::build(mesh, settings);
  btTransform pose;
  pose.setIdentity();
  pose.setRotation(btQuaternion(btVector3(0, 0, 1), 10.0 * 3.14159265358979 / 180.0));
  // The true first point of contact: the vertex furthest to starboard in the world.
  btVector3 truth(0, 0, -1e9);
  for (const auto& v : mesh.vertices_m) {
    const btVector3 w = pose * btVector3(v.x(), v.y(), v.z());
    if (w.y() > truth.y()) truth = w;
  }
  const double depth_m = 0.01;
  btBoxShape wall(btVector3(300, 5, 50));
  btTransform wall_pose;
  wall_pose.setIdentity();
  wall_pose.setOrigin(btVector3(0, truth.y() - depth_m + 5.0, 0));
  const Contact c = deepest_contact(shape.shape(), pose, &wall, wall_pose);
  ASSERT_TRUE(c.found) << engine::collision_shape_kind_name(kind);
  const double miss_m = (c.on_hull - truth).length();
  std::printf("%s: %zu parts, contact %.3f m from the true point (depth %.3f m)\n",
              engine::collision_shape_kind_name(kind), shape.part_count(), miss_m, -c.distance_m);
  EXPECT_LT(miss_m, 0.5);
  EXPECT_NEAR(-c.distance_m, depth_m, 0.05);
}

TEST(HullShape, ConvexDecomposedHullTouchingABankReportsTheTrueContactPoint) {
  expect_contact_at_true_point(engine::CollisionShapeKind::kConvexDecomposition);
}

TEST(HullShape, ConvexHullTouchingABankReportsTheTrueContactPoint) {
  expect_contact_at_true_point(engine::CollisionShapeKind::kConvexHull);
}

TEST(HullShape, DecompositionOfAFineMeshIsRefusedWithTheLimitNamed) {
  const auto fine = assets::generate_hull(assets::preset_particulars("ferry")).mesh_H;  // 3356 triangles
  engine::CollisionShapeSettings settings;
  settings.kind = engine::CollisionShapeKind::kConvexDecomposition;
  try {
    engine::HullShape::build(fine, settings);
    FAIL() << "a 3356-triangle decomposition was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_decomposition_triangles = 1200"), std::string::npos)
        << e.what();
  }
  // The convex hull takes any size.
  EXPECT_EQ(engine::HullShape::build(fine).part_count(), 1u);
}

TEST(HullShape, PartsAreClosedConvexMeshesAroundTheHull) {
  const auto mesh = coarse_hull();
  engine::CollisionShapeSettings settings;
  settings.kind = engine::CollisionShapeKind::kConvexDecomposition;
  const auto shape = engine::HullShape::build(mesh, settings);
  ASSERT_GE(shape.part_count(), 1u);
  double parts_volume = 0;
  for (const auto& part : shape.part_meshes()) {
    const auto topology = assets::check_topology(part);
    EXPECT_TRUE(topology.watertight()) << topology.message;
    EXPECT_GT(topology.signed_volume_m3, 0);
    parts_volume += topology.signed_volume_m3;
  }
  // The parts cover the hull (at least its volume, less the simplification's few per cent).
  const double volume = assets::check_topology(mesh).signed_volume_m3;
  EXPECT_GT(parts_volume, 0.9 * volume);
  // The convex hull's volume is at least the mesh's (it contains it), within the simplification.
  const auto hull = engine::HullShape::build(mesh);
  EXPECT_EQ(hull.part_count(), 1u);
  EXPECT_GT(assets::check_topology(hull.part_meshes()[0]).signed_volume_m3, 0.97 * volume);
}

// A prism along x (from -length/2 to +length/2, `stations` intervals) of a polygon in the (y, z) section,
// closed by the given cap triangles (indices into the polygon); one connected, outward-wound mesh.
assets::TriangleMesh extrude(std::vector<Eigen::Vector2d> polygon,
                             std::vector<std::array<std::uint32_t, 3>> caps, double length_m, int stations) {
  const auto cross2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  double area2 = 0;
  for (std::size_t k = 0; k < polygon.size(); ++k)
    area2 += cross2(polygon[k], polygon[(k + 1) % polygon.size()]);
  const auto n = static_cast<std::uint32_t>(polygon.size());
  assets::TriangleMesh mesh;
  for (int i = 0; i <= stations; ++i)
    for (const auto& p : polygon)
      mesh.vertices_m.emplace_back(length_m * (i / double(stations) - 0.5), p.x(), p.y());
  const bool ccw = area2 > 0;  // counter-clockwise in (y, z) seen from +x
  for (int i = 0; i < stations; ++i)
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t a = i * n + k, b = (i + 1) * n + k, c = (i + 1) * n + (k + 1) % n,
                          d = i * n + (k + 1) % n;
      if (ccw) {
        mesh.triangles.push_back({a, c, b});
        mesh.triangles.push_back({a, d, c});
      } else {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
      }
    }
  for (auto t : caps) {
    const bool t_ccw = cross2(polygon[t[1]] - polygon[t[0]], polygon[t[2]] - polygon[t[0]]) > 0;
    if (!t_ccw) std::swap(t[1], t[2]);
    mesh.triangles.push_back({t[0] + stations * n, t[1] + stations * n, t[2] + stations * n});  // faces +x
    mesh.triangles.push_back({t[0], t[2], t[1]});                                               // faces -x
  }
  return mesh;
}

TEST(HullShape, DecompositionKeepsACatamaransTunnelOpen) {
  // Two demihulls (4 m wide, y = 4..8 and -8..-4, keel at z = 2) under a 1 m deck (z = -3..-2): a pier head
  // 1 m below the deck's underside, on the centreline, is inside the convex hull but clear of the real hull.
  const std::vector<Eigen::Vector2d> section{{-8, 2}, {-4, 2}, {-4, -2}, {4, -2},  {4, 2},
                                             {8, 2},  {8, -2}, {8, -3},  {-8, -3}, {-8, -2}};
  const auto cat = extrude(section,
                           {{0, 1, 2},
                            {0, 2, 9},  // port leg
                            {3, 4, 5},
                            {3, 5, 6},  // starboard leg
                            {8, 9, 2},
                            {8, 2, 3},
                            {8, 3, 6},
                            {8, 6, 7}},  // deck
                           40.0, 8);
  const auto topology = assets::check_topology(cat);
  ASSERT_TRUE(topology.sound()) << topology.message;
  ASSERT_NEAR(topology.signed_volume_m3, 40.0 * (2 * 4 * 4 + 16 * 1), 1e-9);
  btBoxShape pier(btVector3(2, 1, 5));
  btTransform pier_pose, identity;
  identity.setIdentity();
  pier_pose.setIdentity();
  pier_pose.setOrigin(btVector3(0, 0, -1.0 + 5.0));  // top at z = -1 (z down), bottom at z = 9

  engine::CollisionShapeSettings convex;
  const auto hull = engine::HullShape::build(cat, convex);
  EXPECT_TRUE(deepest_contact(hull.shape(), identity, &pier, pier_pose).found);  // bridges the tunnel

  engine::CollisionShapeSettings decomposed;
  decomposed.kind = engine::CollisionShapeKind::kConvexDecomposition;
  decomposed.margin_m = 0.0;
  decomposed.concavity = 10.0;  // the 4 m tunnel in a 43 m-diagonal box is about 90 HACD units deep
  const auto parts = engine::HullShape::build(cat, decomposed);
  EXPECT_GE(parts.part_count(), 2u);
  EXPECT_FALSE(deepest_contact(parts.shape(), identity, &pier, pier_pose).found);
  // Moved 3.05 m to starboard the pier's side (y = 4.05) is 5 cm into the inner wall of the starboard
  // demihull (y = 4): contact, on that wall.
  pier_pose.setOrigin(btVector3(0, 3.05, 4.0));
  const Contact c = deepest_contact(parts.shape(), identity, &pier, pier_pose);
  ASSERT_TRUE(c.found);
  EXPECT_NEAR(c.on_hull.y(), 4.0, 0.1);
  EXPECT_NEAR(-c.distance_m, 0.05, 0.02);
}

}  // namespace
