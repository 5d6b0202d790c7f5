#include "walk/runner/quadruped_parts.hpp"

#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/runner/controller_model.hpp"

namespace walk::runner {

QuadrupedParts makeQuadrupedParts(const sim::ControllerContext& context,
                                  const sim::SensorData& sensors,
                                  const QuadrupedObserverConfig& observer,
                                  const std::string& controller) {
  QuadrupedParts parts;
  parts.model = loadControllerModel(context, controller);
  const int n = parts.model->nq();
  if (sensors.q.size() != n || context.robot.effort_limits.size() != n) {
    throw Error("controller " + controller + ": the robot has " + std::to_string(n) +
                " joints but the sensors or limits give another count");
  }
  if (context.robot.feet.size() != static_cast<std::size_t>(kQuadrupedLegs)) {
    throw Error("controller " + controller +
                ": needs 4 feet (robot.feet: FR, FL, HR, HL), got " +
                std::to_string(context.robot.feet.size()));
  }
  parts.observer = std::make_unique<QuadrupedObserver>(*parts.model, context.robot.feet, observer);
  if (parts.observer->reset(sensors) != EstimatorStatus::Ok) {
    throw Error("controller " + controller +
                ": the first sensor sample is unusable (non-finite)");
  }
  parts.legs = std::make_unique<QuadrupedLegControl>(*parts.model, *parts.observer);
  return parts;
}

Eigen::Matrix3d baseInertiaAboutCom(const RobotModel& model, const Eigen::VectorXd& q) {
  RobotData data(model);
  forwardKinematics(model, data, Eigen::Isometry3d::Identity(), q);
  const Eigen::Vector3d com = centerOfMass(model, data);
  const Body& base = model.bodies().front();
  const Eigen::Vector3d d = base.com - com;
  return base.inertia +
         base.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace walk::runner
