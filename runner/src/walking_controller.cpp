#include "walk/runner/walking_controller.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "walk/core/config/config_node.hpp"
#include "walk/core/data_path.hpp"
#include "walk/core/error.hpp"
#include "walk/core/robot/kinematics.hpp"
#include "walk/runner/controller_model.hpp"

namespace walk::runner {

void load(const ConfigNode& node, WalkingConfig& config) {
  if (node.isNull()) return;
  node.optional("plan", config.plan);
  if (!config.plan.empty()) {
    config.plan_folder = std::filesystem::path(node.source()).parent_path().string();
  }
  node.optional("steps", config.steps, NumberCheck::between(0, 10000));
  if (const auto g = node.optionalChild("straight")) {
    config.straight = true;
    g->optional("steps", config.straight_steps, NumberCheck::between(1, 1000));
    g->optional("step_length", config.straight_step_length, NumberCheck::between(-1.0, 1.0));
    g->optional("cadence", config.straight_cadence, NumberCheck::between(0.1, 10.0));
    g->optional("double_support_fraction", config.straight_double_support_fraction,
                NumberCheck::between(0.05, 0.9));
  }
  if (node.has("generator")) config.generator = node.choice("generator", patternGeneratorNames());
  node.optional("stabilizer", config.stabilizer);
  node.optional("observer", config.observer);
  loadPositionLayer(node, config.layer);
  if (const auto z = node.optionalChild("zmp_tracking")) load(*z, config.zmp_tracking);
  node.optional("feedforward", config.feedforward);
  node.optional("stance_anchor", config.stance_anchor);
  node.optional("tilt_compensation", config.tilt_compensation);
  node.optional("tracking_limit", config.tracking_limit, NumberCheck::between(1e-3, 10.0));
  if (const auto t = node.optionalChild("touchdown")) {
    t->optional("force", config.touchdown_force, NumberCheck::between(1e-3, 1e5));
    t->optional("speed", config.touchdown_speed, NumberCheck::between(1e-4, 10.0));
    t->optional("depth", config.touchdown_depth, NumberCheck::between(0.0, 0.2));
    t->optional("delay", config.touchdown_delay, NumberCheck::between(0.0, 1.0));
    t->optional("foothold", config.touchdown_foothold);
    t->optional("foothold_blend", config.touchdown_foothold_blend, NumberCheck::between(0.0, 1.0));
  }
  if (const auto c = node.optionalChild("sole_compliance")) load(*c, config.sole_compliance);
  node.optional("step_adaptation", config.step_adaptation);
}

namespace {

std::string resolvePlan(const WalkingConfig& c) {
  namespace fs = std::filesystem;
  const fs::path p(c.plan);
  if (p.is_absolute()) return c.plan;
  if (!c.plan_folder.empty() && fs::exists(fs::path(c.plan_folder) / p)) {
    return (fs::path(c.plan_folder) / p).string();
  }
  return dataPath(c.plan);  // throws listing the places looked at
}

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

FootstepPlan alignPlan(const FootstepPlan& plan, const Eigen::Isometry3d& right,
                       const Eigen::Isometry3d& left, double com_height) {
  const Eigen::Vector2d plan_mid = 0.5 * (plan.initial_right.position + plan.initial_left.position);
  const double plan_yaw = 0.5 * (plan.initial_right.yaw + plan.initial_left.yaw);
  const Eigen::Vector2d robot_mid = 0.5 * (right.translation().head<2>() + left.translation().head<2>());
  const double robot_yaw = 0.5 * (yawOf(right.linear()) + yawOf(left.linear()));
  const double angle = robot_yaw - plan_yaw;
  const Eigen::Vector2d offset = robot_mid - Eigen::Rotation2Dd(angle) * plan_mid;
  FootstepPlan moved = transformed(plan, offset, angle);
  moved.com_height = com_height;
  return moved;
}

WalkingController::WalkingController(const WalkingConfig& config) : config_(config) {}
WalkingController::~WalkingController() = default;

std::vector<std::string> WalkingController::referenceNames() const {
  return {"com_x",     "com_y",     "com_z",     "zmp_x",     "zmp_y",     "zmp_ref_x",
          "zmp_ref_y", "zmp_meas_x", "zmp_meas_y", "dcm_ref_x", "dcm_ref_y", "dcm_est_x",
          "dcm_est_y", "r_foot_x",  "r_foot_y",  "r_foot_z",  "l_foot_x",  "l_foot_y",
          "l_foot_z",  "support",   "r_sole_roll", "r_sole_pitch", "l_sole_roll",
          "l_sole_pitch", "r_cop_x", "r_cop_y", "l_cop_x", "l_cop_y"};
}

void WalkingController::reset(const sim::ControllerContext& context,
                              const sim::SensorData& sensors) {
  model_ = loadControllerModel(context, "walking");
  if (model_->legs().size() != 2) {
    throw Error("controller walking: needs a biped (two feet: robot.feet [right sole, left sole])");
  }
  dt_ = context.control_period;
  observer_ = std::make_unique<StateObserver>(*model_, context.robot.feet, config_.observer);
  if (observer_->reset(sensors) != EstimatorStatus::Ok) {
    throw Error("controller walking: the first sensor sample is unusable (non-finite)");
  }
  const ObservedState& s = observer_->state();
  ground_ = 0.5 * (s.soles[0].translation().z() + s.soles[1].translation().z());
  const double com_height = s.com.z() - ground_;

  // The plan, moved onto the robot's feet, at the robot's CoM height.
  FootstepPlan plan;
  if (config_.straight) {
    plan = straightFootstepPlan(config_.straight_steps, config_.straight_step_length, 0.2);
    const double step_time = 1.0 / config_.straight_cadence;
    plan.timing.double_support = config_.straight_double_support_fraction * step_time;
    plan.timing.single_support = step_time - plan.timing.double_support;
  } else {
    try {
      plan = config_.plan.empty() ? defaultFootstepPlan() : loadFootstepPlan(resolvePlan(config_));
    } catch (const Error& e) {
      throw Error(std::string("controller.config.plan: ") + e.what());
    }
  }
  if (config_.steps > 0 && static_cast<std::size_t>(config_.steps) < plan.steps.size()) {
    plan.steps.resize(static_cast<std::size_t>(config_.steps));
  }
  loaded_plan_ = plan;
  plan_ = alignPlan(plan, s.soles[0], s.soles[1], com_height);
  try {
    generator_ = makePatternGenerator(config_.generator, plan_);
    schedule_ = std::make_unique<StepSchedule>(plan_);
  } catch (const Error& e) {
    throw Error(std::string("controller.config.plan: ") + e.what());
  }
  generator_->generate();

  stabilizer_ = makePositionStabilizer(config_.stabilizer, *model_, sensors.q, s.base, com_height,
                                       config_.observer.gravity, dt_,
                                       "controller.config.stabilizer");
  const bool zmp_command = stabilizer_->command() == StabilizerCommand::Zmp;
  feet_admittance_.reset();
  if (config_.layer.foot_admittance_enabled.value_or(false)) {
    feet_admittance_ = std::make_unique<FootAdmittance>(config_.layer.foot_admittance);
  }
  sole_compliance_.reset();
  if (config_.sole_compliance.enabled) {
    sole_compliance_ = std::make_unique<SoleCompliance>(config_.sole_compliance);
  }
  IkSettings ik;
  ik.restarts = 0;
  ik.max_iterations = 20;
  ik.position_tolerance = 1e-9;
  ik.orientation_tolerance = 1e-9;
  ik_ = std::make_unique<WholeBodyIk>(*model_, ik);
  for (int i = 0; i < 2; ++i) {
    sole_size_[static_cast<std::size_t>(i)] =
        Eigen::Vector2d(model_->legs()[static_cast<std::size_t>(i)].sole_length,
                        model_->legs()[static_cast<std::size_t>(i)].sole_width);
  }
  contact_torques_ = std::make_unique<ContactTorques>(*model_);
  adaptation_.reset();
  if (config_.step_adaptation.enabled) {
    adaptation_ = std::make_unique<StepAdaptationLayer>(
        config_.step_adaptation, plan_, model_->legs()[0].sole_length, model_->legs()[0].sole_width);
  }
  ff_data_ = std::make_unique<RobotData>(*model_);
  for (int i = 0; i < 2; ++i) sole_frames_[static_cast<std::size_t>(i)] = model_->legs()[static_cast<std::size_t>(i)].foot;
  sole_targets_.assign(2, Eigen::Isometry3d::Identity());
  feet_.assign(2, Eigen::Isometry3d::Identity());
  swing_fraction_.fill(-1.0);
  hold_height_.fill(0.0);
  holding_.fill(false);
  swinging_.fill(false);
  liftoff_offset_.fill(0.0);
  foothold_offset_.fill(Eigen::Vector3d::Zero());
  foothold_goal_.fill(Eigen::Vector3d::Zero());
  liftoff_foothold_.fill(Eigen::Vector3d::Zero());
  anchored_.fill(true);  // the initial feet stand where the plan was moved to
  settling_.fill(false);  // the initial feet stand as they were placed
  anchor_.setZero();
  expected_acceleration_.setZero();
  // Each sole starts where it stands: on uneven ground its height differs from their mean.
  for (std::size_t k = 0; k < 2; ++k) height_offset_[k] = s.soles[k].translation().z() - ground_;
  phase_hint_ = 0;
  t0_ = sensors.time;
  base_target_ = s.base;
  zmp_tracking_.reset();
  if (zmp_command) {
    zmp_tracking_ = std::make_unique<ZmpTracking>(config_.zmp_tracking, config_.layer.max_com_offset,
                                                  com_height, config_.observer.gravity, dt_,
                                                  "controller.config.zmp_tracking");
    zmp_tracking_->reset(s.com.head<2>());
  }
  q_ = sensors.q;
  command_ = sim::JointCommand::zero(sensors.q);
  command_.kp.setConstant(config_.layer.servo_kp);
  command_.kd.setConstant(config_.layer.servo_kd);
  references_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(referenceNames().size()));
  failed_ = false;
  failure_.clear();
  sampleReference(0.0);
}

void WalkingController::sampleReference(double t) {
  const WalkingPattern& p = generator_->pattern();
  const double T = plan_.sample_period;
  const Eigen::Index n = p.size();
  const double u = std::clamp(t / T, 0.0, static_cast<double>(n - 1));
  const Eigen::Index k = std::min<Eigen::Index>(static_cast<Eigen::Index>(u), n - 2);
  const double a = n > 1 ? u - static_cast<double>(k) : 0.0;
  const Eigen::Index k1 = n > 1 ? k + 1 : k;
  StabilizerReference& r = input_.reference;
  r.com_position = (1 - a) * p.com_position.col(k) + a * p.com_position.col(k1);
  r.com_velocity = (1 - a) * p.com_velocity.col(k) + a * p.com_velocity.col(k1);
  r.zmp = (1 - a) * p.zmp.col(k) + a * p.zmp.col(k1);
  r.dcm = (1 - a) * generator_->dcm().col(k) + a * generator_->dcm().col(k1);
  const double tc = std::min(t, schedule_->duration());
  phase_hint_ = schedule_->phaseAt(tc, phase_hint_);
  const SchedulePhase& phase = schedule_->phases()[static_cast<std::size_t>(phase_hint_)];
  support_ = static_cast<int>(phase.support);
  const double progress = std::clamp((tc - phase.start) / phase.duration, 0.0, 1.0);
  for (int i = 0; i < 2; ++i) {
    const auto j = static_cast<std::size_t>(i);
    swing_fraction_[j] = phase.swing == i ? progress : -1.0;
    const Eigen::Vector4d f = (1 - a) * p.foot_pose[i].col(k) + a * p.foot_pose[i].col(k1);
    // Sole pitch: the stance foot's; a swing foot turns from its lift-off pitch to its
    // landing pitch along a smoothstep of the swing.
    double pitch = phase.feet[i].pitch;
    if (phase.swing == i) {
      pitch += (phase.landing.pitch - pitch) * progress * progress * (3.0 - 2.0 * progress);
    }
    Eigen::Isometry3d& target = sole_targets_[j];
    target.setIdentity();
    target.linear() = (Eigen::AngleAxisd(f(3), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                          .toRotationMatrix();
    target.translation() = Eigen::Vector3d(f(0), f(1), ground_ + f(2));
  }
}

namespace {

// Moves a sole target by a planar offset (x, y, yaw about the vertical through the sole).
void shiftPlanar(Eigen::Isometry3d& target, const Eigen::Vector3d& offset) {
  target.translation().head<2>() += offset.head<2>();
  target.linear() = Eigen::AngleAxisd(offset.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                    target.linear();
}

}  // namespace

bool WalkingController::touchedDown(const ObservedState& s, std::size_t k) const {
  return s.feet[k].wrench.force.z() > config_.touchdown_force;
}

std::optional<Eigen::Vector2d> WalkingController::anchorOffset(const ObservedState& s) const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    if (swing_fraction_[k] >= 0.0 || !anchored_[k] || !s.feet[k].in_contact) continue;
    sum += sole_targets_[k].translation().head<2>() + foothold_goal_[k].head<2>() -
           s.soles[k].translation().head<2>();
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

void WalkingController::anchorFootholds(const ObservedState& s) {
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t o = 1 - k;
    if (anchored_[k] || swing_fraction_[k] >= 0.0) continue;
    if (!config_.touchdown_foothold || swing_fraction_[o] >= 0.0) {
      // Footholds off, or single support without a measured foothold (the foot took no load
      // before the other lifted off): its target stands as its foothold (for stance_anchor,
      // and so that the next landing is measured against it).
      if (s.feet[k].in_contact) anchored_[k] = true;
      continue;
    }
    if (!anchored_[o]) continue;
    if (!touchedDown(s, k) || !s.feet[o].in_contact) continue;
    // The landed sole relative to the other stance sole, from the encoders alone.
    const Eigen::Isometry3d relative = s.soles[o].inverse() * s.soles[k];
    Eigen::Isometry3d other = sole_targets_[o];
    shiftPlanar(other, foothold_goal_[o]);
    const Eigen::Isometry3d landed = other * relative;
    const Eigen::Vector2d d = landed.translation().head<2>() - sole_targets_[k].translation().head<2>();
    const double yaw =
        std::remainder(yawOf(landed.linear()) - yawOf(sole_targets_[k].linear()), 2.0 * M_PI);
    if (!d.allFinite() || !std::isfinite(yaw)) continue;
    foothold_goal_[k] = Eigen::Vector3d(d.x(), d.y(), yaw);
    anchored_[k] = true;
  }
}

sim::ControlStatus WalkingController::fail(const char* why) {
  if (!failed_) {
    failed_ = true;
    failure_ = std::string("controller walking: ") + why;
  }
  return sim::ControlStatus::Failed;
}

sim::ControlStatus WalkingController::update(const sim::SensorData& sensors,
                                             sim::JointCommand& command) {
  command = command_;
  if (failed_) return sim::ControlStatus::Failed;
  if (observer_->update(sensors, dt_, expected_acceleration_) != EstimatorStatus::Ok) {
    return fail("state estimation failed (non-finite or missing sensor data)");
  }
  const ObservedState& s = observer_->state();
  if (s.contacts == 0) return sim::ControlStatus::Ok;  // nothing to stand on: hold
  const double t = sensors.time - t0_ + (adaptation_ ? adaptation_->advance() : 0.0);
  sampleReference(t);
  // The schedule phase of this tick (sampleReference found it) and the time in the schedule.
  const SchedulePhase& phase = schedule_->phases()[static_cast<std::size_t>(phase_hint_)];
  const double tc = std::min(t, schedule_->duration());
  if (adaptation_) {
    for (std::size_t k = 0; k < 2; ++k) {
      sole_xy_[k] = s.soles[k].translation().head<2>();
      sole_contact_[k] = s.feet[k].in_contact;
    }
    adaptation_->update(phase, tc, dt_, s.com.head<2>(), s.dcm, sole_xy_, sole_contact_,
                        input_.reference, sole_targets_);
  }
  // After the adaptation layer (which takes the estimate relative to the stance sole, and
  // moves the sole targets): the estimate into the frame of the commanded feet.
  if (config_.stance_anchor) {
    anchor_ = anchorOffset(s).value_or(anchor_);
    observer_->translate(anchor_);
  }
  if (config_.tilt_compensation) {  // for the next tick's orientation filter
    const StabilizerReference& r = input_.reference;
    const double w2 = config_.observer.gravity / std::max(r.com_position.z(), 1e-3);
    expected_acceleration_.head<2>() = w2 * (r.com_position.head<2>() - r.zmp);
  }
  // Tracking of the pattern, relative to the planned stance feet (so that the estimator's
  // odometry drift, which moves the estimated CoM and soles alike, does not count).
  Eigen::Vector2d sole_est = Eigen::Vector2d::Zero(), sole_plan = Eigen::Vector2d::Zero();
  int stance = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    if (swing_fraction_[k] >= 0.0) continue;
    sole_est += s.soles[k].translation().head<2>();
    sole_plan += sole_targets_[k].translation().head<2>() + foothold_goal_[k].head<2>();
    ++stance;
  }
  if (stance > 0) {
    const Eigen::Vector2d deviation = (s.com.head<2>() - sole_est / stance) -
                                      (input_.reference.com_position.head<2>() - sole_plan / stance);
    if (deviation.norm() > config_.tracking_limit) {
      return fail("the estimated CoM left the pattern (relative to the stance feet) by more than "
                  "tracking_limit");
    }
  }
  observer_->fill(input_);
  if (stabilizer_->update(input_, output_) != StabilizerStatus::Ok) {
    return fail(describe(output_.failure));
  }
  Eigen::Vector3d com = output_.com_position;
  if (zmp_tracking_) {
    StabilizerFailure failure = StabilizerFailure::None;
    if (!zmp_tracking_->comTarget(input_, output_, s.com.head<2>(), s.com_velocity.head<2>(),
                                  s.omega, ground_ + input_.reference.com_position.z(), dt_, com,
                                  failure)) {
      return fail(describe(failure));
    }
  }
  if (feet_admittance_) {
    feet_admittance_->update(output_.zmp, s.feet, s.soles, sole_size_, 2, dt_);
  }
  anchorFootholds(s);
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const bool loaded = touchedDown(s, k);
    Eigen::Isometry3d target = sole_targets_[k];
    const double height = target.translation().z() - ground_;
    if (swing_fraction_[k] >= 0.0) {
      if (!swinging_[k]) {  // lift-off: the stance's corrections fade over half a swing
        swinging_[k] = true;
        liftoff_offset_[k] = height_offset_[k];
        liftoff_foothold_[k] = foothold_offset_[k];
        anchored_[k] = false;
        if (sole_compliance_) sole_compliance_->liftOff(i);
        settling_[k] = true;
        settling_[1 - k] = false;  // the stance foot holds the ground it settled on
      }
      const double fade = std::max(0.0, 1.0 - 2.0 * swing_fraction_[k]);
      if (sole_compliance_) sole_compliance_->swing(i, fade);
      foothold_offset_[k] = liftoff_foothold_[k] * fade;
      // Until the landing is measured, the stance blend below holds the faded offset (0).
      foothold_goal_[k] = foothold_offset_[k];
      double z = height + liftoff_offset_[k] * fade;
      // Early contact in the second half of the swing: do not push the foot into the floor.
      if (swing_fraction_[k] > 0.5 && loaded && !holding_[k]) {
        holding_[k] = true;
        hold_height_[k] = z;
      }
      if (holding_[k]) z = std::max(z, hold_height_[k]);
      height_offset_[k] = z - height;  // taken into the stance at touch-down
      target.translation().z() = ground_ + z;
    } else {
      swinging_[k] = false;
      holding_[k] = false;
      // The measured foothold is taken in over foothold_blend (a step of the stiff servos'
      // target would kick the robot).
      foothold_offset_[k] += (foothold_goal_[k] - foothold_offset_[k]) *
                             (dt_ / (config_.touchdown_foothold_blend + dt_));
      // Late contact: planned on the ground but not loaded yet; keep descending. Once loaded,
      // the foot stays where it found the ground for the rest of its stance.
      if (!loaded && support_ == static_cast<int>(SupportPhase::Double) &&
          tc - phase.start > config_.touchdown_delay) {
        height_offset_[k] = std::max(-config_.touchdown_depth,
                                     height_offset_[k] - dt_ * config_.touchdown_speed);
      }
      // A foot settles in the double support after its landing, for at most the plan's double
      // support time (the last landing's stance lasts to the end of the walk).
      if (settling_[k] && support_ == static_cast<int>(SupportPhase::Double) &&
          tc - phase.start > plan_.timing.double_support) {
        settling_[k] = false;
      }
      target.translation().z() = ground_ + height + height_offset_[k];
      if (sole_compliance_ && settling_[k]) {
        sole_compliance_->settle(i, s.feet[k], s.soles[k], sole_size_[k], target, dt_);
      }
    }
    shiftPlanar(target, foothold_offset_[k]);
    if (sole_compliance_) target = sole_compliance_->apply(i, target);
    feet_[k] = feet_admittance_ && s.feet[k].in_contact && swing_fraction_[k] < 0.0
                   ? feet_admittance_->apply(i, target)
                   : target;
  }
  const double yaw = 0.5 * (yawOf(feet_[0].linear()) + yawOf(feet_[1].linear()));
  base_target_.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  if (output_.has_trunk_tilt) {
    base_target_.linear() = (Eigen::AngleAxisd(output_.trunk_tilt.x(), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(output_.trunk_tilt.y(), Eigen::Vector3d::UnitY()))
                                .toRotationMatrix() *
                            base_target_.linear();
  }
  const IkResult ik = ik_->solveCom(com, base_target_, feet_, q_, 1e-7, 8);
  if (ik.status == IkStatus::InvalidInput || !q_.allFinite()) {
    return fail("whole-body IK got a non-finite target");
  }
  // Velocity reference: the IK solution's rate, so that the servo damping does not lag the
  // swing foot behind its trajectory (kd / kp = 0.1 s with the default gains).
  command_.qd = (q_ - command_.q) / dt_;
  command_.q = q_;
  if (config_.feedforward) {
    forwardKinematics(*model_, *ff_data_, s.base, sensors.q);
    for (std::size_t k = 0; k < 2; ++k) {
      ff_wrenches_[k] = s.feet[k].in_contact ? s.feet[k].wrench : ContactWrench{};
    }
    contact_torques_->compute(*ff_data_, sole_frames_, ff_wrenches_, command_.tau);
    if (!command_.tau.allFinite()) command_.tau.setZero();
  }
  command = command_;
  const StabilizerReference& r = input_.reference;
  references_.head(20) << com.x(), com.y(), com.z(), output_.zmp.x(), output_.zmp.y(), r.zmp.x(),
      r.zmp.y(), s.zmp.x(), s.zmp.y(), r.dcm.x(), r.dcm.y(), s.dcm.x(), s.dcm.y(),
      feet_[0].translation().x(), feet_[0].translation().y(), feet_[0].translation().z(),
      feet_[1].translation().x(), feet_[1].translation().y(), feet_[1].translation().z(),
      static_cast<double>(support_);
  for (std::size_t k = 0; k < 2; ++k) {
    const Eigen::Vector3d o =
        sole_compliance_ ? sole_compliance_->offset(static_cast<int>(k)) : Eigen::Vector3d::Zero();
    references_(20 + 2 * static_cast<Eigen::Index>(k)) = o.x();
    references_(21 + 2 * static_cast<Eigen::Index>(k)) = o.y();
    const Eigen::Vector2d cop = s.feet[k].in_contact ? soleCop(s.feet[k], s.soles[k])
                                                     : Eigen::Vector2d::Zero();
    references_(24 + 2 * static_cast<Eigen::Index>(k)) = std::isfinite(cop.x()) ? cop.x() : 0.0;
    references_(25 + 2 * static_cast<Eigen::Index>(k)) = std::isfinite(cop.y()) ? cop.y() : 0.0;
  }
  return sim::ControlStatus::Ok;
}

}  // namespace walk::runner
