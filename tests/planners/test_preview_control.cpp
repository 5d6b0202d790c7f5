// Preview control: the published gains, the Riccati solution, the backward recursion of the
// preview sum, tracking of a ZMP step pattern, and allocation-free evaluation.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "walk/core/error.hpp"
#include "walk/models/cart_table.hpp"
#include "walk/planners/preview_control.hpp"

// Heap allocations of the whole process (malloc interposed), so that Eigen's are seen too.
#include "support/allocation_counter.hpp"

namespace {

walk::CartTableModel referenceModel() {
  walk::CartTableConfig config;
  config.com_height = 0.814;
  config.sample_period = 0.005;
  config.gravity = 9.81;
  return walk::CartTableModel(config);
}

walk::PreviewControlConfig referenceWeights(int samples) {
  walk::PreviewControlConfig config;
  config.qe = 1.0;
  config.r = 1e-6;
  config.qx.setZero();
  config.preview_samples = samples;
  return config;
}

// Kajita's published numbers for T = 5 ms, z_c = 0.814 m, Qe = 1, R = 1e-6, g = 9.81.
TEST(PreviewGains, MatchPublishedValues) {
  const walk::PreviewGains gains =
      walk::computePreviewGains(referenceModel(), referenceWeights(320));
  auto near = [](double got, double want) { return std::abs(std::abs(got) - want) / want; };
  EXPECT_LE(near(gains.integral, 618.6), 1e-3) << gains.integral;
  EXPECT_LE(near(gains.state(0), 72711.0), 1e-3) << gains.state(0);
  EXPECT_LE(near(gains.state(1), 21547.0), 1e-3) << gains.state(1);
  EXPECT_LE(near(gains.state(2), 177.0), 1e-3) << gains.state(2);
  // Sign convention u = -K_e sum e - K_x s - sum K_d p_ref: all positive, K_d(1) = -K_e.
  EXPECT_GT(gains.integral, 0.0);
  EXPECT_GT(gains.state.minCoeff(), 0.0);
  EXPECT_NEAR(gains.preview(0), -gains.integral, 1e-9 * gains.integral);
  // The closed loop is stable.
  EXPECT_LT(gains.closed_loop_poles_abs.maxCoeff(), 1.0);
  EXPECT_LE(gains.riccati_residual, 1e-10);
  std::printf("K_e = %.4f, K_x = [%.3f, %.3f, %.4f], DARE residual %.2g, %d doubling steps\n",
              gains.integral, gains.state(0), gains.state(1), gains.state(2),
              gains.riccati_residual, gains.riccati_iterations);
}

// The doubling solution equals the limit of the plain Riccati difference equation.
TEST(PreviewGains, DoublingMatchesRiccatiIteration) {
  const walk::CartTableModel model = referenceModel();
  const walk::PreviewGains gains = walk::computePreviewGains(model, referenceWeights(320));
  Eigen::Matrix4d at = Eigen::Matrix4d::Zero();
  at(0, 0) = 1.0;
  at.block<1, 3>(0, 1) = model.C() * model.A();
  at.block<3, 3>(1, 1) = model.A();
  Eigen::Vector4d bt;
  bt << model.C().dot(model.B()), model.B();
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = 1.0;
  const double r = 1e-6;
  Eigen::Matrix4d p = q;
  for (int it = 0; it < 20000; ++it) {
    const Eigen::RowVector4d bpa = bt.transpose() * p * at;
    const Eigen::Matrix4d next =
        q + at.transpose() * p * at - bpa.transpose() * bpa / (r + bt.dot(p * bt));
    p = 0.5 * (next + next.transpose());  // keep P symmetric against round-off drift
  }
  const double scale = p.cwiseAbs().maxCoeff();
  EXPECT_LE((p - gains.riccati).cwiseAbs().maxCoeff() / scale, 1e-9);
  // And a non-zero Qx changes the solution but keeps the residual small.
  walk::PreviewControlConfig weighted = referenceWeights(100);
  weighted.qx = Eigen::Vector3d(1.0, 0.1, 0.01);
  const walk::PreviewGains other = walk::computePreviewGains(model, weighted);
  EXPECT_LE(other.riccati_residual, 1e-10);
  EXPECT_GT((other.riccati - gains.riccati).cwiseAbs().maxCoeff(), 1e-3 * scale);
}

TEST(PreviewGains, RejectsInvalidWeights) {
  const walk::CartTableModel model = referenceModel();
  auto expectError = [&](walk::PreviewControlConfig c, const char* key) {
    try {
      walk::computePreviewGains(model, c);
      ADD_FAILURE() << "no error for " << key;
    } catch (const walk::Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  walk::PreviewControlConfig c = referenceWeights(10);
  c.qe = 0.0;
  expectError(c, "qe");
  c = referenceWeights(10);
  c.r = -1.0;
  expectError(c, "r:");
  c = referenceWeights(10);
  c.qx(1) = NAN;
  expectError(c, "qx[1]");
  c = referenceWeights(0);
  expectError(c, "preview_samples");
}

// Pattern of lateral +-0.1 m ZMP steps every 0.8 s after 2 s of standing, then standing again.
struct StepPattern {
  Eigen::VectorXd reference;
  std::vector<int> jumps;  // sample indices where the reference jumps
};

StepPattern lateralSteps(double period) {
  const int stand = static_cast<int>(std::lround(2.0 / period));
  const int step = static_cast<int>(std::lround(0.8 / period));
  const int steps = 10;
  const int n = stand + steps * step + stand;
  StepPattern pattern;
  pattern.reference = Eigen::VectorXd::Zero(n);
  for (int s = 0; s < steps; ++s) {
    pattern.jumps.push_back(stand + s * step);
    pattern.reference.segment(stand + s * step, step).setConstant(s % 2 == 0 ? 0.1 : -0.1);
  }
  pattern.jumps.push_back(stand + steps * step);
  return pattern;
}

struct Tracked {
  Eigen::Matrix3Xd states;
  Eigen::VectorXd zmp;
  Eigen::VectorXd jerk;
};

Tracked run(const walk::PreviewController& controller, const Eigen::VectorXd& reference) {
  const Eigen::Index n = reference.size();
  Eigen::VectorXd sums(n);
  controller.previewSums(reference, sums);
  Tracked out{Eigen::Matrix3Xd(3, n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  controller.track(reference, sums, Eigen::Vector3d(reference(0), 0.0, 0.0), out.states, out.zmp,
                   out.jerk);
  return out;
}

double maxErrorAwayFromJumps(const StepPattern& pattern, const Eigen::VectorXd& zmp, int guard) {
  double worst = 0.0;
  for (Eigen::Index k = 0; k < zmp.size(); ++k) {
    bool near_jump = false;
    for (int j : pattern.jumps) near_jump = near_jump || std::abs(k - j) <= guard;
    if (!near_jump) worst = std::max(worst, std::abs(zmp(k) - pattern.reference(k)));
  }
  return worst;
}

TEST(PreviewControl, TracksLateralStepsAndImprovesWithPreview) {
  const walk::CartTableModel model = referenceModel();
  const StepPattern pattern = lateralSteps(model.samplePeriod());
  const int guard = static_cast<int>(std::lround(0.2 / model.samplePeriod()));
  std::vector<double> errors;
  for (double preview : {0.4, 0.8, 1.0, 1.6}) {
    const int samples = static_cast<int>(std::lround(preview / model.samplePeriod()));
    const walk::PreviewController controller(model, referenceWeights(samples));
    const Tracked out = run(controller, pattern.reference);
    errors.push_back(maxErrorAwayFromJumps(pattern, out.zmp, guard));
    std::printf("preview %.1f s: max ZMP error away from jumps %.4f mm\n", preview,
                1e3 * errors.back());
  }
  EXPECT_LE(errors.back(), 2e-3) << "max ZMP error with 1.6 s preview";
  for (std::size_t i = 1; i < errors.size(); ++i) {
    EXPECT_LT(errors[i], errors[i - 1]) << "preview index " << i;
  }
}

// At the end of a long stand the CoM is at rest over the final reference.
TEST(PreviewControl, EndsAtRestOverTheFinalZmp) {
  const walk::CartTableModel model = referenceModel();
  const walk::PreviewController controller(model, referenceWeights(320));
  StepPattern pattern = lateralSteps(model.samplePeriod());
  // Shift the whole pattern so that the initial and final references differ.
  const Eigen::Index n = pattern.reference.size();
  Eigen::VectorXd reference = pattern.reference;
  reference.tail(n / 2).array() += 0.05;
  const Tracked out = run(controller, reference);
  EXPECT_NEAR(out.states(0, n - 1), reference(n - 1), 1e-3);
  EXPECT_NEAR(out.states(1, n - 1), 0.0, 1e-3);
  EXPECT_NEAR(out.states(2, n - 1), 0.0, 1e-2);
}

// The backward recursion equals the direct sum over the horizon (1e-9 relative), for horizons
// shorter and longer than the reference.
TEST(PreviewControl, RecursionEqualsDirectSum) {
  const walk::CartTableModel model = referenceModel();
  const StepPattern pattern = lateralSteps(model.samplePeriod());
  Eigen::VectorXd reference = pattern.reference;
  for (Eigen::Index k = 0; k < reference.size(); ++k) {
    reference(k) += 0.03 * std::sin(0.013 * static_cast<double>(k)) + 1.5;
  }
  for (int samples : {1, 2, 37, 320, 1000, 5000}) {
    const walk::PreviewController controller(model, referenceWeights(samples));
    Eigen::VectorXd fast(reference.size()), direct(reference.size());
    controller.previewSums(reference, fast);
    controller.previewSumsDirect(reference, direct);
    const double scale = direct.cwiseAbs().maxCoeff();
    EXPECT_LE((fast - direct).cwiseAbs().maxCoeff(), 1e-9 * scale) << "N = " << samples;
  }
}

// The two-axis evaluation equals the one-axis one on each axis.
TEST(PreviewControl, TwoAxesAtOnceEqualOneAxisEach) {
  const walk::CartTableModel model = referenceModel();
  const walk::PreviewController controller(model, referenceWeights(320));
  const StepPattern pattern = lateralSteps(model.samplePeriod());
  const Eigen::Index n = pattern.reference.size();
  Eigen::Matrix2Xd reference(2, n);
  reference.row(0) = Eigen::VectorXd::LinSpaced(n, 0.0, 3.0).transpose();
  reference.row(1) = pattern.reference.transpose();
  Eigen::Matrix2Xd sums(2, n), zmp(2, n), jerk(2, n);
  Eigen::Matrix3Xd states_x(3, n), states_y(3, n);
  controller.previewSumsXY(reference, sums);
  Eigen::Matrix<double, 3, 2> initial = Eigen::Matrix<double, 3, 2>::Zero();
  initial(1, 0) = 0.01;
  controller.trackXY(reference, sums, initial, states_x, states_y, zmp, jerk);
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::VectorXd ref = reference.row(axis).transpose();
    Eigen::VectorXd s(n), p(n), u(n);
    Eigen::Matrix3Xd states(3, n);
    controller.previewSums(ref, s);
    controller.track(ref, s, initial.col(axis), states, p, u);
    EXPECT_LE((s - sums.row(axis).transpose()).cwiseAbs().maxCoeff(), 1e-9) << axis;
    EXPECT_LE((p - zmp.row(axis).transpose()).cwiseAbs().maxCoeff(), 1e-12) << axis;
    EXPECT_LE((states - (axis == 0 ? states_x : states_y)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// previewSums() and track() allocate nothing.
TEST(PreviewControl, EvaluationAllocatesNothing) {
  const walk::CartTableModel model = referenceModel();
  const walk::PreviewController controller(model, referenceWeights(320));
  const StepPattern pattern = lateralSteps(model.samplePeriod());
  const Eigen::Index n = pattern.reference.size();
  Eigen::VectorXd sums(n), zmp(n), jerk(n);
  Eigen::Matrix3Xd states(3, n);
  walk::test::AllocationCounter counter;
  controller.previewSums(pattern.reference, sums);
  controller.track(pattern.reference, sums, Eigen::Vector3d::Zero(), states, zmp, jerk);
  const long allocations = counter.count();
  EXPECT_EQ(allocations, 0);
  // The counter itself works.
  walk::test::AllocationCounter counter2;
  std::vector<double>* probe = new std::vector<double>(100);
  const long allocations2 = counter2.count();
  delete probe;
  EXPECT_GE(allocations2, 1);
}

}  // namespace
