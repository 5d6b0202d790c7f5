// World: contact forces at rest, terrain surfaces, several worlds in one process and threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "walk/core/error.hpp"
#include "walk/sim/world.hpp"
#include "support/error_of.hpp"

namespace {

using walk::sim::StepMethod;
using walk::sim::TerrainType;
using walk::sim::World;
using walk::sim::WorldConfig;

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  return p;
}

// Drops a 2 kg box from 0.1 m above the plane and returns the world after 1.5 s.
void dropBox(World& world, int& id) {
  id = world.addBox(2.0, Eigen::Vector3d(0.2, 0.1, 0.05), at(0.0, 0.0, 0.125));
  for (int k = 0; k < 1500; ++k) world.step();
}

TEST(World, BoxComesToRestWithNormalForceMg) {
  for (StepMethod method : {StepMethod::Dantzig, StepMethod::QuickStep}) {
    WorldConfig config;
    config.method = method;
    World world(config);
    int id = 0;
    dropBox(world, id);
    const auto state = world.bodyState(id);
    EXPECT_LT(state.linear_velocity.norm(), 1e-3);
    // Rests on the plane: centre at half the height, sinking by at most a millimetre.
    EXPECT_NEAR(state.position.z(), 0.025, 1e-3);
    // Average the contact force over 100 steps: sum of normal forces = m g within 1 %.
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int k = 0; k < 100; ++k) {
      world.step();
      mean += world.bodyContactWrench(id).force / 100.0;
      EXPECT_GE(world.bodyContactWrench(id).contacts, 4);
    }
    const double mg = 2.0 * 9.81;
    EXPECT_NEAR(mean.z(), mg, 0.01 * mg) << walk::sim::stepMethodName(method);
    EXPECT_NEAR(mean.head<2>().norm(), 0.0, 1e-3 * mg);
  }
}

TEST(World, ContactSoftnessFollowsStiffnessAndDamping) {
  walk::sim::ContactConfig c;
  c.stiffness = 1e5;
  c.damping = 500;
  const double h = 1e-3;
  EXPECT_DOUBLE_EQ(c.erp(h), 100.0 / 600.0);
  EXPECT_DOUBLE_EQ(c.cfm(h), 1.0 / 600.0);
  // A sphere resting on n = 1 contact sinks by m g / kp (static spring deflection).
  WorldConfig config;
  config.contact = c;
  World world(config);
  const int id = world.addSphere(5.0, 0.05, Eigen::Vector3d(0, 0, 0.05));
  for (int k = 0; k < 2000; ++k) world.step();
  const double sink = 0.05 - world.bodyState(id).position.z();
  EXPECT_NEAR(sink, 5.0 * 9.81 / c.stiffness, 0.02 * 5.0 * 9.81 / c.stiffness);
}

TEST(World, TerrainSurfacesCarryBodiesAtTheirHeight) {
  // A sphere dropped on each terrain comes to rest one radius above terrainHeight().
  for (TerrainType type :
       {TerrainType::Plane, TerrainType::Slope, TerrainType::Stairs, TerrainType::Rough}) {
    WorldConfig config;
    config.terrain.type = type;
    config.terrain.height = 0.05;
    config.terrain.slope_angle = 0.1;
    config.terrain.slope_direction = 0.7;
    config.terrain.stair_start = 0.0;
    config.terrain.rough_amplitude = 0.05;
    config.contact.friction = 2.0;
    World world(config);
    const double x = 0.45, y = 0.05;  // middle of the second stair step and of a rough cell
    const double ground = world.terrainHeight(x, y);
    const int id = world.addSphere(1.0, 0.02, Eigen::Vector3d(x, y, ground + 0.03));
    for (int k = 0; k < 800; ++k) world.step();
    const auto s = world.bodyState(id);
    // On the slope the sphere centre sits r / cos(angle) above the surface point below it.
    const double lift = type == TerrainType::Slope ? 0.02 / std::cos(0.1) : 0.02;
    EXPECT_NEAR(s.position.z() - world.terrainHeight(s.position.x(), s.position.y()), lift,
                1e-3)
        << walk::sim::terrainTypeName(type);
  }
  WorldConfig stairs;
  stairs.terrain.type = TerrainType::Stairs;
  World w(stairs);
  EXPECT_DOUBLE_EQ(w.terrainHeight(0.4, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(w.terrainHeight(0.6, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(w.terrainHeight(0.9, 0.0), 0.2);
  EXPECT_DOUBLE_EQ(w.terrainHeight(1.2, 0.0), 0.3);
}

TEST(World, RampCarriesBodiesOnItsFlatPartsAndIncline) {
  // An up-ramp and a down-ramp of 5 degrees over 2 m from x = 0.375, at a base height of
  // 0.05 m: spheres dropped on the flat start, mid-incline and the far flat part rest one
  // radius above terrainHeight() (on the incline r / cos(angle) above the point below).
  for (double angle : {0.0873, -0.0873}) {
    WorldConfig config;
    config.terrain.type = TerrainType::Ramp;
    config.terrain.height = 0.05;
    config.terrain.ramp_angle = angle;
    config.contact.friction = 2.0;
    World world(config);
    const double r = 0.02;
    struct Drop {
      double x;
      double lift;
      int id;
    };
    std::vector<Drop> drops = {{0.0, r, 0}, {1.375, r / std::cos(angle), 0}, {3.5, r, 0}};
    for (Drop& d : drops) {
      d.id = world.addSphere(1.0, r, Eigen::Vector3d(d.x, 0.3, world.terrainHeight(d.x, 0.3) +
                                                                     r / std::cos(angle) + 0.01));
    }
    for (int k = 0; k < 800; ++k) world.step();
    for (const Drop& d : drops) {
      const auto s = world.bodyState(d.id);
      EXPECT_NEAR(s.position.z() - world.terrainHeight(s.position.x(), s.position.y()), d.lift,
                  1e-3)
          << "angle " << angle << ", dropped at x = " << d.x << ", rests at x = "
          << s.position.x();
      EXPECT_LT(s.linear_velocity.z(), 0.05) << angle << " " << d.x;
    }
  }
  // The closed-form piecewise height: flat, incline, flat; the floor beyond the raised flat
  // part and outside the width (|y| > 1).
  for (double angle : {0.0873, -0.0873}) {
    WorldConfig config;
    config.terrain.type = TerrainType::Ramp;
    config.terrain.height = 0.05;
    config.terrain.ramp_angle = angle;
    World w(config);
    const double top = 0.05 + 2.0 * std::tan(angle), floor = std::min(0.05, top);
    EXPECT_DOUBLE_EQ(w.terrainHeight(0.0, 0.0), 0.05);
    EXPECT_DOUBLE_EQ(w.terrainHeight(0.3, -0.9), 0.05);
    EXPECT_NEAR(w.terrainHeight(0.375, 0.0), 0.05, 1e-15);
    EXPECT_NEAR(w.terrainHeight(0.875, 0.5), 0.05 + 0.5 * std::tan(angle), 1e-15);
    EXPECT_NEAR(w.terrainHeight(1.375, 0.0), 0.05 + std::tan(angle), 1e-15);
    EXPECT_NEAR(w.terrainHeight(2.375, 0.0), top, 1e-15);
    EXPECT_DOUBLE_EQ(w.terrainHeight(3.0, 0.0), top);
    EXPECT_DOUBLE_EQ(w.terrainHeight(1.375, 1.1), floor);
    EXPECT_DOUBLE_EQ(w.terrainHeight(3.0, -1.1), floor);
    if (angle > 0) {
      EXPECT_DOUBLE_EQ(w.terrainHeight(5.3, 0.0), top);      // the top landing, to 5.375
      EXPECT_DOUBLE_EQ(w.terrainHeight(5.5, 0.0), 0.05);     // beyond it, the floor
      EXPECT_DOUBLE_EQ(w.terrainHeight(-3.0, 0.0), 0.05);
    } else {
      EXPECT_DOUBLE_EQ(w.terrainHeight(-2.5, 0.0), 0.05);    // the start platform, from -2.625
      EXPECT_DOUBLE_EQ(w.terrainHeight(-2.7, 0.0), floor);   // before it, the floor
      EXPECT_DOUBLE_EQ(w.terrainHeight(9.0, 0.0), top);
    }
  }
  // No box edge stands above the surface and no gap opens in it: a sphere rolled slowly over
  // the crest (the raised flat part's edge), down the whole incline and over its foot onto the
  // lower flat ground stays between r and r / cos(angle) above terrainHeight().
  for (double angle : {0.0873, -0.0873}) {
    WorldConfig config;
    config.terrain.type = TerrainType::Ramp;
    config.terrain.ramp_angle = angle;
    World w(config);
    const double r = 0.02, x0 = angle > 0 ? 2.45 : 0.3, dir = angle > 0 ? -1.0 : 1.0;
    const int id = w.addSphere(1.0, r, Eigen::Vector3d(x0, 0.0, w.terrainHeight(x0, 0.0) + r));
    w.setBodyVelocity(id, Eigen::Vector3d(0.1 * dir, 0, 0), Eigen::Vector3d(0, 0.1 / r * dir, 0));
    double lowest = 1.0, highest = -1.0;
    for (int k = 0; k < 3500; ++k) {
      w.step();
      const auto s = w.bodyState(id);
      const double lift = s.position.z() - w.terrainHeight(s.position.x(), s.position.y());
      lowest = std::min(lowest, lift);
      highest = std::max(highest, lift);
    }
    const double end = w.bodyState(id).position.x();
    EXPECT_TRUE(angle > 0 ? end < 0.2 : end > 2.6) << angle << ": rolled to x = " << end;
    EXPECT_GT(lowest, r - 1e-3) << angle;
    EXPECT_LT(highest, r / std::cos(angle) + 1e-3) << angle;
  }
}

TEST(World, RoughTerrainIsSeeded) {
  WorldConfig a, b, c;
  for (WorldConfig* w : {&a, &b, &c}) w->terrain.type = TerrainType::Rough;
  c.terrain.rough_seed = 2;
  World wa(a), wb(b), wc(c);
  int differ = 0;
  for (double x = -1.9; x < 1.9; x += 0.2) {
    EXPECT_EQ(wa.terrainHeight(x, 0.3), wb.terrainHeight(x, 0.3));
    differ += wa.terrainHeight(x, 0.3) != wc.terrainHeight(x, 0.3);
  }
  EXPECT_GT(differ, 10);
}

TEST(World, RoughOffsetMovesTheCells) {
  // The same seed with the grid moved by (0.1, -0.05): every cell top moves with it, and a
  // sphere dropped inside a moved cell rests on the height terrainHeight() reports there.
  WorldConfig a, b;
  for (WorldConfig* w : {&a, &b}) {
    w->terrain.type = TerrainType::Rough;
    w->terrain.rough_amplitude = 0.05;
  }
  b.terrain.rough_offset = Eigen::Vector2d(0.1, -0.05);
  World wa(a), wb(b);
  int differ = 0;
  for (double x = -1.7; x < 1.7; x += 0.2) {
    for (double y = -0.5; y < 0.5; y += 0.2) {
      EXPECT_EQ(wb.terrainHeight(x + 0.1, y - 0.05), wa.terrainHeight(x, y)) << x << " " << y;
      differ += wb.terrainHeight(x, y) != wa.terrainHeight(x, y);
    }
  }
  EXPECT_GT(differ, 30);
  const double x = 0.4, y = 0.05;  // the centre of a moved cell (x edges at 0.3, 0.5; y at -0.05, 0.15)
  const int id = wb.addSphere(1.0, 0.02, Eigen::Vector3d(x, y, wb.terrainHeight(x, y) + 0.03));
  for (int k = 0; k < 800; ++k) wb.step();
  const auto state = wb.bodyState(id);
  EXPECT_NEAR(state.position.z() - wb.terrainHeight(state.position.x(), state.position.y()), 0.02,
              1e-3);
}

TEST(World, InvalidConfigNamesTheField) {
  WorldConfig config;
  config.time_step = -1e-3;
  EXPECT_CONTAINS(walk::test::errorOf([&] { World world(config); }), "world.time_step");
  config = WorldConfig{};
  config.terrain.type = TerrainType::Stairs;
  config.terrain.stair_count = 0;
  EXPECT_THROW(World{config}, walk::Error);
  config = WorldConfig{};
  config.terrain.type = TerrainType::Ramp;
  config.terrain.ramp_angle = 0.6;
  EXPECT_CONTAINS(walk::test::errorOf([&] { World world(config); }), "terrain.ramp_angle");
  // A TerrainConfig built in code is checked as a scenario's is: a NaN grid offset is named.
  config = WorldConfig{};
  config.terrain.type = TerrainType::Rough;
  config.terrain.rough_offset = Eigen::Vector2d(0.0, std::nan(""));
  EXPECT_CONTAINS(walk::test::errorOf([&] { World world(config); }), "terrain.rough_offset[1]");
}

// Final state of a dropped box, sliding with an initial velocity (exercises friction).
Eigen::Vector3d slide(StepMethod method, int iterations) {
  WorldConfig config;
  config.method = method;
  config.iterations = iterations;
  World world(config);
  const int id = world.addBox(1.0, Eigen::Vector3d(0.1, 0.1, 0.1), at(0, 0, 0.06));
  world.setBodyVelocity(id, Eigen::Vector3d(1.0, 0.3, 0.0), Eigen::Vector3d(0, 0, 2.0));
  for (int k = 0; k < 600; ++k) world.step();
  return world.bodyState(id).position;
}

TEST(World, WorldsInParallelThreadsMatchSequentialRuns) {
  for (auto [method, iterations] : {std::pair{StepMethod::Dantzig, 8},
                                    std::pair{StepMethod::QuickStep, 8},
                                    std::pair{StepMethod::QuickStep, 20}}) {
    const Eigen::Vector3d reference = slide(method, iterations);
    EXPECT_GT(reference.x(), 0.01);  // it did slide
    std::vector<Eigen::Vector3d> results(4);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < results.size(); ++i) {
      threads.emplace_back([&, i, method = method, iterations = iterations] {
        results[i] = slide(method, iterations);
      });
    }
    for (auto& t : threads) t.join();
    for (const auto& r : results) EXPECT_EQ(r, reference);  // bit-identical
  }
}

}  // namespace
