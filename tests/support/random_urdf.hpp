#pragma once
// Test support: random URDF robots (trees of revolute, continuous, prismatic and fixed joints
// with random origins, axes and inertias) and random configurations.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <sstream>
#include <string>

namespace walk::test {

inline std::string randomUrdf(std::mt19937& rng, int links, bool chain_only) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> mass(0.2, 3.0);
  std::ostringstream s;
  s.precision(17);
  const auto inertial = [&](std::ostream& out) {
    // Principal moments from a random box so the triangle inequality holds.
    const double m = mass(rng);
    const double a = 0.05 + 0.2 * std::abs(u(rng)), b = 0.05 + 0.2 * std::abs(u(rng)),
                 c = 0.05 + 0.2 * std::abs(u(rng));
    const double ixx = m * (b * b + c * c) / 12, iyy = m * (a * a + c * c) / 12,
                 izz = m * (a * a + b * b) / 12;
    out << "<inertial><origin xyz=\"" << 0.1 * u(rng) << " " << 0.1 * u(rng) << " " << 0.1 * u(rng)
        << "\" rpy=\"" << u(rng) << " " << u(rng) << " " << u(rng) << "\"/><mass value=\"" << m
        << "\"/><inertia ixx=\"" << ixx << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << iyy
        << "\" iyz=\"0\" izz=\"" << izz << "\"/></inertial>";
  };
  s << "<robot name=\"random\">\n<link name=\"link0\">";
  inertial(s);
  s << "</link>\n";
  const char* types[] = {"revolute", "continuous", "prismatic", "fixed"};
  for (int i = 1; i < links; ++i) {
    const int parent = chain_only ? i - 1 : static_cast<int>(std::uniform_int_distribution<>(0, i - 1)(rng));
    const char* type = types[std::uniform_int_distribution<>(0, 3)(rng)];
    s << "<link name=\"link" << i << "\">";
    inertial(s);
    s << "</link>\n<joint name=\"joint" << i << "\" type=\"" << type << "\"><parent link=\"link"
      << parent << "\"/><child link=\"link" << i << "\"/><origin xyz=\"" << 0.3 * u(rng) << " "
      << 0.3 * u(rng) << " " << 0.3 * u(rng) << "\" rpy=\"" << u(rng) << " " << u(rng) << " "
      << u(rng) << "\"/>";
    Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    axis.normalize();
    s << "<axis xyz=\"" << axis.x() << " " << axis.y() << " " << axis.z() << "\"/>";
    s << "<limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"5\"/></joint>\n";
  }
  s << "</robot>\n";
  return s.str();
}

inline Eigen::Isometry3d randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

inline Eigen::VectorXd randomConfiguration(std::mt19937& rng, int n, double range = 1.5) {
  std::uniform_real_distribution<double> u(-range, range);
  Eigen::VectorXd q(n);
  for (int j = 0; j < n; ++j) q(j) = u(rng);
  return q;
}

}  // namespace walk::test
