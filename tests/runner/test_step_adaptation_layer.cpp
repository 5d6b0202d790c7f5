// The step adaptation layer (step_adaptation_layer.hpp) on an ideal LIPM robot: a point mass
// at the pattern's height whose ZMP is the layer's re-planned reference ZMP on every tick
// (exact LIPM steps), walking the default plan from the `dcm` generator, kicked towards the
// left stance foot in the middle of the third step (the right foot swinging). Properties from
// the LIPM and the layer's limits, not from its outputs: every reference ZMP lies in the ankle's
// share A of the supporting soles (single support) or in the hull of both (double support);
// the swing foot lands towards the kick but never closer than min_step_width to the stance
// foot; the re-planned weight transfer leaves the DCM where the new stance ankle can hold it
// (inside its A, about the pattern's DCM moved by that foot's shift), after the kicked step and
// after the next one. (The residual errors the layer leaves are the stabilizer's, which the
// ideal robot has not: the walk is followed to the step after.)
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/pattern_generator.hpp"
#include "walk/planners/step_schedule.hpp"
#include "walk/runner/step_adaptation_layer.hpp"

namespace walk::runner {
namespace {

struct Box {  // the ankle's share A of a sole, in the sole's frame
  Eigen::Vector2d half;
  bool contains(const Eigen::Vector2d& centre, double yaw, const Eigen::Vector2d& p,
                double tol) const {
    const Eigen::Vector2d u = Eigen::Rotation2Dd(-yaw) * (p - centre);
    return std::abs(u.x()) <= half.x() + tol && std::abs(u.y()) <= half.y() + tol;
  }
};

TEST(StepAdaptationLayer, KickTowardsTheStanceFootOnAnIdealLipm) {
  FootstepPlan plan = defaultFootstepPlan();
  plan.steps.resize(6);
  auto generator = makePatternGenerator("dcm", plan);
  generator->generate();
  const WalkingPattern& pattern = generator->pattern();
  const StepSchedule schedule(plan);
  const StepAdaptationConfig config;  // the defaults
  const double length = plan.sole.length, width = plan.sole.width;
  StepAdaptationLayer layer(config, plan, length, width);
  const Box A{0.5 * config.ankle_fraction * Eigen::Vector2d(length, width)};
  const double w = std::sqrt(plan.gravity / plan.com_height);
  const double dt = plan.sample_period;

  Eigen::Vector2d c = pattern.com_position.col(0).head<2>();
  Eigen::Vector2d xi = generator->dcm().col(0);
  std::vector<Eigen::Isometry3d> targets(2, Eigen::Isometry3d::Identity());
  bool kicked = false;
  int checked_transfers = 0;
  int hint = 0;
  for (Eigen::Index i = 0; i + 1 < pattern.size(); ++i) {
    const double t = static_cast<double>(i) * dt;
    hint = schedule.phaseAt(t, hint);
    const SchedulePhase& phase = schedule.phases()[static_cast<std::size_t>(hint)];
    if (!kicked && t >= 4.0) {  // 0.14 m/s to the left (a 5.8 N s push on the 41 kg biped)
      xi.y() += 0.14 / w;
      kicked = true;
    }
    std::array<Eigen::Vector2d, 2> soles{};
    std::array<bool, 2> contact{};
    for (int k = 0; k < 2; ++k) {
      soles[static_cast<std::size_t>(k)] = phase.feet[k].position + layer.shift(k);
      contact[static_cast<std::size_t>(k)] = phase.swing != k;
    }
    StabilizerReference ref;
    ref.com_position = pattern.com_position.col(i);
    ref.com_velocity = pattern.com_velocity.col(i);
    ref.zmp = pattern.zmp.col(i);
    ref.dcm = generator->dcm().col(i);
    const Eigen::Vector2d pattern_dcm = ref.dcm;
    layer.update(phase, t, dt, c, xi, soles, contact, ref, targets);
    const Eigen::Vector2d p = ref.zmp;

    if (kicked && phase.swing >= 0) {  // the ZMP in the stance ankle's share
      const int st = 1 - phase.swing;
      const Eigen::Vector2d sole = phase.feet[st].position + layer.shift(st);
      EXPECT_TRUE(A.contains(sole, phase.feet[st].yaw, p, 1e-6)) << "t = " << t;
    } else if (kicked) {  // between the feet, within their ankle shares
      const Eigen::Vector2d r = phase.feet[0].position + layer.shift(0);
      const Eigen::Vector2d l = phase.feet[1].position + layer.shift(1);
      const Eigen::Vector2d axis = (l - r).normalized();
      const double along = (p - r).dot(axis);
      const double across = Eigen::Vector2d(-axis.y(), axis.x()).dot(p - r);
      EXPECT_GE(along, -A.half.norm() - 1e-6) << "t = " << t;
      EXPECT_LE(along, (l - r).norm() + A.half.norm() + 1e-6) << "t = " << t;
      EXPECT_LE(std::abs(across), A.half.norm() + 1e-6) << "t = " << t;
    }
    // The end of the transfers after the kicked step (4.6 s to 4.8 s) and after the next one
    // (5.6 s to 5.8 s): the DCM where the new stance ankle holds it, about the pattern's DCM
    // moved by that foot's shift.
    if (phase.swing < 0 && (phase.step == 3 || phase.step == 4) &&
        t + dt >= phase.start + phase.duration - 1e-9) {
      const int st = phase.step == 3 ? 0 : 1;
      ++checked_transfers;
      EXPECT_TRUE(A.contains(pattern_dcm + layer.shift(st), phase.feet[st].yaw, xi, 1e-3))
          << "step " << phase.step << ": DCM offset "
          << (xi - pattern_dcm - layer.shift(st)).transpose();
      // The feet never cross.
      const Eigen::Vector2d r = phase.feet[0].position + layer.shift(0);
      const Eigen::Vector2d l = phase.feet[1].position + layer.shift(1);
      EXPECT_GE(l.y() - r.y(), config.min_step_width - 1e-6);
      // The right foot landed towards the kick.
      if (phase.step == 3) EXPECT_GT(layer.shift(0).y(), 0.02);
    }
    if (phase.step == 5) break;  // the rest is the stabilizer's (the ideal robot has none)
    // Exact LIPM step for the ZMP p held over dt.
    const double g = std::exp(w * dt);
    const Eigen::Vector2d a = xi - p;
    xi = p + a * g;
    c = p + 0.5 * a * g + (c - p - 0.5 * a) / g;
  }
  EXPECT_GE(checked_transfers, 2);  // both transfers reached (their last ticks)
  EXPECT_GT(layer.reanchors(), 0);
}

}  // namespace
}  // namespace walk::runner
