#include "walk/core/estimation/base_kalman_filter.hpp"

#include <cmath>
#include <string>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"

namespace walk {
namespace {

// acc + a b, rounded as Eigen's product kernels round it (one fused rounding where the target
// has FMA, else the product and the sum each rounded).
inline double multiplyAdd(double a, double b, double acc) {
#ifdef __FMA__
  return std::fma(a, b, acc);
#else
  return acc + a * b;
#endif
}

using Block = Eigen::Map<Eigen::MatrixXd>;

// out = m(rows, cols): the entries of m at the listed rows and columns, compact.
Block gather(const Eigen::MatrixXd& m, const std::vector<int>& rows,
             const std::vector<int>& cols, double* storage) {
  Block out(storage, static_cast<Eigen::Index>(rows.size()),
            static_cast<Eigen::Index>(cols.size()));
  for (Eigen::Index j = 0; j < out.cols(); ++j) {
    for (Eigen::Index i = 0; i < out.rows(); ++i) {
      out(i, j) = m(rows[static_cast<std::size_t>(i)], cols[static_cast<std::size_t>(j)]);
    }
  }
  return out;
}

// m(rows, cols) = block.
void scatter(const Block& block, const std::vector<int>& rows, const std::vector<int>& cols,
             Eigen::MatrixXd& m) {
  for (Eigen::Index j = 0; j < block.cols(); ++j) {
    for (Eigen::Index i = 0; i < block.rows(); ++i) {
      m(rows[static_cast<std::size_t>(i)], cols[static_cast<std::size_t>(j)]) = block(i, j);
    }
  }
}

// dst = (add ? dst : 0) + sign * lhs rhs (inner: the summed dimension), summed along k in
// ascending order into an accumulator started at 0 and then added to the destination, as
// Eigen's dense product kernel does: on blocks gathered over one axis' indices (the terms of the
// other axes, exactly 0, left out) this is the dense product's result bit for bit.
template <typename Lhs, typename Rhs>
void blockProduct(const Lhs& lhs, const Rhs& rhs, Eigen::Index inner, double sign, bool add,
                  Block& dst) {
  for (Eigen::Index j = 0; j < dst.cols(); ++j) {
    for (Eigen::Index i = 0; i < dst.rows(); ++i) {
      double acc = 0.0;
      for (Eigen::Index k = 0; k < inner; ++k) acc = multiplyAdd(lhs(i, k), rhs(k, j), acc);
      dst(i, j) = (add ? dst(i, j) : 0.0) + sign * acc;
    }
  }
}

}  // namespace

void load(const ConfigNode& node, BaseKalmanFilterConfig& config) {
  const NumberCheck positive = NumberCheck::positive();
  node.optional("base_position_process", config.base_position_process, positive);
  node.optional("base_velocity_process", config.base_velocity_process, positive);
  node.optional("foot_position_process", config.foot_position_process, positive);
  node.optional("foot_position_measurement", config.foot_position_measurement, positive);
  node.optional("foot_velocity_measurement", config.foot_velocity_measurement, positive);
  node.optional("foot_height_measurement", config.foot_height_measurement, positive);
  node.optional("swing_noise_factor", config.swing_noise_factor, NumberCheck::nonNegative());
  node.optional("initial_position_sigma", config.initial_position_sigma, positive);
  node.optional("initial_velocity_sigma", config.initial_velocity_sigma, positive);
  node.optional("initial_foot_sigma", config.initial_foot_sigma, positive);
}

void validate(const BaseKalmanFilterConfig& c, const char* prefix) {
  const std::string p = std::string(prefix) + ".";
  requirePositive(c.base_position_process, p + "base_position_process");
  requirePositive(c.base_velocity_process, p + "base_velocity_process");
  requirePositive(c.foot_position_process, p + "foot_position_process");
  requirePositive(c.foot_position_measurement, p + "foot_position_measurement");
  requirePositive(c.foot_velocity_measurement, p + "foot_velocity_measurement");
  requirePositive(c.foot_height_measurement, p + "foot_height_measurement");
  require(std::isfinite(c.swing_noise_factor) && c.swing_noise_factor >= 0.0,
          p + "swing_noise_factor", "a finite number >= 0", c.swing_noise_factor);
  requirePositive(c.initial_position_sigma, p + "initial_position_sigma");
  requirePositive(c.initial_velocity_sigma, p + "initial_velocity_sigma");
  requirePositive(c.initial_foot_sigma, p + "initial_foot_sigma");
}

BaseKalmanFilter::BaseKalmanFilter(int feet, const BaseKalmanFilterConfig& config)
    : config_(config), feet_(feet) {
  require(feet >= 1 && feet <= 64, "BaseKalmanFilter feet", "a number of feet in 1..64", feet);
  validate(config_);
  const Eigen::Index n = 6 + 3 * feet, m = 7 * feet;
  x_ = Eigen::VectorXd::Zero(n);
  x_saved_ = x_;
  P_ = Eigen::MatrixXd::Identity(n, n);
  P_saved_ = P_;
  A_ = Eigen::MatrixXd::Identity(n, n);
  Q_ = Eigen::MatrixXd::Zero(n, n);
  AP_ = Eigen::MatrixXd::Zero(n, n);
  // C: r_i = p_i - p_b (rows 3i), v_b (rows 3n + 3i), h_i = e_z' p_i (row 6n + i).
  C_ = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < feet; ++i) {
    C_.block<3, 3>(3 * i, 0) = -Eigen::Matrix3d::Identity();
    C_.block<3, 3>(3 * i, 6 + 3 * i) = Eigen::Matrix3d::Identity();
    C_.block<3, 3>(3 * feet + 3 * i, 3) = Eigen::Matrix3d::Identity();
    C_(6 * feet + i, 6 + 3 * i + 2) = 1.0;
  }
  y_ = Eigen::VectorXd::Zero(m);
  innovation_ = Eigen::VectorXd::Zero(m);
  r_ = Eigen::VectorXd::Zero(m);
  S_ = Eigen::MatrixXd::Zero(m, m);
  PCt_ = Eigen::MatrixXd::Zero(n, m);
  K_ = Eigen::MatrixXd::Zero(n, m);
  Kt_ = Eigen::MatrixXd::Zero(m, n);
  // The factor's storage for an M x M matrix (LLT(Index) leaves its status unset, which its
  // move assignment would then read).
  llt_.compute(Eigen::MatrixXd::Identity(m, m));
  work_storage_.assign(static_cast<std::size_t>(work_.size()) * static_cast<std::size_t>(m * m),
                       0.0);
  for (std::size_t w = 0; w < work_.size(); ++w) {
    work_[w] = work_storage_.data() + w * static_cast<std::size_t>(m * m);
  }
  // Per axis a: state p_b(a), v_b(a), p_i(a); measurements r_i(a), v_b(a) of each foot, h_i (z).
  for (int a = 0; a < 3; ++a) {
    std::vector<int>& s = state_axis_[static_cast<std::size_t>(a)];
    std::vector<int>& y = measurement_axis_[static_cast<std::size_t>(a)];
    s = {a, 3 + a};
    for (int i = 0; i < feet; ++i) s.push_back(6 + 3 * i + a);
    for (int i = 0; i < feet; ++i) y.push_back(3 * i + a);
    for (int i = 0; i < feet; ++i) y.push_back(3 * feet + 3 * i + a);
    if (a == 2) {
      for (int i = 0; i < feet; ++i) y.push_back(6 * feet + i);
    }
  }
  reset(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Matrix3Xd::Zero(3, feet));
}

EstimatorStatus BaseKalmanFilter::reset(const Eigen::Vector3d& base_position,
                                        const Eigen::Vector3d& base_velocity,
                                        const Eigen::Ref<const Eigen::Matrix3Xd>& foot_positions) {
  if (foot_positions.cols() != feet_ || !base_position.allFinite() ||
      !base_velocity.allFinite() || !foot_positions.allFinite()) {
    return EstimatorStatus::Failed;
  }
  x_.segment<3>(0) = base_position;
  x_.segment<3>(3) = base_velocity;
  for (int i = 0; i < feet_; ++i) x_.segment<3>(6 + 3 * i) = foot_positions.col(i);
  P_.setZero();
  P_.diagonal().segment<3>(0).setConstant(config_.initial_position_sigma *
                                          config_.initial_position_sigma);
  P_.diagonal().segment<3>(3).setConstant(config_.initial_velocity_sigma *
                                          config_.initial_velocity_sigma);
  P_.diagonal().tail(3 * feet_).setConstant(config_.initial_foot_sigma *
                                            config_.initial_foot_sigma);
  innovation_.setZero();
  return EstimatorStatus::Ok;
}

EstimatorStatus BaseKalmanFilter::update(double dt, const Eigen::Vector3d& acceleration,
                                         const Eigen::Ref<const Eigen::Matrix3Xd>& foot_relative,
                                         const Eigen::Ref<const Eigen::Matrix3Xd>& base_velocity,
                                         const Eigen::Ref<const Eigen::VectorXd>& contact,
                                         double ground_height) {
  if (!std::isfinite(dt) || !(dt > 0.0) || !acceleration.allFinite() ||
      foot_relative.cols() != feet_ || base_velocity.cols() != feet_ ||
      contact.size() != feet_ || !foot_relative.allFinite() || !base_velocity.allFinite() ||
      !contact.allFinite() || !std::isfinite(ground_height) || contact.minCoeff() < 0.0 ||
      contact.maxCoeff() > 1.0) {
    return EstimatorStatus::Failed;
  }
  x_saved_ = x_;
  P_saved_ = P_;
  const int n = feet_;

  // Prediction: x- = A x + B u, P- = A P A' + Q.
  x_.segment<3>(0) += dt * x_.segment<3>(3) + (0.5 * dt * dt) * acceleration;
  x_.segment<3>(3) += dt * acceleration;
  A_.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
  Q_.diagonal().segment<3>(0).setConstant(dt * config_.base_position_process);
  Q_.diagonal().segment<3>(3).setConstant(dt * config_.base_velocity_process);
  for (int i = 0; i < n; ++i) {
    const double s = 1.0 + (1.0 - contact(i)) * config_.swing_noise_factor;
    Q_.diagonal().segment<3>(6 + 3 * i).setConstant(dt * config_.foot_position_process * s);
    r_.segment<3>(3 * i).setConstant(config_.foot_position_measurement * s);
    r_.segment<3>(3 * n + 3 * i).setConstant(config_.foot_velocity_measurement * s);
    r_(6 * n + i) = config_.foot_height_measurement * s;
    // Measurements y.
    y_.segment<3>(3 * i) = foot_relative.col(i);
    y_.segment<3>(3 * n + 3 * i) = base_velocity.col(i);
    y_(6 * n + i) =
        contact(i) * ground_height + (1.0 - contact(i)) * x_(6 + 3 * i + 2);
  }
  // Per axis (its state indices s, measurement indices y; the other entries stay 0):
  // P = A P A' + Q, PC' = P C', S = C PC'.
  for (std::size_t a = 0; a < 3; ++a) {
    const std::vector<int>& s = state_axis_[a];
    const std::vector<int>& y = measurement_axis_[a];
    const Block Pa = gather(P_, s, s, work_[0]);
    const Block Aa = gather(A_, s, s, work_[1]);
    const Block Ca = gather(C_, y, s, work_[2]);
    Block APa(work_[3], Pa.rows(), Pa.cols());
    Block Pp(work_[4], Pa.rows(), Pa.cols());
    Block PCta(work_[5], Pa.rows(), Ca.rows());
    Block Sa(work_[6], Ca.rows(), Ca.rows());
    blockProduct(Aa, Pa, Pa.rows(), 1.0, false, APa);              // AP = A P
    blockProduct(APa, Aa.transpose(), Pa.rows(), 1.0, false, Pp);  // P = AP A'
    for (Eigen::Index i = 0; i < Pp.rows(); ++i) {                // P += Q (diagonal)
      Pp(i, i) += Q_(s[static_cast<std::size_t>(i)], s[static_cast<std::size_t>(i)]);
    }
    blockProduct(Pp, Ca.transpose(), Pp.rows(), 1.0, false, PCta);  // PC' = P C'
    blockProduct(Ca, PCta, Pp.rows(), 1.0, false, Sa);             // S = C PC'
    scatter(Pp, s, s, P_);
    scatter(PCta, s, y, PCt_);
    scatter(Sa, y, y, S_);
  }
  S_.diagonal() += r_;
  llt_.compute(S_);
  if (llt_.info() != Eigen::Success) {
    x_ = x_saved_;
    P_ = P_saved_;
    return EstimatorStatus::Failed;
  }
  Kt_ = PCt_.transpose();
  llt_.solveInPlace(Kt_);
  K_ = Kt_.transpose();
  innovation_ = y_;
  innovation_.noalias() -= C_ * x_;
  x_.noalias() += K_ * innovation_;
  // Joseph form P+ = (I - K C) P- (I - K C)' + K R K' per axis, then symmetrised against
  // round-off.
  for (std::size_t a = 0; a < 3; ++a) {
    const std::vector<int>& s = state_axis_[a];
    const std::vector<int>& y = measurement_axis_[a];
    const Block Pa = gather(P_, s, s, work_[0]);
    const Block Ka = gather(K_, s, y, work_[1]);
    const Block Ca = gather(C_, y, s, work_[2]);
    Block ikc(work_[3], Pa.rows(), Pa.cols());
    ikc.setIdentity();
    Block APa(work_[4], Pa.rows(), Pa.cols());
    Block Pp(work_[5], Pa.rows(), Pa.cols());
    const Eigen::Index m = Ka.cols();
    const auto KR = [&](Eigen::Index i, Eigen::Index k) {  // K R (R diagonal)
      return Ka(i, k) * r_(y[static_cast<std::size_t>(k)]);
    };
    blockProduct(Ka, Ca, m, -1.0, true, ikc);                       // I - K C
    blockProduct(ikc, Pa, Pa.rows(), 1.0, false, APa);              // AP = (I - K C) P-
    blockProduct(APa, ikc.transpose(), Pa.rows(), 1.0, false, Pp);  // P = AP (I - K C)'
    blockProduct(KR, Ka.transpose(), m, 1.0, true, Pp);             // P += K R K'
    scatter(Pp, s, s, P_);
  }
  AP_ = P_.transpose();
  P_ = 0.5 * (P_ + AP_);

  if (!x_.allFinite() || !P_.allFinite()) {
    x_ = x_saved_;
    P_ = P_saved_;
    return EstimatorStatus::Failed;
  }
  return EstimatorStatus::Ok;
}

}  // namespace walk
