#include "walk/runner/contact_torques.hpp"

#include "walk/core/robot/dynamics.hpp"

namespace walk::runner {

ContactTorques::ContactTorques(const RobotModel& model)
    : model_(&model), gravity_(Eigen::VectorXd::Zero(model.nv())), jacobian_(6, model.nv()) {}

void ContactTorques::compute(RobotData& data, std::span<const int> frames,
                             std::span<const ContactWrench> wrenches,
                             Eigen::Ref<Eigen::VectorXd> tau) {
  const int n = model_->nq(), b = model_->baseDofs();
  gravityTorques(*model_, data, gravity_);
  tau = gravity_.tail(n);
  for (std::size_t i = 0; i < frames.size() && i < wrenches.size(); ++i) {
    frameJacobian(*model_, data, frames[i], jacobian_);
    Eigen::Matrix<double, 6, 1> w;
    w << wrenches[i].force, wrenches[i].torque;
    tau.noalias() -= jacobian_.middleCols(b, n).transpose() * w;
  }
}

}  // namespace walk::runner
