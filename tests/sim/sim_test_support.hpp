#pragma once
// Test support for walk::sim: the shipped robots standing, and small URDFs written in the tests.

#include <optional>
#include <sstream>
#include <string>

#include "walk/models/robots.hpp"
#include "walk/sim/robot.hpp"
#include "walk/sim/scenario.hpp"

namespace walk::sim::test {

/// PostureResolver for scenarios of the shipped robots ("nominal", as walk-sim resolves it).
inline std::optional<Posture> shippedPosture(const std::string& name, const std::string& urdf) {
  if (name != "nominal") return std::nullopt;
  const auto p = walk::robots::shippedNominalPosture(urdf);
  if (!p) return std::nullopt;
  return Posture{p->q, p->base_height};
}

/// A shipped robot (biped or quadruped) in its nominal stance, base upright with the feet on
/// z = 0, its feet named for the force sensors.
inline RobotConfig standingRobot(bool biped) {
  RobotConfig r;
  r.urdf = biped ? walk::robots::bipedUrdfPath() : walk::robots::quadrupedUrdfPath();
  const auto p = walk::robots::shippedNominalPosture(r.urdf);
  r.q = p->q;
  r.base_pose.translation() = Eigen::Vector3d(0, 0, p->base_height);
  r.feet = biped ? std::vector<std::string>{"r_sole", "l_sole"}
                 : std::vector<std::string>{"FR_foot", "FL_foot", "HR_foot", "HL_foot"};
  return r;
}

/// Pendulum: a fixed `base` link and a `bob` link on a joint about y at the base origin, the
/// bob's CoM at (0, 0, -length) with rotational inertia diag(i_c) about it.
inline std::string pendulumUrdf(double mass, double length, double i_c,
                                const std::string& type = "continuous", double effort = 0.0,
                                double damping = 0.0) {
  std::ostringstream s;
  s.precision(17);
  s << "<robot name='pendulum'>"
    << "<link name='base'><inertial><mass value='1'/>"
    << "<inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial></link>"
    << "<joint name='swing' type='" << type << "'><parent link='base'/><child link='bob'/>"
    << "<origin xyz='0 0 0' rpy='0 0 0'/><axis xyz='0 1 0'/>"
    << "<limit lower='-3' upper='3' effort='" << effort << "' velocity='100'/>"
    << "<dynamics damping='" << damping << "' friction='0'/></joint>"
    << "<link name='bob'><inertial><origin xyz='0 0 " << -length << "'/><mass value='" << mass
    << "'/><inertia ixx='" << i_c << "' iyy='" << i_c << "' izz='" << i_c
    << "' ixy='0' ixz='0' iyz='0'/></inertial>"
    << "<collision><origin xyz='0 0 " << -length << "'/><geometry><sphere radius='0.02'/>"
    << "</geometry></collision></link>"
    << "</robot>";
  return s.str();
}

}  // namespace walk::sim::test
