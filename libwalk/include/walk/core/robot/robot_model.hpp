#pragma once
/// \file
/// Rigid multibody model of a legged robot built from a URDF (urdfdom -> KDL -> flat tree).
///
/// Pinocchio-style split: RobotModel is immutable after loading, RobotData (robot_data.hpp)
/// holds every result and temporary, and the algorithms (kinematics.hpp, dynamics.hpp) fill a
/// RobotData without allocating.
///
/// Generalised coordinates and velocities (floating base):
///   configuration  (base pose in world, q)                q: (n x 1) actuated joints
///   velocity       v = [v_B; omega_B; qd]                 (6 + n) x 1
/// with v_B the velocity of the base-link origin and omega_B the base angular velocity, both in
/// world coordinates. With a fixed base, v = qd. Joint indices follow the document order of the
/// URDF's <joint> elements (fixed joints take no index). A `floating` joint from an inertia-free
/// `world` link to the base is this floating base (it takes no index either); <mimic> joints are
/// rejected.
///
/// Legs: the feet named in a LegsConfig (legs_config.hpp; fromUrdfFile() reads the
/// `<name>.legs.yaml` next to `<name>.urdf` when there is one), or else detected: the leaf links
/// reached through an actuated joint that are lowest in the nominal stance (within a quarter of
/// the base height above the lowest, so hands, head and fingers are not feet). Two legs are
/// ordered right (smaller y in the base frame at the nominal stance) then left; four legs
/// FR, FL, HR, HL (front = larger x); other counts keep the config's order, or the order of
/// their first joint.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "walk/core/robot/legs_config.hpp"

namespace walk {

/// Whether the base link moves freely (6 extra velocity coordinates) or is welded to the world.
enum class BaseType { Floating, Fixed };

/// Kind of an actuated joint (fixed joints are merged into their parent body).
enum class JointType { Revolute, Continuous, Prismatic };

/// Limits of one actuated joint from the URDF <limit> element (infinite where absent).
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();  ///< position lower bound [rad or m]
  double upper = std::numeric_limits<double>::infinity();   ///< position upper bound [rad or m]
  double velocity = std::numeric_limits<double>::infinity();  ///< |qd| bound [rad/s or m/s]
  double effort = std::numeric_limits<double>::infinity();    ///< |tau| bound [N m or N]
};

/// One moving body: the base, or the links carried by one actuated joint (fixed children merged).
struct Body {
  std::string name;              ///< name of the URDF link that owns the joint
  int parent = -1;               ///< index of the parent body, -1 for the base
  int joint = -1;                ///< index into q of the joint moving this body, -1 for the base
  JointType type = JointType::Revolute;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< parent body frame -> joint frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< joint axis in the joint frame (unit)
  double mass = 0.0;                                ///< mass of the body with merged links [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();    ///< centre of mass in the body frame [m]
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< rotational inertia about com, body axes
};

/// A named frame: every URDF link, attached to a body with a constant offset.
struct Frame {
  std::string name;
  int body = 0;                                              ///< body carrying the frame
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< body frame -> this frame
};

/// A leg: the actuated joints from the base to a foot frame.
struct Leg {
  std::string foot_frame;   ///< name of the foot link
  int foot = -1;            ///< frame index of the foot
  std::vector<int> joints;  ///< indices into q, from the base to the foot
  std::vector<int> bodies;  ///< the bodies joints[i] moves (bodies[i]), from the base to the foot
  double sole_length = 0.0;  ///< sole extent along the foot x axis [m] (0: point foot or unknown)
  double sole_width = 0.0;   ///< sole extent along the foot y axis [m]
};

/// Immutable multibody model loaded from URDF.
class RobotModel {
 public:
  /// Load a URDF file, with the legs config legsConfigPath(path) when that file exists; throws
  /// walk::Error naming the file and what is wrong with it.
  static RobotModel fromUrdfFile(const std::string& path, BaseType base = BaseType::Floating);
  /// Load a URDF file with the given legs config (no file next to the URDF is read).
  static RobotModel fromUrdfFile(const std::string& path, BaseType base, const LegsConfig& legs);
  /// Load URDF text (feet detected); `source` names it in error messages.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source = "<string>",
                                   BaseType base = BaseType::Floating);
  /// Load URDF text with the given legs config (feet empty: detected).
  static RobotModel fromUrdfString(const std::string& xml, const std::string& source,
                                   BaseType base, const LegsConfig& legs);

  const std::string& name() const { return name_; }
  BaseType baseType() const { return base_type_; }
  bool floatingBase() const { return base_type_ == BaseType::Floating; }
  /// Number of actuated joints n.
  int nq() const { return static_cast<int>(joint_names_.size()); }
  /// Number of velocity coordinates: 6 + n (floating base) or n (fixed base).
  int nv() const { return nq() + baseDofs(); }
  /// 6 for a floating base, 0 for a fixed base: the offset of joint j's column is baseDofs() + j.
  int baseDofs() const { return floatingBase() ? 6 : 0; }

  const std::vector<std::string>& jointNames() const { return joint_names_; }
  const std::vector<JointType>& jointTypes() const { return joint_types_; }
  const std::vector<JointLimits>& jointLimits() const { return joint_limits_; }
  /// Lower / upper position limits, effort and velocity limits as n-vectors.
  Eigen::VectorXd lowerPositionLimits() const;
  Eigen::VectorXd upperPositionLimits() const;
  Eigen::VectorXd effortLimits() const;
  Eigen::VectorXd velocityLimits() const;

  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Frame>& frames() const { return frames_; }
  const std::vector<Leg>& legs() const { return legs_; }
  /// Joints of the longest leg (0 without legs): the size of RobotData's leg workspaces.
  int maxLegJoints() const;
  /// Nominal stance q (n): the legs config's stance, other joints 0, clamped to the limits.
  const Eigen::VectorXd& nominalConfiguration() const { return nominal_q_; }
  /// Base origin height in the nominal stance [m], when the legs config gives it.
  std::optional<double> nominalBaseHeight() const { return nominal_base_height_; }
  /// Body index moved by joint j.
  int jointBody(int j) const { return joint_body_[static_cast<std::size_t>(j)]; }

  /// Index of a joint / frame (URDF link) by name; throws walk::Error when unknown.
  int jointIndex(const std::string& joint_name) const;
  int frameIndex(const std::string& link_name) const;
  bool hasFrame(const std::string& link_name) const;
  const std::string& baseLink() const { return frames_.front().name; }

  /// Sum of all link masses [kg].
  double totalMass() const { return total_mass_; }
  /// Where the model came from (file path or the `source` given).
  const std::string& source() const { return source_; }

 private:
  friend class RobotModelBuilder;
  RobotModel() = default;

  std::string name_;
  std::string source_;
  BaseType base_type_ = BaseType::Floating;
  std::vector<std::string> joint_names_;
  std::vector<JointType> joint_types_;
  std::vector<JointLimits> joint_limits_;
  std::vector<int> joint_body_;
  std::vector<Body> bodies_;  ///< topological order: parent index < child index, base first
  std::vector<Frame> frames_;  ///< frames_[0] is the base link
  std::vector<Leg> legs_;
  Eigen::VectorXd nominal_q_;
  std::optional<double> nominal_base_height_;
  double total_mass_ = 0.0;
};

}  // namespace walk
