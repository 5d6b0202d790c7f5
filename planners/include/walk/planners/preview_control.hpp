#pragma once
/// \file
/// ZMP preview control of the cart-table model (Kajita 2003) in Katayama's augmented form.
///
/// Model (walk/models/cart_table.hpp), one horizontal axis:
///   s(k+1) = A s(k) + B u(k),  p(k) = C s(k),   s = [x; xd; xdd] (3), u the CoM jerk.
///
/// Augmented (Katayama 1985) system on the ZMP error e(k) = p(k) - p_ref(k) and the state
/// increment Ds(k) = s(k) - s(k-1), with input increment Du(k) = u(k) - u(k-1):
///
///   z(k) = [e(k); Ds(k)]  (4 x 1),
///   z(k+1) = At z(k) + Bt Du(k) - [1; 0; 0; 0] Dp_ref(k+1),
///   At = [1  C A; 0  A]  (4 x 4),   Bt = [C B; B]  (4 x 1),
///   J = sum_k  Qe e(k)^2 + Ds(k)' Qx Ds(k) + R Du(k)^2.
///
/// P (4 x 4) solves the discrete algebraic Riccati equation (DARE)
///   P = Qt + At' P At - At' P Bt (R + Bt' P Bt)^-1 Bt' P At,   Qt = diag(Qe, Qx),
/// and K = (R + Bt' P Bt)^-1 Bt' P At = [K_e, K_x] (1 x 4). With the closed loop
/// Ac = At - Bt K, the future reference increments enter through the preview gains
///   K_d(j) = c' M^(j-1) b,   j = 1..N,   c = (R + Bt' P Bt)^-1 Bt,  M = Ac',  b = -P [1; 0; 0; 0].
///
/// Summing the increment law over time gives the control law used here (sign convention: all
/// gains enter with a minus sign, so K_e > 0 and K_x > 0 for the cart table):
///
///   u(k) = -K_e sum_{i=0..k} e(i) - K_x s(k) - sum_{j=1..N} K_d(j) p_ref(k+j).
///
/// The preview sum f(k) = sum_{j=1..N} K_d(j) p_ref(k+j) is evaluated by the backward
/// recursion on the 4-vector w(k) = sum_{j=1..N} M^(j-1) b p_ref(k+j):
///   w(k) = b p_ref(k+1) + M w(k+1) - M^N b p_ref(k+N+1),   f(k) = c' w(k),
/// which costs O(16) operations per sample whatever N is. Beyond the last sample the
/// reference is held at its last value.

#include <Eigen/Core>

#include "walk/models/cart_table.hpp"

namespace walk {

/// Weights and horizon of the preview controller.
struct PreviewControlConfig {
  /// Weight Qe on the squared ZMP error e = p - p_ref [1/m^2], > 0.
  double qe = 1.0;
  /// Diagonal of the weight Qx on the state increment Ds = [Dx, Dxd, Dxdd], each >= 0.
  Eigen::Vector3d qx = Eigen::Vector3d::Zero();
  /// Weight R on the squared jerk increment Du [s^6/m^2], > 0.
  double r = 1e-6;
  /// Preview horizon N in samples (N T seconds of future reference), >= 1.
  int preview_samples = 320;
};

/// Gains of the preview controller and the data of the backward recursion (all immutable).
struct PreviewGains {
  double integral = 0.0;                                  ///< K_e [m/s^3 per m s]
  Eigen::RowVector3d state = Eigen::RowVector3d::Zero();  ///< K_x (1 x 3)
  Eigen::VectorXd preview;                                ///< K_d(1..N) (N x 1), K_d(1) = -K_e
  Eigen::Matrix4d riccati = Eigen::Matrix4d::Zero();      ///< P (4 x 4)
  double riccati_residual = 0.0;  ///< |P - Ric(P)|_max / |P|_max after solving
  int riccati_iterations = 0;     ///< doubling steps used
  Eigen::Matrix4d recursion_matrix = Eigen::Matrix4d::Zero();        ///< M = Ac' (4 x 4)
  Eigen::RowVector4d recursion_output = Eigen::RowVector4d::Zero();  ///< c' (1 x 4)
  Eigen::Vector4d recursion_input = Eigen::Vector4d::Zero();         ///< b (4 x 1)
  Eigen::Vector4d recursion_tail = Eigen::Vector4d::Zero();          ///< M^N b (4 x 1)
  Eigen::Vector4d recursion_constant = Eigen::Vector4d::Zero();      ///< sum_{j<N} M^j b (4 x 1)
  Eigen::Vector4d closed_loop_poles_abs = Eigen::Vector4d::Zero();   ///< |eig(Ac)|, sorted
};

/// Solves the DARE  P = Q + A' P A - A' P B (R + B' P B)^-1 B' P A  for a 4-state, 1-input
/// system by the structure-preserving doubling algorithm, then polishes P with Riccati
/// iterations. Returns P; `residual` receives |P - Ric(P)|_max / |P|_max and `iterations` the
/// number of doubling steps. Throws walk::Error when the iteration does not converge.
Eigen::Matrix4d solveDare(const Eigen::Matrix4d& a, const Eigen::Vector4d& b,
                          const Eigen::Matrix4d& q, double r, double* residual = nullptr,
                          int* iterations = nullptr);

/// Gains of the preview controller for `model` and `config`; throws walk::Error naming the
/// weight or horizon that is not valid.
PreviewGains computePreviewGains(const CartTableModel& model, const PreviewControlConfig& config);

/// Preview controller of one axis: an immutable model and gains, and allocation-free
/// evaluation over a whole reference sequence.
class PreviewController {
 public:
  PreviewController(const CartTableModel& model, const PreviewControlConfig& config);

  const CartTableModel& model() const { return model_; }
  const PreviewControlConfig& config() const { return config_; }
  const PreviewGains& gains() const { return gains_; }

  /// Preview sums f(k) = sum_{j=1..N} K_d(j) p_ref(min(k+j, n-1)) for k = 0..n-1 by the backward
  /// recursion (O(1) per sample in N). `sums` must have the size n of `reference`. No allocation.
  void previewSums(const Eigen::Ref<const Eigen::VectorXd>& reference,
                   Eigen::Ref<Eigen::VectorXd> sums) const;

  /// previewSums() of both horizontal axes at once (rows x and y of a 2 x n reference): the
  /// two independent recursions interleave, which hides their latency. No allocation.
  void previewSumsXY(const Eigen::Ref<const Eigen::Matrix2Xd>& reference,
                     Eigen::Ref<Eigen::Matrix2Xd> sums) const;

  /// The same sums evaluated directly, O(N) per sample (the reference for tests and benchmarks).
  void previewSumsDirect(const Eigen::Ref<const Eigen::VectorXd>& reference,
                         Eigen::Ref<Eigen::VectorXd> sums) const;

  /// Runs the control law from the state `initial` over the reference (n samples) with the
  /// preview sums from previewSums(). Fills states (3 x n, column k = s(k) = [x, xd, xdd]),
  /// the cart-table ZMP p(k) = C s(k) (n) and the jerk u(k) (n). No allocation.
  void track(const Eigen::Ref<const Eigen::VectorXd>& reference,
             const Eigen::Ref<const Eigen::VectorXd>& sums, const Eigen::Vector3d& initial,
             Eigen::Ref<Eigen::Matrix3Xd> states, Eigen::Ref<Eigen::VectorXd> zmp,
             Eigen::Ref<Eigen::VectorXd> jerk) const;

  /// track() of both axes at once: reference and sums 2 x n, initial states (3 x 2, column 0
  /// the x axis), states of x and y (3 x n each), ZMP and jerk (2 x n). No allocation. Uses
  /// the structure of the cart-table A (unit upper triangular) and C = [1 0 -z_c/g].
  void trackXY(const Eigen::Ref<const Eigen::Matrix2Xd>& reference,
               const Eigen::Ref<const Eigen::Matrix2Xd>& sums,
               const Eigen::Matrix<double, 3, 2>& initial, Eigen::Ref<Eigen::Matrix3Xd> states_x,
               Eigen::Ref<Eigen::Matrix3Xd> states_y, Eigen::Ref<Eigen::Matrix2Xd> zmp,
               Eigen::Ref<Eigen::Matrix2Xd> jerk) const;

 private:
  CartTableModel model_;
  PreviewControlConfig config_;
  PreviewGains gains_;
};

}  // namespace walk
