#include "walk/runner/quadruped_mpc_controller.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "walk/core/config/config_node.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/models/single_rigid_body.hpp"
#include "walk/runner/quadruped_parts.hpp"

namespace walk::runner {

namespace {

constexpr std::array<const char*, kQuadrupedLegs> kLegNames = {"FR", "FL", "HR", "HL"};

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

Eigen::Vector2d rotate(double yaw, const Eigen::Vector2d& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Moves `value` toward `target` by at most `step` (Euclidean norm).
template <class V>
void rampToward(V& value, const V& target, double step) {
  const V diff = target - value;
  const double norm = diff.norm();
  value = norm <= step ? target : V(value + diff * (step / norm));
}

}  // namespace

ConvexMpcConfig QuadrupedMpcConfig::defaultMpc() {
  ConvexMpcConfig c;
  c.horizon = 10;
  c.dt = 0.03;
  c.mu = 0.5;
  c.f_max = 150.0;
  // MIT's weights with the position and velocity terms raised (0.25 0.25 10 2 2 50 0 0 0.3 0.2
  // 0.2 0.1 let the CoM run 8 % ahead of the command: the legs' unmodelled dynamics push
  // about 0.8 N forward, and a position weight of 2 does not pull it back).
  c.state_weights << 5, 5, 10, 50, 50, 50, 0.05, 0.05, 0.3, 5, 5, 0.1;
  return c;
}

void load(const ConfigNode& node, QuadrupedMpcConfig& config) {
  if (node.isNull()) return;
  node.optional("observer", config.observer);
  if (const auto m = node.optionalChild("mpc")) {
    ConvexMpcConfig& c = config.mpc;
    m->optional("horizon", c.horizon, NumberCheck::between(1, 100));
    m->optional("dt", c.dt, NumberCheck::between(1e-3, 1.0));
    m->optional("state_weights", c.state_weights, NumberCheck::between(0.0, 1e8));
    m->optional("force_weight", c.force_weight, NumberCheck::between(1e-12, 1e3));
    m->optional("mu", c.mu, NumberCheck::between(1e-3, 10.0));
    m->optional("f_min", c.f_min, NumberCheck::between(0.0, 1e5));
    m->optional("f_max", c.f_max, NumberCheck::between(1e-3, 1e5));
    if (!(c.f_max > c.f_min)) m->fail("f_max", "expected f_max > f_min");
    m->optional("swing_leg_coupling", config.swing_leg_coupling, NumberCheck::between(0.0, 1.0));
    if (const auto i = m->optionalChild("inertia")) {
      if (i->isSequence()) {
        Eigen::Vector3d d;
        i->read(d, NumberCheck::between(1e-6, 1e3));
        config.mpc_inertia = d;
      } else {
        const std::size_t k = i->readChoice({"gait", "base", "robot"});
        config.mpc_inertia_source =
            k == 0 ? MpcInertia::Gait : (k == 1 ? MpcInertia::Base : MpcInertia::Robot);
        config.mpc_inertia.reset();
      }
    }
  }
  if (const auto c = node.optionalChild("commands")) load(*c, config.commands);
  if (const auto s = node.optionalChild("swing")) {
    s->optional("height", config.swing_height, NumberCheck::between(0.0, 1.0));
    s->optional("kp", config.swing.kp, NumberCheck::between(0.0, 1e6));
    s->optional("kd", config.swing.kd, NumberCheck::between(0.0, 1e4));
    s->optional("feedforward", config.swing.feedforward);
  }
  node.optional("max_offset", config.max_offset, NumberCheck::between(0.0, 1.0));
  node.optional("stance_damping", config.stance_damping, NumberCheck::between(0.0, 1e4));
  node.optional("joint_damping", config.joint_damping, NumberCheck::between(0.0, 100.0));
  node.optional("failure_damping", config.failure_damping, NumberCheck::between(0.0, 100.0));
  node.optional("max_acceleration", config.max_acceleration, NumberCheck::between(1e-3, 1e3));
  node.optional("max_yaw_acceleration", config.max_yaw_acceleration,
                NumberCheck::between(1e-3, 1e3));
  node.optional("trust_window", config.trust_window, NumberCheck::between(0.0, 0.5));
  node.optional("touchdown_phase", config.touchdown_phase, NumberCheck::between(0.0, 1.0));
  node.optional("late_descent_speed", config.late_descent_speed, NumberCheck::between(0.0, 10.0));
  node.optional("late_depth", config.late_depth, NumberCheck::between(0.0, 0.5));
  node.optional("pose_error_limit", config.pose_error_limit, NumberCheck::between(0.0, 10.0));
  node.optional("slope_adaptation", config.slope_adaptation);
  node.optional("max_tilt", config.max_tilt, NumberCheck::between(0.01, 3.2));
}

QuadrupedMpcController::QuadrupedMpcController(const QuadrupedMpcConfig& config)
    : config_(config) {}

QuadrupedMpcController::~QuadrupedMpcController() = default;

std::vector<std::string> QuadrupedMpcController::referenceNames() const {
  std::vector<std::string> names = {"com_ref_x", "com_ref_y",  "com_ref_z", "com_x",
                                    "com_y",     "com_z",      "vel_x",     "vel_y",
                                    "vel_cmd_x", "vel_cmd_y",  "yaw_rate",  "yaw_rate_cmd",
                                    "roll",      "pitch",      "yaw"};
  for (const char* leg : kLegNames) {
    const std::string l(leg);
    for (const char* q : {"_stance", "_contact", "_fx", "_fy", "_fz", "_px", "_py", "_pz"}) {
      names.push_back(l + q);
    }
  }
  for (const char* q : {"ground_a0", "ground_a1", "ground_a2", "mpc_status"}) names.push_back(q);
  return names;
}

void QuadrupedMpcController::reset(const sim::ControllerContext& context,
                                   const sim::SensorData& sensors) {
  QuadrupedParts parts = makeQuadrupedParts(context, sensors, config_.observer, "quadruped_mpc");
  model_ = std::move(parts.model);
  observer_ = std::move(parts.observer);
  legs_ = std::move(parts.legs);
  const int n = model_->nq();
  dt_ = context.control_period;
  const QuadrupedState& s = observer_->state();

  iterations_ = static_cast<int>(std::lround(config_.mpc.dt / dt_));
  if (iterations_ < 1 || std::abs(iterations_ * dt_ - config_.mpc.dt) > 1e-9) {
    throw Error("controller.config.mpc.dt: " + std::to_string(config_.mpc.dt) +
                " s is not a whole number of control periods (" + std::to_string(dt_) + " s)");
  }
  // The MPC's body: the robot's mass, and an inertia per gait (mpc_inertia_source).
  const SingleRigidBodyConfig robot = singleRigidBodyFromRobot(*model_, sensors.q);
  const Eigen::Matrix3d base_inertia = baseInertiaAboutCom(*model_, sensors.q);
  // Each leg as a point mass at its CoM (the subtree of its first joint's body).
  std::array<Eigen::Matrix3d, kQuadrupedLegs> leg_inertia{};
  {
    RobotData nominal(*model_);
    forwardKinematics(*model_, nominal, Eigen::Isometry3d::Identity(), sensors.q);
    const Eigen::Vector3d com = centerOfMass(*model_, nominal);
    for (int i = 0; i < kQuadrupedLegs; ++i) {
      const int body = model_->jointBody(observer_->legJoints(i)[0]);
      const auto b = static_cast<std::size_t>(body);
      const Eigen::Vector3d r = nominal.subtree_com[b] - com;
      leg_inertia[static_cast<std::size_t>(i)] =
          nominal.subtree_mass[b] *
          (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
  }
  gaits_.clear();
  for (const QuadrupedCommand& c : config_.commands.commands()) {
    gaits_.push_back(namedGait(c.gait, config_.mpc.dt));
  }
  mpcs_.clear();
  for (const Gait& g : gaits_) {
    ConvexMpcConfig mc = config_.mpc;
    mc.body = robot;
    if (config_.mpc_inertia) {
      mc.body.inertia = config_.mpc_inertia->asDiagonal();
    } else if (config_.mpc_inertia_source == MpcInertia::Base) {
      mc.body.inertia = base_inertia;
    } else if (config_.mpc_inertia_source == MpcInertia::Gait) {
      // Leg i counts by the fraction of the contact time (some foot in stance: when forces
      // act) that it swings.
      std::array<double, kQuadrupedLegs> swing{};
      int supported = 0;
      for (int k = 0; k < g.segments; ++k) {
        const double t = (k + 0.5) * g.segment_duration;
        bool any = false;
        for (int i = 0; i < kQuadrupedLegs; ++i) any = any || g.inStance(i, t);
        if (!any) continue;
        ++supported;
        for (int i = 0; i < kQuadrupedLegs; ++i) {
          if (!g.inStance(i, t)) swing[static_cast<std::size_t>(i)] += 1.0;
        }
      }
      mc.body.inertia = base_inertia;
      const Eigen::Matrix3d c = config_.swing_leg_coupling.cwiseSqrt().asDiagonal();
      for (int i = 0; i < kQuadrupedLegs; ++i) {
        const auto k = static_cast<std::size_t>(i);
        if (supported > 0) mc.body.inertia += swing[k] / supported * (c * leg_inertia[k] * c);
      }
    }
    try {
      mpcs_.push_back(std::make_unique<ConvexMpc>(mc));
    } catch (const Error& e) {
      throw Error(std::string("controller.config.mpc: ") + e.what());
    }
  }
  mpc_ = mpcs_.front().get();
  problem_ = mpc_->makeProblem();
  solution_ = mpc_->makeSolution();

  foot_radius_ = config_.observer.estimator.foot_contact_height;
  height_ = s.com.z();
  // The nominal footholds: the starting feet relative to the CoM, in the yaw frame.
  FootPlacementConfig pc;
  const double yaw = s.rpy.z();
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const Eigen::Vector2d d = s.feet.col(i).head<2>() - s.com.head<2>();
    pc.hip_offsets.col(i) << rotate(-yaw, d), 0.0;
  }
  pc.com_height = height_;
  pc.max_offset = config_.max_offset;
  try {
    placement_ = std::make_unique<FootPlacement>(pc);
  } catch (const Error& e) {
    throw Error(std::string("controller.config: ") + e.what());
  }

  scheduler_ = GaitScheduler(gaits_.front());
  velocity_cmd_.setZero();
  yaw_rate_cmd_ = 0.0;
  pose_des_ << s.com.x(), s.com.y(), yaw;
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    scheduled_stance_[k] = scheduler_.inStance(i);
    mode_[k] = scheduled_stance_[k] ? LegMode::Stance : LegMode::Swing;
    liftoff_[k] = s.feet.col(i);
    touchdown_[k] = s.feet.col(i);
    target_[k] = s.feet.col(i);
    foothold_[k] = s.feet.col(i);
    late_time_[k] = 0.0;
    mpc_stance_[k] = false;
  }
  plane_.setZero();
  fitGround();
  forces_.setZero();
  tick_ = 0;
  solves_ = 0;
  mpc_failures_ = 0;
  last_mpc_status_ = 0;
  tau_ = Eigen::VectorXd::Zero(n);
  output_.reset("quadruped_mpc", sensors.q, context.robot.effort_limits, config_.joint_damping,
                config_.failure_damping);
  references_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(referenceNames().size()));
}

void QuadrupedMpcController::fitGround() {
  // Least squares z = a0 + a1 x + a2 y through the last touch-down points (seed 002):
  // (W'W) a = W' z with W = [1 x y]; kept unchanged when the points are (nearly) collinear.
  Eigen::Matrix3d wtw = Eigen::Matrix3d::Zero();
  Eigen::Vector3d wtz = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : touchdown_) {
    const Eigen::Vector3d w(1.0, p.x(), p.y());
    wtw.noalias() += w * w.transpose();
    wtz += w * (p.z() - foot_radius_);
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(wtw);
  if (ldlt.info() != Eigen::Success || !(std::abs(wtw.determinant()) > 1e-8)) return;
  const Eigen::Vector3d a = ldlt.solve(wtz);
  if (a.allFinite()) plane_ = a;
}

void QuadrupedMpcController::solveMpc() {
  // The MPC of the gait running now (a requested gait starts at a cycle boundary).
  for (std::size_t g = 0; g < gaits_.size(); ++g) {
    if (gaits_[g].name == scheduler_.gait().name) {
      mpc_ = mpcs_[g].get();
      break;
    }
  }
  const QuadrupedState& s = observer_->state();
  problem_.state << s.rpy, s.com, s.angular_velocity, s.com_velocity;
  const QuadrupedCommand& c = config_.commands.at(tick_ * dt_);
  const double height = c.height > 0.0 ? c.height : height_;
  MpcCommand mc;
  mc.velocity = velocity_cmd_;
  mc.yaw_rate = yaw_rate_cmd_;
  mc.height = height;
  mc.start = pose_des_;
  mpc_->referenceFromCommand(mc, problem_.state, problem_.reference);
  auto& ref = problem_.reference;
  for (Eigen::Index k = 0; k < ref.cols(); ++k) {
    // Above the ground plane, along it, and (slope adaptation) level with it.
    ref(5, k) = groundHeight(ref(3, k), ref(4, k)) + height;
    ref(11, k) = plane_(1) * ref(9, k) + plane_(2) * ref(10, k);
    if (config_.slope_adaptation) {
      const double cy = std::cos(ref(2, k)), sy = std::sin(ref(2, k));
      ref(1, k) = -std::atan(plane_(1) * cy + plane_(2) * sy);
      ref(0, k) = std::atan(-plane_(1) * sy + plane_(2) * cy);
    }
  }
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    problem_.feet.col(i) = s.feet.col(i) - Eigen::Vector3d(0.0, 0.0, foot_radius_);
  }
  scheduler_.contactTable(config_.mpc.dt, problem_.contacts);
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    // A foot that has not touched down carries nothing now.
    if (mode_[static_cast<std::size_t>(i)] == LegMode::LateContact) problem_.contacts(i, 0) = 0;
  }
  const QpStatus status = mpc_->solve(problem_, solution_);
  ++solves_;
  last_mpc_status_ = static_cast<int>(status);
  if (status == QpStatus::Optimal && solution_.first_forces.allFinite()) {
    forces_ = solution_.first_forces;
    for (int i = 0; i < kQuadrupedLegs; ++i) {
      mpc_stance_[static_cast<std::size_t>(i)] = problem_.contacts(i, 0) != 0;
    }
  } else {
    ++mpc_failures_;  // keep the last forces (legs that left stance get none)
  }
}

sim::ControlStatus QuadrupedMpcController::update(const sim::SensorData& sensors,
                                                  sim::JointCommand& command) {
  command = output_.command();
  if (output_.failed()) return sim::ControlStatus::Failed;

  // Contact trust following the planned phase: ramps over trust_window at both ends.
  const double w = config_.trust_window;
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    double t = 0.0;
    const Gait& g = scheduler_.gait();
    if (g.durations[static_cast<std::size_t>(i)] == g.segments) {
      t = 1.0;  // always in stance: no touch-down or lift-off to ramp over
    } else if (scheduler_.inStance(i)) {
      const double phase = scheduler_.stancePhase(i);
      t = w > 0.0 ? std::clamp(std::min(phase, 1.0 - phase) / w, 0.0, 1.0) : 1.0;
    }
    trust_[static_cast<std::size_t>(i)] = t;
  }
  if (observer_->update(sensors, dt_, trust_) != EstimatorStatus::Ok) {
    return output_.fail("state estimation failed (non-finite or missing sensor data)", command);
  }
  const QuadrupedState& s = observer_->state();
  if (std::acos(std::clamp(s.base.linear()(2, 2), -1.0, 1.0)) > config_.max_tilt) {
    return output_.fail("the base tilted beyond max_tilt (a fall)", command);
  }

  // The command, ramped; the gait switched at the next cycle boundary.
  const double time = tick_ * dt_;
  const std::size_t index = config_.commands.indexAt(time);
  const QuadrupedCommand& c = config_.commands.commands()[index];
  const Gait& gait = gaits_[index];
  if (gait.name != scheduler_.gait().name && !scheduler_.transitionPending()) {
    scheduler_.requestGait(gait);
  }
  rampToward(velocity_cmd_, c.velocity, config_.max_acceleration * dt_);
  yaw_rate_cmd_ += std::clamp(c.yaw_rate - yaw_rate_cmd_, -config_.max_yaw_acceleration * dt_,
                              config_.max_yaw_acceleration * dt_);
  pose_des_.head<2>() += rotate(pose_des_(2), velocity_cmd_) * dt_;
  pose_des_(2) += yaw_rate_cmd_ * dt_;
  const double limit = config_.pose_error_limit;
  const Eigen::Vector2d error = pose_des_.head<2>() - s.com.head<2>();
  if (error.norm() > limit) pose_des_.head<2>() = s.com.head<2>() + error * (limit / error.norm());
  pose_des_(2) = s.rpy.z() + std::clamp(wrapAngle(pose_des_(2) - s.rpy.z()), -limit, limit);

  if (tick_ % iterations_ == 0) solveMpc();

  // Leg control.
  legs_->computeBias(*observer_);
  const Gait& current = scheduler_.gait();
  FootPlacementState fs;
  fs.com_position = s.com;
  fs.com_velocity = s.com_velocity;
  fs.desired_velocity << rotate(s.rpy.z(), velocity_cmd_), 0.0;
  fs.yaw = s.rpy.z();
  fs.desired_yaw_rate = yaw_rate_cmd_;
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool stance = scheduler_.inStance(i);
    if (stance != scheduled_stance_[k]) {
      if (stance) {
        mode_[k] = (mode_[k] == LegMode::EarlyContact || s.touchdown[k]) ? LegMode::Stance
                                                                         : LegMode::LateContact;
        late_time_[k] = 0.0;
        if (mode_[k] == LegMode::Stance) {
          touchdown_[k] = s.feet.col(i);
          fitGround();
        }
      } else {
        mode_[k] = LegMode::Swing;
        liftoff_[k] = s.feet.col(i);
      }
      scheduled_stance_[k] = stance;
    }
    switch (mode_[k]) {
      case LegMode::Stance:
        legs_->stance(*observer_, i, mpc_stance_[k] ? Eigen::Vector3d(forces_.col(i))
                                                    : Eigen::Vector3d::Zero(),
                      config_.stance_damping, tau_);
        target_[k] = s.feet.col(i);
        break;
      case LegMode::EarlyContact:
        legs_->stance(*observer_, i, Eigen::Vector3d::Zero(), config_.stance_damping, tau_);
        target_[k] = s.feet.col(i);
        break;
      case LegMode::Swing: {
        const double duration = current.swingTime(i);
        const double remaining = scheduler_.remainingSwing(i);
        const double elapsed = std::clamp(duration - remaining, 0.0, duration);
        Eigen::Vector3d p = placement_->footstep(i, fs, remaining, current.stanceTime(i));
        p.z() = groundHeight(p.x(), p.y()) + foot_radius_;
        foothold_[k] = p;
        const SwingTrajectory swing(liftoff_[k], p, config_.swing_height,
                                    duration > 0.0 ? duration : dt_);
        const SwingTrajectory::Sample r = swing.evaluate(elapsed);
        legs_->swing(*observer_, i, r.position, r.velocity, r.acceleration, config_.swing, tau_);
        target_[k] = r.position;
        if (s.touchdown[k] && elapsed > config_.touchdown_phase * duration) {
          mode_[k] = LegMode::EarlyContact;
          touchdown_[k] = s.feet.col(i);
          fitGround();
        }
        break;
      }
      case LegMode::LateContact: {
        late_time_[k] += dt_;
        const double depth = config_.late_descent_speed * late_time_[k];
        const bool deepest = depth >= config_.late_depth;
        Eigen::Vector3d p = foothold_[k];
        p.z() -= deepest ? config_.late_depth : depth;
        const Eigen::Vector3d v(0.0, 0.0, deepest ? 0.0 : -config_.late_descent_speed);
        legs_->swing(*observer_, i, p, v, Eigen::Vector3d::Zero(), config_.swing, tau_);
        target_[k] = p;
        if (s.touchdown[k]) {
          mode_[k] = LegMode::Stance;
          touchdown_[k] = s.feet.col(i);
          fitGround();
        }
        break;
      }
    }
  }
  scheduler_.advance(dt_);
  ++tick_;

  if (output_.apply(tau_, command) != sim::ControlStatus::Ok) return sim::ControlStatus::Failed;

  // References.
  Eigen::Index r = 0;
  auto put = [&](double v) { references_(r++) = v; };
  const auto& ref = problem_.reference;
  put(ref(3, 0));
  put(ref(4, 0));
  put(ref(5, 0));
  for (int j = 0; j < 3; ++j) put(s.com(j));
  const Eigen::Vector2d v_yaw = rotate(-s.rpy.z(), s.com_velocity.head<2>());
  put(v_yaw.x());
  put(v_yaw.y());
  put(velocity_cmd_.x());
  put(velocity_cmd_.y());
  put(s.angular_velocity.z());
  put(yaw_rate_cmd_);
  for (int j = 0; j < 3; ++j) put(s.rpy(j));
  for (int i = 0; i < kQuadrupedLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    put(scheduled_stance_[k] ? 1.0 : 0.0);
    put(s.touchdown[k] ? 1.0 : 0.0);
    const bool loaded = mode_[k] == LegMode::Stance && mpc_stance_[k];
    for (int j = 0; j < 3; ++j) put(loaded ? forces_(j, i) : 0.0);
    for (int j = 0; j < 3; ++j) put(target_[k](j));
  }
  for (int j = 0; j < 3; ++j) put(plane_(j));
  put(last_mpc_status_);
  return sim::ControlStatus::Ok;
}

}  // namespace walk::runner
