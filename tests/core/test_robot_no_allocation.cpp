// The robot-model algorithms allocate nothing once the RobotData workspace exists.

#include <gtest/gtest.h>

#include <vector>

#include "support/allocation_counter.hpp"
#include "walk/core/data_path.hpp"
#include "walk/core/robot/dynamics.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/whole_body_ik.hpp"

namespace walk {
namespace {

TEST(RobotNoAllocation, CounterSeesAnAllocation) {
  // The counter itself works: a std::vector and a dynamic Eigen matrix (Eigen's own aligned
  // allocator, called from inside a shared library of walk: RobotData) are both seen.
  test::AllocationCounter counter;
  std::vector<double> v(100);
  v[0] = 1.0;
  EXPECT_GE(counter.count(), 1);
  const long before = counter.count();
  Eigen::MatrixXd m = Eigen::MatrixXd::Random(7, 7);
  EXPECT_GT(counter.count(), before);
  const long before_library = counter.count();
  const auto model = RobotModel::fromUrdfFile(dataPath("models/robots/quadruped.urdf"));
  RobotData data(model);
  EXPECT_GT(counter.count(), before_library + 10);
  EXPECT_GT(m.norm(), 0.0);
}

TEST(RobotNoAllocation, KinematicsDynamicsAndIk) {
  for (const char* file : {"models/robots/biped.urdf", "models/robots/quadruped.urdf"}) {
    const auto model = RobotModel::fromUrdfFile(dataPath(file));
    RobotData data(model);
    Matrix6X J(6, model.nv());
    Eigen::Matrix3Xd Jc(3, model.nv());
    Eigen::VectorXd g(model.nv());
    Eigen::MatrixXd M(model.nv(), model.nv());
    const int rows = model.legs()[0].joints.size() >= 6 ? 6 : 3;
    Eigen::MatrixXd lambda(rows, rows), m_leg(model.legs()[0].joints.size(), model.legs()[0].joints.size());
    Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq(), 0.2);
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translation() << 0.0, 0.0, 0.8;
    LegIk ik(model, 0);
    forwardKinematics(model, data, base, q);
    const Eigen::Isometry3d target = framePose(model, data, model.legs()[0].foot);
    Eigen::VectorXd q_ik = Eigen::VectorXd::Zero(model.nq());

    // Each call on its own, so a failure names the allocating algorithm.
    const auto allocations = [](auto&& call) {
      test::AllocationCounter counter;
      call();
      return counter.count();
    };
    EXPECT_EQ(allocations([&] { forwardKinematics(model, data, base, q); }), 0) << file;
    EXPECT_EQ(allocations([&] {
                for (const auto& leg : model.legs()) frameJacobian(model, data, leg.foot, J);
              }), 0) << file;
    EXPECT_EQ(allocations([&] { comJacobian(model, data, Jc); }), 0) << file;
    EXPECT_EQ(allocations([&] { gravityTorques(model, data, g); }), 0) << file;
    EXPECT_EQ(allocations([&] { massMatrix(model, data, M); }), 0) << file;
    Eigen::Matrix3d inertia;
    EXPECT_EQ(allocations([&] { inertia = compositeInertia(model, data); }), 0) << file;
    EXPECT_EQ(allocations([&] { legMassMatrix(model, data, 0, m_leg); }), 0) << file;
    EXPECT_EQ(allocations([&] { legOperationalSpaceInertia(model, data, 0, rows, lambda); }), 0) << file;
    IkResult result;
    EXPECT_EQ(allocations([&] { result = ik.solve(base, target, q_ik); }), 0) << file;
    EXPECT_EQ(result.status, IkStatus::Converged);
    EXPECT_GT(inertia.trace(), 0.0);
  }
}

}  // namespace
}  // namespace walk
