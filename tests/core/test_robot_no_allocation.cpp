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
  // The counter itself works: a vector allocation is seen.
  test::AllocationCounter counter;
  std::vector<double> v(100);
  v[0] = 1.0;
  EXPECT_GE(counter.count(), 1);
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

    test::AllocationCounter counter;
    forwardKinematics(model, data, base, q);
    for (const auto& leg : model.legs()) frameJacobian(model, data, leg.foot, J);
    comJacobian(model, data, Jc);
    gravityTorques(model, data, g);
    massMatrix(model, data, M);
    const Eigen::Matrix3d inertia = compositeInertia(model, data);
    legMassMatrix(model, data, 0, m_leg);
    legOperationalSpaceInertia(model, data, 0, rows, lambda);
    const IkResult result = ik.solve(base, target, q_ik);
    EXPECT_EQ(counter.count(), 0) << file;
    EXPECT_EQ(result.status, IkStatus::Converged);
    EXPECT_GT(inertia.trace(), 0.0);
  }
}

}  // namespace
}  // namespace walk
