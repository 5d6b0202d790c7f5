#pragma once
// Test support for walk::sim: small URDFs written in the tests.

#include <sstream>
#include <string>

namespace walk::sim::test {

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
