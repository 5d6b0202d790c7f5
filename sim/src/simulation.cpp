#include "walk/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "walk/core/error.hpp"

namespace walk::sim {

std::string runStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return "completed";
    case RunStatus::Fell: return "fell";
    case RunStatus::Diverged: return "diverged";
    case RunStatus::ControllerFailed: return "controller_failed";
  }
  return "?";
}

namespace {

// Longest run, in time steps (keeps step counts far inside std::int64_t).
constexpr double kMaxSteps = 1e12;

// Whole number of steps in `period`, or an error naming the field.
std::int64_t wholeSteps(double period, double h, const std::string& field) {
  const double k = period / h;
  const double r = std::round(k);
  if (!(r >= 1.0) || std::abs(k - r) > 1e-6 * r) {
    std::ostringstream s;
    s << field << ": 1/rate = " << period << " s must be a whole number (>= 1) of time steps h = "
      << h << " s";
    throw Error(s.str());
  }
  return static_cast<std::int64_t>(r);
}


}  // namespace

void Simulation::readSoles(std::vector<Eigen::Isometry3d>& soles) const {
  for (std::size_t i = 0; i < soles.size(); ++i) {
    soles[i] = robot_->linkPose(robot_->footLink(static_cast<int>(i)));
  }
}

void Simulation::readLogLinks(std::vector<Eigen::Isometry3d>& poses) const {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i] = robot_->linkPose(log_link_indices_[i]);
  }
}

void validate(const SimulationConfig& c, double h) {
  require(c.duration >= h && c.duration <= kMaxSteps * h, "duration",
          "at least one time step and at most 1e12 steps", c.duration);
  require(c.control_rate > 0 && std::isfinite(c.control_rate), "controller.rate", "a number > 0",
          c.control_rate);
  require(c.log_rate > 0 && std::isfinite(c.log_rate), "log.rate", "a number > 0", c.log_rate);
  require(c.log_digits >= 0 && c.log_digits <= 17, "log.digits", "an integer in 0..17",
          c.log_digits);
  require(c.max_position > 0, "divergence.max_position", "a number > 0", c.max_position);
  require(c.max_velocity > 0, "divergence.max_velocity", "a number > 0", c.max_velocity);
  require(c.max_angular_velocity > 0, "divergence.max_angular_velocity", "a number > 0",
          c.max_angular_velocity);
  require(c.fall_height_ratio >= 0 && c.fall_height_ratio < 1, "fall.height_ratio",
          "a number in [0, 1)", c.fall_height_ratio);
  require(c.fall_tilt > 0, "fall.tilt", "a number > 0", c.fall_tilt);
  require(c.settle_tolerance > 0 && std::isfinite(c.settle_tolerance), "scoring.settle_tolerance",
          "a number > 0 m", c.settle_tolerance);
  wholeSteps(1.0 / c.control_rate, h, "controller.rate");
  wholeSteps(1.0 / c.log_rate, h, "log.rate");
}

Simulation::Simulation(const SimulationSetup& setup, std::unique_ptr<Controller> controller)
    : setup_(setup),
      controller_(std::move(controller)),
      support_polygon_(World::kMaxRecordedContacts) {
  if (!controller_) throw Error("Simulation: no controller given");
  validate(setup.world);
  const double h = setup.world.time_step;
  validate(setup.run, h);
  control_steps_ = wholeSteps(1.0 / setup.run.control_rate, h, "controller.rate");
  log_steps_ = wholeSteps(1.0 / setup.run.log_rate, h, "log.rate");
  total_steps_ = static_cast<std::int64_t>(std::llround(setup.run.duration / h));

  world_ = std::make_unique<World>(setup.world);
  robot_ = std::make_unique<Robot>(*world_, setup.robot);
  sensor_reader_ = std::make_unique<Sensors>(*robot_, setup.imu, setup.seed);
  sensor_reader_->resize(sensors_);

  for (std::size_t i = 0; i < setup.pushes.size(); ++i) {
    const Push& p = setup.pushes[i];
    const std::string field = "disturbances[" + std::to_string(i) + "]";
    require(p.magnitude >= 0 && p.magnitude <= kMaxPushForce, field + ".magnitude",
            "a number in [0, 1e9]", p.magnitude);
    require(p.start >= 0 && p.start < setup.run.duration, field + ".start",
            "a time in [0, duration)", p.start);
    require(p.duration >= h && std::isfinite(p.duration), field + ".duration",
            "at least one time step", p.duration);
    require(p.direction.allFinite() && p.direction.cwiseAbs().maxCoeff() > 0, field + ".direction",
            "a finite non-zero vector, |direction| =", p.direction.norm());
    require(p.point.cwiseAbs().maxCoeff() <= kMaxPushPoint, field + ".point",
            "coordinates within +-1e3 m, |point| =", p.point.norm());
    try {
      push_links_.push_back(p.link.empty() ? 0 : robot_->linkIndex(p.link));
    } catch (const Error& e) {
      throw Error(field + ".link: " + e.what());
    }
    // Steps [begin, end), the end clamped to the run (duration may be huge).
    const double end = std::min(p.start + p.duration, setup.run.duration + h);
    push_begin_.push_back(std::llround(p.start / h));
    push_end_.push_back(std::llround(end / h));
  }

  const Eigen::Vector3d b = robot_->basePose().translation();
  initial_height_ = b.z() - world_->terrainHeight(b.x(), b.y());
  initial_com_ = robot_->centerOfMass();

  // Scoring buffers: nothing is allocated while stepping.
  result_.initial_com = initial_com_;
  result_.total_mass = robot_->totalMass();
  result_.initial_support_polygon.reserve(static_cast<std::size_t>(World::kMaxRecordedContacts));
  support_points_.resize(2, World::kMaxRecordedContacts);
  std::size_t longest_link = 0;
  for (const std::string& l : robot_->linkNames()) longest_link = std::max(longest_link, l.size());
  result_.non_foot_contact_body.reserve(longest_link);
  for (std::size_t i = 0; i < push_begin_.size(); ++i) {
    score_end_.push_back(std::min(push_end_[i], total_steps_));
    DisturbanceScore d;
    d.start = setup.pushes[i].start;
    d.end = static_cast<double>(score_end_[i]) * h;
    result_.disturbances.push_back(d);
  }
  if (!push_begin_.empty()) {
    trace_stride_ = std::max<std::int64_t>(1, (total_steps_ + kMaxComTrace - 1) / kMaxComTrace);
    com_trace_.resize(static_cast<std::size_t>(total_steps_ / trace_stride_ + 1));
    com_trace_[0] = initial_com_.head<2>();
  }

  for (std::size_t i = 0; i < setup.run.log_links.size(); ++i) {
    try {
      log_link_indices_.push_back(robot_->linkIndex(setup.run.log_links[i]));
    } catch (const Error& e) {
      throw Error("log.links[" + std::to_string(i) + "]: " + e.what());
    }
  }
  link_poses_.resize(log_link_indices_.size());
  first_link_poses_.resize(log_link_indices_.size());

  sensor_reader_->resize(first_row_);
  soles_.resize(robot_->feet().size());
  first_soles_.resize(robot_->feet().size());
  sensor_reader_->read(0.0, sensors_);
  sensor_reader_->readGroundTruth(0.0, truth_);
  ControllerContext context;
  context.robot.name = robot_->name();
  context.robot.base_link = robot_->baseLink();
  context.robot.base = setup_.robot.base;
  context.robot.joint_names = robot_->jointNames();
  context.robot.lower_limits = robot_->lowerLimits();
  context.robot.upper_limits = robot_->upperLimits();
  context.robot.effort_limits = robot_->effortLimits();
  context.robot.feet = robot_->feet();
  context.robot.total_mass = robot_->urdfMass();  // the URDF's, not robot.mass_scale's
  context.control_period = static_cast<double>(control_steps_) * h;
  context.time_step = h;
  context.urdf = setup.robot.urdf;
  controller_->reset(context, sensors_);
  command_ = JointCommand::zero(robot_->jointPositions());
}

Simulation::~Simulation() {
  // The controller may refer to the robot; the robot must go before its world.
  controller_.reset();
  sensor_reader_.reset();
  robot_.reset();
  world_.reset();
}

bool Simulation::step(CsvLog* log) {
  if (stopped_) return false;
  const std::int64_t k = world_->stepCount();
  if (k >= total_steps_) {
    stopped_ = true;
    return false;
  }
  const double t = world_->time();
  const bool control_tick = k % control_steps_ == 0;
  const bool log_tick = log && k % log_steps_ == 0;
  if (control_tick || log_tick) {
    sensor_reader_->read(t, sensors_);
    sensor_reader_->readGroundTruth(t, truth_);
  }
  if (control_tick) {
    if (controller_->update(sensors_, command_) != ControlStatus::Ok) {
      result_.status = RunStatus::ControllerFailed;
      result_.message = "controller '" + controller_->name() + "' failed at t = " +
                        std::to_string(t) + " s: " + controller_->failureMessage();
      stopped_ = true;
      return false;
    }
    // A command of the wrong size or with a NaN / infinity never reaches the actuators: the
    // run stops as the controller's failure (the last valid command is not kept acting).
    const bool finite = command_.tau.allFinite() && command_.q.allFinite() &&
                        command_.qd.allFinite() && command_.kp.allFinite() &&
                        command_.kd.allFinite();
    if (!finite || !robot_->setCommand(command_)) {
      result_.status = RunStatus::ControllerFailed;
      result_.message = "controller '" + controller_->name() + "' at t = " + std::to_string(t) +
                        " s gave an invalid command (" +
                        (finite ? "vectors not of size n = " + std::to_string(robot_->nq())
                                : std::string("a NaN or infinite value")) +
                        ")";
      stopped_ = true;
      return false;
    }
  }
  if (log_tick) {
    readSoles(soles_);
    readLogLinks(link_poses_);
    if (k == 0) {
      // No contact force has been computed before the first step: the row waits for it.
      first_row_ = sensors_;
      first_truth_ = truth_;
      first_soles_ = soles_;
      first_link_poses_ = link_poses_;
      first_row_pending_ = true;
    } else {
      log->write(sensors_, truth_, soles_, controller_->references(), link_poses_);
    }
  }

  for (std::size_t i = 0; i < push_links_.size(); ++i) {
    if (k >= push_begin_[i] && k < push_end_[i]) {
      robot_->addForce(push_links_[i], setup_.pushes[i].force(), setup_.pushes[i].point);
    }
  }
  world_->step();
  if (first_row_pending_) {
    // The wrenches of the first step (solved from the state at t_0) and their ZMP, at the
    // soles of t_0.
    first_row_pending_ = false;
    for (std::size_t i = 0; i < first_row_.feet.size(); ++i) {
      first_row_.feet[i] = robot_->footWrench(static_cast<int>(i));
    }
    first_truth_.zmp_valid = measuredZmp(first_row_.feet, first_soles_, first_truth_.zmp);
    log->write(first_row_, first_truth_, first_soles_, controller_->references(),
               first_link_poses_);
  }

  // Divergence.
  std::string what;
  if (!robot_->stateIsSane(setup_.run.max_position, setup_.run.max_velocity,
                           setup_.run.max_angular_velocity, &what)) {
    result_.status = RunStatus::Diverged;
    std::ostringstream s;
    s << "simulation diverged at t = " << world_->time() << " s (step " << world_->stepCount()
      << "): " << what
      << "; try a smaller time step, softer contacts or lower gains";
    result_.message = s.str();
    stopped_ = true;
    return false;
  }
  // Excursions, scores and fall.
  const Eigen::Isometry3d base = robot_->basePose();
  const double tilt = std::acos(std::clamp(base.linear()(2, 2), -1.0, 1.0));
  const Eigen::Vector3d com = robot_->centerOfMass();
  result_.max_base_tilt = std::max(result_.max_base_tilt, tilt);
  result_.max_com_displacement =
      std::max(result_.max_com_displacement, (com - initial_com_).head<2>().norm());
  score(com, tilt);
  if (!result_.non_foot_contact) {
    const int link = robot_->nonFootTerrainContact();
    if (link >= 0) {
      result_.non_foot_contact = true;
      result_.non_foot_contact_time = world_->time();
      result_.non_foot_contact_body = robot_->linkNames()[static_cast<std::size_t>(link)];
    }
  }
  if (!result_.fell && setup_.robot.base == BaseType::Floating) {
    const Eigen::Vector3d p = base.translation();
    const double height = p.z() - world_->terrainHeight(p.x(), p.y());
    const bool low = setup_.run.fall_height_ratio > 0 &&
                     height < setup_.run.fall_height_ratio * initial_height_;
    const bool touched = setup_.run.fall_on_non_foot_contact && result_.non_foot_contact;
    if (low || tilt > setup_.run.fall_tilt || touched) {
      result_.fell = true;
      result_.fall_time = world_->time();
      if (setup_.run.stop_on_fall) {
        result_.status = RunStatus::Fell;
        std::ostringstream s;
        s << "robot fell at t = " << world_->time() << " s (base height " << height
          << " m, tilt " << tilt << " rad";
        if (touched) s << ", link '" << result_.non_foot_contact_body << "' touched the ground";
        s << ")";
        result_.message = s.str();
        stopped_ = true;
        return false;
      }
    }
  }
  if (observer_) observer_(*this);
  return true;
}

RunResult Simulation::run(CsvLog* log, const std::function<void(double)>& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t steps0 = world_->stepCount();
  while (step(log)) {
    if (progress && world_->stepCount() % 1000 == 0) {
      progress(static_cast<double>(world_->stepCount()) / static_cast<double>(total_steps_));
    }
  }
  // Final row at the end time.
  if (log && result_.status == RunStatus::Completed && world_->stepCount() % log_steps_ == 0) {
    sensor_reader_->read(world_->time(), sensors_);
    sensor_reader_->readGroundTruth(world_->time(), truth_);
    readSoles(soles_);
    readLogLinks(link_poses_);
    log->write(sensors_, truth_, soles_, controller_->references(), link_poses_);
  }
  const auto t1 = std::chrono::steady_clock::now();
  result_.wall_time += std::chrono::duration<double>(t1 - t0).count();
  result_.steps = world_->stepCount();
  result_.simulated_time = world_->time();
  result_.real_time_factor =
      result_.wall_time > 0 ? result_.simulated_time / result_.wall_time : 0.0;
  (void)steps0;
  result_.solver_messages = world_->solverMessages();
  result_.final_base_position = robot_->basePose().translation();
  result_.final_com = robot_->centerOfMass();
  finishScores();
  return result_;
}

void Simulation::score(const Eigen::Vector3d& com, double tilt) {
  torque_square_sum_ += robot_->jointTorques().squaredNorm();
  tilt_square_sum_ += tilt * tilt;
  ++scored_steps_;
  const std::int64_t k = world_->stepCount();  // the state at t_k, after the k-th step
  const double d = (com - initial_com_).head<2>().norm();
  for (std::size_t i = 0; i < score_end_.size(); ++i) {
    if (k > push_begin_[i] && k <= score_end_[i]) {
      DisturbanceScore& s = result_.disturbances[i];
      s.max_com_offset = std::max(s.max_com_offset, d);
      if (k == score_end_[i]) s.com_offset_at_end = d;
    }
  }
  if (!com_trace_.empty() && k % trace_stride_ == 0) {
    com_trace_[static_cast<std::size_t>(k / trace_stride_)] = com.head<2>();
  }
  if (k == kSupportPolygonStep) {
    const std::span<const Eigen::Vector3d> points = world_->robotTerrainContacts();
    const Eigen::Index n = static_cast<Eigen::Index>(points.size());
    // Rounded to 0.1 um: the corners along one sole edge then share their coordinate exactly
    // (ODE gives them round-off apart, and SupportPolygon's monotone chain, which starts from
    // the lexicographically first point, would keep a corner 1e-17 m left of its edge).
    constexpr double kQuantum = 1e-7;
    for (Eigen::Index j = 0; j < n; ++j) {
      support_points_.col(j) =
          (points[static_cast<std::size_t>(j)].head<2>() / kQuantum).array().round() * kQuantum;
    }
    if (support_polygon_.compute(support_points_.leftCols(n), 1e-9)) {
      for (int i = 0; i < support_polygon_.size(); ++i) {
        result_.initial_support_polygon.push_back(support_polygon_.vertex(i));
      }
    }
  }
}

void Simulation::finishScores() {
  const double n = static_cast<double>(scored_steps_) * robot_->nq();
  result_.torque_rms = n > 0 ? std::sqrt(torque_square_sum_ / n) : 0.0;
  result_.base_tilt_rms =
      scored_steps_ > 0 ? std::sqrt(tilt_square_sum_ / static_cast<double>(scored_steps_)) : 0.0;
  result_.final_com_displacement = (result_.final_com - initial_com_).head<2>().norm();
  result_.survived = result_.status == RunStatus::Completed && !result_.fell &&
                     !result_.non_foot_contact;
  // Settle times: the last trace sample after the push's end farther than the tolerance from
  // the final CoM; the CoM has settled from the next sample on.
  const double h = world_->timeStep();
  const bool completed =
      result_.status == RunStatus::Completed && world_->stepCount() == total_steps_;
  const Eigen::Vector2d final_xy = result_.final_com.head<2>();
  const double tol = setup_.run.settle_tolerance;
  for (std::size_t i = 0; i < score_end_.size(); ++i) {
    DisturbanceScore& d = result_.disturbances[i];
    d.settle_time = -1.0;
    const std::int64_t e = score_end_[i];
    if (!completed || e >= total_steps_ || com_trace_.empty()) continue;
    const std::int64_t first = (e + trace_stride_ - 1) / trace_stride_;
    std::int64_t last_out = -1;
    for (std::int64_t j = static_cast<std::int64_t>(com_trace_.size()) - 1; j >= first; --j) {
      if ((com_trace_[static_cast<std::size_t>(j)] - final_xy).norm() > tol) {
        last_out = j;
        break;
      }
    }
    const std::int64_t settled =
        last_out < 0 ? e : std::min((last_out + 1) * trace_stride_, total_steps_);
    d.settle_time = static_cast<double>(std::max<std::int64_t>(settled - e, 0)) * h;
  }
}

}  // namespace walk::sim
