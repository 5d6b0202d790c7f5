// CMP model: the hip torque moves the pivot; LIPM about the CMP; agreement with
// the core CMP.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "walk/core/contact/cmp.hpp"
#include "walk/core/error.hpp"
#include "walk/models/cmp_model.hpp"
#include "walk/models/lipm.hpp"
#include "support/rk4.hpp"

namespace {

using walk::CmpModel;

// xdd = (g + zdd)/z (x - p) + tau/(M z) equals (g + zdd)/z (x - cmp), and
// reduces to the LIPM without torque and vertical acceleration.
TEST(CmpModel, DynamicsAreTheLipmAboutTheCmp) {
  const CmpModel model({55.0, 9.81});
  const Eigen::Vector2d x(0.1, -0.04);
  const Eigen::Vector2d p(0.05, 0.01);
  const Eigen::Vector2d tau(12.0, -7.0);
  for (double zdd : {0.0, 1.5, -2.0}) {
    const double z = 0.78;
    const Eigen::Vector2d cmp = model.cmp(p, tau, zdd);
    EXPECT_LT((model.acceleration(x, z, zdd, p, tau) - (9.81 + zdd) / z * (x - cmp)).norm(), 1e-13);
    EXPECT_LT((model.hipTorque(p, cmp, zdd) - tau).norm(), 1e-12);
  }
  const walk::Lipm lipm({0.78, 9.81});
  EXPECT_LT((model.acceleration(x, 0.78, 0.0, p, Eigen::Vector2d::Zero()) - lipm.acceleration(x, p))
                .norm(),
            1e-13);
}

// The CMP equals the core's cmpFromZmp with tau = (-Ldot_y, Ldot_x).
TEST(CmpModel, AgreesWithCoreCmp) {
  const CmpModel model({40.0, 9.81});
  const Eigen::Vector3d zmp(0.02, -0.03, 0.0);
  const Eigen::Vector3d ldot(3.0, -5.0, 0.7);
  const double zdd = 0.4;
  const auto core = walk::cmpFromZmp(zmp, model.normalForce(zdd), ldot);
  ASSERT_TRUE(core.has_value());
  const Eigen::Vector2d cmp = model.cmp(zmp.head<2>(), Eigen::Vector2d(-ldot.y(), ldot.x()), zdd);
  EXPECT_LT((cmp - core->head<2>()).norm(), 1e-14);
}

// Hip strategy: with the ZMP limited to |p| <= d, a velocity above the
// ankle-strategy bound d w cannot be captured by the ZMP alone, but a hip
// torque placing the CMP at the capture point brings the pendulum to rest (RK4
// simulation of the torque law).
TEST(CmpModel, HipTorqueCapturesBeyondTheZmpBound) {
  const double z = 0.8, g = 9.81, d = 0.1, mass = 60.0;
  const double w = std::sqrt(g / z);
  const CmpModel model({mass, g});
  const double v0 = 1.3 * d * w;  // beyond the ankle-strategy bound
  auto simulate = [&](bool use_hip) {
    const double capture = v0 / w;  // constant cmp target (from x = 0)
    auto acc = [&](double xx) {
      const double p = d;  // ZMP at the front edge, the most the ankle can do
      const double tau =
          use_hip ? model.hipTorque(Eigen::Vector2d(p, 0), Eigen::Vector2d(capture, 0), 0.0).x()
                  : 0.0;
      return model
          .acceleration(Eigen::Vector2d(xx, 0), z, 0.0, Eigen::Vector2d(p, 0),
                        Eigen::Vector2d(tau, 0))
          .x();
    };
    // The state y = (x, v).
    auto f = [&](const Eigen::Vector2d &y, double) {
      return Eigen::Vector2d(y(1), acc(y(0)));
    };
    return walk::test::rk4(f, Eigen::Vector2d(0.0, v0), 0.0, 4.0, 4000)(1);  // 4 s at 1 ms
  };
  EXPECT_GT(simulate(false), v0);                  // diverges: not capturable with the ZMP alone
  EXPECT_LT(std::abs(simulate(true)), 1e-3 * v0);  // comes to rest over the CMP
}

TEST(CmpModel, InvalidConfigThrows) {
  try {
    CmpModel model({-1.0, 9.81});
    FAIL();
  } catch (const walk::Error &e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos);
  }
}

}  // namespace
