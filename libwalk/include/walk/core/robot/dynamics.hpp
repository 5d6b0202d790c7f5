#pragma once
/// \file
/// Mass matrix, gravity torques, composite inertia and operational-space inertia.
///
/// Same coordinates as kinematics.hpp. The equations of motion read
///   M(q) vd + C(q, v) v + g(q) = S^T tau + sum_i J_i^T f_i,
/// with g = dV/dq the gradient of the potential energy V = -sum_i m_i g0 . c_i, g0 = (0, 0, -9.81).

#include <Eigen/Core>

#include "walk/core/robot/kinematics.hpp"

namespace walk {

/// Standard gravity vector in world [m/s^2].
inline const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

/// Generalised gravity forces g(q) (nv x 1) after forwardKinematics().
void gravityTorques(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::VectorXd> tau);

/// Joint-space mass matrix M (nv x nv, symmetric positive definite) after forwardKinematics().
void massMatrix(const RobotModel& model, RobotData& data, Eigen::Ref<Eigen::MatrixXd> mass);

/// Rotational inertia of the whole robot about its CoM, world axes [kg m^2].
Eigen::Matrix3d compositeInertia(const RobotModel& model, RobotData& data);

/// Mass matrix of one leg with everything else locked (k x k, k = leg joints), the leg's block of M,
/// computed from the leg's own joint columns over the bodies they move (O(bodies k^2), not the
/// whole matrix). Allocates nothing.
void legMassMatrix(const RobotModel& model, RobotData& data, int leg,
                   Eigen::Ref<Eigen::MatrixXd> mass);

/// Outcome of legOperationalSpaceInertia().
enum class OperationalSpaceStatus {
  Ok,                  ///< J M_leg^-1 J^T is invertible; lambda is its inverse
  RankDeficient,       ///< the foot Jacobian has rank < rows (a short or singular chain): lambda
                       ///< is the pseudo-inverse, infinite inertia along the missing directions
                       ///< replaced by 0
  SingularMassMatrix,  ///< M_leg is not positive definite (a massless chain); lambda zeroed
  InvalidInput         ///< bad leg index, rows not 3 or 6, lambda not rows x rows, or non-finite
};

/// Operational-space inertia Lambda = (J M_leg^-1 J^T)^-1 (rows x rows) of a leg's foot, with
/// J the rows `rows` (3: linear only, 6: linear and angular, world axes) of the foot Jacobian on
/// the leg's k joints and M_leg (k x k) the leg's block of M, after forwardKinematics().
/// Legs of any length (workspaces in RobotData, sized at load). Eigenvalues of J M_leg^-1 J^T
/// below 1e-9 times the largest count as zero (numerical rank deficiency, e.g. 6 rows on a leg
/// of fewer than 6 joints). Allocates nothing, never throws.
OperationalSpaceStatus legOperationalSpaceInertia(const RobotModel& model, RobotData& data,
                                                  int leg, int rows,
                                                  Eigen::Ref<Eigen::MatrixXd> lambda);

}  // namespace walk
