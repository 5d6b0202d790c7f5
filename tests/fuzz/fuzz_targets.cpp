#include "fuzz/fuzz_targets.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>

#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"
#include "walk/planners/convex_mpc.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/gait.hpp"
#include "walk/planners/gait_scheduler.hpp"
#include "walk/planners/pattern_generator.hpp"
#include "walk/runner/controllers.hpp"
#include "walk/sim/robot.hpp"
#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"
#include "walk/sim/world.hpp"

namespace walk::fuzz {

namespace {

// Simulation steps taken per input: enough for ODE to integrate the initial state (where
// overflowing values assert) while keeping an input well under a second.
constexpr int kSimSteps = 20;
// Longest MPC horizon the target builds (the workspace grows as N^2; walk-mpc has no limit
// below ConvexMpcConfig's own).
constexpr int kMaxFuzzHorizon = 40;

void finding(const std::string& what) { throw FuzzFinding(what); }

// The postures walk-sim resolves ("nominal" of the shipped robots).
std::optional<sim::Posture> shippedPosture(const std::string& name, const std::string& urdf) {
  if (name != "nominal") return std::nullopt;
  const auto p = robots::shippedNominalPosture(urdf);
  if (!p) return std::nullopt;
  return sim::Posture{p->q, p->base_height};
}

}  // namespace

void urdf(std::string_view input) {
  const std::string xml(input);
  const RobotModel model = RobotModel::fromUrdfString(xml, "fuzz.urdf");
  // What walk-info prints: total mass and the CoM at the zero configuration.
  RobotData data(model);
  forwardKinematics(model, data, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(model.nq()));
  const Eigen::Vector3d com = centerOfMass(model, data);
  if (!std::isfinite(model.totalMass()) || !com.allFinite()) {
    finding("a loaded URDF gives a non-finite mass or CoM");
  }
  // The same robot in ODE, fixed base (a floating one would just fall), stepped.
  sim::World world;
  sim::RobotConfig config;
  config.urdf = "fuzz.urdf";
  config.urdf_xml = xml;
  config.base = BaseType::Fixed;
  config.base_pose.translation() = Eigen::Vector3d(0, 0, 1);
  sim::Robot robot(world, config);
  for (int k = 0; k < kSimSteps; ++k) world.step();
}

void footstepPlan(std::string_view input) {
  const ConfigFile file = ConfigFile::parse(std::string(input), "fuzz_plan.yaml");
  FootstepPlan plan;
  loadConfig(file.root(), plan);
  for (const std::string& name : patternGeneratorNames()) {
    const auto generator = makePatternGenerator(name, plan);  // walk::Error if it overflows
    generator->generate();
    const WalkingPattern& p = generator->pattern();
    const bool finite = p.time.allFinite() && p.com_position.allFinite() &&
                        p.com_velocity.allFinite() && p.com_acceleration.allFinite() &&
                        p.zmp.allFinite() && p.zmp_reference.allFinite() &&
                        p.jerk_x.allFinite() && p.jerk_y.allFinite() &&
                        p.foot_pose[0].allFinite() && p.foot_pose[1].allFinite() &&
                        generator->dcm().allFinite();
    if (!finite) finding("the " + name + " generator accepted a plan and produced a NaN");
  }
}

void scenario(std::string_view input) {
  const std::string directory = std::string(WALK_SOURCE_DIR) + "/sim/scenarios";
  sim::Scenario s = sim::parseScenario(std::string(input), "fuzz_scenario.yaml", directory,
                                       runner::controllerRegistry(), &shippedPosture);
  sim::Simulation simulation(s.setup, std::move(s.controller));
  for (int k = 0; k < kSimSteps; ++k) {
    if (!simulation.step()) break;  // fell, diverged or the controller failed: a clean stop
  }
}

void mpcProblem(std::string_view input) {
  const ConfigFile file = ConfigFile::parse(std::string(input), "fuzz_mpc.yaml");
  const ConfigNode in = file.root();
  in.expectMap();
  ConvexMpcConfig cfg;
  in.optional("horizon", cfg.horizon, NumberCheck::between(1, kMaxFuzzHorizon));
  in.optional("dt", cfg.dt);
  in.optional("vary_along_horizon", cfg.vary_along_horizon);
  in.optional("structured_qp", cfg.structured_qp);
  if (const auto b = in.optionalChild("qp_backend")) {
    cfg.qp_backend = parseQpBackend(b->as<std::string>());
  }
  if (const auto b = in.optionalChild("body")) {
    b->expectMap();
    b->optional("mass", cfg.body.mass);
    b->optional("gravity", cfg.body.gravity);
    if (const auto inertia = b->optionalChild("inertia")) {
      const Eigen::Vector3d d = inertia->as<Eigen::Vector3d>();
      cfg.body.inertia = d.asDiagonal();
    }
  }
  if (const auto w = in.optionalChild("weights")) {
    w->expectMap();
    w->optional("state", cfg.state_weights);
    w->optional("force", cfg.force_weight);
  }
  if (const auto l = in.optionalChild("limits")) {
    l->expectMap();
    l->optional("mu", cfg.mu);
    l->optional("f_min", cfg.f_min);
    l->optional("f_max", cfg.f_max);
  }
  ConvexMpc mpc(cfg);
  ConvexMpcProblem pb = mpc.makeProblem();
  const ConfigNode s = in.child("state");
  s.expectMap();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  const char* parts[] = {"rpy", "position", "angular_velocity", "velocity"};
  for (int i = 0; i < 4; ++i) {
    v.setZero();
    s.optional(parts[i], v);
    pb.state.segment<3>(3 * i) = v;
  }
  MpcCommand command;
  if (const auto c = in.optionalChild("command")) {
    c->expectMap();
    c->optional("velocity", command.velocity);
    c->optional("height", command.height);
    c->optional("yaw_rate", command.yaw_rate);
  }
  mpc.referenceFromCommand(command, pb.state, pb.reference);
  const ConfigNode feet = in.child("feet");
  feet.expectSequence(4);
  for (int i = 0; i < 4; ++i) pb.feet.col(i) = feet[i].as<Eigen::Vector3d>();
  for (int k = 0; k < mpc.horizon(); ++k) pb.feet_horizon.middleCols<4>(4 * k) = pb.feet;
  std::string gait_name = "trot";
  double phase = 0.0;
  if (const auto g = in.optionalChild("gait")) {
    g->expectMap();
    g->optional("name", gait_name);
    g->optional("phase", phase, NumberCheck::between(0, 1000));
  }
  GaitScheduler scheduler(namedGait(gait_name, cfg.dt));
  scheduler.advance(phase * cfg.dt);
  scheduler.contactTable(cfg.dt, pb.contacts);
  file.finish();

  ConvexMpcSolution solution = mpc.makeSolution();
  for (int repeat = 0; repeat < 2; ++repeat) {  // the second solve may warm start
    const QpStatus status = mpc.solve(pb, solution);
    if (!solution.forces.allFinite() || !solution.first_forces.allFinite()) {
      finding(std::string("the MPC wrote a non-finite force (status ") + toString(status) + ")");
    }
    if (status == QpStatus::Optimal && !std::isfinite(solution.cost)) {
      finding("the MPC reported optimal with a non-finite cost");
    }
  }
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"urdf", &urdf},
      {"footstep_plan", &footstepPlan},
      {"scenario", &scenario},
      {"mpc_problem", &mpcProblem},
  };
  return all;
}

}  // namespace walk::fuzz
