#pragma once
/// \file
/// The two robots shipped with walk (models/robots/*.urdf): file paths, key dimensions and the
/// nominal standing configurations.
///
/// Sign conventions (both robots). Base frame x forward, y left, z up; at the zero
/// configuration every leg hangs straight down. Joint angles follow the right-hand rule about
/// the joint axis as written in the URDF (roll about +x, pitch about +y, yaw about +z), the same
/// on the left and the right side:
///   - a positive pitch angle (hip pitch, knee, ankle pitch; quadruped hip and knee) moves the
///     link's distal end backward (-x): a positive hip pitch swings the leg back;
///   - a positive roll angle (hip roll, ankle roll; quadruped ab/ad) moves the distal end to +y
///     (left): for a right leg that is adduction, for a left leg abduction.
///   - Biped: the knee bends forward with knee > 0 (limits [0, 2.4] rad); a knees-bent stance
///     with soles parallel to the pelvis has hip pitch = ankle pitch = -knee / 2.
///   - Quadruped: the knees point backward as on the MIT Mini Cheetah, so in a stance hip > 0
///     (thigh tilted back) and knee < 0 (limits [-2.6, 0] rad).
///
/// Joint order (the document order of the URDF's <joint> elements, fixed joints excluded):
///   biped      r_hip_yaw, r_hip_roll, r_hip_pitch, r_knee, r_ankle_pitch, r_ankle_roll,
///              then the same six l_* joints (right leg = 0, left leg = 1);
///   quadruped  FR_abad, FR_hip, FR_knee, FL_*, HR_*, HL_* (legs FR, FL, HR, HL = 0..3).
/// Base links `pelvis` (biped) and `body` (quadruped); foot frames `r_sole`, `l_sole` (centre
/// of the sole's bottom face, z up, x forward) and FR_foot, FL_foot, HR_foot, HL_foot (centre
/// of the foot sphere); an `imu` link coincides with the base frame of each robot.

#include <Eigen/Core>
#include <optional>
#include <string>

namespace walk::robots {

// ---- biped (models/robots/biped.urdf) -------------------------------------------------------

/// Hip joint centres (where the hip yaw, roll and pitch axes meet) in the pelvis frame:
/// (0, +-kBipedHipY, kBipedHipZ) [m].
inline constexpr double kBipedHipY = 0.1;
inline constexpr double kBipedHipZ = -0.12;
/// Thigh length: hip centre to knee axis [m].
inline constexpr double kBipedThighLength = 0.4;
/// Shank length: knee axis to the ankle centre (where ankle pitch and roll axes meet) [m].
inline constexpr double kBipedShankLength = 0.4;
/// Height of the ankle centre above the sole frame (bottom face of the sole) [m].
inline constexpr double kBipedAnkleHeight = 0.08;
/// Sole rectangle, centred on the sole frame: length along x and width along y [m].
inline constexpr double kBipedSoleLength = 0.19;
inline constexpr double kBipedSoleWidth = 0.095;
/// Knee angle of the nominal stance [rad].
inline constexpr double kBipedNominalKnee = 0.85;

/// Absolute path of biped.urdf (walk::dataPath("models/robots/biped.urdf")).
std::string bipedUrdfPath();

/// Nominal knees-bent stance (12 x 1, joint order above): per leg hip yaw 0, hip roll 0,
/// hip pitch -kBipedNominalKnee/2, knee kBipedNominalKnee, ankle pitch -kBipedNominalKnee/2,
/// ankle roll 0 [rad]. With the pelvis upright at height bipedNominalBaseHeight() both soles are
/// flat on z = 0, each directly below its hip, and the CoM is about 0.80 m above the soles.
Eigen::VectorXd bipedNominalStance();

/// Height of the pelvis origin above the soles in bipedNominalStance() with the pelvis upright:
/// -kBipedHipZ + (thigh + shank) cos(knee / 2) + kBipedAnkleHeight [m].
double bipedNominalBaseHeight();

// ---- quadruped (models/robots/quadruped.urdf) -----------------------------------------------

/// Ab/ad joints at (+-kQuadrupedAbadX, +-kQuadrupedAbadY, 0) in the body frame [m].
inline constexpr double kQuadrupedAbadX = 0.19;
inline constexpr double kQuadrupedAbadY = 0.049;
/// Lateral offset, outward, from the ab/ad axis to the hip joint (the thigh plane) [m].
inline constexpr double kQuadrupedAbadLinkLength = 0.062;
/// Hip axis to knee axis [m].
inline constexpr double kQuadrupedThighLength = 0.209;
/// Knee axis to the foot-sphere centre [m].
inline constexpr double kQuadrupedShankLength = 0.195;
/// Radius of the spherical feet [m].
inline constexpr double kQuadrupedFootRadius = 0.02;

/// Absolute path of quadruped.urdf (walk::dataPath("models/robots/quadruped.urdf")).
std::string quadrupedUrdfPath();

/// Nominal stance (12 x 1, joint order above): every leg ab/ad 0, and hip > 0, knee < 0 such
/// that the foot-sphere centre is directly below the hip joint, kQuadrupedFootRadius above the
/// ground, when the body is upright at quadrupedNominalBaseHeight() (law of cosines on the
/// thigh-shank triangle) [rad].
Eigen::VectorXd quadrupedNominalStance();

/// Height of the body origin above the ground in quadrupedNominalStance(): 0.30 m; the foot
/// spheres then touch z = 0 at (+-0.19, +-(0.049 + 0.062)) [m].
double quadrupedNominalBaseHeight();

// ---- both -----------------------------------------------------------------------------------

/// A nominal standing configuration: joint positions and the base height that puts the feet on
/// z = 0 with the base upright.
struct NominalPosture {
  Eigen::VectorXd q;
  double base_height = 0.0;  ///< [m]
};

/// The nominal posture of the shipped robot whose URDF is the file `urdf` (the same file as
/// bipedUrdfPath() or quadrupedUrdfPath(), by std::filesystem::equivalent); std::nullopt for
/// any other or a missing file.
std::optional<NominalPosture> shippedNominalPosture(const std::string& urdf);

}  // namespace walk::robots
