// Eigen's EigenSolver trips -Wmaybe-uninitialized inside Eigen's own headers (GCC 12); the
// pragma must precede the first Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "walk/planners/preview_control.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "walk/core/error.hpp"

namespace walk {

namespace {

/// One Riccati map Ric(P) = Q + A' P A - A' P B (R + B' P B)^-1 B' P A.
Eigen::Matrix4d riccatiMap(const Eigen::Matrix4d& a, const Eigen::Vector4d& b,
                           const Eigen::Matrix4d& q, double r, const Eigen::Matrix4d& p) {
  const Eigen::RowVector4d bpa = b.transpose() * p * a;
  const double denom = r + b.dot(p * b);
  Eigen::Matrix4d next = q + a.transpose() * p * a - bpa.transpose() * bpa / denom;
  return 0.5 * (next + next.transpose());
}

double relativeResidual(const Eigen::Matrix4d& a, const Eigen::Vector4d& b,
                        const Eigen::Matrix4d& q, double r, const Eigen::Matrix4d& p) {
  const double scale = std::max(p.cwiseAbs().maxCoeff(), 1e-300);
  return (riccatiMap(a, b, q, r, p) - p).cwiseAbs().maxCoeff() / scale;
}

std::string number(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

Eigen::Matrix4d solveDare(const Eigen::Matrix4d& a, const Eigen::Vector4d& b,
                          const Eigen::Matrix4d& q, double r, double* residual, int* iterations) {
  // Structure-preserving doubling (Chu, Fan, Lin 2005):
  //   W_k = I + G_k H_k,  A_{k+1} = A_k W_k^-1 A_k,  G_{k+1} = G_k + A_k W_k^-1 G_k A_k',
  //   H_{k+1} = H_k + A_k' H_k W_k^-1 A_k,  with A_0 = A, G_0 = B R^-1 B', H_0 = Q;  H_k -> P.
  // The iteration doubles the horizon of the underlying Riccati difference equation at each
  // step, so it converges quadratically even when the closed loop is slow.
  Eigen::Matrix4d ak = a;
  Eigen::Matrix4d gk = b * b.transpose() / r;
  Eigen::Matrix4d hk = q;
  const Eigen::Matrix4d identity = Eigen::Matrix4d::Identity();
  int used = 0;
  bool converged = false;
  for (int it = 0; it < 100; ++it) {
    ++used;
    const Eigen::PartialPivLU<Eigen::Matrix4d> w(identity + gk * hk);
    const Eigen::Matrix4d w_a = w.solve(ak);
    const Eigen::Matrix4d w_g = w.solve(gk);
    const Eigen::Matrix4d h_next = hk + ak.transpose() * hk * w_a;
    const Eigen::Matrix4d g_next = gk + ak * w_g * ak.transpose();
    const Eigen::Matrix4d a_next = ak * w_a;
    const double change = (h_next - hk).cwiseAbs().maxCoeff();
    const double scale = h_next.cwiseAbs().maxCoeff();
    hk = 0.5 * (h_next + h_next.transpose());
    gk = 0.5 * (g_next + g_next.transpose());
    ak = a_next;
    if (!hk.allFinite()) break;
    if (change <= 1e-15 * scale) {
      converged = true;
      break;
    }
  }
  if (!converged) {
    throw Error("preview control: the Riccati equation (DARE) did not converge after " +
                std::to_string(used) + " doubling steps; check that Qe > 0 and R > 0");
  }
  // Polish with a few fixed-point Riccati steps (each contracts the error by the closed loop).
  Eigen::Matrix4d p = hk;
  for (int it = 0; it < 3; ++it) p = riccatiMap(a, b, q, r, p);
  const double res = relativeResidual(a, b, q, r, p);
  if (!(res <= 1e-10)) {
    throw Error("preview control: the Riccati equation (DARE) residual is " + number(res) +
                " (expected <= 1e-10)");
  }
  if (residual) *residual = res;
  if (iterations) *iterations = used;
  return p;
}

PreviewGains computePreviewGains(const CartTableModel& model, const PreviewControlConfig& config) {
  if (!std::isfinite(config.qe) || config.qe <= 0.0) {
    throw Error("preview control: qe: expected a finite number > 0, got " + number(config.qe));
  }
  if (!std::isfinite(config.r) || config.r <= 0.0) {
    throw Error("preview control: r: expected a finite number > 0, got " + number(config.r));
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(config.qx[i]) || config.qx[i] < 0.0) {
      throw Error("preview control: qx[" + std::to_string(i) +
                  "]: expected a finite number >= 0, got " + number(config.qx[i]));
    }
  }
  if (config.preview_samples < 1) {
    throw Error("preview control: preview_samples: expected >= 1, got " +
                std::to_string(config.preview_samples));
  }

  // Augmented system z = [e; Ds].
  const Eigen::Matrix3d& a = model.A();
  const Eigen::Vector3d& b = model.B();
  const Eigen::RowVector3d& c = model.C();
  Eigen::Matrix4d at = Eigen::Matrix4d::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = c * a;
  at.block<3, 3>(1, 1) = a;
  Eigen::Vector4d bt;
  bt(0) = c.dot(b);
  bt.tail<3>() = b;
  Eigen::Matrix4d qt = Eigen::Matrix4d::Zero();
  qt(0, 0) = config.qe;
  qt.block<3, 3>(1, 1) = config.qx.asDiagonal();

  PreviewGains gains;
  gains.riccati =
      solveDare(at, bt, qt, config.r, &gains.riccati_residual, &gains.riccati_iterations);
  const Eigen::Matrix4d& p = gains.riccati;
  const double denom = config.r + bt.dot(p * bt);
  const Eigen::RowVector4d k = bt.transpose() * p * at / denom;
  gains.integral = k(0);
  gains.state = k.tail<3>();

  const Eigen::Matrix4d ac = at - bt * k;
  gains.recursion_matrix = ac.transpose();
  gains.recursion_output = bt.transpose() / denom;
  gains.recursion_input = -p.col(0);

  const int n = config.preview_samples;
  gains.preview.resize(n);
  Eigen::Vector4d v = gains.recursion_input;
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (int j = 0; j < n; ++j) {
    gains.preview(j) = gains.recursion_output.dot(v);
    sum += v;
    v = gains.recursion_matrix * v;
  }
  gains.recursion_tail = v;
  gains.recursion_constant = sum;

  Eigen::Vector4d poles = Eigen::EigenSolver<Eigen::Matrix4d>(ac).eigenvalues().cwiseAbs();
  std::sort(poles.data(), poles.data() + 4);
  gains.closed_loop_poles_abs = poles;
  return gains;
}

PreviewController::PreviewController(const CartTableModel& model,
                                     const PreviewControlConfig& config)
    : model_(model), config_(config), gains_(computePreviewGains(model, config)) {}

void PreviewController::previewSums(const Eigen::Ref<const Eigen::VectorXd>& reference,
                                    Eigen::Ref<Eigen::VectorXd> sums) const {
  const Eigen::Index n = reference.size();
  if (n == 0 || sums.size() != n) return;
  const Eigen::Matrix4d& m = gains_.recursion_matrix;
  const Eigen::RowVector4d& c = gains_.recursion_output;
  const Eigen::Vector4d& b = gains_.recursion_input;
  const Eigen::Vector4d& tail = gains_.recursion_tail;
  const Eigen::Index horizon = config_.preview_samples;
  const double last = reference(n - 1);
  // At the last sample the whole horizon sees the held final value.
  Eigen::Vector4d w = gains_.recursion_constant * last;
  sums(n - 1) = c.dot(w);
  for (Eigen::Index k = n - 2; k >= 0; --k) {
    const Eigen::Index leaving = k + horizon + 1;
    const double y_leaving = leaving < n ? reference(leaving) : last;
    w = b * reference(k + 1) + m * w - tail * y_leaving;
    sums(k) = c.dot(w);
  }
}

void PreviewController::previewSumsDirect(const Eigen::Ref<const Eigen::VectorXd>& reference,
                                          Eigen::Ref<Eigen::VectorXd> sums) const {
  const Eigen::Index n = reference.size();
  if (n == 0 || sums.size() != n) return;
  const Eigen::Index horizon = config_.preview_samples;
  const double last = reference(n - 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    double f = 0.0;
    for (Eigen::Index j = 1; j <= horizon; ++j) {
      const Eigen::Index i = k + j;
      f += gains_.preview(j - 1) * (i < n ? reference(i) : last);
    }
    sums(k) = f;
  }
}

void PreviewController::track(const Eigen::Ref<const Eigen::VectorXd>& reference,
                              const Eigen::Ref<const Eigen::VectorXd>& sums,
                              const Eigen::Vector3d& initial, Eigen::Ref<Eigen::Matrix3Xd> states,
                              Eigen::Ref<Eigen::VectorXd> zmp,
                              Eigen::Ref<Eigen::VectorXd> jerk) const {
  const Eigen::Index n = reference.size();
  if (sums.size() != n || states.cols() != n || zmp.size() != n || jerk.size() != n) return;
  const Eigen::Matrix3d& a = model_.A();
  const Eigen::Vector3d& b = model_.B();
  const Eigen::RowVector3d& c = model_.C();
  const double ke = gains_.integral;
  const Eigen::RowVector3d& kx = gains_.state;
  Eigen::Vector3d s = initial;
  double error_sum = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double p = c.dot(s);
    error_sum += p - reference(k);
    const double u = -ke * error_sum - kx.dot(s) - sums(k);
    states.col(k) = s;
    zmp(k) = p;
    jerk(k) = u;
    s = a * s + b * u;
  }
}

void PreviewController::previewSumsXY(const Eigen::Ref<const Eigen::Matrix2Xd>& reference,
                                      Eigen::Ref<Eigen::Matrix2Xd> sums) const {
  const Eigen::Index n = reference.cols();
  if (n == 0 || sums.cols() != n) return;
  const Eigen::Matrix4d& m = gains_.recursion_matrix;
  const Eigen::RowVector4d& c = gains_.recursion_output;
  const Eigen::Vector4d& b = gains_.recursion_input;
  const Eigen::Vector4d& tail = gains_.recursion_tail;
  const Eigen::Index horizon = config_.preview_samples;
  const Eigen::Vector2d last = reference.col(n - 1);
  // Column 0: x axis, column 1: y axis.
  Eigen::Matrix<double, 4, 2> w = gains_.recursion_constant * last.transpose();
  sums.col(n - 1) = (c * w).transpose();
  for (Eigen::Index k = n - 2; k >= 0; --k) {
    const Eigen::Index leaving = k + horizon + 1;
    const Eigen::Vector2d y_leaving = leaving < n ? Eigen::Vector2d(reference.col(leaving)) : last;
    w = m * w + b * reference.col(k + 1).transpose() - tail * y_leaving.transpose();
    sums.col(k) = (c * w).transpose();
  }
}

void PreviewController::trackXY(const Eigen::Ref<const Eigen::Matrix2Xd>& reference,
                                const Eigen::Ref<const Eigen::Matrix2Xd>& sums,
                                const Eigen::Matrix<double, 3, 2>& initial,
                                Eigen::Ref<Eigen::Matrix3Xd> states_x,
                                Eigen::Ref<Eigen::Matrix3Xd> states_y,
                                Eigen::Ref<Eigen::Matrix2Xd> zmp,
                                Eigen::Ref<Eigen::Matrix2Xd> jerk) const {
  const Eigen::Index n = reference.cols();
  if (sums.cols() != n || states_x.cols() != n || states_y.cols() != n || zmp.cols() != n ||
      jerk.cols() != n) {
    return;
  }
  // Scalar code for the two interleaved axes (Eigen's 3 x 2 expressions are slower here).
  const Eigen::Matrix3d& a = model_.A();
  const Eigen::Vector3d& b = model_.B();
  const double c0 = model_.C()(0), c2 = model_.C()(2);
  const double ke = gains_.integral;
  const double k0 = gains_.state(0), k1 = gains_.state(1), k2 = gains_.state(2);
  const double a01 = a(0, 1), a02 = a(0, 2), a12 = a(1, 2);  // A is unit upper triangular
  const double b0 = b(0), b1 = b(1), b2 = b(2);
  double x[2] = {initial(0, 0), initial(0, 1)};
  double v[2] = {initial(1, 0), initial(1, 1)};
  double acc[2] = {initial(2, 0), initial(2, 1)};
  double error_sum[2] = {0.0, 0.0};
  for (Eigen::Index k = 0; k < n; ++k) {
    states_x(0, k) = x[0];
    states_x(1, k) = v[0];
    states_x(2, k) = acc[0];
    states_y(0, k) = x[1];
    states_y(1, k) = v[1];
    states_y(2, k) = acc[1];
    for (int i = 0; i < 2; ++i) {
      const double p = c0 * x[i] + c2 * acc[i];
      error_sum[i] += p - reference(i, k);
      const double u = -ke * error_sum[i] - (k0 * x[i] + k1 * v[i] + k2 * acc[i]) - sums(i, k);
      zmp(i, k) = p;
      jerk(i, k) = u;
      x[i] += a01 * v[i] + a02 * acc[i] + b0 * u;
      v[i] += a12 * acc[i] + b1 * u;
      acc[i] += b2 * u;
    }
  }
}

}  // namespace walk
