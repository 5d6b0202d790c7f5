#pragma once
/// \file
/// The Stabilizer contract: one balance feedback law between a reference (pattern generator or
/// constant stance) and the joint layer (whole-body IK for position-controlled robots, the
/// contact-force distribution for torque-controlled ones).
///
/// Frames and units: world frame, z up, SI units. Horizontal quantities (ZMP, DCM) are world
/// x-y [m]; the CoM is 3-D [m], the laws act on its x-y part and pass its height through.
///
/// Lifecycle: construct (or configure()) from a config struct (throws walk::Error on a bad
/// config: that is initialisation), reset() before a run, then update() once per control period.
/// update() allocates nothing and never throws. A non-finite or missing input gives
/// StabilizerStatus::Failed with a fixed StabilizerFailure reason and a finite, safe output: the
/// last good targets are held (or the reference, or the estimate, when nothing good was
/// produced yet) and the internal state (integrators, admittance offset) is left untouched.

#include <array>
#include <memory>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "walk/core/contact/zmp.hpp"

namespace walk {

class SupportPolygon;

/// Largest number of feet a stabilizer input carries (4: the quadruped).
inline constexpr int kStabilizerMaxFeet = 4;

/// Result of one update().
enum class StabilizerStatus { Ok, Failed };

/// Why an update() failed (fixed set, no allocation).
enum class StabilizerFailure {
  None,                 ///< status Ok
  NonFiniteReference,   ///< a reference value is NaN or infinite
  NonFiniteEstimate,    ///< the estimated CoM position/velocity or base orientation is not finite
  NonFiniteWrench,      ///< a measured foot wrench of a foot in contact is not finite
  NoContact,            ///< no foot in contact, or the feet carry no normal force (no ZMP)
  MissingSupportPolygon,///< the support polygon is absent or empty
  BadFootCount,         ///< foot_count outside 0..kStabilizerMaxFeet
  ForceDistributionFailed,  ///< the contact-force QP found no solution (infeasible, invalid
                            ///< contact data, iteration limit without a finite point)
};

/// Static English description of a failure reason ("none", "non-finite reference", ...).
const char* describe(StabilizerFailure failure);

/// What a stabilizer's primary command is, i.e. what the layer below must realise.
enum class StabilizerCommand {
  ComPosition,  ///< the desired CoM (position-controlled robot: whole-body IK tracks it)
  Zmp,          ///< the desired ZMP (realised by foot wrenches / foot admittance)
  FootWrenches, ///< the desired ground-on-foot wrenches (torque-controlled robot: J^T f)
};

/// The reference the stabilizer tracks (from a pattern generator, or a constant stance with
/// zero velocity, the ZMP and the DCM at the CoM's ground point). Consistent references satisfy
/// the LIPM: dcm = com_xy + com_velocity_xy / omega, d(dcm)/dt = omega (dcm - zmp).
struct StabilizerReference {
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();  ///< x_ref (3) [m]
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  ///< xd_ref (3) [m/s]
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();           ///< p_ref (2) [m]
  Eigen::Vector2d dcm = Eigen::Vector2d::Zero();           ///< xi_ref (2) [m]
  /// Desired base orientation world_R_base (unit quaternion) and angular velocity (world axes)
  /// [rad/s], for the laws that control the trunk orientation (passivity); upright by default.
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();
};

/// The estimated floating-base state (from the estimator, never from simulator ground truth).
struct StabilizerEstimate {
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();  ///< x (3) [m]
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();  ///< xd (3) [m/s]
  /// Base orientation world_R_base (unit quaternion).
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();
  /// Base angular velocity omega_B, world axes [rad/s].
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();
};

/// One foot's force/torque measurement: the ground-on-robot wrench (world axes, moment about
/// wrench.point) and whether the foot is in contact (from F/T thresholds or the schedule), and
/// the estimated sole pose (world_T_sole: origin at the sole frame, z the sole normal), which
/// the force-distributing stabilizers use as the contact frame.
struct StabilizerFoot {
  ContactWrench wrench;
  bool in_contact = false;
  Eigen::Isometry3d sole = Eigen::Isometry3d::Identity();
};

/// Everything a stabilizer sees in one control period.
struct StabilizerInput {
  StabilizerReference reference;
  StabilizerEstimate estimate;
  /// Feet 0 .. foot_count-1 (biped: right = 0, left = 1; quadruped FR, FL, HR, HL).
  std::array<StabilizerFoot, kStabilizerMaxFeet> feet{};
  int foot_count = 0;
  /// Height of the ground plane the ZMP lies on [m].
  double ground_height = 0.0;
  /// Support polygon of the feet in contact (world x-y); not owned, must outlive update().
  /// Stabilizers that clamp the ZMP fail on a null or empty polygon.
  const SupportPolygon* support_polygon = nullptr;
};

/// What a stabilizer asks of the layer below. Every field is finite after every update(),
/// whatever the status.
struct StabilizerOutput {
  StabilizerStatus status = StabilizerStatus::Ok;
  StabilizerFailure failure = StabilizerFailure::None;
  /// Desired CoM x_d (3) [m] and CoM velocity xd_d (3) [m/s], for whole-body IK.
  Eigen::Vector3d com_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_velocity = Eigen::Vector3d::Zero();
  /// Desired ZMP p_d (2) [m], world x-y.
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  /// Measured ZMP (2) [m] the law used (the reference ZMP if the law does not measure it).
  Eigen::Vector2d measured_zmp = Eigen::Vector2d::Zero();
  /// Desired ground-on-foot wrenches (world axes, moment about each foot's wrench.point); only
  /// meaningful when has_foot_wrenches (passivity fills them; zero for a foot not in contact).
  std::array<ContactWrench, kStabilizerMaxFeet> foot_wrenches{};
  bool has_foot_wrenches = false;
  /// True if the desired ZMP was moved onto the support polygon's boundary (saturated).
  bool zmp_clamped = false;
  /// The law's ZMP before clamping to the support polygon (2) [m] (= zmp if never clamped).
  Eigen::Vector2d unclamped_zmp = Eigen::Vector2d::Zero();
  /// Desired centroidal moment pivot (2) [m]: where the ground force's line of action must pass
  /// for the desired CoM acceleration, CoM x-y - (desired CoM acceleration x-y) / w^2. Equals
  /// zmp unless the stabilizer also commands centroidal angular momentum (hip strategy).
  Eigen::Vector2d cmp = Eigen::Vector2d::Zero();
  /// Desired trunk (base) tilt, roll about world x and pitch about world y [rad], on top of
  /// the reference's upright posture; only meaningful when has_trunk_tilt.
  Eigen::Vector2d trunk_tilt = Eigen::Vector2d::Zero();
  bool has_trunk_tilt = false;
};

/// The contract every stabilizer implements.
class Stabilizer {
 public:
  virtual ~Stabilizer() = default;
  /// Registered name ("zmp_admittance", "dcm_feedback").
  virtual const char* name() const = 0;
  /// What the primary command is (see StabilizerCommand).
  virtual StabilizerCommand command() const = 0;
  /// Control period dt [s] the law is integrated at.
  virtual double controlPeriod() const = 0;
  /// A copy with the same config and internal state (allocates: not for the control loop; for
  /// what-if predictions and tests).
  virtual std::unique_ptr<Stabilizer> clone() const = 0;
  /// Clears the internal state; the next update() starts from its input.
  virtual void reset() = 0;
  /// One control period. Allocation-free, never throws; returns output.status.
  virtual StabilizerStatus update(const StabilizerInput& input, StabilizerOutput& output) = 0;
};

/// Checks the reference, estimate and the wrenches of the feet in contact for finiteness and
/// foot_count for range; StabilizerFailure::None if all is well. Allocation-free.
StabilizerFailure checkStabilizerInput(const StabilizerInput& input);

/// Measured ZMP (world x-y) of the feet in contact (combinedZmp of their wrenches on the plane
/// z = ground_height). False if no foot is in contact or their total normal force is not
/// positive. Allocation-free.
bool measuredZmp(const StabilizerInput& input, Eigen::Vector2d& zmp);

/// Fills `output` for a failed update: status Failed, `failure`, zero CoM velocity, and the CoM
/// and ZMP targets of `last` if given (the last good output), else of the reference if it is
/// finite, else of the estimate if it is finite, else zero. Every field ends finite.
void holdStabilizerOutput(const StabilizerOutput* last, const StabilizerInput& input,
                          StabilizerFailure failure, StabilizerOutput& output);

}  // namespace walk
