// walk-info [ROBOT.urdf]: load a robot (the shipped biped by default) and print its mass, CoM
// height above the feet at the zero configuration, legs and joint count.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "walk/core/data_path.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"

int main(int argc, char** argv) {
  try {
    if (argc > 2 || (argc == 2 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help"))) {
      std::cout << "usage: walk-info [ROBOT.urdf]   (default: the shipped biped)\n";
      return argc > 2 ? 2 : 0;
    }
    const std::string path = argc == 2 ? argv[1] : walk::dataPath("models/robots/biped.urdf");
    const auto model = walk::RobotModel::fromUrdfFile(path);
    walk::RobotData data(model);
    walk::forwardKinematics(model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.nq()));
    const Eigen::Vector3d com = walk::centerOfMass(model, data);
    double lowest_foot = 0.0;
    for (const auto& leg : model.legs()) {
      lowest_foot = std::min(lowest_foot, walk::framePose(model, data, leg.foot).translation().z());
    }
    std::printf("robot      %s (%s)\n", model.name().c_str(), path.c_str());
    std::printf("mass       %.3f kg\n", model.totalMass());
    std::printf("CoM height %.3f m above the lowest foot frame (zero configuration)\n", com.z() - lowest_foot);
    std::printf("joints     %d actuated, %zu bodies, %zu frames\n", model.nq(), model.bodies().size(),
                model.frames().size());
    std::printf("legs       %zu\n", model.legs().size());
    for (std::size_t leg = 0; leg < model.legs().size(); ++leg) {
      std::printf("  leg %zu: foot %-10s joints", leg, model.legs()[leg].foot_frame.c_str());
      for (int j : model.legs()[leg].joints) std::printf(" %s", model.jointNames()[static_cast<std::size_t>(j)].c_str());
      std::printf("\n");
    }
    return 0;
  } catch (const walk::Error& e) {
    std::cerr << "walk-info: " << e.what() << "\n";
    return 1;
  }
}
