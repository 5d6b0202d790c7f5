#include "walk/runner/quadruped_leg_control.hpp"

#include "walk/core/error.hpp"
#include "walk/core/robot/dynamics.hpp"
#include "walk/core/robot/rnea.hpp"

namespace walk::runner {

QuadrupedLegControl::QuadrupedLegControl(const RobotModel& model,
                                         const QuadrupedObserver& observer)
    : model_(&model),
      h_(Eigen::VectorXd::Zero(model.nv())),
      lambda_(Eigen::MatrixXd::Zero(3, 3)) {
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const int first = observer.legJoints(i)[0];
    int found = -1;
    for (std::size_t l = 0; l < model.legs().size(); ++l) {
      if (!model.legs()[l].joints.empty() && model.legs()[l].joints.front() == first) {
        found = static_cast<int>(l);
      }
    }
    if (found < 0) throw Error("quadruped leg control: a foot's leg is not a leg of the model");
    model_leg_[static_cast<std::size_t>(i)] = found;
    swing_force_[static_cast<std::size_t>(i)].setZero();
  }
}

void QuadrupedLegControl::computeBias(QuadrupedObserver& observer) {
  nonlinearEffects(*model_, observer.data(), observer.velocity(), h_);
}

void QuadrupedLegControl::stance(const QuadrupedObserver& observer, int leg,
                                 const Eigen::Vector3d& force, double damping,
                                 Eigen::Ref<Eigen::VectorXd> tau) const {
  const Eigen::Vector3d f = force + damping * observer.state().foot_velocities.col(leg);
  const Eigen::Vector3d t = -(observer.legJacobian(leg).transpose() * f);
  const auto& joints = observer.legJoints(leg);
  const int base = model_->baseDofs();
  for (int j = 0; j < 3; ++j) tau(joints[j]) = h_(base + joints[j]) + t(j);
}

void QuadrupedLegControl::swing(QuadrupedObserver& observer, int leg, const Eigen::Vector3d& p_d,
                                const Eigen::Vector3d& v_d, const Eigen::Vector3d& a_d,
                                const SwingGains& gains, Eigen::Ref<Eigen::VectorXd> tau) {
  const QuadrupedState& s = observer.state();
  Eigen::Vector3d force = gains.kp.cwiseProduct(p_d - s.feet.col(leg)) +
                          gains.kd.cwiseProduct(v_d - s.foot_velocities.col(leg));
  if (gains.feedforward &&
      legOperationalSpaceInertia(*model_, observer.data(), model_leg_[leg], 3, lambda_) ==
          OperationalSpaceStatus::Ok) {
    force.noalias() += lambda_ * a_d;
  }
  swing_force_[leg] = force;
  const Eigen::Vector3d t = observer.legJacobian(leg).transpose() * force;
  const auto& joints = observer.legJoints(leg);
  const int base = model_->baseDofs();
  for (int j = 0; j < 3; ++j) tau(joints[j]) = h_(base + joints[j]) + t(j);
}

}  // namespace walk::runner
