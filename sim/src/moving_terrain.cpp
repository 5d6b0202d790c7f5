// Moving ground of a World: the platforms and the tilting plate as ODE kinematic bodies
// (terrain.hpp gives the motion laws).
//
// A kinematic body has infinite mass: constraints and forces do not move it, ODE integrates its
// pose with the velocity it is given, and a contact joint with it uses that velocity in the
// constraint's right-hand side (the relative normal velocity of the two surfaces). The World
// therefore places each body at its pose of time t_k after every step (and at construction) and
// gives it the mean velocity of the coming step,
//     v_k = (p(t_{k+1}) - p(t_k)) / h,   omega_k = a (theta(t_{k+1}) - theta(t_k)) / h,
// so the contacts of step k see the ground's motion over that step and the integrated pose is
// p(t_{k+1}) (set again exactly after the step, so no round-off accumulates).

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "world_impl.hpp"

namespace walk::sim {

namespace {

// Unit tilt axis (cos psi, sin psi, 0).
Eigen::Vector3d tiltAxisVector(const TerrainConfig& t) {
  return Eigen::Vector3d(std::cos(t.tilt_axis), std::sin(t.tilt_axis), 0.0);
}

double tiltAt(const TerrainConfig& t, double time) {
  return tiltAngleAt(t.tilt_angle, t.tilt_start, t.tilt_duration, time);
}

// Centre of the tilting plate at tilt angle theta: the plate's top face passes through the
// axis point o = (0, 0, height), so its centre is o + R(theta) (0, 0, -thickness / 2).
Eigen::Vector3d plateCentre(const TerrainConfig& t, const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(0, 0, t.height) + R * Eigen::Vector3d(0, 0, -0.5 * kTiltThickness);
}

}  // namespace

void World::Impl::buildMovingTerrain() {
  const TerrainConfig& t = config.terrain;
  auto kinematicBox = [&](const Eigen::Vector3d& size) {
    dBodyID b = dBodyCreate(world);
    dBodySetKinematic(b);
    dBodySetGravityMode(b, 0);
    dGeomID g = dCreateBox(terrain_space, size.x(), size.y(), size.z());
    dGeomSetBody(g, b);
    dGeomSetCategoryBits(g, kTerrainCategory);
    dGeomSetCollideBits(g, kRobotCategory | kFreeCategory);
    terrain_geoms.push_back(g);
    terrain_bodies.push_back(b);  // user data stays null: no contact sensor on the ground
  };
  if (t.type == TerrainType::Platforms) {
    for (const PlatformConfig& p : t.platforms) kinematicBox(p.size);
  } else if (t.type == TerrainType::Tilting) {
    kinematicBox(Eigen::Vector3d(t.tilt_extent, t.tilt_extent, kTiltThickness));
  }
  if (!terrain_bodies.empty()) moveTerrain(0);
}

void World::Impl::moveTerrain(std::int64_t k) {
  const TerrainConfig& t = config.terrain;
  const double h = config.time_step;
  const double t0 = static_cast<double>(k) * h, t1 = static_cast<double>(k + 1) * h;
  if (t.type == TerrainType::Platforms) {
    for (std::size_t i = 0; i < terrain_bodies.size(); ++i) {
      const PlatformConfig& p = t.platforms[i];
      const double z0 = platformOffset(p, t0), z1 = platformOffset(p, t1);
      dBodyID b = terrain_bodies[i];
      dBodySetPosition(b, p.position.x(), p.position.y(), t.height + z0 - 0.5 * p.size.z());
      dBodySetLinearVel(b, 0.0, 0.0, (z1 - z0) / h);
      dBodySetAngularVel(b, 0.0, 0.0, 0.0);
    }
  } else if (t.type == TerrainType::Tilting) {
    const Eigen::Vector3d a = tiltAxisVector(t);
    const double th0 = tiltAt(t, t0), th1 = tiltAt(t, t1);
    const Eigen::Matrix3d R0 = Eigen::AngleAxisd(th0, a).toRotationMatrix();
    const Eigen::Matrix3d R1 = Eigen::AngleAxisd(th1, a).toRotationMatrix();
    const Eigen::Vector3d c0 = plateCentre(t, R0), c1 = plateCentre(t, R1);
    dBodyID b = terrain_bodies[0];
    dBodySetPosition(b, c0.x(), c0.y(), c0.z());
    dQuaternion q;
    quatToOde(Eigen::Quaterniond(R0), q);
    dBodySetQuaternion(b, q);
    const Eigen::Vector3d v = (c1 - c0) / h, w = a * ((th1 - th0) / h);
    dBodySetLinearVel(b, v.x(), v.y(), v.z());
    dBodySetAngularVel(b, w.x(), w.y(), w.z());
  }
}

double World::Impl::movingTerrainHeight(double x, double y, double time) const {
  const TerrainConfig& t = config.terrain;
  if (t.type == TerrainType::Platforms) {
    // The highest platform top over (x, y), else the floor.
    double z = floor_height;
    bool over = false;
    for (const PlatformConfig& p : t.platforms) {
      if (std::abs(x - p.position.x()) <= 0.5 * p.size.x() &&
          std::abs(y - p.position.y()) <= 0.5 * p.size.y()) {
        const double top = t.height + platformOffset(p, time);
        z = over ? std::max(z, top) : top;
        over = true;
      }
    }
    return z;
  }
  // Tilting: the plane n . (p - o) = 0 with n = R(theta) e_z, o = (0, 0, height), solved for z
  // (n_z = cos theta > 0 for |theta| < pi/2); the same formula beyond the plate's edge.
  const Eigen::Vector3d n =
      Eigen::AngleAxisd(tiltAt(t, time), tiltAxisVector(t)).toRotationMatrix().col(2);
  return t.height - (n.x() * x + n.y() * y) / n.z();
}

}  // namespace walk::sim
