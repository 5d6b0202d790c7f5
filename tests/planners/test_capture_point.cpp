// Capturability of the LIPM with a rectangular sole: the N-step regions against Koolen's scalar
// recursion, the ankle-strategy yardstick, and the capture region against brute force.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/planners/capture_point.hpp"

namespace {

using walk::CapturePoint;
using walk::CapturePointConfig;

// Koolen et al. 2012: along a foot axis u the extent d_N obeys
// d_N = (d_{N-1} + l - r) e^{-w dt} + r with r the sole's half-extent along u.
TEST(CapturePoint, RegionExtentsFollowKoolensRecursion) {
  CapturePointConfig config;
  config.max_steps = 4;
  const CapturePoint cp(config);
  const double decay = std::exp(-std::sqrt(9.81 / 0.8) * config.step_time);
  const Eigen::Vector2d axes[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (const auto& u : axes) {
    const double r =
        std::abs(u.x()) * config.sole_length / 2 + std::abs(u.y()) * config.sole_width / 2;
    double d = r;
    for (int n = 0; n <= config.max_steps; ++n) {
      EXPECT_NEAR(cp.capturableExtent(n, u), d, 1e-12) << n;
      d = (d + config.max_step_length - r) * decay + r;
    }
    // The limit for infinitely many steps: d_inf = r + l e^{-w dt} / (1 - e^{-w dt}).
    EXPECT_LT(cp.capturableExtent(config.max_steps, u),
              r + config.max_step_length * decay / (1 - decay));
  }
  // The regions are nested.
  for (int n = 1; n <= config.max_steps; ++n) {
    for (int i = 0; i < cp.capturable(n - 1).size(); ++i) {
      EXPECT_TRUE(cp.capturable(n).contains(cp.capturable(n - 1).vertex(i), 1e-12)) << n;
    }
  }
}

// Yardstick (DESIGN.md): standing over the sole centre, a velocity jump v is recoverable with
// the ankle alone iff v <= d w, d the ZMP range ahead of the CoM.
TEST(CapturePoint, AnkleStrategyBound) {
  const CapturePoint cp;
  const double d = cp.config().sole_length / 2;
  const double bound = d * cp.omega();
  walk::StanceFoot stance{{0.3, -0.1}, 0.0};
  walk::LipmState s;
  s.position = stance.position;
  s.velocity = {0.999 * bound, 0.0};
  EXPECT_EQ(cp.stepsToCapture(s, stance), 0);
  s.velocity = {1.001 * bound, 0.0};
  EXPECT_EQ(cp.stepsToCapture(s, stance), 1);
  // The foot heading matters: rotated by 90 degrees the range ahead is the half-width.
  stance.yaw = M_PI / 2;
  s.velocity = {1.001 * cp.config().sole_width / 2 * cp.omega(), 0.0};
  EXPECT_EQ(cp.stepsToCapture(s, stance), 1);
  s.velocity = {0.999 * cp.config().sole_width / 2 * cp.omega(), 0.0};
  EXPECT_EQ(cp.stepsToCapture(s, stance), 0);
}

// Brute force over a grid of ZMPs in the sole: a foot position inside the 1-step capture
// region leaves the touch-down ICP inside the new sole for some ZMP; one well outside does not.
TEST(CapturePoint, OneStepCaptureRegionAgainstBruteForce) {
  const CapturePoint cp;
  const auto& config = cp.config();
  const walk::StanceFoot stance{{0.1, 0.05}, 0.3};
  walk::LipmState s;
  s.position = stance.position + Eigen::Vector2d(0.02, 0.01);
  s.velocity = {0.6, 0.15};
  ASSERT_EQ(cp.stepsToCapture(s, stance), 1);
  const walk::CaptureRegion region = cp.captureRegion(s, stance, 1);
  ASSERT_FALSE(region.empty());
  const Eigen::Vector2d xi = cp.instantaneous(s);
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(stance.yaw).toRotationMatrix();
  auto capturableBy = [&](const Eigen::Vector2d& step, double slack) {
    if ((step - stance.position).norm() > config.max_step_length + slack) return false;
    const int grid = 60;
    for (int i = 0; i <= grid; ++i) {
      for (int j = 0; j <= grid; ++j) {
        const Eigen::Vector2d local((i / double(grid) - 0.5) * config.sole_length,
                                    (j / double(grid) - 0.5) * config.sole_width);
        const Eigen::Vector2d p = stance.position + rot * local;
        const Eigen::Vector2d y = cp.afterTime(xi, p, config.step_time);
        const Eigen::Vector2d rel = rot.transpose() * (y - step);
        if (std::abs(rel.x()) <= config.sole_length / 2 + slack &&
            std::abs(rel.y()) <= config.sole_width / 2 + slack) {
          return true;
        }
      }
    }
    return false;
  };
  // Every vertex and the centroid of the region work (grid slack 4 mm).
  EXPECT_TRUE(capturableBy(region.centroid(), 0.0));
  for (int i = 0; i < region.size(); ++i) {
    EXPECT_TRUE(capturableBy(region.vertex(i), 4e-3)) << i;
  }
  // Points 2 cm outside the region along its vertex directions do not.
  for (int i = 0; i < region.size(); ++i) {
    const Eigen::Vector2d out =
        region.vertex(i) + 0.02 * (region.vertex(i) - region.centroid()).normalized();
    EXPECT_FALSE(capturableBy(out, 0.0)) << i;
  }
}

// Legs: the landing foot may not cross under the stance foot. Along the foot axes the extents
// follow the scalar recursion with the half-disk reach: forward h_L = l, towards the swing
// side h_L = l, towards the stance side h_L = -min_step_width.
TEST(CapturePoint, LegConstrainedRegionsFollowTheScalarRecursion) {
  CapturePointConfig config;
  config.max_steps = 3;
  const CapturePoint cp(config);
  const double decay = std::exp(-cp.omega() * config.step_time);
  const double l = config.max_step_length, wmin = config.min_step_width;
  const double rx = config.sole_length / 2, ry = config.sole_width / 2;
  // Forward (x): the half disk reaches h = sqrt(l^2 - wmin^2) (less the polygon's inner
  // approximation), and the extents follow the scalar recursion with it.
  const double hx = cp.reach(walk::StanceLeg::Right).support({1, 0});
  EXPECT_LE(hx, std::sqrt(l * l - wmin * wmin) + 1e-12);
  EXPECT_GE(hx, std::sqrt(l * l - wmin * wmin) * std::cos(M_PI / config.reach_vertices));
  double ahead = rx;
  for (int n = 0; n <= 3; ++n) {
    EXPECT_NEAR(cp.capturable(n, walk::StanceLeg::Right).support({1, 0}), ahead, 1e-12) << n;
    EXPECT_NEAR(cp.capturable(n, walk::StanceLeg::Left).support({1, 0}), ahead, 1e-12) << n;
    ahead = decay * (hx + ahead) + (1 - decay) * rx;
  }
  // Lateral: right stance, the next step goes left (+y) then right (-y) alternately.
  double left = ry, right = ry;      // extents of D_n(Right) along +y and -y: a_n, b_n
  double left_l = ry, right_l = ry;  // the same for D_n(Left)
  for (int n = 0; n <= 3; ++n) {
    EXPECT_NEAR(cp.capturable(n, walk::StanceLeg::Right).support({0, 1}), left, 1e-12) << n;
    EXPECT_NEAR(cp.capturable(n, walk::StanceLeg::Right).support({0, -1}), right, 1e-12) << n;
    EXPECT_NEAR(cp.capturable(n, walk::StanceLeg::Left).support({0, 1}), right_l, 1e-12) << n;
    EXPECT_NEAR(cp.capturable(n, walk::StanceLeg::Left).support({0, -1}), left_l, 1e-12) << n;
    const double next_left = decay * (l + right_l) + (1 - decay) * ry;
    const double next_right = decay * (-wmin + left_l) + (1 - decay) * ry;
    const double next_left_l = decay * (l + right) + (1 - decay) * ry;
    const double next_right_l = decay * (-wmin + left) + (1 - decay) * ry;
    left = next_left, right = next_right, left_l = next_left_l, right_l = next_right_l;
  }
  // A push towards the stance side needs more steps than without the leg constraint.
  walk::LipmState s;
  s.velocity = {0.0, -0.12 * cp.omega()};  // ICP 0.12 m to the right of the right foot
  walk::StanceFoot any{{0.0, 0.0}, 0.0, walk::StanceLeg::Any};
  walk::StanceFoot right_stance{{0.0, 0.0}, 0.0, walk::StanceLeg::Right};
  const int free_steps = cp.stepsToCapture(s, any);
  const int leg_steps = cp.stepsToCapture(s, right_stance);
  EXPECT_EQ(free_steps, 1);
  EXPECT_TRUE(leg_steps == -1 || leg_steps > free_steps) << leg_steps;
}

TEST(CapturePoint, InvalidConfigThrowsNamingTheField) {
  CapturePointConfig config;
  config.step_time = 0.0;
  try {
    CapturePoint cp(config);
    FAIL();
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("step_time"), std::string::npos);
  }
  config = {};
  config.max_steps = 9;
  EXPECT_THROW(CapturePoint{config}, walk::Error);
}

}  // namespace

namespace {

const char* kConfigYaml = R"(
com_height: 0.85
gravity: 9.81
sole_length: 0.2
sole_width: 0.1
max_step_length: 0.45
step_time: 0.35
min_step_width: 0.12
max_steps: 2
reach_vertices: 16
)";

TEST(CapturePointConfig, StrictYamlLoading) {
  CapturePointConfig config;
  walk::loadConfig(walk::ConfigFile::parse(kConfigYaml, "capture.yaml").root(), config);
  EXPECT_EQ(config.com_height, 0.85);
  EXPECT_EQ(config.max_step_length, 0.45);
  EXPECT_EQ(config.max_steps, 2);
  EXPECT_EQ(config.reach_vertices, 16);
  EXPECT_EQ(config.min_step_width, 0.12);
  auto expectError = [](const std::string& text, const std::string& needle) {
    CapturePointConfig c;
    try {
      walk::loadConfig(walk::ConfigFile::parse(text, "capture.yaml").root(), c);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const walk::Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("capture.yaml"), std::string::npos) << e.what();
    }
  };
  const std::string text = kConfigYaml;
  expectError(text + "step_tme: 0.3\n", "step_tme");  // unknown key
  expectError(text.substr(0, text.find("step_time")) +
                  "min_step_width: 0.1\nmax_steps: 2\nreach_vertices: 16\n",
              "step_time");  // missing key
  std::string bad = text;
  bad.replace(bad.find("0.45"), 4, "-0.4");
  expectError(bad, "max_step_length");
  bad = text;
  bad.replace(bad.find("reach_vertices: 16"), 18, "reach_vertices: 18");
  expectError(bad, "reach_vertices");
}

}  // namespace
