#include "walk/models/robots.hpp"

#include <cmath>
#include <filesystem>

#include "walk/core/data_path.hpp"

namespace walk::robots {

std::string bipedUrdfPath() { return dataPath("models/robots/biped.urdf"); }

std::string quadrupedUrdfPath() { return dataPath("models/robots/quadruped.urdf"); }

Eigen::VectorXd bipedNominalStance() {
  // Per leg: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll. The pitch angles sum
  // to zero, so the sole stays parallel to the pelvis; equal thigh and shank lengths put the
  // ankle directly below the hip.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  for (int leg = 0; leg < 2; ++leg) {
    q(6 * leg + 2) = -0.5 * kBipedNominalKnee;
    q(6 * leg + 3) = kBipedNominalKnee;
    q(6 * leg + 4) = -0.5 * kBipedNominalKnee;
  }
  return q;
}

double bipedNominalBaseHeight() {
  return -kBipedHipZ + (kBipedThighLength + kBipedShankLength) * std::cos(0.5 * kBipedNominalKnee) +
         kBipedAnkleHeight;
}

Eigen::VectorXd quadrupedNominalStance() {
  // Hip-to-foot distance h (vertical); thigh a, shank b. Law of cosines:
  //   h^2 = a^2 + b^2 + 2 a b cos(knee)        (knee < 0: knee points backward)
  //   b^2 = a^2 + h^2 - 2 a h cos(hip)         (hip > 0: thigh tilted back, foot below the hip)
  const double a = kQuadrupedThighLength;
  const double b = kQuadrupedShankLength;
  const double h = quadrupedNominalBaseHeight() - kQuadrupedFootRadius;
  const double knee = -std::acos((h * h - a * a - b * b) / (2.0 * a * b));
  const double hip = std::acos((a * a + h * h - b * b) / (2.0 * a * h));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  for (int leg = 0; leg < 4; ++leg) {
    q(3 * leg + 1) = hip;
    q(3 * leg + 2) = knee;
  }
  return q;
}

double quadrupedNominalBaseHeight() { return 0.30; }

std::optional<NominalPosture> shippedNominalPosture(const std::string& urdf) {
  std::error_code ec;
  if (std::filesystem::equivalent(urdf, bipedUrdfPath(), ec)) {
    return NominalPosture{bipedNominalStance(), bipedNominalBaseHeight()};
  }
  if (std::filesystem::equivalent(urdf, quadrupedUrdfPath(), ec)) {
    return NominalPosture{quadrupedNominalStance(), quadrupedNominalBaseHeight()};
  }
  return std::nullopt;
}

}  // namespace walk::robots
