#pragma once
/// \file
/// The robot model a runner controller builds at reset(): the URDF of the context (with its
/// `<robot>.legs.yaml`), checked against what the controller is told of the robot: a floating
/// base, foot force/torque sensors, and the sensors' feet (robot.feet) being the model's legs in
/// order (biped right, left; quadruped FR, FL, HR, HL), which the IK and the state observer
/// index alike. Throws walk::Error naming the controller and the mismatch.

#include <memory>
#include <string>

#include "walk/core/robot/robot_model.hpp"
#include "walk/sim/controller.hpp"

namespace walk::runner {

std::unique_ptr<RobotModel> loadControllerModel(const sim::ControllerContext& context,
                                                const std::string& controller);

}  // namespace walk::runner
