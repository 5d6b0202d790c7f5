// Downstream use of an installed walk: load the installed biped, check its mass is plausible.
#include <walk/core/data_path.hpp>
#include <walk/core/error.hpp>
#include <walk/core/robot/kinematics.hpp>
#include <walk/core/robot/robot_model.hpp>

#include <iostream>

int main() {
  try {
    const auto model = walk::RobotModel::fromUrdfFile(walk::dataPath("models/robots/biped.urdf"));
    walk::RobotData data(model);
    walk::forwardKinematics(model, data, Eigen::Isometry3d::Identity(),
                            Eigen::VectorXd::Zero(model.nq()));
    const Eigen::Vector3d com = walk::centerOfMass(model, data);
    std::cout << "downstream: " << model.name() << " mass " << model.totalMass() << " kg, "
              << model.nq() << " joints, CoM z " << com.z() << " m\n";
    return (model.totalMass() > 1.0 && model.nq() == 12) ? 0 : 1;
  } catch (const walk::Error& e) {
    std::cerr << "downstream: " << e.what() << "\n";
    return 1;
  }
}
