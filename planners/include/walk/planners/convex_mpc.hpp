#pragma once
/// \file
/// Convex single-rigid-body model-predictive control of the ground-reaction forces
/// (MIT Cheetah 3, seeds 000, 002, 003), condensed to a QP in the stance forces only.
///
/// Problem over N steps of dt (x: 13-state of SingleRigidBody, u_k: forces of the 4 feet):
///   min  sum_{k=1..N} (x_k - x_ref,k)' Q (x_k - x_ref,k) + sum_{k=0..N-1} R |u_k|^2
///   s.t. x_{k+1} = A_k x_k + B_k u_k                      (exact discretisation)
///        f_{i,k} = 0 for legs in swing at step k           (D_k u_k = 0)
///        |f_x| <= mu f_z, |f_y| <= mu f_z                  (friction pyramid, world frame)
///        f_min <= f_z <= f_max                             (normal-force bounds)
/// Q = diag(state_weights) on [rpy, p, omega, pd] (the gravity state has no weight).
///
/// Condensing. The dynamics are eliminated and only stance forces stay as QP variables
/// U = [f_{(0,a)}; ...] (step-major, legs in order FR, FL, HR, HL; n = 3 * number of stance feet
/// summed over the horizon). The predicted states depend on U only through the per-step net
/// wrench (F_j = sum_a f_{a,j}, tau_j = sum_a r_{a,j} x f_{a,j}), and the model splits into
///   translation: pd_k = pd_0 + dt sum_{j<k} (F_j/m + g),
///                p_k = p_0 + k dt pd_0 + dt^2 sum_{j<k} (k - j - 1/2) (F_j/m + g),
///   rotation:    z = [Theta; omega], z_{j+1} = A_j z_j + E_j I_j^-1 tau_j,
///                A_j = [I, dt R_j^T; 0, I], E_j = [dt^2/2 R_j^T; dt I], R_j = R_z(yaw_j).
/// The condensed Hessian blocks are, for stance foot a at step j and b at step l,
///   H_{(j,a),(l,b)} = 2 (M^F_{jl} + [r_{a,j}]x' I_j^-1 M^s_{jl} I_l^-1 [r_{b,l}]x) + 2 R delta,
/// with M^F_{jl} (3x3 diagonal, closed form in j, l) and M^s_{jl} (3x3) from one backward block
/// recursion over the 6-state rotational chain per column l: O(N^2) small blocks, shared by all
/// feet. The gradient comes from one backward (adjoint) recursion, O(N).
/// The QP is then: min 1/2 U'HU + g'U, friction rows as general constraints (4 per stance foot,
/// two nonzeros each) and the normal force bounds as simple bounds, solved by a walk QP backend
/// with warm start when the contact pattern repeats.
///
/// Model per step: with `vary_along_horizon` the yaw of step j is the reference yaw at t_j and
/// the feet are the per-step foot positions (relative to the reference CoM); otherwise yaw and
/// feet are frozen at their current values (MIT's choice).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <walk/core/qp/qp_problem.hpp>
#include <walk/core/qp/qp_solver.hpp>
#include <walk/models/single_rigid_body.hpp>

#include "walk/planners/gait.hpp"

namespace walk {

/// How the structured QP solver factorises the condensed Hessian H = 2 (B'QB + R I).
enum class MpcFactorization {
  Automatic,      ///< the cheapest of the three by an operation count (default)
  DenseCholesky,  ///< H = L L', n^3/3: best for few feet and short horizons
  Woodbury,       ///< H = 2 (R I + G' M G) with the (6N x 6N) wrench-space M: (6N)^3 LU
  Riccati,        ///< Riccati recursion through the 12-state dynamics: O(N), long horizons
};

/// Convex MPC configuration (defaults: MIT mini-cheetah-class robot, issue 6 standard problem).
struct ConvexMpcConfig {
  /// Mass and inertia of the single rigid body.
  SingleRigidBodyConfig body;
  /// Horizon length N, steps (>= 1; no upper limit).
  int horizon = 10;
  /// Step length dt, s (> 0).
  double dt = 0.03;
  /// Diagonal of Q on [roll, pitch, yaw, x, y, z, omega_x, omega_y, omega_z, vx, vy, vz]
  /// (rad, m, rad/s, m/s); each >= 0.
  Eigen::Matrix<double, 12, 1> state_weights =
      (Eigen::Matrix<double, 12, 1>() << 0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1)
          .finished();
  /// Force weight R (on every force component, 1/N^2), > 0.
  double force_weight = 4e-5;
  /// Friction coefficient mu of the pyramid |f_x|, |f_y| <= mu f_z (> 0).
  double mu = 0.4;
  /// Normal force bounds f_min <= f_z <= f_max for stance feet, N (0 <= f_min < f_max).
  double f_min = 0.0;
  double f_max = 120.0;
  /// Use per-step yaw (from the reference) and per-step feet (ConvexMpcProblem::feet_horizon)
  /// instead of freezing them at their current values.
  bool vary_along_horizon = false;
  /// Solve the QP with the MPC's own structure-exploiting dual active-set method (see
  /// ConvexMpc::solveStructured); false: hand the dense QP to `qp_backend`.
  bool structured_qp = true;
  /// Factorisation used by the structured solver.
  MpcFactorization factorization = MpcFactorization::Automatic;
  /// QP backend used when structured_qp is false (active_set: walk's Goldfarb-Idnani solver;
  /// ipopt: reference).
  QpBackend qp_backend = QpBackend::ActiveSet;
  /// Re-use the previous active set when the contact table is unchanged (qp_backend only).
  bool warm_start = true;
  /// QP solver settings.
  QpSettings qp;

  /// Throws walk::Error naming the field if a value is out of range.
  void validate() const;
};

/// Commanded motion from which the reference trajectory is built (seed 000).
struct MpcCommand {
  /// Commanded horizontal CoM velocity in the yaw-rotated frame (x forward, y left), m/s.
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  /// Commanded CoM height above the ground (z = 0), m.
  double height = 0.30;
  /// Commanded yaw rate, rad/s.
  double yaw_rate = 0.0;
  /// Desired pose (x, y, yaw) now, from which the reference is integrated (m, m, rad). Unset:
  /// the current state's. Keeping it as persistent state integrated at the commanded velocity
  /// (as MIT does, clamped near the measured pose) gives position feedback and removes drift.
  std::optional<Eigen::Vector3d> start;
};

/// One MPC problem instance (inputs of ConvexMpc::solve). Sized by ConvexMpc::makeProblem().
struct ConvexMpcProblem {
  /// Current state [rpy (rad), p (m), omega (rad/s, world), pd (m/s)].
  Eigen::Matrix<double, 12, 1> state = Eigen::Matrix<double, 12, 1>::Zero();
  /// (12 x N) reference x_ref,k for k = 1..N (same layout as state).
  Eigen::Matrix<double, 12, Eigen::Dynamic> reference;
  /// (3 x 4) current foot positions, world frame, m (legs FR, FL, HR, HL).
  Eigen::Matrix<double, 3, 4> feet = Eigen::Matrix<double, 3, 4>::Zero();
  /// (3 x 4N) foot positions per step (column 4k + i: leg i during step k), world, m.
  /// Used only with vary_along_horizon.
  Eigen::Matrix<double, 3, Eigen::Dynamic> feet_horizon;
  /// (4 x N) contact table: 1 = stance during step k.
  ContactTable contacts;
};

/// Result of one MPC solve. Sized by ConvexMpc::makeSolution().
struct ConvexMpcSolution {
  QpStatus status = QpStatus::InvalidInput;
  /// (12 x N) optimal forces, world frame, N: rows 3i..3i+2 = leg i; swing legs exactly 0.
  Eigen::Matrix<double, 12, Eigen::Dynamic> forces;
  /// (3 x 4) forces of the first step (the ones to apply now).
  Eigen::Matrix<double, 3, 4> first_forces = Eigen::Matrix<double, 3, 4>::Zero();
  /// MPC cost sum ||x_k - x_ref,k||_Q^2 + R ||u_k||^2 at the optimum (QP objective + constant).
  double cost = 0.0;
  /// QP objective 1/2 U'HU + g'U.
  double qp_objective = 0.0;
  int variables = 0;     ///< n of the condensed QP
  int constraints = 0;   ///< m (friction rows) of the condensed QP
  int qp_iterations = 0; ///< active-set changes (or Ipopt iterations)
  double kkt_residual = 0.0;
  double primal_residual = 0.0;
  bool warm_started = false;
  double setup_seconds = 0.0;  ///< time for model and condensing
  double qp_seconds = 0.0;     ///< time in the QP solver
};

/// Convex MPC. Immutable configuration; all workspace allocated in the constructor; solve()
/// allocates nothing (with the active-set backend) and never throws.
class ConvexMpc {
 public:
  /// Throws walk::Error if the configuration is invalid.
  explicit ConvexMpc(const ConvexMpcConfig& config = {});
  ~ConvexMpc();
  ConvexMpc(const ConvexMpc&) = delete;
  ConvexMpc& operator=(const ConvexMpc&) = delete;

  const ConvexMpcConfig& config() const { return config_; }
  const SingleRigidBody& model() const { return model_; }
  int horizon() const { return N_; }

  /// A problem with every matrix sized for this horizon (zero state, all feet in stance).
  ConvexMpcProblem makeProblem() const;
  /// A solution with every matrix sized for this horizon.
  ConvexMpcSolution makeSolution() const;

  /// Reference from a command: xy and yaw integrated from the current state (or command.start)
  /// at the commanded
  /// velocity (rotated by the reference yaw) and yaw rate, height commanded, roll = pitch = 0,
  /// omega = (0, 0, yaw_rate). Fills reference (12 x N). Allocates nothing.
  void referenceFromCommand(const MpcCommand& command, const Eigen::Matrix<double, 12, 1>& state,
                            Eigen::Ref<Eigen::Matrix<double, 12, Eigen::Dynamic>> reference) const;

  /// Solve one problem. Returns the QP status (InvalidInput for wrong sizes or non-finite data).
  QpStatus solve(const ConvexMpcProblem& problem, ConvexMpcSolution& solution);

  /// Views of the condensed QP of the last solve (valid until the next solve), for tests and
  /// for checking against other solvers.
  QpProblemRef lastQp() const;
  /// Constant term of the condensed cost of the last solve (cost = objective + constant).
  double lastCostConstant() const { return cost_constant_; }

  struct Workspace;  ///< preallocated buffers (convex_mpc.cpp)

 private:
  bool condense(const ConvexMpcProblem& problem, bool need_hessian);
  /// Goldfarb-Idnani dual active set on the condensed QP with H^-1 in factored form, one of:
  /// the dense Cholesky of H; the Woodbury form H^-1 = (I - G' (R I + M P)^-1 M G) / (2R) of
  /// H = 2 (R I + G' M G) with the (6N x 6N) wrench-space Hessian M and P = G G' (block
  /// diagonal), a factorisation of size 6N however many feet are in stance; or a Riccati
  /// recursion through the 12-state dynamics (H^-1 y is the LQ problem with linear input cost
  /// -y, x_0 = 0), O(N) per factorisation and per application. Constraint normals touch one
  /// foot (<= 2 nonzeros), so each active-set change costs one H^-1 application plus O(n q).
  /// Cold start every call.
  QpStatus solveStructured(ConvexMpcSolution& solution);

  ConvexMpcConfig config_;
  SingleRigidBody model_;
  int N_;
  std::unique_ptr<Workspace> ws_;
  std::unique_ptr<QpSolver> qp_;
  double cost_constant_ = 0.0;
};

}  // namespace walk
