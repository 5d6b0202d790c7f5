// DCM planner: the backward recursion, continuous double support, the CoM by forward
// integration, against the LIPM closed forms and finite differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "walk/models/dcm_model.hpp"
#include "walk/planners/dcm_planner.hpp"
#include "walk/planners/footstep_plan.hpp"

namespace {

using walk::DcmPlanner;

// Each end-of-step DCM equals the next step's initial DCM, and the closed-form evolution with
// the segment's constant ZMP takes its initial DCM to its end-of-step DCM.
TEST(DcmPlanner, EndOfStepDcmIsTheNextInitialDcm) {
  const DcmPlanner planner(walk::defaultFootstepPlan());
  const auto& seg = planner.segments();
  ASSERT_EQ(seg.size(), walk::defaultFootstepPlan().steps.size() + 2);
  for (std::size_t j = 0; j + 1 < seg.size(); ++j) {
    EXPECT_LT((seg[j].dcm_end - seg[j + 1].dcm_start).norm(), 1e-15) << j;
    EXPECT_NEAR(seg[j].end, seg[j + 1].start, 1e-15);
    walk::DcmState s;
    s.dcm = seg[j].dcm_start;
    const walk::DcmState e = planner.model().evolve(s, seg[j].zmp, seg[j].end - seg[j].start);
    EXPECT_LT((e.dcm - seg[j].dcm_end).norm(), 1e-12) << j;
    // Mid single support (j = 1..n) the reference is the closed-form evolution.
    if (j >= 1) {
      const double mid = 0.5 * (seg[j].start + seg[j].end);
      EXPECT_LT((planner.dcmAt(mid) - planner.model().evolve(s, seg[j].zmp, mid - seg[j].start).dcm)
                    .norm(),
                1e-12)
          << j;
    }
  }
  // Starts at rest over the initial feet, ends at rest over the final feet.
  const auto plan = walk::defaultFootstepPlan();
  const Eigen::Vector2d start = 0.5 * (plan.initial_right.position + plan.initial_left.position);
  EXPECT_LT((seg.front().dcm_start - start).norm(), 1e-15);
  EXPECT_LT((seg.front().zmp - start).norm(), 1e-3);  // virtual ZMP of the first segment
  Eigen::Vector2d rate;
  EXPECT_LT((planner.dcmAt(planner.schedule().duration(), &rate) - seg.back().zmp).norm(), 1e-15);
  EXPECT_LT(rate.norm(), 1e-15);
}

// The ZMP p = xi - xid / w is continuous at every double-support boundary (no jump at
// hand-over), and equals the stance-foot centre in single support.
TEST(DcmPlanner, ContinuousDoubleSupport) {
  const DcmPlanner planner(walk::defaultFootstepPlan());
  const double w = planner.model().omega();
  auto zmp = [&](double t) {
    Eigen::Vector2d rate;
    const Eigen::Vector2d xi = planner.dcmAt(t, &rate);
    return Eigen::Vector2d(xi - rate / w);
  };
  const double eps = 1e-9;
  for (const auto& tr : planner.transitions()) {
    for (double t : {tr.start, tr.start + tr.duration}) {
      EXPECT_LT((zmp(t + eps) - zmp(t - eps)).norm(), 1e-6) << t;
      EXPECT_LT((planner.dcmAt(t + eps) - planner.dcmAt(t - eps)).norm(), 1e-6) << t;
    }
  }
  for (const auto& phase : planner.schedule().phases()) {
    if (phase.swing < 0) continue;
    for (double s : {0.0, 0.3, 0.7, 1.0}) {
      EXPECT_LT((zmp(phase.start + s * phase.duration) - phase.zmp_start).norm(), 1e-9);
    }
  }
}

// The sampled CoM obeys the LIPM: the second difference of the position equals
// w^2 (x - p_ref) (an independent check of the forward integration), and xd = -w (x - xi).
TEST(DcmPlanner, ComSatisfiesTheLipm) {
  DcmPlanner planner(walk::defaultFootstepPlan());
  planner.generate();
  const auto& p = planner.pattern();
  const double T = planner.plan().sample_period;
  const double w = planner.model().omega();
  double worst = 0.0;
  for (Eigen::Index k = 1; k + 1 < p.size(); ++k) {
    const Eigen::Vector2d acc_fd =
        (p.com_position.col(k + 1).head<2>() - 2.0 * p.com_position.col(k).head<2>() +
         p.com_position.col(k - 1).head<2>()) /
        (T * T);
    const Eigen::Vector2d lipm = w * w * (p.com_position.col(k).head<2>() - p.zmp_reference.col(k));
    worst = std::max(worst, (acc_fd - lipm).norm());
    ASSERT_LT((p.com_velocity.col(k).head<2>() +
               w * (p.com_position.col(k).head<2>() - planner.dcm().col(k)))
                  .norm(),
              1e-12);
  }
  // O(T^2) error of the second difference against a continuous ZMP with bounded rate.
  EXPECT_LT(worst, 0.05);
}

// Moving the plan moves the pattern: translation and rotation invariance.
TEST(DcmPlanner, InvariantToRigidMotionsOfThePlan) {
  const auto plan = walk::defaultFootstepPlan();
  const Eigen::Vector2d offset(1000.0, -250.0);
  const double angle = 1.1;
  DcmPlanner a(plan);
  DcmPlanner b(walk::transformed(plan, offset, angle));
  a.generate();
  b.generate();
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(angle).toRotationMatrix();
  double worst = 0.0;
  for (Eigen::Index k = 0; k < a.pattern().size(); ++k) {
    const Eigen::Vector2d moved = rot * a.pattern().com_position.col(k).head<2>() + offset;
    worst = std::max(worst, (moved - b.pattern().com_position.col(k).head<2>()).norm());
  }
  EXPECT_LT(worst, 1e-9 * 1000.0);
}

}  // namespace
