// The QP solve path and the contact-force distribution perform no heap allocation once the
// workspace exists.
//
// Two guards: Eigen's runtime guard (EIGEN_RUNTIME_NO_MALLOC here and at the top of the qp and
// wrench sources; it asserts only in builds without NDEBUG), and a counter of every call to
// malloc / calloc / realloc in the process (tests/support/allocation_counter.hpp), which works
// in Release builds and also sees std:: containers and operator new.
#define EIGEN_RUNTIME_NO_MALLOC

#include <array>
#include <cstddef>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <walk/core/qp/qp_solver.hpp>
#include <walk/core/wrench/contact_force_distribution.hpp>

#include "core/test_qp_random.hpp"
#include "support/allocation_counter.hpp"

namespace walk {
namespace {

/// Number of heap allocations made by f(); Eigen's guard is armed meanwhile.
template <class F>
long allocationsDuring(F&& f) {
  test::AllocationCounter counter;
  Eigen::internal::set_is_malloc_allowed(false);
  f();
  Eigen::internal::set_is_malloc_allowed(true);
  return counter.count();
}

TEST(QpNoAllocation, CounterTripsOnDeliberateAllocation) {
  // An Eigen allocation in this file...
  const long here = [] {
    test::AllocationCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    return counter.count() + static_cast<long>(v.size() - 100);
  }();
  EXPECT_GE(here, 1);
  // ...and one inside the library: a result that must be resized.
  ActiveSetQpSolver as(20, 30);
  const auto q = test::makeRandomQp(20, 30, 1);
  QpResult fresh;
  test::AllocationCounter counter;
  as.solve(q.ref(), fresh);
  EXPECT_GE(counter.count(), 1);
}

#ifndef NDEBUG
// With assertions on, Eigen's guard itself aborts on an allocation, here and inside the library.
TEST(QpNoAllocationDeathTest, EigenGuardTripsOnDeliberateAllocation) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::VectorXd v(100);
        v.setZero();
      },
      "heap allocation is forbidden");
  EXPECT_DEATH(
      {
        ActiveSetQpSolver as(20, 30);
        const auto q = test::makeRandomQp(20, 30, 1);
        QpResult fresh;  // must be resized inside solve()
        Eigen::internal::set_is_malloc_allowed(false);
        as.solve(q.ref(), fresh);
      },
      "heap allocation is forbidden");
}
#endif

TEST(QpNoAllocation, ActiveSetSolveColdWarmInfeasibleNotConvex) {
  ActiveSetQpSolver as(150, 300);
  const auto big = test::makeRandomQp(150, 300, 2);
  const auto mid = test::makeRandomQp(60, 100, 3);
  auto infeasible = test::makeRandomQp(60, 100, 4);
  infeasible.C.row(1) = infeasible.C.row(0);
  infeasible.lb[0] = 1.0;
  infeasible.ub[0] = std::numeric_limits<double>::infinity();
  infeasible.lb[1] = -std::numeric_limits<double>::infinity();
  infeasible.ub[1] = -1.0;
  auto nonconvex = mid;
  nonconvex.H(0, 0) = -1.0;
  // Same H and C as mid, other g and bounds: the warm solve after mid is a hot start.
  auto mid_moved = mid;
  mid_moved.g *= 1.05;
  mid_moved.ub.array() += 1e-3;
  mid_moved.lb.array() += 1e-3;
  // One result object per problem size, sized by a first solve.
  QpResult r_big, r_mid;
  ASSERT_EQ(as.solve(big.ref(), r_big), QpStatus::Optimal);
  ASSERT_EQ(as.solve(mid.ref(), r_mid), QpStatus::Optimal);
  QpStatus s1{}, s2{}, s3{}, s4{}, s5{}, s6{};
  bool hot = false;
  const long n = allocationsDuring([&] {
    s1 = as.solve(big.ref(), r_big);
    s2 = as.solve(mid.ref(), r_mid);
    s3 = as.solve(mid.ref(), r_mid, true);
    s6 = as.solve(mid_moved.ref(), r_mid, true);
    hot = r_mid.hot_started;
    s4 = as.solve(infeasible.ref(), r_mid);
    s5 = as.solve(nonconvex.ref(), r_mid);
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(s1, QpStatus::Optimal);
  EXPECT_EQ(s2, QpStatus::Optimal);
  EXPECT_EQ(s3, QpStatus::Optimal);
  EXPECT_EQ(s6, QpStatus::Optimal);
  EXPECT_TRUE(hot);
  EXPECT_EQ(s4, QpStatus::Infeasible);
  EXPECT_EQ(s5, QpStatus::NotConvex);
}

TEST(QpNoAllocation, ForceDistribution) {
  std::array<ContactPoint, 4> feet;
  const double x = 0.19, y = 0.11;
  const Eigen::Vector3d p[4] = {{x, -y, -0.3}, {x, y, -0.3}, {-x, -y, -0.3}, {-x, y, -0.3}};
  for (int i = 0; i < 4; ++i) {
    feet[i].position = p[i];
    feet[i].mu = 0.6;
    feet[i].f_max = 150.0;
  }
  std::array<SurfaceContact, 2> soles;
  for (int s = 0; s < 2; ++s) {
    soles[s].position = Eigen::Vector3d(0.0, s == 0 ? -0.1 : 0.1, -0.8);
    soles[s].vertices = SurfaceContact::rectangle(0.2, 0.1);
  }
  const std::array<bool, 4> trot = {true, false, false, true};
  ContactForceDistribution dist(8);
  ContactForces quad, biped;
  Eigen::Matrix<double, 6, 1> b;
  b << 5, 0, 90, 1, -2, 0;
  ASSERT_EQ(dist.solveBalance({.points = feet}, b, {}, quad), QpStatus::Optimal);
  ASSERT_EQ(dist.solvePassivity({.surfaces = soles}, {0, 0, 600}, {3, 4, 0}, {}, biped),
            QpStatus::Optimal);
  QpStatus s1{}, s2{}, s3{}, s4{};
  const long n = allocationsDuring([&] {
    s1 = dist.solveBalance({.points = feet}, b, {}, quad);
    s2 = dist.solveBalance({.points = feet}, b, {}, quad);  // warm
    s3 = dist.solveBalance({.points = feet, .point_active = trot}, b, {}, quad);
    s4 = dist.solvePassivity({.surfaces = soles}, {0, 0, 600}, {3, 4, 0}, {}, biped);
  });
  EXPECT_EQ(n, 0);
  EXPECT_EQ(s1, QpStatus::Optimal);
  EXPECT_EQ(s2, QpStatus::Optimal);
  EXPECT_EQ(s3, QpStatus::Optimal);
  EXPECT_EQ(s4, QpStatus::Optimal);
}

}  // namespace
}  // namespace walk
