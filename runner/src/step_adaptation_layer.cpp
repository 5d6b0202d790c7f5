#include "walk/runner/step_adaptation_layer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"

namespace walk::runner {

void load(const ConfigNode& node, StepAdaptationConfig& config) {
  if (node.isNull()) return;
  node.optional("enabled", config.enabled);
  node.optional("ankle_fraction", config.ankle_fraction, NumberCheck::between(0.0, 1.0));
  node.optional("freeze_time", config.freeze_time, NumberCheck::between(0.0, 10.0));
  node.optional("target_filter", config.target_filter, NumberCheck::between(0.0, 10.0));
  node.optional("adapt_timing", config.adapt_timing);
  node.optional("step_time", config.step_time, NumberCheck::between(1e-3, 10.0));
  node.optional("max_speedup", config.max_speedup, NumberCheck::between(1.0, 10.0));
  node.optional("max_step_length", config.max_step_length, NumberCheck::between(1e-3, 5.0));
  node.optional("min_step_width", config.min_step_width, NumberCheck::between(0.0, 5.0));
  node.optional("com_tolerance", config.com_tolerance, NumberCheck::between(0.0, 1.0));
  node.optional("capture_steps", config.capture_steps, NumberCheck::between(1, CapturePoint::kMaxSteps));
}

namespace {

const char* const kKey = "controller.config.step_adaptation";

CapturePointConfig capturePointConfig(const StepAdaptationConfig& c, const FootstepPlan& plan,
                                      double sole_length, double sole_width) {
  if (!(c.ankle_fraction >= 0.0 && c.ankle_fraction <= 1.0)) {
    throw Error(std::string(kKey) + ".ankle_fraction: expected a number in [0, 1], got " +
                std::to_string(c.ankle_fraction));
  }
  if (!(c.com_tolerance >= 0.0 && c.com_tolerance <= 1.0)) {
    throw Error(std::string(kKey) + ".com_tolerance: expected a number in [0, 1], got " +
                std::to_string(c.com_tolerance));
  }
  if (!(c.min_step_width < c.max_step_length)) {
    throw Error(std::string(kKey) + ".min_step_width: must be less than max_step_length (" +
                std::to_string(c.max_step_length) + " m), got " + std::to_string(c.min_step_width));
  }
  CapturePointConfig cp;
  cp.com_height = plan.com_height;
  cp.gravity = plan.gravity;
  cp.sole_length = sole_length;
  cp.sole_width = sole_width;
  cp.max_step_length = c.max_step_length;
  cp.step_time = plan.timing.single_support + plan.timing.double_support;
  cp.max_steps = c.capture_steps;
  cp.min_step_width = c.min_step_width;
  cp.reach_vertices = 32;
  return cp;
}

CapturePoint makeCapturePoint(const StepAdaptationConfig& c, const FootstepPlan& plan,
                              double sole_length, double sole_width) {
  const CapturePointConfig cp = capturePointConfig(c, plan, sole_length, sole_width);
  try {
    return CapturePoint(cp);
  } catch (const Error& e) {
    throw Error(std::string(kKey) + ": " + e.what());
  }
}

// Convex hull of two convex regions (Andrew's monotone chain over their vertices; fixed
// storage, no allocation).
CaptureRegion convexHull(const CaptureRegion& a, const CaptureRegion& b) {
  using Point = Eigen::Vector2d;
  constexpr int kMax = 16;
  std::array<Point, kMax> points;
  int n = 0;
  for (const CaptureRegion* r : {&a, &b}) {
    for (int i = 0; i < r->size() && n < kMax; ++i) {
      points[static_cast<std::size_t>(n++)] = r->vertex(i);
    }
  }
  std::sort(points.begin(), points.begin() + n, [](const Point& p, const Point& q) {
    return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
  });
  const auto turn = [](const Point& o, const Point& p, const Point& q) {
    return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x());
  };
  Eigen::Matrix<double, 2, Eigen::Dynamic, Eigen::ColMajor, 2, 2 * kMax> hull(2, 2 * kMax);
  int k = 0;
  const auto add = [&](int i, int lower) {
    const Point& p = points[static_cast<std::size_t>(i)];
    while (k >= lower && turn(hull.col(k - 2), hull.col(k - 1), p) <= 0.0) --k;
    hull.col(k++) = p;
  };
  for (int i = 0; i < n; ++i) add(i, 2);  // lower chain
  for (int i = n - 2, lower = k + 1; i >= 0; --i) add(i, lower);  // upper chain
  if (k > 1) --k;  // the last point repeats the first
  return CaptureRegion::fromCounterClockwise(hull.leftCols(k));
}

}  // namespace

StepAdaptationLayer::StepAdaptationLayer(const StepAdaptationConfig& config,
                                         const FootstepPlan& plan, double sole_length,
                                         double sole_width)
    : config_(config), capture_(makeCapturePoint(config, plan, sole_length, sole_width)) {
  omega_ = capture_.omega();
  double_support_ = plan.timing.double_support;
  const Eigen::Vector2d half =
      0.5 * config.ankle_fraction * Eigen::Vector2d(sole_length, sole_width);
  ankle_ = CaptureRegion::rectangle(-half, half);
  reset();
}

void StepAdaptationLayer::reset() {
  o_xi_.setZero();
  o_c_.setZero();
  for (auto& s : shift_) s.setZero();
  for (auto& z : ankle_zmp_) z.setZero();
  target_.setZero();
  swing_step_ = -1;
  active_ = false;
  reanchors_ = 0;
  clock_ = 0.0;
  advance_ = 0.0;
  deadline_ = -1.0;
  recover_ = -1;
  second_ = false;
  transfer_active_ = false;
  landing_ = AdaptedLanding{};
}

void StepAdaptationLayer::update(const SchedulePhase& phase, double t, double dt,
                                 const Eigen::Vector2d& com, const Eigen::Vector2d& dcm,
                                 const std::array<Eigen::Vector2d, 2>& soles,
                                 const std::array<bool, 2>& in_contact, StabilizerReference& reference,
                                 std::vector<Eigen::Isometry3d>& sole_targets) {
  // ZMP offset: the shift (and the ankle's ZMP offset) of the feet under the pattern's ZMP.
  const auto zmpOffset = [&]() -> Eigen::Vector2d {
    if (phase.swing >= 0) {
      const auto st = static_cast<std::size_t>(1 - phase.swing);
      return shift_[st] + ankle_zmp_[st];
    }
    const Eigen::Vector2d r = phase.feet[0].position, l = phase.feet[1].position;
    const double len2 = (l - r).squaredNorm();
    const double lambda =
        len2 > 1e-12 ? std::clamp((reference.zmp - r).dot(l - r) / len2, 0.0, 1.0) : 0.5;
    return (1.0 - lambda) * (shift_[0] + ankle_zmp_[0]) + lambda * (shift_[1] + ankle_zmp_[1]);
  };
  Eigen::Vector2d o_p = zmpOffset();
  double rate = 1.0;

  // After an adapted swing, the landed foot's shift is where it landed (estimated sole).
  if (phase.swing < 0 && landed_ >= 0) {
    const auto k = static_cast<std::size_t>(landed_);
    if (in_contact[k] && soles[k].allFinite()) {
      shift_[k] = soles[k] - phase.feet[k].position;
      target_ = shift_[k];
      landed_ = -1;
    }
  }

  // The weight transfer after an adapted swing: re-planned from the estimate when the planned
  // transfer would not leave the DCM where the new stance foot's ankle can hold it.
  if (phase.swing < 0 && recover_ >= 0 && phase.step >= 0 && dcm.allFinite() && com.allFinite()) {
    const auto nw = static_cast<std::size_t>(recover_), od = 1 - nw;
    const double t_l = phase.start + phase.duration - t;
    if (t_l > 1e-6) {
      const Eigen::Vector2d old_sole = phase.feet[od].position + shift_[od];
      const Eigen::Vector2d new_sole = phase.feet[nw].position + shift_[nw];
      const Eigen::Vector2d drift =
          in_contact[od] && soles[od].allFinite() ? Eigen::Vector2d(soles[od] - old_sole)
                                                  : Eigen::Vector2d::Zero();
      const Eigen::Vector2d dcm_p = dcm - drift, com_p = com - drift;
      const Eigen::Rotation2Dd Rn(phase.feet[nw].yaw);
      // The pattern's DCM at the end of the transfer (its ZMP linear to zmp_end).
      const double g = std::exp(omega_ * t_l);
      const Eigen::Vector2d v_pat = (phase.zmp_end - reference.zmp) / t_l;
      const Eigen::Vector2d xi_end =
          phase.zmp_end + v_pat / omega_ + (reference.dcm - reference.zmp - v_pat / omega_) * g;
      if (!transfer_active_) {
        // The estimated DCM at the end of the planned transfer (the re-planned ZMP linear to
        // the new stance foot's), from the pattern's translated by the new foot's shift.
        const Eigen::Vector2d p_now = reference.zmp + o_p;
        const Eigen::Vector2d p_end = phase.zmp_end + shift_[nw] + ankle_zmp_[nw];
        const Eigen::Vector2d v = (p_end - p_now) / t_l;
        const Eigen::Vector2d xi = p_end + v / omega_ + (dcm_p - p_now - v / omega_) * g;
        transfer_active_ = !ankle_.contains(Rn.inverse() * (xi - xi_end - shift_[nw]), 1e-9);
      }
      if (transfer_active_) {
        // Rest at the end: the new foot's shift plus its ankle's share z towards the DCM
        // offset; the ZMP held constant until then, inside the hull of both feet's A.
        const Eigen::Vector2d z =
            Rn * ankle_.closestPoint(Rn.inverse() * (dcm_p - reference.dcm - shift_[nw]));
        const Eigen::Vector2d rest = xi_end + shift_[nw] + z;
        const Eigen::Vector2d hold = (dcm_p * g - rest) / (g - 1.0);
        const CaptureRegion support =
            convexHull(ankle_.transformed(phase.feet[od].yaw, old_sole),
                       ankle_.transformed(phase.feet[nw].yaw, new_sole));
        o_xi_ = dcm_p - reference.dcm;
        o_c_ = com_p - reference.com_position.head<2>();
        o_p = support.closestPoint(hold) - reference.zmp;
        ankle_zmp_[nw] = z;
        ++reanchors_;
      }
    }
  }

  if (phase.swing >= 0) {
    const auto sw = static_cast<std::size_t>(phase.swing);
    const auto st = 1 - sw;
    const Eigen::Vector2d D = shift_[st];
    if (phase.step != swing_step_) {  // a new swing: the translated plan by default
      swing_step_ = phase.step;
      target_ = D;
      ankle_zmp_[sw].setZero();
      active_ = false;
      deadline_ = -1.0;
      landed_ = -1;
      second_ = recover_ >= 0;  // the step after an adapted one
      transfer_active_ = false;
      recover_ = -1;
      // The rest of the plan translated by the stance foot's shift: no transient of its own
      // (what the robot still deviates from it is the stabilizer's, or the next re-plan's).
      o_p = zmpOffset();
      o_xi_ = o_p;
    }
    // Time left in the swing: in pattern time, and in real time (an earlier touch-down).
    const double t_left = std::max(0.0, phase.start + phase.duration - t);
    double t_r = deadline_ >= 0.0 ? std::max(0.0, deadline_ - clock_) : t_left;
    if (t_r > config_.freeze_time) {
      const Eigen::Vector2d stance = phase.feet[st].position + D;
      // The estimated CoM and DCM relative to the estimated stance sole, moved onto the
      // planned one (the estimate's odometry drift moves the CoM and the soles alike).
      const Eigen::Vector2d drift =
          in_contact[st] && soles[st].allFinite() ? Eigen::Vector2d(soles[st] - stance)
                                                  : Eigen::Vector2d::Zero();
      const Eigen::Vector2d dcm_p = dcm - drift, com_p = com - drift;
      const double yaw = phase.feet[st].yaw;
      const Eigen::Rotation2Dd R(yaw);
      // Re-plan from the estimated state when the ankle cannot hold the DCM error: the ZMP
      // that would hold it still leaves A.
      if (dcm.allFinite() && com.allFinite()) {
        const Eigen::Vector2d e = dcm_p - (reference.dcm + o_xi_);
        const Eigen::Vector2d u = R.inverse() * (reference.zmp + o_p + e - stance);
        // Or when the estimated CoM left the re-planned one by more than com_tolerance (the
        // ankle holds the DCM, but the walk would stop on the tracking limit).
        const bool com_off =
            config_.com_tolerance > 0.0 &&
            (com_p - reference.com_position.head<2>() - o_c_).norm() > config_.com_tolerance;
        // Once re-planned, the plan follows the estimate until the landing is frozen.
        if (active_ || !ankle_.contains(u, 1e-9) || com_off) {
          const double earliest = std::max(config_.step_time, t_left / config_.max_speedup);
          if (!active_ && (config_.adapt_timing || second_) && t_left > earliest) {
            deadline_ = clock_ + earliest;  // step earlier
            t_r = earliest;
          }
          active_ = true;
          landed_ = phase.swing;
          recover_ = phase.swing;
          o_xi_ = dcm_p - reference.dcm;
          o_c_ = com_p - reference.com_position.head<2>();
          // The ankle's share: the stance ZMP moved towards the DCM offset, inside A.
          const Eigen::Vector2d toward = R.inverse() * (o_xi_ - D);
          ankle_zmp_[st] = R * ankle_.closestPoint(toward);
          o_p = zmpOffset();
          ++reanchors_;
        }
      }
      // Landing shift that brings the DCM offset to rest on the new foot.
      const double T = double_support_;
      const double kappa = omega_ * T / (1.0 - std::exp(-omega_ * T));
      const Eigen::Vector2d z = ankle_zmp_[st];
      // DCM offset at the real touch-down from the pattern's at its own touch-down.
      const Eigen::Vector2d p_total = reference.zmp + o_p, xi_total = reference.dcm + o_xi_;
      const Eigen::Vector2d y_td =
          p_total + (xi_total - p_total) * std::exp(omega_ * t_r) -
          (reference.zmp + (reference.dcm - reference.zmp) * std::exp(omega_ * t_left));
      const Eigen::Vector2d d = z + (y_td - D - z) * kappa;
      Eigen::Vector2d candidate = D + d;
      if (d.squaredNorm() > 1e-18 && dcm.allFinite()) {
        // Inside the N-step capture region of the estimated state, else the reachable set.
        const StanceLeg leg = st == 0 ? StanceLeg::Right : StanceLeg::Left;
        const int n = capture_.config().max_steps;
        const double grow = std::exp(omega_ * t_r);
        const CaptureRegion touchdown =
            capture_.sole().transformed(yaw, stance).scaled(1.0 - grow).translated(grow * dcm_p);
        const CaptureRegion reach = capture_.reach(leg).transformed(yaw, stance);
        const CaptureRegion region = CaptureRegion::intersection(
            CaptureRegion::minkowskiSum(
                touchdown,
                capture_.capturable(n - 1, nextStanceLeg(leg)).scaled(-1.0).transformed(yaw, Eigen::Vector2d::Zero())),
            reach);
        Eigen::Vector2d landing = phase.landing.position + candidate;
        const bool inside = !region.empty() && region.contains(landing, 1e-9);
        if (!inside) landing = region.empty() ? reach.closestPoint(landing) : region.closestPoint(landing);
        candidate = landing - phase.landing.position;
        landing_.step = phase.step;
        landing_.foot = phase.swing;
        landing_.planned = phase.landing.position;
        landing_.target = landing;
        landing_.stance = stance;
        landing_.stance_yaw = yaw;
        landing_.in_capture_region = !region.empty() && region.contains(landing, 1e-6);
      }
      // The landing target follows the candidate through a first-order filter.
      target_ += (candidate - target_) * std::min(1.0, dt / std::max(config_.target_filter, dt));
      // The swing foot moves to its target linearly, arriving freeze_time before touch-down.
      const double remaining = t_r - config_.freeze_time;
      shift_[sw] += (target_ - shift_[sw]) * std::min(1.0, dt / remaining);
    } else {
      shift_[sw] = target_;
    }
    // The pattern clock runs faster until the earlier touch-down.
    if (deadline_ >= 0.0 && t_left > 0.0) {
      rate = t_r > dt ? std::max(1.0, t_left / t_r) : std::max(1.0, t_left / dt);
    }
  }

  // The re-planned references and the shifted sole targets.
  reference.com_position.head<2>() += o_c_;
  reference.com_velocity.head<2>() += omega_ * (o_xi_ - o_c_);
  reference.zmp += o_p;
  reference.dcm += o_xi_;
  for (std::size_t k = 0; k < 2 && k < sole_targets.size(); ++k) {
    sole_targets[k].translation().head<2>() += shift_[k];
  }

  // LIPM response to o_p over the tick (exact for o_p constant over dt).
  const double g = std::exp(omega_ * dt);
  const Eigen::Vector2d a = o_xi_ - o_p;
  o_xi_ = o_p + a * g;
  o_c_ = o_p + 0.5 * a * g + (o_c_ - o_p - 0.5 * a) / g;
  advance_ += (rate - 1.0) * dt;
  clock_ += dt;
}

}  // namespace walk::runner
