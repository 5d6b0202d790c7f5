#pragma once
/// \file
/// What every quadruped controller of walk::runner builds at reset(): the robot model of the
/// context (loadControllerModel), checked to have 4 feet (FR, FL, HR, HL) and as many joints
/// as the sensors report, the QuadrupedObserver started on the first sample, and the
/// QuadrupedLegControl on them; and the base link's inertia, the rotational inertia of the
/// body that the contact torques of pinned, torque-controlled legs turn.

#include <memory>
#include <string>

#include <Eigen/Core>

#include "walk/core/robot/robot_model.hpp"
#include "walk/runner/quadruped_leg_control.hpp"
#include "walk/runner/quadruped_observer.hpp"
#include "walk/sim/controller.hpp"

namespace walk::runner {

struct QuadrupedParts {
  std::unique_ptr<RobotModel> model;
  std::unique_ptr<QuadrupedObserver> observer;  ///< reset on the first sample
  std::unique_ptr<QuadrupedLegControl> legs;
};

/// Throws walk::Error naming `controller` for a robot that is not a 4-footed floating-base
/// robot with matching joint counts, a bad observer config or an unusable first sample.
QuadrupedParts makeQuadrupedParts(const sim::ControllerContext& context,
                                  const sim::SensorData& sensors,
                                  const QuadrupedObserverConfig& observer,
                                  const std::string& controller);

/// The base body's own rotational inertia about the whole-body CoM (parallel axes), base axes,
/// with the joints at q and the base at the identity [kg m^2].
Eigen::Matrix3d baseInertiaAboutCom(const RobotModel& model, const Eigen::VectorXd& q);

}  // namespace walk::runner
