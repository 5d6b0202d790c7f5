#include "walk/runner/controller_model.hpp"

#include "walk/core/error.hpp"

namespace walk::runner {

std::unique_ptr<RobotModel> loadControllerModel(const sim::ControllerContext& context,
                                                const std::string& controller) {
  const std::string who = "controller " + controller + ": ";
  if (context.robot.base != BaseType::Floating) throw Error(who + "needs a floating-base robot");
  if (context.robot.feet.empty()) {
    throw Error(who + "the robot has no foot force sensors (robot.feet)");
  }
  auto model = std::make_unique<RobotModel>(RobotModel::fromUrdfFile(context.urdf));
  const auto& feet = context.robot.feet;
  if (model->legs().size() != feet.size()) {
    throw Error(who + "robot.feet names " + std::to_string(feet.size()) +
                " feet but the model has " + std::to_string(model->legs().size()) + " legs");
  }
  for (std::size_t i = 0; i < feet.size(); ++i) {
    if (model->legs()[i].foot_frame != feet[i]) {
      throw Error(who + "robot.feet[" + std::to_string(i) + "] is '" + feet[i] + "' but leg " +
                  std::to_string(i) + " ends at '" + model->legs()[i].foot_frame +
                  "' (list the feet in the legs' order)");
    }
  }
  if (model->nq() != static_cast<int>(context.robot.joint_names.size())) {
    throw Error(who + "the model has " + std::to_string(model->nq()) + " joints, the robot " +
                std::to_string(context.robot.joint_names.size()));
  }
  return model;
}

}  // namespace walk::runner
