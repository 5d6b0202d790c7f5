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
/// moderate sizes (the block matrix products stay under Eigen's stack-allocation limit).

#include <cmath>

#include <Eigen/Core>

#include "walk/core/math/matrix_exponential.hpp"

namespace walk {

/// Workspace and method for exact discretisation of (A, B) with n = Nx states, m = Nu inputs.
template <int Nx = Eigen::Dynamic, int Nu = Eigen::Dynamic>
class ExactDiscretizer {
 public:
  /// Size of the block matrix [A B; 0 0].
  static constexpr int N = (Nx == Eigen::Dynamic || Nu == Eigen::Dynamic) ? Eigen::Dynamic
                                                                           : Nx + Nu;
  using BlockMatrix = Eigen::Matrix<double, N, N>;

  /// n states and m inputs (must equal Nx, Nu when those are fixed).
  explicit ExactDiscretizer(Eigen::Index n = (Nx > 0 ? Nx : 0),
                            Eigen::Index m = (Nu > 0 ? Nu : 0))
      : n_(n), m_(m), block_(BlockMatrix::Zero(n + m, n + m)),
        exp_(BlockMatrix::Zero(n + m, n + m)),
        ws_(n + m) {}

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
    if (!(T >= 0.0) || !std::isfinite(T)) return false;
    // [A T, B T; 0 0]; the lower rows stay zero from construction
    block_.topLeftCorner(n_, n_) = A * T;
    block_.topRightCorner(n_, m_) = B * T;
    if (!matrixExponential(block_, exp_, ws_)) return false;
    A_d = exp_.topLeftCorner(n_, n_);
    B_d = exp_.topRightCorner(n_, m_);
    return true;
  }

 private:
  Eigen::Index n_, m_;
  BlockMatrix block_;  ///< (n+m x n+m) [A T, B T; 0 0]
  BlockMatrix exp_;    ///< (n+m x n+m) its exponential [A_d B_d; 0 I]
  MatrixExponentialWorkspace<BlockMatrix> ws_;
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
