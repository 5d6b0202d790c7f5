// The hip strategy on the LIPM with angular momentum (c_dd = w^2 (c - cmp), an ideal ZMP
// tracker and an ideal trunk): inside the support polygon it is dcm_feedback; when the ZMP
// saturates, the CMP leaves the polygon by the rest of the correction, the robot recovers DCM
// offsets beyond the ZMP range's capturability bound (which dcm_feedback loses), the tilt stays
// within its limit and the trunk returns upright.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stabilizers/lipm_plant.hpp"
#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/error.hpp"
#include "walk/stabilizers/dcm_feedback.hpp"
#include "walk/stabilizers/hip_strategy.hpp"

namespace walk {
namespace {

using test::LipmParams;
using test::PlantState;

HipStrategyConfig config(double max_tilt = 0.5) {
  const LipmParams m;
  HipStrategyConfig c;
  c.dcm.com_height = m.com_height;
  c.dcm.k_p = 3.0;
  c.mass = m.mass;
  c.trunk_inertia = Eigen::Vector2d(1.5, 2.0);
  c.max_tilt = max_tilt;
  return c;
}

struct HipRun {
  double final_dcm_error = 0.0;
  double max_tilt = 0.0;
  double final_tilt = 0.0;
  double max_cmp_outside = 0.0;  // largest distance of the CMP outside the polygon [m]
};

// The loop from the CoM at the reference with a velocity giving the DCM offset xi0.
template <class Stab>
HipRun run(Stab& stab, const Eigen::Vector2d& xi0, double d, double t_end) {
  const LipmParams m;
  SupportPolygon polygon;
  test::squarePolygon(polygon, Eigen::Vector2d::Zero(), d);
  const StabilizerReference ref = test::standingReference(Eigen::Vector2d::Zero(), m.com_height);
  PlantState s;
  s.velocity = xi0 * m.omega();
  StabilizerOutput out;
  HipRun r;
  for (int k = 0; k * stab.controlPeriod() < t_end; ++k) {
    EXPECT_EQ(stab.update(test::plantInput(s, ref, m, s.zmp, &polygon), out), StabilizerStatus::Ok);
    EXPECT_TRUE(polygon.contains(out.zmp, 1e-12));
    test::evolveLipm(s, out.cmp, Eigen::Vector2d::Zero(), m, stab.controlPeriod());
    s.zmp = out.zmp;
    if (out.has_trunk_tilt) r.max_tilt = std::max(r.max_tilt, out.trunk_tilt.cwiseAbs().maxCoeff());
    r.max_cmp_outside = std::max(r.max_cmp_outside, polygon.signedDistance(out.cmp));
  }
  r.final_dcm_error = (s.position + s.velocity / m.omega()).norm();
  r.final_tilt = out.has_trunk_tilt ? out.trunk_tilt.cwiseAbs().maxCoeff() : 0.0;
  return r;
}

TEST(HipStrategy, InsideThePolygonItIsDcmFeedback) {
  HipStrategy hip(config());
  DcmFeedback dcm(config().dcm);
  const HipRun a = run(hip, Eigen::Vector2d(0.02, -0.01), 0.1, 2.0);
  const HipRun b = run(dcm, Eigen::Vector2d(0.02, -0.01), 0.1, 2.0);
  EXPECT_EQ(a.max_tilt, 0.0);
  EXPECT_LE(a.max_cmp_outside, 0.0);
  EXPECT_NEAR(a.final_dcm_error, b.final_dcm_error, 1e-15);
}

TEST(HipStrategy, CmpLeavesThePolygonByTheRestOfTheCorrection) {
  // Trunk at rest, upright: the first tick's CMP is the unclamped ZMP of the DCM law.
  const LipmParams m;
  SupportPolygon polygon;
  test::squarePolygon(polygon, Eigen::Vector2d::Zero(), 0.05);
  HipStrategy hip(config());
  PlantState s;
  s.velocity = Eigen::Vector2d(0.08, -0.03) * m.omega();  // DCM outside the polygon
  StabilizerOutput out;
  ASSERT_EQ(hip.update(test::plantInput(s, test::standingReference(Eigen::Vector2d::Zero(), 0.8),
                                        m, s.zmp, &polygon),
                       out),
            StabilizerStatus::Ok);
  ASSERT_TRUE(out.zmp_clamped);
  EXPECT_LT((out.cmp - out.unclamped_zmp).norm(), 1e-12);
  EXPECT_GT(polygon.signedDistance(out.cmp), 0.05);
  // The trunk pitches forward (+y rotation) for a forward DCM and rolls for a rightward one:
  // after one period it has moved by dt^2 times L_dot / I.
  EXPECT_GT(out.trunk_tilt.y(), 0.0);
  EXPECT_GT(out.trunk_tilt.x(), 0.0);
}

TEST(HipStrategy, PassesTheCapturabilityBoundOfTheAnkleStrategy) {
  const double d = 0.05;
  for (const Eigen::Vector2d dir : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                    Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
    // 1.05 d: lost by DCM feedback (its own test), recovered with the trunk.
    DcmFeedback dcm(config().dcm);
    EXPECT_GT(run(dcm, 1.05 * d * dir, d, 5.0).final_dcm_error, 10.0 * d);
    HipStrategy hip(config());
    const HipRun r = run(hip, 1.05 * d * dir, d, 6.0);
    EXPECT_LT(r.final_dcm_error, 1e-3) << dir.transpose();
    EXPECT_GT(r.max_cmp_outside, 0.0);
    EXPECT_LE(r.max_tilt, 0.5 + 1e-12);
    // And the trunk came back upright.
    EXPECT_LT(r.final_tilt, 0.02) << dir.transpose();
  }
}

TEST(HipStrategy, TiltNeverPassesItsLimit) {
  HipStrategy hip(config(0.1));
  const HipRun r = run(hip, Eigen::Vector2d(0.5, 0.5), 0.05, 1.0);  // hopeless: saturates
  EXPECT_LE(r.max_tilt, 0.1 + 1e-12);
  EXPECT_GE(r.max_tilt, 0.1 - 1e-12);
}

TEST(HipStrategy, NonFiniteInputFailsWithAFiniteOutput) {
  const LipmParams m;
  SupportPolygon polygon;
  test::squarePolygon(polygon, Eigen::Vector2d::Zero(), 0.05);
  HipStrategy hip(config());
  PlantState s;
  StabilizerInput in =
      test::plantInput(s, test::standingReference(Eigen::Vector2d::Zero(), 0.8), m, s.zmp, &polygon);
  in.estimate.com_velocity.x() = std::numeric_limits<double>::quiet_NaN();
  StabilizerOutput out;
  EXPECT_EQ(hip.update(in, out), StabilizerStatus::Failed);
  EXPECT_EQ(out.failure, StabilizerFailure::NonFiniteEstimate);
  EXPECT_TRUE(out.com_position.allFinite() && out.zmp.allFinite() && out.cmp.allFinite() &&
              out.trunk_tilt.allFinite());
}

TEST(HipStrategy, LoadingIsStrictAndNamesTheKey) {
  const std::string good =
      "com_height: 0.8\ngravity: 9.81\ncontrol_period: 0.001\nk_p: 3\nk_i: 0\nintegral_limit: "
      "0.05\nmass: 40\ntrunk_inertia: [1.5, 2]\nreturn_stiffness: 6\nreturn_damping: 5\nmax_tilt: "
      "0.4\n";
  HipStrategyConfig c;
  loadConfig(ConfigFile::parse(good, "hip.yaml").root(), c);
  EXPECT_EQ(c.trunk_inertia.y(), 2.0);
  EXPECT_EQ(c.max_tilt, 0.4);
  for (const auto& [text, key] : std::vector<std::pair<std::string, std::string>>{
           {good + "extra: 1\n", "extra"},
           {good.substr(0, good.find("max_tilt")), "max_tilt"},
           {std::string(good).replace(good.find("mass: 40"), 8, "mass: -1"), "mass"}}) {
    try {
      HipStrategyConfig bad;
      loadConfig(ConfigFile::parse(text, "hip.yaml").root(), bad);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
  HipStrategyConfig zero_inertia = config();
  zero_inertia.trunk_inertia.x() = 0.0;
  EXPECT_THROW(HipStrategy{zero_inertia}, Error);
}

}  // namespace
}  // namespace walk
