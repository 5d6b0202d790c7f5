// The passivity-based balance law (Hyon/Ott, seed 001) on the shipped biped's stance: two soles
// 0.19 m x 0.095 m, 0.2 m apart, CoM 0.8 m above them, M = 41.21 kg.
//  - Constraints: every corner force lies in its friction pyramid with a non-negative normal
//    force, and each foot's centre of pressure lies in its sole, for feasible and infeasible
//    demands alike.
//  - A feasible demand: the net wrench of the output foot wrenches about the CoM equals the law's
//    (F, T), computed here from the equations of passivity.hpp, up to the bias of the
//    regularisation, which for inactive constraints is that of the closed-form regularised
//    least squares, r = a3 (S G G' + a3 I)^-1 w_d (G the grasp map built here).
//  - NaN / missing input: Failed, finite output, the last good wrenches held.
//  - update() allocates nothing.
#include "support/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/stabilizers/passivity.hpp"
#include "walk/stabilizers/stabilizer_factory.hpp"

namespace walk {
namespace {

constexpr double kMass = 41.21;
constexpr double kG = 9.81;
constexpr double kLength = 0.19, kWidth = 0.095, kHalfGap = 0.1, kComHeight = 0.8;

Eigen::Matrix3d skewOf(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

PassivityConfig bipedConfig() {
  PassivityConfig c;
  c.mass = kMass;
  c.gravity = kG;
  c.sole_length = kLength;
  c.sole_width = kWidth;
  c.mu = 0.5;
  return c;
}

// Two feet on z = 0 (right at y = -kHalfGap), optionally yawed / tilted soles; CoM above the
// middle at rest, upright.
StabilizerInput stance(double yaw_right = 0.0, double tilt_left = 0.0) {
  StabilizerInput in;
  in.reference.com_position = Eigen::Vector3d(0, 0, kComHeight);
  in.estimate.com_position = in.reference.com_position;
  in.foot_count = 2;
  for (int i = 0; i < 2; ++i) {
    StabilizerFoot& f = in.feet[static_cast<std::size_t>(i)];
    f.in_contact = true;
    f.sole = Eigen::Isometry3d::Identity();
    f.sole.translation() = Eigen::Vector3d(0, i == 0 ? -kHalfGap : kHalfGap, 0);
    f.wrench.point = f.sole.translation();
    f.wrench.force = Eigen::Vector3d(0, 0, kMass * kG / 2);
  }
  in.feet[0].sole.linear() = Eigen::AngleAxisd(yaw_right, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  in.feet[1].sole.linear() = Eigen::AngleAxisd(tilt_left, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return in;
}

// The law of passivity.hpp, written out here: F = M g e_z - K_P e - K_D e_dot, T = K_R e_R - D_R w
// with e_R the rotation vector of R_d R^T (from Eigen's angle-axis, not walk's so3Log).
void expectedWrench(const PassivityConfig& c, const StabilizerInput& in, Eigen::Vector3d& F,
                    Eigen::Vector3d& T) {
  const StabilizerEstimate& e = in.estimate;
  const StabilizerReference& r = in.reference;
  F = Eigen::Vector3d(0, 0, c.mass * c.gravity);
  for (int a = 0; a < 3; ++a) {
    F[a] -= c.com_stiffness[a] * (e.com_position[a] - r.com_position[a]) +
            c.com_damping[a] * (e.com_velocity[a] - r.com_velocity[a]);
  }
  const Eigen::AngleAxisd err(r.base_orientation.toRotationMatrix() *
                              e.base_orientation.toRotationMatrix().transpose());
  const Eigen::Vector3d rot = err.angle() * err.axis();
  for (int a = 0; a < 3; ++a) {
    T[a] = c.orientation_stiffness[a] * rot[a] -
           c.orientation_damping[a] * (e.base_angular_velocity[a] - r.base_angular_velocity[a]);
  }
}

// Net wrench of the output foot wrenches about p: [sum f; sum (m_i + (p_i - p) x f_i)].
Eigen::Matrix<double, 6, 1> netWrench(const StabilizerOutput& out, int feet, const Eigen::Vector3d& p) {
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  for (int i = 0; i < feet; ++i) {
    const ContactWrench& f = out.foot_wrenches[static_cast<std::size_t>(i)];
    w.head<3>() += f.force;
    w.tail<3>() += f.torque + (f.point - p).cross(f.force);
  }
  return w;
}

void randomise(StabilizerInput& in, std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  in.estimate.com_position += scale * Eigen::Vector3d(0.03 * u(rng), 0.03 * u(rng), 0.01 * u(rng));
  in.estimate.com_velocity = scale * Eigen::Vector3d(0.1 * u(rng), 0.1 * u(rng), 0.05 * u(rng));
  const Eigen::Vector3d tilt = scale * Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
  in.estimate.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()));
  in.estimate.base_angular_velocity = scale * Eigen::Vector3d(0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng));
}

TEST(Passivity, ForcesInsideFrictionPyramidsAndCopInsideSoles) {
  Passivity stab(bipedConfig());
  const double mu = stab.config().mu;
  std::mt19937_64 rng(7);
  // Scale 1: mostly feasible; 30: demands beyond the soles and friction (clipped by the QP).
  for (const double scale : {1.0, 30.0}) {
    for (int trial = 0; trial < 200; ++trial) {
      StabilizerInput in = stance(trial % 3 == 0 ? 0.3 : 0.0, trial % 5 == 0 ? 0.1 : 0.0);
      randomise(in, rng, scale);
      if (trial % 7 == 0) in.feet[1].in_contact = false;  // single support on the right
      StabilizerOutput out;
      ASSERT_EQ(stab.update(in, out), StabilizerStatus::Ok) << describe(out.failure);
      ASSERT_TRUE(out.has_foot_wrenches);
      const ContactForces& d = stab.distribution();
      for (int i = 0; i < 2; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const Eigen::Isometry3d& sole = in.feet[k].sole;
        const ContactWrench& w = out.foot_wrenches[k];
        if (!in.feet[k].in_contact) {
          EXPECT_EQ(w.force, Eigen::Vector3d::Zero());
          EXPECT_EQ(w.torque, Eigen::Vector3d::Zero());
          continue;
        }
        // Corner forces in sole axes: inside the pyramid, normal >= 0.
        const double fz_tol = 1e-9 * kMass * kG;
        for (int v = 0; v < 4; ++v) {
          const Eigen::Vector3d f = sole.linear().transpose() * d.vertex_forces.col(4 * i + v);
          EXPECT_GE(f.z(), -fz_tol);
          EXPECT_LE(std::abs(f.x()), mu * f.z() + fz_tol);
          EXPECT_LE(std::abs(f.y()), mu * f.z() + fz_tol);
        }
        // The foot's CoP in sole coordinates: p = (-m_y, m_x) / f_z with the wrench in sole axes
        // about the sole origin (the sole plane z = 0), within the rectangle.
        const Eigen::Vector3d f = sole.linear().transpose() * w.force;
        const Eigen::Vector3d m = sole.linear().transpose() * w.torque;
        EXPECT_LT((w.point - sole.translation()).norm(), 1e-12);
        if (f.z() > 1e-6) {
          EXPECT_LE(std::abs(-m.y() / f.z()), kLength / 2 + 1e-9);
          EXPECT_LE(std::abs(m.x() / f.z()), kWidth / 2 + 1e-9);
        }
      }
    }
  }
}

TEST(Passivity, FeasibleDemandReproducedUpToTheRegularisationBias) {
  const PassivityConfig c = bipedConfig();
  Passivity stab(c);
  std::mt19937_64 rng(3);
  int compared = 0;
  for (int trial = 0; trial < 50; ++trial) {
    StabilizerInput in = stance();
    randomise(in, rng, 0.3);
    StabilizerOutput out;
    ASSERT_EQ(stab.update(in, out), StabilizerStatus::Ok);
    Eigen::Vector3d F, T;
    expectedWrench(c, in, F, T);
    EXPECT_LT((stab.force() - F).norm(), 1e-9 * F.norm());
    EXPECT_LT((stab.torque() - T).norm(), 1e-9 * (1.0 + T.norm()));

    // The closed-form regularised least squares on the 8 corner forces (world axes: the soles
    // are level), valid when it violates no constraint.
    Eigen::Matrix<double, 6, 24> G;
    const Eigen::Vector3d c_pos = in.estimate.com_position;
    for (int i = 0; i < 2; ++i) {
      for (int v = 0; v < 4; ++v) {
        const double x = (v == 0 || v == 3) ? kLength / 2 : -kLength / 2;
        const double y = (v < 2) ? kWidth / 2 : -kWidth / 2;
        const Eigen::Vector3d p(x, (i == 0 ? -kHalfGap : kHalfGap) + y, 0.0);
        G.block<3, 3>(0, 3 * (4 * i + v)).setIdentity();
        G.block<3, 3>(3, 3 * (4 * i + v)) = skewOf(p - c_pos);
      }
    }
    Eigen::Matrix<double, 6, 1> wd;
    wd << F, T;
    Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
    S.diagonal() << c.weights.force, c.weights.force, c.weights.force, c.weights.torque,
        c.weights.torque, c.weights.torque;
    const Eigen::Matrix<double, 24, 24> H =
        G.transpose() * S * G + c.weights.regularization * Eigen::Matrix<double, 24, 24>::Identity();
    const Eigen::Matrix<double, 24, 1> f = H.ldlt().solve(G.transpose() * S * wd);
    bool inside = true;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d fk = f.segment<3>(3 * k);
      inside = inside && fk.z() > 0 && std::abs(fk.x()) < c.mu * fk.z() &&
               std::abs(fk.y()) < c.mu * fk.z();
    }
    if (!inside) continue;  // a constraint would be active: no closed form to compare with
    ++compared;
    const Eigen::Matrix<double, 6, 1> bias = G * f - wd;
    const Eigen::Matrix<double, 6, 1> achieved = netWrench(out, 2, c_pos);
    // Same optimum as the QP (unique, no active constraint): the wrench error is the bias.
    EXPECT_LT((achieved - G * f).norm(), 1e-6) << "trial " << trial;
    // And the bias itself is small: force to 1e-9 N, moment to 1e-5 N m (a3 / a2 = 1e-8 of
    // the order |w| / l, l ~ 0.1 m).
    EXPECT_LT(bias.head<3>().norm(), 1e-6);
    EXPECT_LT(bias.tail<3>().norm(), 1e-5);
    EXPECT_LT((achieved.head<3>() - F).norm(), 1e-6);
    EXPECT_LT((achieved.tail<3>() - T).norm(), 1e-5);
    // The desired ZMP is that of the net wrench: moment about it has no horizontal part.
    const Eigen::Vector3d z(out.zmp.x(), out.zmp.y(), 0.0);
    const Eigen::Matrix<double, 6, 1> about_zmp = netWrench(out, 2, z);
    EXPECT_LT(std::abs(about_zmp[3]), 1e-6);
    EXPECT_LT(std::abs(about_zmp[4]), 1e-6);
  }
  EXPECT_GE(compared, 25);
}

TEST(Passivity, StandingStillCarriesTheWeightEquallyUnderTheCom) {
  Passivity stab(bipedConfig());
  StabilizerOutput out;
  ASSERT_EQ(stab.update(stance(), out), StabilizerStatus::Ok);
  // Symmetric stance, CoM above the middle: each foot carries half the weight, no moment. The
  // split between the feet lies in the null space of G, fixed by a3 alone, so it is resolved
  // to about eps (a1 / a3) M g = 1e-3 N only (contact_force_distribution.hpp).
  const PassivityWeights& w = stab.config().weights;
  const double split = 1e-15 * (w.force / w.regularization) * kMass * kG;
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(out.foot_wrenches[static_cast<std::size_t>(i)].force.z(), kMass * kG / 2, split);
  }
  EXPECT_NEAR(out.foot_wrenches[0].force.z() + out.foot_wrenches[1].force.z(), kMass * kG, 1e-6);
  EXPECT_LT(out.zmp.norm(), 1e-9);
}

TEST(Passivity, NonFiniteInputFailsWithAFiniteOutputHoldingTheLastWrenches) {
  Passivity stab(bipedConfig());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  StabilizerInput bad = stance();
  bad.estimate.base_angular_velocity.y() = nan;
  StabilizerOutput out;
  EXPECT_EQ(stab.update(bad, out), StabilizerStatus::Failed);
  EXPECT_EQ(out.failure, StabilizerFailure::NonFiniteEstimate);
  EXPECT_FALSE(out.has_foot_wrenches);
  for (const ContactWrench& w : out.foot_wrenches) {
    EXPECT_TRUE(w.force.allFinite() && w.torque.allFinite() && w.point.allFinite());
  }
  StabilizerOutput good;
  ASSERT_EQ(stab.update(stance(), good), StabilizerStatus::Ok);
  const std::pair<void (*)(StabilizerInput&), StabilizerFailure> cases[] = {
      {[](StabilizerInput& in) { in.estimate.base_angular_velocity.y() = NAN; },
       StabilizerFailure::NonFiniteEstimate},
      {[](StabilizerInput& in) { in.feet[1].sole.translation().x() = NAN; },
       StabilizerFailure::NonFiniteEstimate},
      {[](StabilizerInput& in) { in.reference.base_orientation.x() = INFINITY; },
       StabilizerFailure::NonFiniteReference},
      {[](StabilizerInput& in) { in.estimate.com_velocity.z() = NAN; },
       StabilizerFailure::NonFiniteEstimate},
      {[](StabilizerInput& in) { in.feet[0].in_contact = in.feet[1].in_contact = false; },
       StabilizerFailure::NoContact},
  };
  for (const auto& [corrupt, reason] : cases) {
    StabilizerInput in = stance();
    corrupt(in);
    EXPECT_EQ(stab.update(in, out), StabilizerStatus::Failed);
    EXPECT_EQ(out.failure, reason) << describe(out.failure);
    EXPECT_TRUE(out.has_foot_wrenches);
    for (int i = 0; i < 2; ++i) {
      const auto k = static_cast<std::size_t>(i);
      EXPECT_EQ(out.foot_wrenches[k].force, good.foot_wrenches[k].force);
      EXPECT_EQ(out.foot_wrenches[k].torque, good.foot_wrenches[k].torque);
    }
    EXPECT_TRUE(out.zmp.allFinite() && out.com_position.allFinite());
  }
}

TEST(Passivity, ExtremeFiniteDemandsGiveFiniteOutputs) {
  // Huge finite states (the QP at the edge of double range): Ok or Failed, never NaN.
  Passivity stab(bipedConfig());
  for (const double big : {1e6, 1e100, 1e150, 1e300}) {
    StabilizerInput in = stance();
    in.estimate.com_velocity = Eigen::Vector3d(big, -big, big);
    StabilizerOutput out;
    const StabilizerStatus s = stab.update(in, out);
    if (s == StabilizerStatus::Failed) {
      EXPECT_TRUE(out.failure == StabilizerFailure::ForceDistributionFailed ||
                  out.failure == StabilizerFailure::NonFiniteEstimate)
          << describe(out.failure);
    }
    for (const ContactWrench& w : out.foot_wrenches) {
      EXPECT_TRUE(w.force.allFinite() && w.torque.allFinite()) << big;
    }
    EXPECT_TRUE(out.zmp.allFinite() && out.measured_zmp.allFinite()) << big;
  }
}

TEST(Passivity, UpdateAllocatesNothingAcrossContactChanges) {
  Passivity stab(bipedConfig());
  StabilizerInput in = stance();
  StabilizerOutput out;
  ASSERT_EQ(stab.update(in, out), StabilizerStatus::Ok);
  std::mt19937_64 rng(11);
  long allocations = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 300; ++k) {
      StabilizerInput s = stance();
      randomise(s, rng, 1.0);
      s.feet[0].in_contact = k % 3 != 1;
      s.feet[1].in_contact = k % 3 != 2;
      stab.update(s, out);
      s.estimate.com_position.x() = std::numeric_limits<double>::quiet_NaN();
      stab.update(s, out);
    }
    stab.reset();
    stab.update(in, out);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST(Passivity, LoadingIsStrictAndChecksTheWeightOrder) {
  const std::string text =
      "type: passivity\nmass: 41.21\ngravity: 9.81\ncontrol_period: 0.001\n"
      "com_stiffness: [1500, 1500, 6000]\ncom_damping: [300, 300, 600]\n"
      "orientation_stiffness: [300, 300, 150]\norientation_damping: [30, 30, 15]\n"
      "weights: {force: 1.0, torque: 1.0e-2, regularization: 1.0e-10}\nmu: 0.5\n"
      "sole_length: 0.19\nsole_width: 0.095\n";
  auto stab = makeStabilizer(ConfigFile::parse(text, "p.yaml").root());
  EXPECT_STREQ(stab->name(), "passivity");
  EXPECT_EQ(stab->command(), StabilizerCommand::FootWrenches);
  auto expectError = [](const std::string& yaml, const std::string& key) {
    try {
      makeStabilizer(ConfigFile::parse(yaml, "p.yaml").root());
      FAIL() << "accepted: " << key;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expectError(text + "k_i: 1\n", "k_i");
  std::string missing = text;
  missing.erase(missing.find("mu: 0.5\n"), 8);
  expectError(missing, "mu");
  std::string swapped = text;
  swapped.replace(swapped.find("torque: 1.0e-2"), 14, "torque: 10.0");
  expectError(swapped, "weights.force");
  std::string negative = text;
  negative.replace(negative.find("[300, 300, 600]"), 15, "[300, -1, 600]");
  expectError(negative, "com_damping");
}

}  // namespace
}  // namespace walk
