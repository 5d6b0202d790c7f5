// Contact-force distribution: admissibility of every force, reproduction of feasible wrenches,
// the stated priority for infeasible ones, exact zeros for inactive contacts, and agreement of
// the active-set and Ipopt backends.
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <walk/core/contact/friction_pyramid.hpp>
#include <walk/core/contact/grasp_map.hpp>
#include <walk/core/error.hpp>
#include <walk/core/wrench/contact_force_distribution.hpp>

namespace walk {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
constexpr double kG = 9.81;

// Quadruped feet FR, FL, HR, HL about a CoM at the origin, 0.3 m above flat ground.
std::array<ContactPoint, 4> quadrupedFeet(double mu = 0.6, double f_max = 150.0) {
  std::array<ContactPoint, 4> feet;
  const double x = 0.19, y = 0.11, z = -0.3;
  const Eigen::Vector3d p[4] = {{x, -y, z}, {x, y, z}, {-x, -y, z}, {-x, y, z}};
  for (int i = 0; i < 4; ++i) {
    feet[i].position = p[i];
    feet[i].mu = mu;
    feet[i].f_min = 0.0;
    feet[i].f_max = f_max;
  }
  return feet;
}

// Biped soles 0.2 x 0.1 m, feet 0.2 m apart, CoM 0.8 m above.
std::array<SurfaceContact, 2> bipedSoles(double mu = 0.7) {
  std::array<SurfaceContact, 2> soles;
  for (int s = 0; s < 2; ++s) {
    soles[s].position = Eigen::Vector3d(0.02, s == 0 ? -0.1 : 0.1, -0.8);
    soles[s].mu = mu;
    soles[s].vertices = SurfaceContact::rectangle(0.2, 0.1);
  }
  return soles;
}

// Every force inside its pyramid (world rows) and normal bounds, within tol.
void expectAdmissible(const ContactSet& set, const ContactForces& out, double tol = 1e-9) {
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    EXPECT_TRUE(frictionPyramid(set.points[i]).contains(out.point_forces.col(i), tol))
        << "point " << i << ": " << out.point_forces.col(i).transpose();
  }
  int vertex = 0;
  for (std::size_t s = 0; s < set.surfaces.size(); ++s) {
    const SurfaceContact& c = set.surfaces[s];
    double normal_sum = 0.0;
    for (int v = 0; v < c.vertexCount(); ++v, ++vertex) {
      const ContactPoint vc = c.vertexContact(v);
      EXPECT_TRUE(frictionPyramid(vc).contains(out.vertex_forces.col(vertex), tol))
          << "surface " << s << " vertex " << v;
      normal_sum += c.normal().dot(out.vertex_forces.col(vertex));
    }
    const bool active = set.surface_active.empty() || set.surface_active[s];
    if (active) {
      EXPECT_GE(normal_sum, c.f_min - tol);
      EXPECT_LE(normal_sum, c.f_max + tol);
    }
  }
}

// Random force inside the pyramid of a contact (contact axes -> world).
Eigen::Vector3d randomAdmissibleForce(std::mt19937& rng, const Eigen::Matrix3d& R, double mu,
                                      double fz_max) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double fz = fz_max * (0.1 + 0.9 * U(rng));
  const Eigen::Vector3d fc(mu * fz * (2 * U(rng) - 1), mu * fz * (2 * U(rng) - 1), fz);
  return R * fc;
}

Eigen::Matrix3d randomTilt(std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(U(rng), U(rng), 0.3 * U(rng)).normalized();
  return Eigen::AngleAxisd(max_angle * U(rng), axis).toRotationMatrix();
}

TEST(ForceDistribution, QuadrupedStandingReproducesWeight) {
  auto feet = quadrupedFeet();
  ContactForceDistribution dist(4);
  ContactForces out;
  ContactSet set{.points = feet};
  const double mass = 9.0;
  ASSERT_EQ(dist.solvePassivity(set, {0, 0, mass * kG}, Eigen::Vector3d::Zero(), {}, out),
            QpStatus::Optimal);
  EXPECT_LE(out.wrench_error.cwiseAbs().maxCoeff(), 1e-6);
  expectAdmissible(set, out);
  // Symmetric stance: each foot carries a quarter of the weight. The split between the diagonal
  // pairs lies in the null space of G and is fixed only by the a3 |f|^2 term, so its accuracy is
  // limited to about eps * (a1 / a3) |f| (1e-4 N with the defaults).
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out.point_forces(2, i), mass * kG / 4, 1e-4);
  EXPECT_EQ(out.variables, 12);
}

TEST(ForceDistribution, RepeatedSolvesHotStartAndAgreeWithColdOnes) {
  // A control loop: same contacts, the desired wrench changing a little. With warm start the
  // second and later solves restart from the kept factorisation (hot_started) and give the
  // cold solver's forces; a change of the contact set starts cold again.
  auto feet = quadrupedFeet();
  ContactForceDistribution warm(4);
  ContactForceDistributionSettings cold_settings;
  cold_settings.warm_start = false;
  ContactForceDistribution cold(4, cold_settings);
  ContactForces a, b;
  ContactSet set{.points = feet};
  for (int k = 0; k < 5; ++k) {
    const Eigen::Vector3d force(2.0 * k, -1.0 * k, 9.0 * kG + 3.0 * k);
    const Eigen::Vector3d torque(0.3 * k, -0.2 * k, 0.1);
    ASSERT_EQ(warm.solvePassivity(set, force, torque, {}, a), QpStatus::Optimal);
    ASSERT_EQ(cold.solvePassivity(set, force, torque, {}, b), QpStatus::Optimal);
    EXPECT_EQ(a.hot_started, k > 0) << k;
    EXPECT_FALSE(b.hot_started);
    EXPECT_LE((a.point_forces - b.point_forces).cwiseAbs().maxCoeff(), 1e-7) << k;
  }
  const std::array<bool, 4> three = {true, true, false, true};
  ContactSet fewer{.points = feet, .point_active = three};
  ASSERT_EQ(warm.solvePassivity(fewer, {0, 0, 9.0 * kG}, Eigen::Vector3d::Zero(), {}, a),
            QpStatus::Optimal);
  EXPECT_FALSE(a.hot_started);
}

TEST(ForceDistribution, RandomFeasibleWrenchesReproduced) {
  // Wrenches made by random admissible forces on tilted feet are feasible by construction.
  std::mt19937 rng(3);
  ContactForceDistribution dist(8);
  ContactForces out;
  for (int trial = 0; trial < 100; ++trial) {
    auto feet = quadrupedFeet(0.5, 200.0);
    Vector6 w = Vector6::Zero();
    for (auto& f : feet) {
      f.orientation = randomTilt(rng, 0.4);
      f.position += Eigen::Vector3d(0.03, 0.03, 0.02) * (rng() % 3 - 1.0);
      const Eigen::Vector3d fw = randomAdmissibleForce(rng, f.orientation, f.mu, 0.9 * f.f_max);
      w.head<3>() += fw;
      w.tail<3>() += f.position.cross(fw);
    }
    ContactSet set{.points = feet};
    ASSERT_EQ(dist.solvePassivity(set, w.head<3>(), w.tail<3>(), {}, out), QpStatus::Optimal);
    EXPECT_LE(out.wrench_error.norm(), 1e-6 * std::max(1.0, w.norm())) << trial;
    expectAdmissible(set, out);
    // The reported wrench is the grasp map applied to the world forces.
    Vector6 check = Vector6::Zero();
    for (int i = 0; i < 4; ++i) check += graspMapWorld(feet[i].position, Eigen::Vector3d::Zero()) * out.point_forces.col(i);
    EXPECT_LE((check - out.wrench).norm(), 1e-9);
  }
}

TEST(ForceDistribution, BipedSolesFeasibleWrenchReproduced) {
  std::mt19937 rng(5);
  auto soles = bipedSoles();
  soles[0].f_max = 700.0;
  soles[1].f_max = 700.0;
  ContactForceDistribution dist(8);
  ContactForces out;
  for (int trial = 0; trial < 50; ++trial) {
    Vector6 w = Vector6::Zero();
    for (auto& s : soles) {
      for (int v = 0; v < 4; ++v) {
        const Eigen::Vector3d fw = randomAdmissibleForce(rng, s.orientation, s.mu, 150.0);
        w.head<3>() += fw;
        w.tail<3>() += s.vertexWorld(v).cross(fw);
      }
    }
    ContactSet set{.surfaces = soles};
    ASSERT_EQ(dist.solvePassivity(set, w.head<3>(), w.tail<3>(), {}, out), QpStatus::Optimal);
    EXPECT_LE(out.wrench_error.norm(), 1e-6 * std::max(1.0, w.norm())) << trial;
    expectAdmissible(set, out);
    EXPECT_EQ(out.variables, 24);
    // Surface wrenches add up to the total (moments shifted to the reference point).
    Vector6 sum = Vector6::Zero();
    for (int s = 0; s < 2; ++s) {
      sum += wrenchGraspMap(soles[s].position, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()) *
             out.surface_wrenches.col(s);
    }
    EXPECT_LE((sum - out.wrench).norm(), 1e-9);
  }
}

TEST(ForceDistribution, InfeasibleTorqueSacrificedBeforeForce) {
  // The desired moment about x needs far more than the 0.11 m half-track allows under ~90 N.
  auto feet = quadrupedFeet();
  ContactSet set{.points = feet};
  const Eigen::Vector3d F(5.0, -3.0, 90.0);
  const Eigen::Vector3d T(60.0, 4.0, 1.0);
  ContactForceDistribution dist(4);
  ContactForces prio, equal;
  ASSERT_EQ(dist.solvePassivity(set, F, T, {}, prio), QpStatus::Optimal);
  expectAdmissible(set, prio);
  PassivityWeights same;
  same.torque = same.force;
  ASSERT_EQ(dist.solvePassivity(set, F, T, same, equal), QpStatus::Optimal);
  const double eF = prio.wrench_error.head<3>().norm(), eT = prio.wrench_error.tail<3>().norm();
  const double eF_equal = equal.wrench_error.head<3>().norm();
  EXPECT_GT(eT, 40.0);            // the moment cannot be produced
  EXPECT_LT(eF, 1e-2 * eT);       // the force is kept (up to a2/a1)
  EXPECT_LT(eF, 0.1 * eF_equal);  // and much better than without the priority
  EXPECT_GT(eF_equal, 1.0);
}

TEST(ForceDistribution, InfeasibleForceProjectedOntoFrictionCone) {
  // Lateral force beyond friction: with a1 >> a2 the force error is the distance from F to the
  // aggregate pyramid |F_x| <= mu F_z, i.e. (F_x - mu F_z) / sqrt(1 + mu^2).
  const double mu = 0.5;
  auto feet = quadrupedFeet(mu, 1e3);
  ContactSet set{.points = feet};
  const Eigen::Vector3d F(80.0, 0.0, 100.0);
  ContactForceDistribution dist(4);
  ContactForces out;
  ASSERT_EQ(dist.solvePassivity(set, F, Eigen::Vector3d::Zero(), {}, out), QpStatus::Optimal);
  expectAdmissible(set, out);
  const double expected = (F.x() - mu * F.z()) / std::sqrt(1 + mu * mu);
  EXPECT_NEAR(out.wrench_error.head<3>().norm(), expected, 1e-3 * expected);
  EXPECT_NEAR(out.wrench.x(), mu * out.wrench.z(), 1e-6);
}

TEST(ForceDistribution, InactiveContactsCarryExactlyZero) {
  auto feet = quadrupedFeet();
  const std::array<bool, 4> trot = {true, false, false, true};  // FR + HL
  ContactSet set{.points = feet, .point_active = trot};
  ContactForceDistribution dist(4);
  ContactForces out;
  ASSERT_EQ(dist.solvePassivity(set, {0, 0, 88.0}, {0, 0, 0}, {}, out), QpStatus::Optimal);
  EXPECT_EQ(out.variables, 6);
  for (int i : {1, 2}) {
    EXPECT_EQ(out.point_forces(0, i), 0.0);
    EXPECT_EQ(out.point_forces(1, i), 0.0);
    EXPECT_EQ(out.point_forces(2, i), 0.0);
  }
  EXPECT_GT(out.point_forces(2, 0), 10.0);
  EXPECT_GT(out.point_forces(2, 3), 10.0);
  expectAdmissible(set, out);
  // A diagonal pair passes through the CoM: weight alone is feasible.
  EXPECT_LE(out.wrench_error.norm(), 1e-6);

  // Biped single support: the swing sole is zero.
  auto soles = bipedSoles();
  const std::array<bool, 2> right_only = {true, false};
  ContactSet bset{.surfaces = soles, .surface_active = right_only};
  ASSERT_EQ(dist.solvePassivity(bset, {0, 0, 500.0}, {0, 0, 0}, {}, out), QpStatus::Optimal);
  EXPECT_EQ(out.variables, 12);
  EXPECT_TRUE((out.vertex_forces.rightCols(4).array() == 0.0).all());
  EXPECT_TRUE((out.surface_wrenches.col(1).array() == 0.0).all());
  expectAdmissible(bset, out);

  // No contact at all (flight): zero forces, status optimal.
  const std::array<bool, 4> none = {false, false, false, false};
  ContactSet flight{.points = feet, .point_active = none};
  ASSERT_EQ(dist.solvePassivity(flight, {0, 0, 88.0}, {0, 0, 0}, {}, out), QpStatus::Optimal);
  EXPECT_TRUE((out.point_forces.array() == 0.0).all());
}

TEST(ForceDistribution, NormalForceBounds) {
  // f_min on every foot and an f_max too small for the weight on two feet.
  auto feet = quadrupedFeet(0.6, 40.0);
  for (auto& f : feet) f.f_min = 5.0;
  ContactSet set{.points = feet};
  ContactForceDistribution dist(8);
  ContactForces out;
  // Weight shifted to the front: the hind feet still carry at least f_min.
  ASSERT_EQ(dist.solvePassivity(set, {0, 0, 100.0}, {0, -15.0, 0}, {}, out), QpStatus::Optimal);
  expectAdmissible(set, out);
  for (int i = 0; i < 4; ++i) EXPECT_GE(out.point_forces(2, i), 5.0 - 1e-9);
  // Surface total-normal bound.
  auto soles = bipedSoles();
  soles[0].f_max = 200.0;
  soles[1].f_min = 20.0;
  ContactSet bset{.surfaces = soles};
  ASSERT_EQ(dist.solvePassivity(bset, {0, 0, 600.0}, {-100.0, 0, 0}, {}, out), QpStatus::Optimal);
  expectAdmissible(bset, out);
  EXPECT_NEAR(out.surface_wrenches(2, 0), 200.0, 1e-6);  // right sole saturated
}

TEST(ForceDistribution, BalanceFormMatchesIpoptAndFiltersWithBeta) {
  std::mt19937 rng(11);
  ContactForceDistributionSettings ipopt_settings;
  ipopt_settings.backend = QpBackend::Ipopt;
  ContactForceDistribution as(4), ip(4, ipopt_settings);
  BalanceWeights weights;
  weights.beta = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    auto feet = quadrupedFeet(0.4, 120.0);
    for (auto& f : feet) f.orientation = randomTilt(rng, 0.2);
    ContactSet set{.points = feet};
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    Vector6 b;
    b << 20 * U(rng), 20 * U(rng), 90 + 10 * U(rng), 8 * U(rng), 8 * U(rng), 3 * U(rng);
    ContactForces ra, ri;
    ASSERT_EQ(as.solveBalance(set, b, weights, ra), QpStatus::Optimal);
    ASSERT_EQ(ip.solveBalance(set, b, weights, ri), QpStatus::Optimal);
    EXPECT_LE((ra.point_forces - ri.point_forces).cwiseAbs().maxCoeff(), 1e-5) << trial;
    EXPECT_NEAR(ra.objective, ri.objective, 1e-6 * std::max(1.0, ri.objective));
    expectAdmissible(set, ra);
  }
  // beta pulls the solution towards the previous one.
  auto feet = quadrupedFeet(0.6, 150.0);
  ContactSet set{.points = feet};
  Vector6 b1, b2;
  b1 << 0, 0, 90, 0, 0, 0;
  b2 << 10, 0, 90, 5, -5, 0;
  ContactForces f1, f2_free, f2_filtered;
  BalanceWeights free_w, filtered_w;
  free_w.beta = 0.0;
  filtered_w.beta = 10.0;
  ContactForceDistribution d_free(4), d_filtered(4);
  ASSERT_EQ(d_free.solveBalance(set, b1, free_w, f1), QpStatus::Optimal);
  ASSERT_EQ(d_filtered.solveBalance(set, b1, filtered_w, f1), QpStatus::Optimal);
  ASSERT_EQ(d_free.solveBalance(set, b2, free_w, f2_free), QpStatus::Optimal);
  ASSERT_EQ(d_filtered.solveBalance(set, b2, filtered_w, f2_filtered), QpStatus::Optimal);
  const double step_free = (f2_free.point_forces - f1.point_forces).norm();
  const double step_filtered = (f2_filtered.point_forces - f1.point_forces).norm();
  EXPECT_LT(step_filtered, 0.5 * step_free);
  // The passivity form is the balance form with S = diag(a1 I, a2 I), alpha = a3, beta = 0.
  PassivityWeights pw;
  BalanceWeights bw;
  bw.S << pw.force, pw.force, pw.force, pw.torque, pw.torque, pw.torque;
  bw.alpha = pw.regularization;
  bw.beta = 0.0;
  ContactForces p_out, b_out;
  ASSERT_EQ(d_free.solvePassivity(set, b2.head<3>(), b2.tail<3>(), pw, p_out), QpStatus::Optimal);
  ASSERT_EQ(d_free.solveBalance(set, b2, bw, b_out), QpStatus::Optimal);
  EXPECT_LE((p_out.point_forces - b_out.point_forces).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ForceDistribution, InvalidInputRejectedWithoutThrowing) {
  auto feet = quadrupedFeet();
  ContactForceDistribution dist(4);
  ContactForces out;
  const std::array<bool, 3> wrong = {true, true, true};
  EXPECT_EQ(dist.solvePassivity({.points = feet, .point_active = wrong}, {0, 0, 1}, {0, 0, 0}, {}, out),
            QpStatus::InvalidInput);
  auto soles = bipedSoles();
  EXPECT_EQ(dist.solvePassivity({.surfaces = soles}, {0, 0, 1}, {0, 0, 0}, {}, out),
            QpStatus::InvalidInput);  // 8 vertices > 4 forces
  auto bad = feet;
  bad[2].mu = -1.0;
  EXPECT_EQ(dist.solvePassivity({.points = bad}, {0, 0, 1}, {0, 0, 0}, {}, out),
            QpStatus::InvalidInput);
  PassivityWeights zero;
  zero.regularization = 0.0;
  EXPECT_EQ(dist.solvePassivity({.points = feet}, {0, 0, 1}, {0, 0, 0}, zero, out),
            QpStatus::InvalidInput);
  EXPECT_THROW(ContactForceDistribution(0), Error);
  // Usable afterwards.
  EXPECT_EQ(dist.solvePassivity({.points = feet}, {0, 0, 80}, {0, 0, 0}, {}, out), QpStatus::Optimal);
}

}  // namespace
}  // namespace walk
