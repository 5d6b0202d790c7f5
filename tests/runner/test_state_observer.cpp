// The walking and balance controllers' StateObserver on the shipped biped standing at its
// nominal posture (synthetic sensors: encoders, an IMU at rest, each sole carrying half the
// weight): translate() moves every position of the observed state and the support polygon by
// the same horizontal offset and nothing else, allocates nothing and ignores a non-finite
// offset; an expected acceleration reaches the estimator (a non-finite one fails the update).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/allocation_counter.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"
#include "walk/runner/state_observer.hpp"
#include "walk/sim/sensors.hpp"

namespace walk::runner {
namespace {

struct Standing {
  Standing()
      : model(RobotModel::fromUrdfFile(robots::bipedUrdfPath())),
        posture(*robots::shippedNominalPosture(robots::bipedUrdfPath())) {
    sensors.q = posture.q;
    sensors.qd = Eigen::VectorXd::Zero(model.nq());
    sensors.tau = Eigen::VectorXd::Zero(model.nq());
    sensors.imu.accel = Eigen::Vector3d(0, 0, 9.81);
    sensors.feet.resize(2);
    // Half the weight on each sole, its centre of pressure 1 cm ahead of the sole origin.
    for (sim::FootWrench& f : sensors.feet) {
      f.force = Eigen::Vector3d(0, 0, 200.0);
      f.torque = Eigen::Vector3d(0, -200.0 * 0.01, 0);
    }
  }
  RobotModel model;
  robots::NominalPosture posture;
  sim::SensorData sensors;
};

TEST(StateObserver, TranslateMovesEveryPositionAndThePolygonOnly) {
  Standing st;
  StateObserver observer(st.model, {"r_sole", "l_sole"});
  ASSERT_EQ(observer.reset(st.sensors), EstimatorStatus::Ok);
  for (int k = 0; k < 50; ++k) ASSERT_EQ(observer.update(st.sensors, 1e-3), EstimatorStatus::Ok);
  const ObservedState before = observer.state();
  ASSERT_EQ(before.contacts, 2);
  ASSERT_TRUE(before.zmp_valid);
  const Eigen::MatrixXd hull_before = observer.supportPolygon().vertices();
  ASSERT_EQ(hull_before.cols(), 4);

  const Eigen::Vector2d d(0.031, -0.017);
  {
    walk::test::AllocationCounter counter;
    observer.translate(d);
    EXPECT_EQ(counter.count(), 0);
  }
  const ObservedState& after = observer.state();
  const Eigen::Vector3d d3(d.x(), d.y(), 0.0);
  EXPECT_LT((after.base.translation() - before.base.translation() - d3).norm(), 1e-15);
  EXPECT_TRUE(after.base.linear().isApprox(before.base.linear(), 0.0));
  EXPECT_LT((after.com - before.com - d3).norm(), 1e-15);
  EXPECT_LT((after.dcm - before.dcm - d).norm(), 1e-15);
  EXPECT_LT((after.zmp - before.zmp - d).norm(), 1e-15);
  EXPECT_EQ(after.com_velocity, before.com_velocity);
  EXPECT_EQ(after.base_velocity, before.base_velocity);
  EXPECT_EQ(after.omega, before.omega);
  EXPECT_EQ(after.ground_height, before.ground_height);
  for (int k = 0; k < 2; ++k) {
    const auto i = static_cast<std::size_t>(k);
    EXPECT_LT((after.soles[i].translation() - before.soles[i].translation() - d3).norm(), 1e-15);
    EXPECT_LT((after.feet[i].wrench.point - before.feet[i].wrench.point - d3).norm(), 1e-15);
    EXPECT_EQ(after.feet[i].wrench.force, before.feet[i].wrench.force);
    EXPECT_EQ(after.feet[i].wrench.torque, before.feet[i].wrench.torque);
    EXPECT_EQ(after.feet[i].in_contact, before.feet[i].in_contact);
  }
  // The polygon: the same corners, each moved by d (the hull's start vertex may differ).
  const auto hull = observer.supportPolygon().vertices();
  ASSERT_EQ(hull.cols(), hull_before.cols());
  for (Eigen::Index c = 0; c < hull_before.cols(); ++c) {
    double nearest = INFINITY;
    for (Eigen::Index e = 0; e < hull.cols(); ++e) {
      nearest = std::min(nearest, (hull.col(e) - hull_before.col(c) - d).norm());
    }
    EXPECT_LT(nearest, 1e-12) << "corner " << c;
  }
  // The ZMP of the state lies in the moved polygon as it lay in the old one.
  EXPECT_TRUE(observer.supportPolygon().contains(after.zmp, 1e-12));

  // A non-finite offset changes nothing; the next update starts from the estimator's frame.
  const ObservedState moved = observer.state();
  observer.translate(Eigen::Vector2d(NAN, 0.0));
  EXPECT_EQ(observer.state().com, moved.com);
  ASSERT_EQ(observer.update(st.sensors, 1e-3), EstimatorStatus::Ok);
  EXPECT_LT((observer.state().com - before.com).norm(), 1e-6);
}

TEST(StateObserver, ExpectedAccelerationReachesTheEstimator) {
  // At rest, an expected acceleration of 1 m/s^2 forward makes the orientation filter see the
  // up axis leaning back: the estimated pitch moves; a non-finite one fails the update.
  Standing st;
  StateObserver plain(st.model, {"r_sole", "l_sole"}), told(st.model, {"r_sole", "l_sole"});
  ASSERT_EQ(plain.reset(st.sensors), EstimatorStatus::Ok);
  ASSERT_EQ(told.reset(st.sensors), EstimatorStatus::Ok);
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(plain.update(st.sensors, 1e-3), EstimatorStatus::Ok);
    ASSERT_EQ(told.update(st.sensors, 1e-3, Eigen::Vector3d(1.0, 0, 0)), EstimatorStatus::Ok);
  }
  const Eigen::Quaterniond a(plain.state().base.linear()), b(told.state().base.linear());
  EXPECT_LT(a.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
  EXPECT_GT(b.angularDistance(a), 1e-3);
  EXPECT_EQ(told.update(st.sensors, 1e-3, Eigen::Vector3d(0, NAN, 0)), EstimatorStatus::Failed);
}

}  // namespace
}  // namespace walk::runner
