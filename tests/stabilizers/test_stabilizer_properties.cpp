// Properties every registered stabilizer must have, each built by name from YAML through the
// factory: NaN or missing input gives Failed and a finite output holding the last good target,
// update() allocates nothing, and the loop on the LIPM converges from a small CoM offset.
#include "support/allocation_counter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "stabilizers/lipm_plant.hpp"
#include "walk/core/config/config_file.hpp"
#include "walk/core/config/config_node.hpp"
#include "walk/core/contact/support_polygon.hpp"
#include "walk/core/error.hpp"
#include "walk/stabilizers/stabilizer_factory.hpp"

namespace walk {
namespace {

using test::LipmParams;
using test::PlantState;

// One test config per registered stabilizer; a new registration without one fails below.
const std::map<std::string, std::string>& testConfigs() {
  static const std::map<std::string, std::string> configs{
      {"zmp_admittance",
       "type: zmp_admittance\ncom_height: 0.8\ngravity: 9.81\ncontrol_period: 0.001\n"
       "k_x: 8.0\nk_p: 1.5\nmax_com_offset: 0.1\n"},
      {"dcm_feedback",
       "type: dcm_feedback\ncom_height: 0.8\ngravity: 9.81\ncontrol_period: 0.001\n"
       "k_p: 3.0\nk_i: 0.5\nintegral_limit: 0.05\n"},
      {"hip_strategy",
       "type: hip_strategy\ncom_height: 0.8\ngravity: 9.81\ncontrol_period: 0.001\n"
       "k_p: 3.0\nk_i: 0.5\nintegral_limit: 0.05\nmass: 30\ntrunk_inertia: [1.5, 2.0]\n"
       "return_stiffness: 6\nreturn_damping: 5\nmax_tilt: 0.4\n"},
      // The LIPM plant's mass, a sole larger than the CoP excursions of the convergence test.
      {"passivity",
       "type: passivity\nmass: 30.0\ngravity: 9.81\ncontrol_period: 0.001\n"
       "com_stiffness: [300, 300, 3000]\ncom_damping: [150, 150, 600]\n"
       "orientation_stiffness: [300, 300, 150]\norientation_damping: [30, 30, 15]\n"
       "weights: {force: 1.0, torque: 1.0e-2, regularization: 1.0e-10}\nmu: 0.5\n"
       "sole_length: 0.3\nsole_width: 0.3\n"},
  };
  return configs;
}

std::unique_ptr<Stabilizer> make(const std::string& name) {
  const auto it = testConfigs().find(name);
  if (it == testConfigs().end()) return nullptr;
  return makeStabilizer(ConfigFile::parse(it->second, name + ".yaml").root());
}

bool finite(const StabilizerOutput& o) {
  bool ok = o.com_position.allFinite() && o.com_velocity.allFinite() && o.zmp.allFinite() &&
            o.measured_zmp.allFinite();
  for (const ContactWrench& w : o.foot_wrenches) {
    ok = ok && w.point.allFinite() && w.force.allFinite() && w.torque.allFinite();
  }
  return ok;
}

class EveryStabilizer : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    stab = make(GetParam());
    ASSERT_NE(stab, nullptr) << "no test config for registered stabilizer " << GetParam();
    EXPECT_EQ(std::string(stab->name()), GetParam());
    test::squarePolygon(polygon, Eigen::Vector2d::Zero(), 0.08);
    ref = test::standingReference(Eigen::Vector2d::Zero(), m.com_height);
  }
  StabilizerInput goodInput() const {
    PlantState s;
    s.position = Eigen::Vector2d(0.005, -0.003);
    s.zmp = s.position;
    return test::plantInput(s, ref, m, s.zmp, &polygon);
  }
  LipmParams m;
  SupportPolygon polygon;
  StabilizerReference ref;
  std::unique_ptr<Stabilizer> stab;
};

TEST_P(EveryStabilizer, NonFiniteOrMissingInputFailsWithAFiniteHeldOutput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using Corrupt = void (*)(StabilizerInput&, double);
  const std::pair<Corrupt, StabilizerFailure> cases[] = {
      {[](StabilizerInput& in, double v) { in.reference.com_position.x() = v; },
       StabilizerFailure::NonFiniteReference},
      {[](StabilizerInput& in, double v) { in.reference.zmp.y() = v; },
       StabilizerFailure::NonFiniteReference},
      {[](StabilizerInput& in, double v) { in.reference.dcm.x() = v; },
       StabilizerFailure::NonFiniteReference},
      {[](StabilizerInput& in, double v) { in.estimate.com_position.y() = v; },
       StabilizerFailure::NonFiniteEstimate},
      {[](StabilizerInput& in, double v) { in.estimate.com_velocity.x() = v; },
       StabilizerFailure::NonFiniteEstimate},
      {[](StabilizerInput& in, double v) { in.estimate.base_orientation.w() = v; },
       StabilizerFailure::NonFiniteEstimate},
      {[](StabilizerInput& in, double v) { in.feet[0].wrench.force.z() = v; },
       StabilizerFailure::NonFiniteWrench},
      {[](StabilizerInput& in, double v) { in.feet[0].wrench.torque.x() = v; },
       StabilizerFailure::NonFiniteWrench},
  };
  for (const double bad : {nan, inf}) {
    for (const auto& [corrupt, reason] : cases) {
      // Fresh (nothing good yet): a finite output anyway.
      stab->reset();
      StabilizerInput in = goodInput();
      corrupt(in, bad);
      StabilizerOutput out;
      EXPECT_EQ(stab->update(in, out), StabilizerStatus::Failed);
      EXPECT_EQ(out.failure, reason) << describe(out.failure);
      EXPECT_TRUE(finite(out));
      // After good updates: the last good targets are held.
      StabilizerOutput good;
      for (int k = 0; k < 5; ++k) ASSERT_EQ(stab->update(goodInput(), good), StabilizerStatus::Ok);
      EXPECT_EQ(stab->update(in, out), StabilizerStatus::Failed);
      EXPECT_TRUE(finite(out));
      EXPECT_EQ(out.com_position, good.com_position);
      EXPECT_EQ(out.zmp, good.zmp);
      EXPECT_EQ(out.com_velocity, Eigen::Vector3d::Zero());
    }
  }
  // Missing input: no foot in contact and no support polygon.
  StabilizerInput missing = goodInput();
  missing.feet[0].in_contact = false;
  missing.support_polygon = nullptr;
  StabilizerOutput out;
  EXPECT_EQ(stab->update(missing, out), StabilizerStatus::Failed);
  EXPECT_TRUE(out.failure == StabilizerFailure::NoContact ||
              out.failure == StabilizerFailure::MissingSupportPolygon)
      << describe(out.failure);
  EXPECT_TRUE(finite(out));
  missing = goodInput();
  missing.foot_count = kStabilizerMaxFeet + 1;
  EXPECT_EQ(stab->update(missing, out), StabilizerStatus::Failed);
  EXPECT_EQ(out.failure, StabilizerFailure::BadFootCount);
}

TEST_P(EveryStabilizer, UpdateAllocatesNothing) {
  StabilizerInput in = goodInput();
  StabilizerInput bad = goodInput();
  bad.estimate.com_velocity.y() = std::numeric_limits<double>::quiet_NaN();
  StabilizerOutput out;
  ASSERT_EQ(stab->update(in, out), StabilizerStatus::Ok);  // first update outside the count
  long allocations = 0;
  {
    test::AllocationCounter counter;
    for (int k = 0; k < 200; ++k) {
      in.estimate.com_position.x() += 1e-5;
      stab->update(in, out);
      stab->update(bad, out);
    }
    stab->reset();
    stab->update(in, out);
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
}

TEST_P(EveryStabilizer, ConvergesOnTheLipmFromASmallComOffset) {
  PlantState s;
  s.position = Eigen::Vector2d(0.01, -0.01);  // at rest, 1 cm off the reference in x and y
  s.zmp = s.position;
  StabilizerOutput out;
  const int steps = static_cast<int>(std::lround(10.0 / stab->controlPeriod()));
  for (int k = 0; k < steps; ++k) {
    ASSERT_EQ(test::stepPlant(*stab, s, ref, m, Eigen::Vector2d::Zero(), &polygon, out),
              StabilizerStatus::Ok);
    ASSERT_TRUE(finite(out));
  }
  EXPECT_LT((s.position - ref.com_position.head<2>()).norm(), 1e-4);
  EXPECT_LT(s.velocity.norm(), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryStabilizer, ::testing::ValuesIn(stabilizerNames()),
                         [](const auto& info) { return info.param; });

TEST(StabilizerFactory, UnknownNameListsTheKnownOnes) {
  const ConfigNode empty = ConfigFile::parse("{}", "x.yaml").root();
  try {
    makeStabilizer("zmp_admitance", empty);
    FAIL() << "accepted an unknown name";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("zmp_admitance"), std::string::npos) << msg;
    for (const std::string& n : stabilizerNames()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
  }
  try {
    makeStabilizer(ConfigFile::parse("type: ankle_hip_blend\n", "x.yaml").root());
    FAIL() << "accepted an unknown type";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("type"), std::string::npos) << msg;
    for (const std::string& n : stabilizerNames()) EXPECT_NE(msg.find(n), std::string::npos) << msg;
  }
}

TEST(StabilizerFactory, UnknownKeyIsRejected) {
  const std::string text = testConfigs().at("zmp_admittance") + "k_d: 1.0\n";
  try {
    makeStabilizer(ConfigFile::parse(text, "x.yaml").root());
    FAIL() << "accepted an unknown key";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("k_d"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace walk
