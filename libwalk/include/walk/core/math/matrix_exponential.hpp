#pragma once
/// \file
/// Matrix exponential e^M of a square matrix by scaling and squaring with Pade approximants
/// (Higham 2005: degree 3, 5, 7, 9 or 13 chosen from the 1-norm, scaling by 2^-s for degree 13).
///
/// Works for fixed-size and dynamic-size Eigen matrices. With a MatrixExponentialWorkspace sized
/// once, compute() allocates nothing on the heap for fixed sizes and for dynamic sizes up to
/// Eigen's stack-allocation limit (checked in tests with EIGEN_RUNTIME_NO_MALLOC).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

namespace walk {

/// Preallocated temporaries of matrixExponential for square matrices of type MatrixType.
template <typename MatrixType>
struct MatrixExponentialWorkspace {
  /// Size n of the matrices (ignored for fixed-size MatrixType).
  explicit MatrixExponentialWorkspace(Eigen::Index n = MatrixType::RowsAtCompileTime > 0
                                                          ? MatrixType::RowsAtCompileTime
                                                          : 0)
      : lu(n) {
    resize(n);
  }
  /// Resizes every buffer to n x n (allocates for dynamic sizes).
  void resize(Eigen::Index n) {
    A.resize(n, n); A2.resize(n, n); A4.resize(n, n); A6.resize(n, n); A8.resize(n, n);
    U.resize(n, n); V.resize(n, n); P.resize(n, n); Q.resize(n, n);
    lu = Eigen::PartialPivLU<MatrixType>(n);
  }
  Eigen::Index size() const { return A.rows(); }

  MatrixType A, A2, A4, A6, A8, U, V, P, Q;  ///< (n x n) scratch
  Eigen::PartialPivLU<MatrixType> lu;        ///< factorisation of V - U
};

namespace detail {

/// Pade part of the scaling-and-squaring method. On entry ws.A holds the matrix X and norm1 is
/// the 1-norm that selects the degree m (for the block matrix of a discretisation this is the
/// norm of the whole block). On exit ws.A holds the scaled X_s = X / 2^s, and
///   ws.P = W = sum_{k odd} b_k X_s^{k-1},   ws.U = X_s W (odd part),   ws.V = sum_{k even} b_k X_s^k,
/// so that r_m(X_s) = (V - U)^-1 (V + U). Returns s, the number of squarings still to apply.
template <typename MatrixType>
int padeApproximant(double norm1, MatrixExponentialWorkspace<MatrixType>& ws) {
  // Pade coefficients b_0..b_m of degree m (numerator; the denominator alternates signs)
  static constexpr double b3[] = {120.0, 60.0, 12.0, 1.0};
  static constexpr double b5[] = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
  static constexpr double b7[] = {17297280.0, 8648640.0, 1995840.0, 277200.0,
                                  25200.0,    1512.0,    56.0,      1.0};
  static constexpr double b9[] = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0,
                                  30270240.0,    2162160.0,    110880.0,     3960.0,
                                  90.0,          1.0};
  static constexpr double b13[] = {64764752532480000.0, 32382376266240000.0, 7771770303897600.0,
                                   1187353796428800.0,  129060195264000.0,   10559470521600.0,
                                   670442572800.0,      33522128640.0,       1323241920.0,
                                   40840800.0,          960960.0,            16380.0,
                                   182.0,               1.0};
  // largest 1-norm for which degree m meets double precision without scaling (Higham 2005)
  constexpr double theta3 = 1.495585217958292e-2;
  constexpr double theta5 = 2.539398330063230e-1;
  constexpr double theta7 = 9.504178996162932e-1;
  constexpr double theta9 = 2.097847961257068e0;
  constexpr double theta13 = 5.371920351148152e0;

  const Eigen::Index n = ws.A.rows();
  const auto I = MatrixType::Identity(n, n);
  int squarings = 0;
  if (norm1 > theta13) {
    // scale by 2^-s so that the 1-norm is at most theta13
    squarings = static_cast<int>(std::ceil(std::log2(norm1 / theta13)));
    ws.A *= std::ldexp(1.0, -squarings);
  }
  ws.A2.noalias() = ws.A * ws.A;
  if (norm1 <= theta3) {
    ws.P = b3[3] * ws.A2 + b3[1] * I;
    ws.V = b3[2] * ws.A2 + b3[0] * I;
  } else if (norm1 <= theta5) {
    ws.A4.noalias() = ws.A2 * ws.A2;
    ws.P = b5[5] * ws.A4 + b5[3] * ws.A2 + b5[1] * I;
    ws.V = b5[4] * ws.A4 + b5[2] * ws.A2 + b5[0] * I;
  } else if (norm1 <= theta7) {
    ws.A4.noalias() = ws.A2 * ws.A2;
    ws.A6.noalias() = ws.A4 * ws.A2;
    ws.P = b7[7] * ws.A6 + b7[5] * ws.A4 + b7[3] * ws.A2 + b7[1] * I;
    ws.V = b7[6] * ws.A6 + b7[4] * ws.A4 + b7[2] * ws.A2 + b7[0] * I;
  } else if (norm1 <= theta9) {
    ws.A4.noalias() = ws.A2 * ws.A2;
    ws.A6.noalias() = ws.A4 * ws.A2;
    ws.A8.noalias() = ws.A4 * ws.A4;
    ws.P = b9[9] * ws.A8 + b9[7] * ws.A6 + b9[5] * ws.A4 + b9[3] * ws.A2 + b9[1] * I;
    ws.V = b9[8] * ws.A8 + b9[6] * ws.A6 + b9[4] * ws.A4 + b9[2] * ws.A2 + b9[0] * I;
  } else {
    ws.A4.noalias() = ws.A2 * ws.A2;
    ws.A6.noalias() = ws.A4 * ws.A2;
    ws.Q = b13[13] * ws.A6 + b13[11] * ws.A4 + b13[9] * ws.A2;
    ws.P.noalias() = ws.A6 * ws.Q;
    ws.P += b13[7] * ws.A6 + b13[5] * ws.A4 + b13[3] * ws.A2 + b13[1] * I;
    ws.Q = b13[12] * ws.A6 + b13[10] * ws.A4 + b13[8] * ws.A2;
    ws.V.noalias() = ws.A6 * ws.Q;
    ws.V += b13[6] * ws.A6 + b13[4] * ws.A4 + b13[2] * ws.A2 + b13[0] * I;
  }
  ws.U.noalias() = ws.A * ws.P;
  return squarings;
}

}  // namespace detail

/// E = e^M using the workspace ws (sized M.rows()). Returns false, leaving E untouched, if M is
/// not square, does not match the workspace size, or has a non-finite entry.
template <typename MatrixType, typename Derived, typename DerivedOut>
bool matrixExponential(const Eigen::MatrixBase<Derived>& M,
                       const Eigen::MatrixBase<DerivedOut>& E_out,
                       MatrixExponentialWorkspace<MatrixType>& ws) {
  auto& E = const_cast<Eigen::MatrixBase<DerivedOut>&>(E_out);
  const Eigen::Index n = M.rows();
  if (M.cols() != n || ws.size() != n || E.rows() != n || E.cols() != n) return false;
  if (!M.allFinite()) return false;
  if (n == 0) return true;
  ws.A = M;
  const int squarings = detail::padeApproximant(M.cwiseAbs().colwise().sum().maxCoeff(), ws);
  // r_m(A) = (V - U)^-1 (V + U), then square s times
  ws.Q = ws.V - ws.U;
  ws.P = ws.V + ws.U;
  ws.lu.compute(ws.Q);
  ws.A.noalias() = ws.lu.solve(ws.P);
  for (int k = 0; k < squarings; ++k) {
    ws.P.noalias() = ws.A * ws.A;
    ws.A = ws.P;
  }
  E = ws.A;
  return true;
}

/// e^M for a one-off use (allocates a workspace). Throws nothing; returns a matrix of NaN-free
/// entries only if M is finite: check M.allFinite() first, the result is zero otherwise.
template <typename Derived>
typename Derived::PlainObject matrixExponential(const Eigen::MatrixBase<Derived>& M) {
  using Plain = typename Derived::PlainObject;
  MatrixExponentialWorkspace<Plain> ws(M.rows());
  Plain E = Plain::Zero(M.rows(), M.cols());
  matrixExponential(M, E, ws);
  return E;
}

}  // namespace walk
