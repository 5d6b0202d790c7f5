#pragma once
/// \file
/// The closed-loop controllers of walk::runner, registered by name for scenario files
/// (controller.type), beside walk::sim's built-ins `passive` and `hold`:
///   balance   position-controlled balance: state observer + zmp_admittance | dcm_feedback
///             + whole-body IK (position_balance_controller.hpp)
///   walking   position-controlled biped walking a footstep plan: pattern generator + the same
///             loop with swing feet and touch-down handling (walking_controller.hpp)
///   torque_balance  torque-controlled balance: state observer + passivity (CoM and trunk
///             spring-dampers, contact-force QP) + J^T f and gravity torques
///             (torque_balance_controller.hpp)
///   quadruped_mpc  torque-controlled quadruped locomotion (MIT Cheetah 3): two-stage
///             estimation, gait scheduler, convex MPC, swing and stance leg control, foot
///             placement, ground plane fit (quadruped_mpc_controller.hpp)
///   quadruped_balance  torque-controlled quadruped standing: PD on the CoM and orientation to
///             a desired body wrench, the Cheetah 3 balance QP over the four feet, stance leg
///             torques h - J^T f (quadruped_balance_controller.hpp)

#include "walk/sim/controller.hpp"

namespace walk::runner {

/// Adds the runner's controllers to `registry`.
void addControllers(sim::ControllerRegistry& registry);

/// sim's built-ins and the runner's controllers: what walk-sim knows.
sim::ControllerRegistry controllerRegistry();

}  // namespace walk::runner
