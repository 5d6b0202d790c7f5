// The two-stage floating-base estimator on the shipped robots' models with synthetic sensors:
// a base moving at constant velocity and yaw rate over fixed feet (joint motion from the leg
// IK, joint velocities from J_foot v = 0), strict YAML loading, no allocation in update(),
// NaN or missing input -> Failed with the last good estimate kept.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "support/allocation_counter.hpp"
#include "support/error_of.hpp"
#include "walk/core/config/config.hpp"
#include "walk/core/estimation/floating_base_estimator.hpp"
#include "walk/core/math/so3.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/leg_ik.hpp"
#include "walk/models/robots.hpp"

namespace walk {
namespace {

constexpr double kG = 9.81;

// A robot standing still at its nominal posture (base upright at the origin, heading 0): the
// sensor sample it gives, with the feet carrying weight/n each.
struct StandingSample {
  explicit StandingSample(const RobotModel& model, const robots::NominalPosture& posture, int feet)
      : q(posture.q), qd(Eigen::VectorXd::Zero(model.nq())),
        forces(static_cast<std::size_t>(feet), Eigen::Vector3d(0, 0, 100.0)) {
    input.q = {q.data(), static_cast<std::size_t>(q.size())};
    input.qd = {qd.data(), static_cast<std::size_t>(qd.size())};
    input.gyro.setZero();
    input.accel = Eigen::Vector3d(0, 0, kG);
    input.foot_forces = forces;
  }
  Eigen::VectorXd q, qd;
  std::vector<Eigen::Vector3d> forces;
  EstimatorInput input;
};

TEST(FloatingBaseEstimator, StandingStillResetsToTheNominalPoseAndStays) {
  for (const bool biped : {true, false}) {
    const std::string urdf = biped ? robots::bipedUrdfPath() : robots::quadrupedUrdfPath();
    const auto model = RobotModel::fromUrdfFile(urdf);
    const auto posture = *robots::shippedNominalPosture(urdf);
    FloatingBaseEstimatorConfig config;
    config.foot_contact_height = biped ? 0.0 : robots::kQuadrupedFootRadius;
    FloatingBaseEstimator est(model, config);
    ASSERT_EQ(est.feet(), biped ? 2 : 4);
    StandingSample s(model, posture, est.feet());
    EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed) << "before reset";
    ASSERT_EQ(est.reset(s.input, 0.0), EstimatorStatus::Ok);
    for (int k = 0; k < 1000; ++k) ASSERT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Ok);
    const auto& e = est.estimate();
    EXPECT_LT((e.position - Eigen::Vector3d(0, 0, posture.base_height)).norm(), 1e-9) << urdf;
    EXPECT_LT(e.velocity.norm(), 1e-9) << urdf;
    EXPECT_LT(e.orientation.angularDistance(Eigen::Quaterniond::Identity()), 1e-12) << urdf;
    EXPECT_EQ(e.contact, Eigen::VectorXd::Ones(est.feet())) << urdf;
  }
}

// The biped's soles fixed at their nominal poses under a moving base: the sensor sample of a
// base pose, twist and acceleration. q from the leg IK, qd from J_foot [v; omega; qd] = 0 per
// leg; IMU gyro = R^T omega and accel = R^T (a + (0, 0, g)).
struct FixedFeetSampler {
  FixedFeetSampler(const RobotModel& m, const robots::NominalPosture& posture)
      : model(m), data(m), q(posture.q), qd(Eigen::VectorXd::Zero(m.nq())), J(6, m.nv()),
        forces(2, Eigen::Vector3d(0, 0, 200.0)) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() = Eigen::Vector3d(0.0, 0.0, posture.base_height);
    forwardKinematics(model, data, base, posture.q);
    for (const Leg& leg : model.legs()) soles.push_back(framePose(model, data, leg.foot));
    for (int l = 0; l < 2; ++l) ik.emplace_back(model, l);
    input.q = {q.data(), static_cast<std::size_t>(q.size())};
    input.qd = {qd.data(), static_cast<std::size_t>(qd.size())};
    input.foot_forces = forces;
  }
  void sample(const Eigen::Isometry3d& pose, const Eigen::Vector3d& v, const Eigen::Vector3d& omega,
              const Eigen::Vector3d& acceleration) {
    for (int l = 0; l < 2; ++l) {
      const IkResult r = ik[static_cast<std::size_t>(l)].solve(pose, soles[static_cast<std::size_t>(l)], q);
      EXPECT_EQ(r.status, IkStatus::Converged);
    }
    forwardKinematics(model, data, pose, q);
    for (const Leg& leg : model.legs()) {
      frameJacobian(model, data, leg.foot, J);
      Eigen::Matrix<double, 6, 6> Jq;
      for (int c = 0; c < 6; ++c) Jq.col(c) = J.col(6 + leg.joints[static_cast<std::size_t>(c)]);
      Eigen::Matrix<double, 6, 1> base_twist;
      base_twist << v, omega;
      const Eigen::Matrix<double, 6, 1> qd_leg = -Jq.lu().solve(J.leftCols<6>() * base_twist);
      for (int c = 0; c < 6; ++c) qd(leg.joints[static_cast<std::size_t>(c)]) = qd_leg(c);
    }
    input.gyro = pose.linear().transpose() * omega;
    input.accel = pose.linear().transpose() * (acceleration + Eigen::Vector3d(0, 0, kG));
  }
  const RobotModel& model;
  RobotData data;
  Eigen::VectorXd q, qd;
  Matrix6X J;
  std::vector<Eigen::Vector3d> forces;
  std::vector<Eigen::Isometry3d> soles;
  std::vector<LegIk> ik;
  EstimatorInput input;
};

TEST(FloatingBaseEstimator, BaseMovingOverFixedFeetIsTracked) {
  // Biped: base p(t) = p0 + v t, R(t) = Rz(r t) Ry(0.05), soles fixed (no acceleration). The
  // estimator starts at rest: its velocity converges to v, its orientation and height stay on
  // the truth.
  const std::string urdf = robots::bipedUrdfPath();
  const auto model = RobotModel::fromUrdfFile(urdf);
  const auto posture = *robots::shippedNominalPosture(urdf);
  const Eigen::Vector3d p0(0.0, 0.0, posture.base_height), v(0.06, -0.03, 0.02);
  const double rate = 0.15, pitch = 0.05, dt = 1e-3;
  FixedFeetSampler s(model, posture);
  const Eigen::Vector3d omega(0, 0, rate);
  // The sample of time t; returns the base pose.
  const auto sample = [&](double t) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(rate * t, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
    pose.translation() = p0 + v * t;
    s.sample(pose, v, omega, Eigen::Vector3d::Zero());
    return pose;
  };

  FloatingBaseEstimator est(model);
  sample(0.0);
  ASSERT_EQ(est.reset(s.input, 0.0, p0.head<2>()), EstimatorStatus::Ok);
  double worst_angle = 0.0;
  for (int k = 1; k <= 1500; ++k) {
    const Eigen::Isometry3d truth = sample(k * dt);
    ASSERT_EQ(est.update(s.input, dt), EstimatorStatus::Ok);
    const auto& e = est.estimate();
    worst_angle = std::max(worst_angle, e.orientation.angularDistance(Eigen::Quaterniond(truth.linear())));
    if (k == 1500) {
      EXPECT_LT((e.velocity - v).norm(), 2e-3) << e.velocity.transpose();
      EXPECT_LT((e.position - truth.translation()).norm(), 2e-3)
          << e.position.transpose() << " vs " << truth.translation().transpose();
      EXPECT_LT((e.angular_velocity - Eigen::Vector3d(0, 0, rate)).norm(), 1e-12);
    }
  }
  EXPECT_LT(worst_angle, 1e-6);
}

TEST(FloatingBaseEstimator, ExpectedAccelerationKeepsTheTiltOfAnAcceleratingBase) {
  // The upright base sways over fixed soles, x(t) = A sin(W t) (a walking robot's step-to-step
  // CoM motion: A = 3 cm, 0.6 Hz, peak acceleration A W^2 = 0.43 m/s^2). The accelerometer's
  // specific force leans by a/g: taken as the up axis, the orientation filter tilts towards it
  // at its correction gain's rate. Given the acceleration the caller expects (here the true
  // one), the tilt stays on the truth, and the position (whose Kalman input is the raw specific
  // force) is tracked as well.
  const std::string urdf = robots::bipedUrdfPath();
  const auto model = RobotModel::fromUrdfFile(urdf);
  const auto posture = *robots::shippedNominalPosture(urdf);
  const double amplitude = 0.03, w = 2.0 * M_PI * 0.6, dt = 1e-3;
  const Eigen::Vector3d p0(0.0, 0.0, posture.base_height);
  FixedFeetSampler s(model, posture);
  double worst[2] = {0.0, 0.0}, position_error[2] = {0.0, 0.0};
  for (const bool expected : {false, true}) {
    FloatingBaseEstimator est(model);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = p0;
    s.sample(pose, Eigen::Vector3d(amplitude * w, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    ASSERT_EQ(est.reset(s.input, 0.0, p0.head<2>()), EstimatorStatus::Ok);
    for (int k = 1; k <= 3000; ++k) {
      const double t = k * dt;
      pose.translation() = p0 + Eigen::Vector3d(amplitude * std::sin(w * t), 0, 0);
      const Eigen::Vector3d v(amplitude * w * std::cos(w * t), 0, 0);
      const Eigen::Vector3d a(-amplitude * w * w * std::sin(w * t), 0, 0);
      s.sample(pose, v, Eigen::Vector3d::Zero(), a);
      s.input.expected_acceleration = expected ? a : Eigen::Vector3d::Zero();
      ASSERT_EQ(est.update(s.input, dt), EstimatorStatus::Ok);
      const auto& e = est.estimate();
      worst[expected] = std::max(worst[expected], e.orientation.angularDistance(Eigen::Quaterniond::Identity()));
      position_error[expected] =
          std::max(position_error[expected], (e.position - pose.translation()).norm());
    }
  }
  // Without: the tilt error's amplitude is about (kappa / W) (A W^2 / g) = 5.7 mrad.
  EXPECT_GT(worst[0], 3e-3);
  EXPECT_LT(worst[1], 1e-9);
  EXPECT_LT(position_error[1], 2e-3);
}

TEST(FloatingBaseEstimator, RollingRoundFeetGiveTheBaseVelocity) {
  // Quadruped with sphere feet (radius r, frame at the centre): the base translates at v with
  // its orientation fixed while every foot rolls without slipping, i.e. the material point
  // r below each foot's centre (world z) is at rest: qd_leg = -J_c,q^-1 J_c,B [v; 0] with J_c
  // the Jacobian of that point, integrated in time. The centres then move (by r times the
  // shank's rotation) and only the contact point is still: the estimate must converge to v,
  // as it would not from the centres' kinematics (a bias of r * omega_shank).
  const std::string urdf = robots::quadrupedUrdfPath();
  const auto model = RobotModel::fromUrdfFile(urdf);
  const auto posture = *robots::shippedNominalPosture(urdf);
  const double r = robots::kQuadrupedFootRadius, dt = 1e-3;
  RobotData data(model);
  const Eigen::Vector3d p0(0.0, 0.0, posture.base_height), v(0.3, 0.05, 0.0);
  Eigen::VectorXd q = posture.q, qd = Eigen::VectorXd::Zero(model.nq());
  Matrix6X J(6, model.nv());
  std::vector<Eigen::Vector3d> forces(4, Eigen::Vector3d(0, 0, 50.0));
  EstimatorInput in;
  in.q = {q.data(), static_cast<std::size_t>(q.size())};
  in.qd = {qd.data(), static_cast<std::size_t>(qd.size())};
  in.foot_forces = forces;
  in.gyro.setZero();
  in.accel = Eigen::Vector3d(0, 0, kG);
  double shank_rate = 0.0;
  const auto joint_rates = [&](const Eigen::Isometry3d& base) {
    forwardKinematics(model, data, base, q);
    for (const Leg& leg : model.legs()) {
      const Eigen::Isometry3d foot = framePose(model, data, leg.foot);
      frameJacobian(model, data, leg.foot, J, foot.linear().transpose() * Eigen::Vector3d(0, 0, -r));
      Eigen::Matrix3d Jq;
      for (int c = 0; c < 3; ++c) Jq.col(c) = J.block<3, 1>(0, 6 + leg.joints[static_cast<std::size_t>(c)]);
      const Eigen::Vector3d qd_leg = -Jq.lu().solve(J.block<3, 3>(0, 0) * v);
      for (int c = 0; c < 3; ++c) qd(leg.joints[static_cast<std::size_t>(c)]) = qd_leg(c);
      shank_rate = std::max(shank_rate, std::abs(qd_leg(1) + qd_leg(2)));
    }
  };
  FloatingBaseEstimatorConfig config;
  config.foot_contact_height = r;
  FloatingBaseEstimator est(model, config);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = p0;
  joint_rates(base);
  ASSERT_EQ(est.reset(in), EstimatorStatus::Ok);
  for (int k = 1; k <= 1000; ++k) {
    q += qd * dt;  // explicit Euler over 1 s; the rates are smooth
    base.translation() = p0 + v * (k * dt);
    joint_rates(base);
    ASSERT_EQ(est.update(in, dt), EstimatorStatus::Ok);
  }
  // The centres did move relative to the ground: r * shank rate is a visible velocity.
  ASSERT_GT(r * shank_rate, 0.01);
  EXPECT_LT((est.estimate().velocity - v).norm(), 2e-3) << est.estimate().velocity.transpose();
}

TEST(FloatingBaseEstimator, ContactTrustFollowsTheForceRampOrTheSchedule) {
  // Biped soles flat: the normal force is the sensor's z force; ramp 5 N (trust 0) to 15 N (1).
  const std::string biped = robots::bipedUrdfPath();
  const auto model = RobotModel::fromUrdfFile(biped);
  FloatingBaseEstimatorConfig config;
  FloatingBaseEstimator est(model, config);
  StandingSample s(model, *robots::shippedNominalPosture(biped), 2);
  s.forces[0].z() = 0.0;
  s.forces[1].z() = 10.0;
  ASSERT_EQ(est.reset(s.input), EstimatorStatus::Ok);
  ASSERT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Ok);
  EXPECT_EQ(est.estimate().contact(0), 0.0);
  EXPECT_NEAR(est.estimate().contact(1), 0.5, 1e-9);
  s.forces[0].z() = 400.0;
  ASSERT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Ok);
  EXPECT_EQ(est.estimate().contact(0), 1.0);

  // Quadruped on a schedule.
  const std::string quadruped = robots::quadrupedUrdfPath();
  const auto model4 = RobotModel::fromUrdfFile(quadruped);
  config.contact_source = ContactSource::Schedule;
  FloatingBaseEstimator scheduled(model4, config);
  StandingSample s4(model4, *robots::shippedNominalPosture(quadruped), 4);
  const std::array<bool, 4> plan = {true, false, true, true};
  s4.input.contact_schedule = plan;
  ASSERT_EQ(scheduled.reset(s4.input), EstimatorStatus::Ok);
  EXPECT_EQ(scheduled.estimate().contact, Eigen::Vector4d(1, 0, 1, 1));
  s4.input.contact_schedule = {};
  EXPECT_EQ(scheduled.update(s4.input, 1e-3), EstimatorStatus::Failed) << "no schedule";
}

TEST(FloatingBaseEstimator, GivenContactTrustIsUsedAndOutOfRangeTrustFails) {
  // ContactSource::Trust: the caller's per-foot trust is the filter's c_i, and a trust of 1 or 0
  // gives exactly the estimate of the schedule true or false.
  const std::string quadruped = robots::quadrupedUrdfPath();
  const auto model = RobotModel::fromUrdfFile(quadruped);
  FloatingBaseEstimatorConfig config;
  config.foot_contact_height = robots::kQuadrupedFootRadius;
  config.contact_source = ContactSource::Trust;
  FloatingBaseEstimator trusted(model, config);
  config.contact_source = ContactSource::Schedule;
  FloatingBaseEstimator scheduled(model, config);
  StandingSample s(model, *robots::shippedNominalPosture(quadruped), 4);
  std::array<double, 4> trust = {1.0, 0.25, 0.0, 1.0};
  s.input.contact_trust = trust;
  const std::array<bool, 4> plan = {true, false, false, true};
  s.input.contact_schedule = plan;
  ASSERT_EQ(trusted.reset(s.input), EstimatorStatus::Ok);
  EXPECT_EQ(trusted.estimate().contact, Eigen::Vector4d(1, 0.25, 0, 1));
  trust[1] = 0.0;
  ASSERT_EQ(scheduled.reset(s.input), EstimatorStatus::Ok);
  s.input.accel = Eigen::Vector3d(0.3, -0.2, kG + 0.5);  // a moving base: the filters respond
  for (int k = 0; k < 200; ++k) {
    ASSERT_EQ(trusted.update(s.input, 1e-3), EstimatorStatus::Ok);
    ASSERT_EQ(scheduled.update(s.input, 1e-3), EstimatorStatus::Ok);
  }
  EXPECT_GT(trusted.estimate().velocity.norm(), 1e-3);
  EXPECT_LT((trusted.estimate().position - scheduled.estimate().position).norm(), 1e-12);
  EXPECT_LT((trusted.estimate().velocity - scheduled.estimate().velocity).norm(), 1e-12);
  for (const double bad : {-0.1, 1.5, std::nan("")}) {
    trust[2] = bad;
    EXPECT_EQ(trusted.update(s.input, 1e-3), EstimatorStatus::Failed) << bad;
  }
  trust[2] = 0.0;
  s.input.contact_trust = {};
  EXPECT_EQ(trusted.update(s.input, 1e-3), EstimatorStatus::Failed) << "no trust";
  FloatingBaseEstimatorConfig loaded;
  loadConfig(ConfigFile::parse("contact_source: trust\n", "estimator.yaml").root(), loaded);
  EXPECT_EQ(loaded.contact_source, ContactSource::Trust);
}

TEST(FloatingBaseEstimator, NaNOrMissingInputFailsAndKeepsTheLastGoodEstimate) {
  const std::string urdf = robots::bipedUrdfPath();
  const auto model = RobotModel::fromUrdfFile(urdf);
  const auto posture = *robots::shippedNominalPosture(urdf);
  FloatingBaseEstimator est(model);
  StandingSample s(model, posture, 2);
  ASSERT_EQ(est.reset(s.input), EstimatorStatus::Ok);
  s.input.gyro = Eigen::Vector3d(0.01, 0, 0);
  ASSERT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Ok);
  const FloatingBaseEstimate good = est.estimate();
  const double nan = std::nan("");
  const auto expectUnchanged = [&](const char* what) {
    const auto& e = est.estimate();
    EXPECT_EQ(e.orientation.coeffs(), good.orientation.coeffs()) << what;
    EXPECT_EQ(e.position, good.position) << what;
    EXPECT_EQ(e.velocity, good.velocity) << what;
    EXPECT_EQ(e.gyro_bias, good.gyro_bias) << what;
    EXPECT_TRUE(e.foot_positions.allFinite()) << what;
  };
  s.q(3) = nan;
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("NaN encoder");
  s.q(3) = posture.q(3);
  s.qd(5) = INFINITY;
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("infinite joint velocity");
  s.qd(5) = 0.0;
  s.input.accel.x() = nan;
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("NaN accelerometer");
  s.input.accel.x() = 0.0;
  s.input.expected_acceleration.y() = nan;
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("NaN expected acceleration");
  s.input.expected_acceleration.y() = 0.0;
  s.forces[1].y() = nan;
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("NaN foot force");
  s.forces[1].y() = 0.0;
  s.input.foot_forces = std::span<const Eigen::Vector3d>(s.forces).first(1);
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("one foot force missing");
  s.input.foot_forces = s.forces;
  s.input.q = {};
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Failed);
  expectUnchanged("no encoders");
  s.input.q = {s.q.data(), static_cast<std::size_t>(s.q.size())};
  EXPECT_EQ(est.update(s.input, nan), EstimatorStatus::Failed);
  expectUnchanged("NaN period");
  EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Ok) << "recovers";
}

TEST(FloatingBaseEstimator, UpdateAllocatesNothing) {
  for (const bool biped : {true, false}) {
    const std::string urdf = biped ? robots::bipedUrdfPath() : robots::quadrupedUrdfPath();
    const auto model = RobotModel::fromUrdfFile(urdf);
    const auto posture = *robots::shippedNominalPosture(urdf);
    FloatingBaseEstimator est(model);
    StandingSample s(model, posture, est.feet());
    ASSERT_EQ(est.reset(s.input), EstimatorStatus::Ok);
    s.input.gyro = Eigen::Vector3d(0.01, -0.02, 0.03);
    s.forces[0].z() = 8.0;  // on the trust ramp
    long allocations = 0;
    {
      test::AllocationCounter counter;
      for (int k = 0; k < 100; ++k) est.update(s.input, 1e-3);
      s.q(0) = std::nan("");
      est.update(s.input, 1e-3);  // the failure path too
      est.reset(s.input);
      s.q(0) = posture.q(0);
      est.reset(s.input, 0.3);  // and a successful reset
      allocations = counter.count();
    }
    EXPECT_EQ(allocations, 0) << urdf;
    EXPECT_EQ(est.update(s.input, 1e-3), EstimatorStatus::Ok);
    EXPECT_TRUE(est.estimate().position.allFinite());
  }
}

TEST(FloatingBaseEstimator, ConfigLoadsStrictlyFromYaml) {
  FloatingBaseEstimatorConfig c;
  auto file = ConfigFile::parse(
      "imu_frame: imu\nfeet: [r_sole, l_sole]\ncontact_source: schedule\n"
      "contact_force_min: 5\ncontact_force_full: 50\nfoot_contact_height: 0.01\n"
      "orientation: {correction_gain: 2, bias_gain: 0.5}\n"
      "kalman: {foot_velocity_measurement: 0.2, swing_noise_factor: 50}\n",
      "estimator.yaml");
  loadConfig(file.root(), c);
  EXPECT_EQ(c.feet, (std::vector<std::string>{"r_sole", "l_sole"}));
  EXPECT_EQ(c.contact_source, ContactSource::Schedule);
  EXPECT_EQ(c.contact_force_full, 50.0);
  EXPECT_EQ(c.orientation.correction_gain, 2.0);
  EXPECT_EQ(c.orientation.acceleration_gate, OrientationFilterConfig{}.acceleration_gate);
  EXPECT_EQ(c.kalman.swing_noise_factor, 50.0);

  const auto error = [](const std::string& text) {
    FloatingBaseEstimatorConfig d;
    return test::errorOf([&] { loadConfig(ConfigFile::parse(text, "estimator.yaml").root(), d); });
  };
  EXPECT_CONTAINS(error("kalman: {foot_velocity_noise: 0.2}\n"), "kalman.foot_velocity_noise");
  EXPECT_CONTAINS(error("orientation: {correction_gain: -1}\n"), "orientation.correction_gain");
  EXPECT_CONTAINS(error("contact_source: sometimes\n"), "contact_source");
  EXPECT_CONTAINS(error("contact_force_min: 50\ncontact_force_full: 40\n"), "contact_force_full");
  EXPECT_CONTAINS(error("kalman: {foot_height_measurement: .nan}\n"),
                  "kalman.foot_height_measurement");
}

TEST(FloatingBaseEstimator, ConstructionNamesWhatIsWrong) {
  const auto model = RobotModel::fromUrdfFile(robots::bipedUrdfPath());
  FloatingBaseEstimatorConfig c;
  c.imu_frame = "gyro_link";
  EXPECT_CONTAINS(test::errorOf([&] { FloatingBaseEstimator e(model, c); }), "estimator.imu_frame");
  c.imu_frame = "l_sole";
  EXPECT_CONTAINS(test::errorOf([&] { FloatingBaseEstimator e(model, c); }), "not fixed to the base");
  c.imu_frame = "imu";
  c.feet = {"r_sole", "l_shoe"};
  EXPECT_CONTAINS(test::errorOf([&] { FloatingBaseEstimator e(model, c); }), "l_shoe");
  c.feet = {};
  c.orientation.gravity = 0.0;
  EXPECT_CONTAINS(test::errorOf([&] { FloatingBaseEstimator e(model, c); }), "orientation.gravity");
}

}  // namespace
}  // namespace walk
