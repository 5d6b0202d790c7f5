// ConvexMpc::solve, the gait scheduler's contact table and swing trajectories allocate nothing
// once constructed (process-wide operator new counter).
#include <gtest/gtest.h>

#include <vector>

#include "planners/test_convex_mpc_standard.hpp"
#include "support/allocation_counter.hpp"

#include <walk/planners/swing_trajectory.hpp>

namespace {

using walk_test::MpcCase;

TEST(ConvexMpcNoAllocation, CounterSeesAnAllocation) {
  walk::test::AllocationCounter counter;
  std::vector<double> v(10);
  v[0] = 1.0;
  EXPECT_GE(counter.count(), 1);
}

TEST(ConvexMpcNoAllocation, SolveAllocatesNothing) {
  for (int variant = 0; variant < 4; ++variant) {
    const bool structured = variant < 3;
    for (int horizon : {10, 30}) {
      auto cfg = walk_test::standardConfig(horizon);
      cfg.structured_qp = structured;
      cfg.factorization = variant == 0   ? walk::MpcFactorization::DenseCholesky
                          : variant == 1 ? walk::MpcFactorization::Woodbury
                                         : walk::MpcFactorization::Riccati;
      walk::ConvexMpc mpc(cfg);
      std::vector<walk::ConvexMpcProblem> problems;
      for (MpcCase c : {MpcCase::AllStance, MpcCase::Trot, MpcCase::TrotPush}) {
        for (int phase : {0, 3, 7}) {
          problems.push_back(mpc.makeProblem());
          walk_test::standardProblem(mpc, c, phase, problems.back());
        }
      }
      // A gait with varying stance counts (1..3 feet) as well.
      problems.push_back(mpc.makeProblem());
      walk_test::standardProblem(mpc, MpcCase::TrotPush, 0, problems.back());
      walk::GaitScheduler walk_gait(walk::namedGait("gallop", cfg.dt));
      walk_gait.contactTable(cfg.dt, problems.back().contacts);
      auto sol = mpc.makeSolution();
      walk::test::AllocationCounter counter;
      for (int rep = 0; rep < 2; ++rep) {
        for (const auto& pb : problems) {
          EXPECT_EQ(mpc.solve(pb, sol), walk::QpStatus::Optimal);
        }
      }
      EXPECT_EQ(counter.count(), 0) << "variant " << variant << " horizon " << horizon;
    }
  }
}

TEST(ConvexMpcNoAllocation, SchedulerAndSwingAllocateNothing) {
  walk::GaitScheduler sched(walk::namedGait("trot"));
  walk::ContactTable table(4, 30);
  const walk::SwingTrajectory swing(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 0.0, 0.0), 0.08,
                                    0.15);
  double sum = 0.0;
  walk::test::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) {
    sched.advance(0.01);
    sched.contactTable(0.03, table);
    sum += sched.remainingSwing(1) + swing.evaluate(0.001 * i).position.z();
  }
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(sum, 0.0);
}

}  // namespace
