// The LIPM capturability bound M omega d: the distance d along the push from the CoM's ground
// point to the support polygon's edge (squares, random convex polygons, outside points,
// degenerate hulls), the bound's formula, the bound of the shipped biped computed from its
// model (d from the sole rectangles of biped.legs.yaml), and the comparison rows made from
// summaries with and without the fields the bound needs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"
#include "walk/runner/capturability_bound.hpp"
#include "walk/runner/comparison.hpp"
#include "walk/runner/run_plan.hpp"

namespace {

using walk::runner::capturabilityBound;
using walk::runner::supportDistance;

Eigen::Matrix2Xd square() {
  Eigen::Matrix2Xd p(2, 6);
  p << 1, -1, 0.2, -1, 1, 0,  //
      1, -1, 0.3, 1, -1, 0;    // four corners (any order) and two interior points
  return p;
}

TEST(CapturabilityBound, DistanceInASquare) {
  const auto sq = square();
  EXPECT_NEAR(*supportDistance(sq, {0, 0}, {1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(*supportDistance(sq, {0, 0}, {0, -3}), 1.0, 1e-12);  // direction need not be unit
  EXPECT_NEAR(*supportDistance(sq, {0, 0}, {1, 1}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(*supportDistance(sq, {0.5, 0}, {-1, 0}), 1.5, 1e-12);
  EXPECT_NEAR(*supportDistance(sq, {0.5, 0}, {1, 0}), 0.5, 1e-12);
  EXPECT_NEAR(*supportDistance(sq, {1, 0}, {1, 0}), 0.0, 1e-12);     // on the edge
  EXPECT_EQ(*supportDistance(sq, {1.5, 0}, {-1, 0}), 0.0);           // outside
  Eigen::Matrix2Xd segment(2, 2);
  segment << 0, 1, 0, 0;
  EXPECT_EQ(*supportDistance(segment, {0.5, 0}, {1, 0}), 0.0);
  EXPECT_FALSE(supportDistance(sq, {0, 0}, {0, 0}).has_value());
  EXPECT_FALSE(supportDistance(sq, {NAN, 0}, {1, 0}).has_value());
}

// On random convex polygons: p + d u is on the boundary, p + (d - e) u inside, p + (d + e) u out.
TEST(CapturabilityBound, DistanceReachesTheBoundary) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1, 1);
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::Matrix2Xd pts(2, 8);
    for (int i = 0; i < 8; ++i) pts.col(i) = Eigen::Vector2d(uni(rng), 0.5 * uni(rng));
    walk::SupportPolygon hull(8);
    ASSERT_TRUE(hull.compute(pts));
    if (hull.size() < 3) continue;
    const Eigen::Vector2d p = hull.centroid();
    const double angle = 3.14159 * uni(rng);
    const Eigen::Vector2d u(std::cos(angle), std::sin(angle));
    const double d = *supportDistance(pts, p, 2.0 * u);
    ASSERT_GT(d, 0.0);
    EXPECT_NEAR(hull.signedDistance(p + d * u), 0.0, 1e-9);
    EXPECT_TRUE(hull.contains(p + (d - 1e-6) * u));
    EXPECT_FALSE(hull.contains(p + (d + 1e-6) * u));
  }
}

TEST(CapturabilityBound, ImpulseIsMassOmegaDistance) {
  const double mass = 30.0, g = 9.81, z = 0.8, ground = 0.1;
  std::string why;
  const auto b = capturabilityBound(mass, {0.25, 0, z + ground}, square(), ground, {1, 0, -0.3},
                                    g, &why);
  ASSERT_TRUE(b.has_value()) << why;
  EXPECT_NEAR(b->distance, 0.75, 1e-12);
  EXPECT_NEAR(b->omega, std::sqrt(g / z), 1e-12);
  EXPECT_NEAR(b->impulse, mass * std::sqrt(g / z) * 0.75, 1e-9);
  EXPECT_FALSE(capturabilityBound(mass, {0, 0, 1}, square(), 0, {0, 0, 1}, g, &why));
  EXPECT_NE(why.find("horizontal"), std::string::npos) << why;
  EXPECT_FALSE(capturabilityBound(mass, {0, 0, -1}, square(), 0, {1, 0, 0}, g, &why));
  EXPECT_NE(why.find("above the ground"), std::string::npos) << why;
  EXPECT_FALSE(capturabilityBound(0, {0, 0, 1}, square(), 0, {1, 0, 0}, g, &why));
  EXPECT_FALSE(capturabilityBound(mass, {0, 0, 1}, square(), 0, {1, 0, 0}, 0, &why));
}

// The shipped biped at its nominal posture: d forward is from the CoM to the toe line of the
// soles (sole frame x + length / 2), sideways to the outer edge of the left sole.
TEST(CapturabilityBound, ShippedBipedFromItsModel) {
  const std::string urdf = walk::robots::bipedUrdfPath();
  const walk::RobotModel model = walk::RobotModel::fromUrdfFile(urdf);
  const auto posture = walk::robots::shippedNominalPosture(urdf);
  ASSERT_TRUE(posture.has_value());
  walk::RobotData data(model);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation().z() = posture->base_height;
  walk::forwardKinematics(model, data, base, posture->q);
  const Eigen::Vector3d com = walk::centerOfMass(model, data);
  ASSERT_EQ(model.legs().size(), 2u);
  Eigen::Matrix2Xd corners(2, 8);
  double toe = -1e9, heel = 1e9, left = -1e9;
  for (int l = 0; l < 2; ++l) {
    const auto& leg = model.legs()[static_cast<std::size_t>(l)];
    ASSERT_GT(leg.sole_length, 0.0);
    const Eigen::Isometry3d sole = walk::framePose(model, data, leg.foot);
    int k = 0;
    for (const double sx : {-0.5, 0.5})
      for (const double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d c =
            sole * Eigen::Vector3d(sx * leg.sole_length, sy * leg.sole_width, 0);
        corners.col(4 * l + k++) = c.head<2>();
      }
    toe = std::max(toe, sole.translation().x() + 0.5 * leg.sole_length);
    heel = std::min(heel, sole.translation().x() - 0.5 * leg.sole_length);
    left = std::max(left, sole.translation().y() + 0.5 * leg.sole_width);
  }
  const double g = 9.81, M = model.totalMass();
  const auto fwd = capturabilityBound(M, com, corners, 0.0, {1, 0, 0}, g);
  const auto back = capturabilityBound(M, com, corners, 0.0, {-1, 0, 0}, g);
  const auto side = capturabilityBound(M, com, corners, 0.0, {0, 1, 0}, g);
  ASSERT_TRUE(fwd && back && side);
  EXPECT_NEAR(fwd->distance, toe - com.x(), 1e-9);
  EXPECT_NEAR(back->distance, com.x() - heel, 1e-9);
  EXPECT_NEAR(side->distance, left - com.y(), 1e-9);
  EXPECT_NEAR(fwd->impulse, M * std::sqrt(g / com.z()) * (toe - com.x()), 1e-9);
  // The biped's sole is shorter ahead of the CoM than the stance is wide.
  EXPECT_LT(fwd->impulse, side->impulse);
  std::printf("biped bound: M %.2f kg, z_c %.3f m, forward %.2f N s (d %.3f m), backward %.2f N s "
              "(d %.3f m), left %.2f N s (d %.3f m)\n",
              M, com.z(), fwd->impulse, fwd->distance, back->impulse, back->distance,
              side->impulse, side->distance);
}

std::optional<walk::sim::Posture> posture(const std::string& name, const std::string& urdf) {
  if (name != "nominal") return std::nullopt;
  const auto p = walk::robots::shippedNominalPosture(urdf);
  if (!p) return std::nullopt;
  return walk::sim::Posture{p->q, p->base_height};
}

const char* const kFile = R"(
seeds: [4]
strategies: [{name: stiff, set: {controller.config.kp: 3000}}]
experiments:
  - name: quiet
    scenario: biped_push_hold.yaml
    metric: torque_rms
    pass: {survived: true}
  - name: push_left
    scenario: biped_push_hold.yaml
    set: {"disturbances[0].direction": [0, 2, 0], "disturbances[0].duration": 0.2}
    search: {key: "disturbances[0].magnitude", low: 0, high: 600, tolerance: 5, report: impulse}
    bound: capturability
    pass: {impulse: {min: 50}}
)";

TEST(CapturabilityBound, RowsFromSummaries) {
  walk::runner::PlanOptions options;
  options.program = "/bin/false";
  options.postures = &posture;
  const walk::runner::RunPlan plan(
      walk::runner::parseExperiments(kFile, "rows.yaml",
                                     std::string(WALK_SOURCE_DIR) + "/sim/scenarios"),
      options);
  ASSERT_EQ(plan.cells().size(), 2u);
  const auto& quiet = plan.cells()[0];
  const auto& push = plan.cells()[1];
  // A summary with the simulator's new fields.
  const auto full = walk::runner::SummaryFields::parse(R"({
      "status": "completed", "survived": false, "torque_rms": 12.5, "total_mass": 30.0,
      "initial_com": [0.01, 0.0, 0.81],
      "initial_support_polygon": [[-0.1, -0.15], [0.1, -0.15], [0.1, 0.15], [-0.1, 0.15]]})",
                                                       "full.json");
  const auto run = walk::runner::runRow(plan, quiet, plan.command(quiet), full);
  EXPECT_FALSE(run.survived);  // the summary's survived wins over its status
  EXPECT_FALSE(run.survived_derived);
  ASSERT_TRUE(run.value.has_value());
  EXPECT_EQ(*run.value, 12.5);
  EXPECT_EQ(run.pass, false);
  EXPECT_EQ(run.command, plan.command(quiet).shellLine());

  const std::vector<walk::runner::Probe> probes = {
      {0, true, "completed", "a"}, {600, false, "fell", "b"}, {300, true, "completed", "c"}};
  const auto row = walk::runner::searchRow(plan, push, probes, full, 300.0, 305.0);
  ASSERT_TRUE(row.value.has_value());
  EXPECT_DOUBLE_EQ(*row.value, 300.0 * 0.2);  // impulse: value x the push's duration
  ASSERT_TRUE(row.bound.has_value()) << row.note;
  const double d = 0.15;  // from y = 0 to the polygon's left edge
  EXPECT_NEAR(*row.bound, 30.0 * std::sqrt(9.81 / 0.81) * d, 1e-9);
  EXPECT_NEAR(*row.bound_distance, d, 1e-12);
  EXPECT_EQ(row.pass, true);  // impulse 60 >= 50
  EXPECT_EQ(row.command, "c");  // the largest surviving probe's

  // Without the fields: no bound, a note naming them; the metric's absence is named too.
  const auto old = walk::runner::SummaryFields::parse(R"({"status": "completed"})", "old.json");
  const auto bare = walk::runner::searchRow(plan, push, probes, old, 300.0, 305.0);
  EXPECT_FALSE(bare.bound.has_value());
  for (const char* field : {"total_mass", "initial_com", "initial_support_polygon"}) {
    EXPECT_NE(bare.note.find(field), std::string::npos) << bare.note;
  }
  EXPECT_TRUE(bare.survived_derived);
  const auto old_run = walk::runner::runRow(plan, quiet, plan.command(quiet), old);
  EXPECT_TRUE(old_run.survived);  // status completed, no survived field
  EXPECT_TRUE(old_run.survived_derived);
  EXPECT_FALSE(old_run.value.has_value());
  EXPECT_NE(old_run.note.find("torque_rms missing"), std::string::npos) << old_run.note;
}

}  // namespace
