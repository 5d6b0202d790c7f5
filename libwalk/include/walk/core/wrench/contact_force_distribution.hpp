#pragma once
/// \file
/// Contact-force distribution: the contact forces that best produce a desired wrench about a
/// reference point (the CoM) subject to friction pyramids and normal-force bounds.
///
/// Unknowns: one force f_k (3 x 1) per active point contact and per vertex of each active
/// surface contact (a sole as point forces at its corners), expressed in the contact axes R_k
/// (world_R_contact). With the grasp map G_k = [R_k; hat(p_k - p_ref) R_k] (6 x 3) and
/// G = [G_1 ... G_K] (6 x 3K), G f is the net wrench [force; moment about p_ref] in world axes.
/// Every form solved here is
///
///   min_f  (G f - w_d)' S (G f - w_d) + alpha |f|^2 + beta |f - f_prev|^2
///   s.t.   |f_x| <= mu f_z, |f_y| <= mu f_z           (pyramid rows, per force, contact axes)
///          f_min <= f_z <= f_max                      (per point contact)
///          0 <= f_z,  f_min <= sum_vertices f_z <= f_max   (per surface contact)
///
/// which is
///  - the passivity-balancing form (Hyon 2006, Ott 2011; seed 001)
///      argmin a1 |F - G_F f|^2 + a2 |T - G_T f|^2 + a3 |f|^2,  a1 >> a2 >> a3,
///    with S = diag(a1 I3, a2 I3), alpha = a3, beta = 0, w_d = [F; T];
///  - the quadruped balance QP (MIT Cheetah 3; seed 002)
///      (A f - b_d)' S (A f - b_d) + alpha |f|^2 + beta |f - f_prev|^2,  C f <= d,
///    with A = G about the CoM and b_d = [m (pdd_d + g); I_G wd_d].
/// Inactive contacts carry exactly zero force: their variables are removed from the QP.
/// Note |f|^2 is the same in contact and world axes (R orthogonal).
///
/// All workspace is allocated in the constructor for max_forces point forces; solve() allocates
/// nothing with the active-set backend once `ContactForces` has been sized by a first solve with
/// the same contact counts.

#include <memory>
#include <span>

#include <Eigen/Core>

#include <walk/core/contact/contact_point.hpp>
#include <walk/core/contact/surface_contact.hpp>
#include <walk/core/qp/qp_solver.hpp>

namespace walk {

/// The contacts of one solve. Spans view the caller's data (no copies).
struct ContactSet {
  /// Point contacts (e.g. quadruped feet).
  std::span<const ContactPoint> points = {};
  /// Activity per point contact (same length as points), or empty for all active.
  std::span<const bool> point_active = {};
  /// Surface contacts (e.g. biped soles), each distributed over its vertices.
  std::span<const SurfaceContact> surfaces = {};
  /// Activity per surface contact, or empty for all active.
  std::span<const bool> surface_active = {};
  /// Reference point p_ref of the wrench moments (the CoM), world coordinates [m].
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
};

/// Weights of the passivity-balancing form: a1 >> a2 >> a3 so that the force error is reduced
/// before the torque error, and the torque error before the force magnitude. A feasible wrench
/// is reproduced up to a bias of order (a3/a2) |f| l / (K l^2) in moment (K contacts with lever
/// arms l about p_ref), 1e-6 relative with the defaults (tested). The split of the load inside
/// the null space of G is fixed by a3 alone and so is resolved only to about eps (a1/a3) |f|.
struct PassivityWeights {
  double force = 1.0;             ///< a1, weight of |F - G_F f|^2 [1/N^2]
  double torque = 1e-2;           ///< a2, weight of |T - G_T f|^2 [1/(N m)^2]
  double regularization = 1e-10;  ///< a3, weight of |f|^2 [1/N^2]
};

/// Weights of the quadruped balance form (MIT Cheetah 3).
struct BalanceWeights {
  /// Diagonal of S (6 x 1), [force x y z; moment x y z] weights of the wrench error.
  Eigen::Matrix<double, 6, 1> S = (Eigen::Matrix<double, 6, 1>() << 1, 1, 10, 20, 20, 10).finished();
  double alpha = 1e-3;  ///< weight of |f|^2
  double beta = 1e-2;   ///< weight of |f - f_prev|^2 (f_prev: previous solution, world axes)
};

/// Settings of ContactForceDistribution.
struct ContactForceDistributionSettings {
  /// QP backend (config key qp_backend: active_set | ipopt).
  QpBackend backend = QpBackend::ActiveSet;
  /// Warm-start the QP from the previous active set when the contact layout is unchanged.
  bool warm_start = true;
  /// QP solver settings.
  QpSettings qp = {};
};

/// Result of a distribution. Forces are in world axes [N], the environment on the robot.
struct ContactForces {
  QpStatus status = QpStatus::InvalidInput;
  /// (3 x n_points) force of each point contact, exactly zero for inactive contacts.
  Eigen::Matrix3Xd point_forces;
  /// (3 x sum n_v) forces at the surface vertices, surfaces in order and vertices in order;
  /// exactly zero for inactive surfaces.
  Eigen::Matrix3Xd vertex_forces;
  /// (6 x n_surfaces) net wrench of each surface [force; moment about its contact origin],
  /// world axes [N, N m].
  Eigen::Matrix<double, 6, Eigen::Dynamic> surface_wrenches;
  /// Achieved wrench G f [force; moment about the reference] (world) [N, N m].
  Eigen::Matrix<double, 6, 1> wrench = Eigen::Matrix<double, 6, 1>::Zero();
  /// wrench - w_d [N, N m].
  Eigen::Matrix<double, 6, 1> wrench_error = Eigen::Matrix<double, 6, 1>::Zero();
  double objective = 0.0;  ///< value of the cost at the solution
  int iterations = 0;      ///< QP iterations
  int variables = 0;       ///< QP variables (3 x active point forces)
  /// The active-set backend restarted from the kept factorisation of the previous solve (same
  /// contacts and weights, warm start on; see walk::QpResult::hot_started).
  bool hot_started = false;
};

/// Solves the contact-force distribution QP (see the file comment).
class ContactForceDistribution {
 public:
  /// Workspace for at most max_forces point forces (point contacts plus surface vertices).
  /// Throws walk::Error if max_forces < 1.
  explicit ContactForceDistribution(int max_forces, ContactForceDistributionSettings settings = {});
  ~ContactForceDistribution();
  ContactForceDistribution(const ContactForceDistribution&) = delete;
  ContactForceDistribution& operator=(const ContactForceDistribution&) = delete;

  /// General form: min (G f - w_d)' S (G f - w_d) + alpha |f|^2 + beta |f - f_prev|^2.
  /// S (6 x 6) symmetric positive semidefinite; alpha + beta > 0 (needed for a strictly convex
  /// QP). f_prev is the previous solution of this object for the same contacts (zero for a
  /// contact that was not active or after reset()). Returns the QP status (InvalidInput for
  /// wrong spans, too many forces, bad weights or contact data). Never throws.
  QpStatus solve(const ContactSet& contacts, const Eigen::Matrix<double, 6, 1>& w_desired,
                 const Eigen::Matrix<double, 6, 6>& S, double alpha, double beta,
                 ContactForces& out);

  /// Passivity-balancing form: w_d = [F; T] (world, T about the reference),
  /// S = diag(a1 I3, a2 I3), alpha = a3, beta = 0.
  QpStatus solvePassivity(const ContactSet& contacts, const Eigen::Vector3d& force,
                          const Eigen::Vector3d& torque, const PassivityWeights& weights,
                          ContactForces& out);

  /// Quadruped balance form: w_d = b_d, S = diag(weights.S), alpha, beta.
  QpStatus solveBalance(const ContactSet& contacts, const Eigen::Matrix<double, 6, 1>& b_desired,
                        const BalanceWeights& weights, ContactForces& out);

  /// Forget the previous solution (f_prev = 0) and the QP warm start.
  void reset();

  int maxForces() const;

  struct Workspace;  ///< preallocated QP data (contact_force_distribution.cpp)

 private:
  ContactForceDistributionSettings settings_;
  std::unique_ptr<QpSolver> solver_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace walk
