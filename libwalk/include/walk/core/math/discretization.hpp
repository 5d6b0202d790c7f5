#pragma once
/// \file
/// Exact (zero-order-hold) discretisation of a linear time-invariant system.
///
///   continuous:  x'(t) = A x(t) + B u(t),  u constant over each sample of length T
///   discrete:    x_{k+1} = A_d x_k + B_d u_k,
///                A_d = e^{A T},  B_d = int_0^T e^{A s} ds B,
/// computed together as one matrix exponential of the (n + m) x (n + m) block matrix
///   exp( [A B; 0 0] T ) = [A_d B_d; 0 I].
/// A: (n x n), B: (n x m), T [s] >= 0.
///
/// ExactDiscretizer<Nx, Nu> holds the workspace: with fixed Nx, Nu it never allocates; with
/// Eigen::Dynamic it allocates once in the constructor and discretize() allocates nothing for
/// moderate sizes (the matrix products stay under Eigen's stack-allocation limit).

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "walk/core/math/matrix_exponential.hpp"

namespace walk {

/// Workspace and method for exact discretisation of (A, B) with n = Nx states, m = Nu inputs.
///
/// The exponential of the block matrix M = [A B; 0 0] T is computed with its structure: every
/// power is M^k = [Abar^k, Abar^(k-1) Bbar; 0 0] (Abar = A T, Bbar = B T), so the Pade
/// approximant r(M) = (V - U)^-1 (V + U) is block upper triangular with
///   r_11 = (V_A - U_A)^-1 (V_A + U_A),   r_12 = 2 (V_A - U_A)^-1 W_A Bbar,
/// where U_A = Abar W_A and V_A are the odd and even Pade parts of Abar; the degree and the
/// scaling 2^-s are chosen from the 1-norm of the whole block, and squaring uses
/// [E_11 E_12; 0 I]^2 = [E_11^2, E_11 E_12 + E_12]. This is the same approximant as the
/// (n + m) x (n + m) scaling-and-squaring method at the cost of n x n products.
template <int Nx = Eigen::Dynamic, int Nu = Eigen::Dynamic>
class ExactDiscretizer {
 public:
  using StateMatrix = Eigen::Matrix<double, Nx, Nx>;  ///< (n x n)
  using InputMatrix = Eigen::Matrix<double, Nx, Nu>;  ///< (n x m)

  /// n states and m inputs (must equal Nx, Nu when those are fixed).
  explicit ExactDiscretizer(Eigen::Index n = (Nx > 0 ? Nx : 0),
                            Eigen::Index m = (Nu > 0 ? Nu : 0))
      : n_(n), m_(m), ws_(n), scaled_B_(InputMatrix::Zero(n, m)),
        E12_(InputMatrix::Zero(n, m)), tmp12_(InputMatrix::Zero(n, m)) {}

  Eigen::Index states() const { return n_; }
  Eigen::Index inputs() const { return m_; }

  /// A_d = e^{A T}, B_d = int_0^T e^{A s} ds B. Returns false, leaving A_d, B_d untouched, if
  /// a size does not match, T < 0 or an entry of A, B, T is not finite. Allocates nothing.
  /// A_d, B_d may be any writable Eigen expressions of the right size (matrices or blocks).
  template <typename DA, typename DB, typename DAd, typename DBd>
  bool discretize(const Eigen::MatrixBase<DA>& A, const Eigen::MatrixBase<DB>& B, double T,
                  const Eigen::MatrixBase<DAd>& A_d_out,
                  const Eigen::MatrixBase<DBd>& B_d_out) {
    auto& A_d = const_cast<Eigen::MatrixBase<DAd>&>(A_d_out);
    auto& B_d = const_cast<Eigen::MatrixBase<DBd>&>(B_d_out);
    if (A.rows() != n_ || A.cols() != n_ || B.rows() != n_ || B.cols() != m_) return false;
    if (A_d.rows() != n_ || A_d.cols() != n_ || B_d.rows() != n_ || B_d.cols() != m_)
      return false;
    if (!(T >= 0.0) || !std::isfinite(T) || !A.allFinite() || !B.allFinite()) return false;
    if (n_ == 0) return true;
    // Abar = A T, Bbar = B T; 1-norm of [Abar Bbar; 0 0] = max column sum of either block
    ws_.A = A * T;
    scaled_B_ = B * T;
    double norm1 = ws_.A.cwiseAbs().colwise().sum().maxCoeff();
    if (m_ > 0) norm1 = std::max(norm1, scaled_B_.cwiseAbs().colwise().sum().maxCoeff());
    const int squarings = detail::padeApproximant(norm1, ws_);
    if (squarings > 0) scaled_B_ *= std::ldexp(1.0, -squarings);
    // r_12 = 2 (V - U)^-1 W Bbar,  r_11 = (V - U)^-1 (V + U)
    tmp12_.noalias() = ws_.P * scaled_B_;
    ws_.Q = ws_.V - ws_.U;
    ws_.P = ws_.V + ws_.U;
    ws_.lu.compute(ws_.Q);
    ws_.A.noalias() = ws_.lu.solve(ws_.P);
    E12_.noalias() = ws_.lu.solve(tmp12_);
    E12_ *= 2.0;
    // [E11 E12; 0 I]^2 = [E11^2, E11 E12 + E12]
    for (int k = 0; k < squarings; ++k) {
      tmp12_.noalias() = ws_.A * E12_;
      E12_ += tmp12_;
      ws_.P.noalias() = ws_.A * ws_.A;
      ws_.A = ws_.P;
    }
    A_d = ws_.A;
    B_d = E12_;
    return true;
  }

 private:
  Eigen::Index n_, m_;
  MatrixExponentialWorkspace<StateMatrix> ws_;  ///< n x n Pade workspace
  InputMatrix scaled_B_;                        ///< (n x m) B T / 2^s
  InputMatrix E12_;                             ///< (n x m) upper-right block of the exponential
  InputMatrix tmp12_;                           ///< (n x m) scratch
};

/// One-off exact discretisation (allocates a workspace for dynamic sizes). Same contract as
/// ExactDiscretizer::discretize.
template <int Nx, int Nu>
bool discretizeExact(const Eigen::Matrix<double, Nx, Nx>& A, const Eigen::Matrix<double, Nx, Nu>& B,
                     double T, Eigen::Matrix<double, Nx, Nx>& A_d,
                     Eigen::Matrix<double, Nx, Nu>& B_d) {
  ExactDiscretizer<Nx, Nu> d(A.rows(), B.cols());
  return d.discretize(A, B, T, A_d, B_d);
}

/// One-off exact discretisation of dynamic-size views (allocates). A_d, B_d must be sized.
bool discretizeExact(const Eigen::Ref<const Eigen::MatrixXd>& A,
                     const Eigen::Ref<const Eigen::MatrixXd>& B, double T,
                     Eigen::Ref<Eigen::MatrixXd> A_d, Eigen::Ref<Eigen::MatrixXd> B_d);

}  // namespace walk
