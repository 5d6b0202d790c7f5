#pragma once
// Test support for the scoring tests: a small floating robot ("lander") with a foot merged
// into its base and a swinging arm.

#include <string>

namespace walk::sim::test {

/// Lander: a base box (5 kg, 0.3 x 0.3 x 0.1 m, CoM at the base origin, inertia
/// diag(0.05, 0.05, 0.05)) with a sole plate `sole` (0.5 kg) fixed under it, both bottoms
/// 0.05 m below the base origin, and an arm (0.5 kg, a sphere of radius 0.03 whose centre is
/// 0.02 m from the joint) on the hinge `swing` about x at (0, 0.25, 0): at q = 0 the arm hangs
/// down and its sphere's bottom is level with the sole's; at q = pi it points up. Total 6 kg.
inline std::string landerUrdf() {
  return "<robot name='lander'>"
         "<link name='base'><inertial><origin xyz='0 0 0'/><mass value='5'/>"
         "<inertia ixx='0.05' iyy='0.05' izz='0.05' ixy='0' ixz='0' iyz='0'/></inertial>"
         "<collision><origin xyz='0 0 0'/><geometry><box size='0.3 0.3 0.1'/></geometry>"
         "</collision></link>"
         "<joint name='sole_joint' type='fixed'><parent link='base'/><child link='sole'/>"
         "<origin xyz='0 0 -0.05'/></joint>"
         "<link name='sole'><inertial><origin xyz='0 0 0.005'/><mass value='0.5'/>"
         "<inertia ixx='0.001' iyy='0.001' izz='0.002' ixy='0' ixz='0' iyz='0'/></inertial>"
         "<collision><origin xyz='0 0 0.005'/><geometry><box size='0.2 0.2 0.01'/></geometry>"
         "</collision></link>"
         "<joint name='swing' type='revolute'><parent link='base'/><child link='arm'/>"
         "<origin xyz='0 0.25 0'/><axis xyz='1 0 0'/>"
         "<limit lower='-4' upper='4' effort='0' velocity='10'/></joint>"
         "<link name='arm'><inertial><origin xyz='0 0 -0.02'/><mass value='0.5'/>"
         "<inertia ixx='0.0002' iyy='0.0002' izz='0.0002' ixy='0' ixz='0' iyz='0'/></inertial>"
         "<collision><origin xyz='0 0 -0.02'/><geometry><sphere radius='0.03'/></geometry>"
         "</collision></link>"
         "</robot>";
}

}  // namespace walk::sim::test
