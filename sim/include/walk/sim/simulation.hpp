#pragma once
/// \file
/// A simulation run: world + robot + sensors + controller + pushes, stepped to a duration,
/// with the divergence check, fall detection, logging and the run summary.
///
/// Step k (time t_k = k h):
///   1. every `control_steps` steps: read the sensors at t_k, controller.update(), new command;
///   2. every `log_steps` steps: write the log row of t_k (sensors at t_k, the link poses of
///      log_links at t_k; the foot wrenches are those of the last step, and for the first row,
///      which has no last step, those of the first step, so that it has forces and a ZMP too);
///   3. add the pushes active at step k;
///   4. World::step() (actuators evaluate the command, contacts, integration);
///   5. divergence check (non-finite or exploding body state: the run stops, status Diverged)
///      and fall check (base below fall_height_ratio of its initial height above the terrain,
///      or tilted more than fall_tilt, or, with fall_on_non_foot_contact, a robot body other
///      than the feet touching the terrain: status Fell, the run stops if stop_on_fall);
///   6. scoring from the ground truth after the step (RunResult; no allocation).
///
/// Scores (RunResult), over the N steps taken, with c_k the CoM after step k (c_0 initial),
/// d_k = |(c_k - c_0)_xy| its horizontal displacement, theta_k the base tilt (angle of the
/// base z axis from vertical) and tau_k the applied joint torques (n x 1):
///   torque_rms = sqrt(sum_k |tau_k|^2 / (N n)),   base_tilt_rms = sqrt(sum_k theta_k^2 / N),
///   max_com_displacement = max_k d_k,   final_com_displacement = d_N,
///   per push i over its steps (b_i, e_i]: com_offset_at_end = d_{e_i},
///   max_com_offset = max d_k, and settle_time = the time after the push's end from which on
///   |(c_k - c_N)_xy| <= settle_tolerance for every k (-1 if the run did not complete or the
///   push did not end before the run's end). The settle time reads a CoM trace sized at
///   construction (one sample every max(1, ceil(N_total / kMaxComTrace)) steps, so the
///   settle time has that resolution). initial_support_polygon is the convex hull (world
///   x-y) of the robot's terrain contact points found in step 50 (empty if the run stopped
///   earlier or nothing touched).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "walk/core/contact/support_polygon.hpp"
#include "walk/sim/controller.hpp"
#include "walk/sim/csv_log.hpp"
#include "walk/sim/push.hpp"
#include "walk/sim/robot.hpp"
#include "walk/sim/sensors.hpp"
#include "walk/sim/world.hpp"

namespace walk::sim {

/// Run parameters.
struct SimulationConfig {
  /// Simulated duration [s] (> 0).
  double duration = 5.0;
  /// Controller rate [Hz] (> 0); 1/rate must be a whole number of time steps.
  double control_rate = 1000.0;
  /// Log rate [Hz] (> 0); 1/rate must be a whole number of time steps.
  double log_rate = 1000.0;
  /// Significant digits of the numbers in the CSV log (printf "%.<digits>g"), 1..17; 0 writes
  /// the shortest text that reads back to the same double (exact, about 3x slower to write).
  int log_digits = 9;
  /// Links whose world poses are logged (columns link_<name>_x .. _qz, csv_log.hpp), in this
  /// order; empty: none. Each must be a link of the robot (error naming log.links).
  std::vector<std::string> log_links;
  /// Divergence limits: body distance from the origin [m], speed [m/s], angular speed [rad/s].
  double max_position = 1.0e3;
  double max_velocity = 1.0e2;
  double max_angular_velocity = 1.0e3;
  /// Fall: base origin height above the terrain below this fraction of the initial height
  /// (0 disables) ...
  double fall_height_ratio = 0.5;
  /// ... or base z axis tilted from vertical by more than this angle [rad] (floating base).
  double fall_tilt = 1.0;
  /// Stop the run when the robot falls.
  bool stop_on_fall = true;
  /// A robot body other than the feet' bodies touching the terrain counts as a fall
  /// (floating base).
  bool fall_on_non_foot_contact = true;
  /// Scoring: the CoM has settled after a push once it stays within this horizontal distance
  /// of the run's final CoM [m] (> 0).
  double settle_tolerance = 0.005;
};

/// Most samples of the CoM trace behind the settle times (RunResult::disturbances).
inline constexpr std::int64_t kMaxComTrace = std::int64_t{1} << 21;
/// The step after which RunResult::initial_support_polygon is taken.
inline constexpr std::int64_t kSupportPolygonStep = 50;

/// Scores of one disturbance (a push), see the file comment.
struct DisturbanceScore {
  double start = 0.0;  ///< [s]
  double end = 0.0;    ///< start + duration, at most the run's duration [s]
  /// Horizontal CoM displacement from the initial CoM at the push's end [m] (-1 if the run
  /// stopped before it).
  double com_offset_at_end = -1.0;
  /// Largest horizontal CoM displacement from the initial CoM during the push [m].
  double max_com_offset = 0.0;
  /// Time after the push's end until the horizontal CoM stays within settle_tolerance of the
  /// run's final CoM [s]; -1 if the run stopped early or the push did not end before the run.
  double settle_time = -1.0;
};

/// Throws walk::Error naming the field when a parameter is out of range.
void validate(const SimulationConfig& config, double time_step);

/// How a run ended.
enum class RunStatus { Completed, Fell, Diverged, ControllerFailed };
std::string runStatusName(RunStatus status);

/// Summary of a run.
struct RunResult {
  RunStatus status = RunStatus::Completed;
  std::string message;          ///< why it stopped early (empty when completed)
  bool fell = false;            ///< the robot fell (even if the run continued)
  double fall_time = -1.0;      ///< time of the fall [s], -1 if it did not fall
  double simulated_time = 0.0;  ///< [s]
  std::int64_t steps = 0;
  double wall_time = 0.0;          ///< [s]
  double real_time_factor = 0.0;   ///< simulated_time / wall_time
  std::int64_t solver_messages = 0;  ///< ODE solver warnings while stepping
  Eigen::Vector3d final_base_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d final_com = Eigen::Vector3d::Zero();
  /// Largest horizontal distance of the CoM from its initial position over the run [m].
  double max_com_displacement = 0.0;
  /// Largest tilt of the base z axis from vertical over the run [rad].
  double max_base_tilt = 0.0;

  /// A robot body other than the feet touched the terrain (even if not counted as a fall),
  /// first at this time [s] (-1 if never), the link owning that body's frame.
  bool non_foot_contact = false;
  double non_foot_contact_time = -1.0;
  std::string non_foot_contact_body;
  /// Completed, did not fall and nothing but the feet touched the terrain.
  bool survived = false;
  /// Scores from the ground truth (see the file comment).
  double torque_rms = 0.0;              ///< [N m] (or N for prismatic joints)
  double final_com_displacement = 0.0;  ///< horizontal, from the initial CoM [m]
  double base_tilt_rms = 0.0;           ///< [rad]
  std::vector<DisturbanceScore> disturbances;  ///< one per push, in scenario order
  Eigen::Vector3d initial_com = Eigen::Vector3d::Zero();  ///< [m]
  double total_mass = 0.0;  ///< of the simulated robot (with robot.mass_scale) [kg]
  /// Convex hull of the robot's terrain contact points after kSupportPolygonStep steps,
  /// counter-clockwise, world x-y [m].
  std::vector<Eigen::Vector2d> initial_support_polygon;
};

/// Everything a run is made of.
struct SimulationSetup {
  WorldConfig world;
  RobotConfig robot;
  ImuConfig imu;
  std::vector<Push> pushes;
  SimulationConfig run;
  std::uint64_t seed = 1;
};

/// One simulation run. Not copyable.
class Simulation {
 public:
  /// Builds world, robot and sensors and resets the controller on the first sample.
  /// Throws walk::Error for invalid settings (naming the field) or an unknown push link.
  Simulation(const SimulationSetup& setup, std::unique_ptr<Controller> controller);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  World& world() { return *world_; }
  Robot& robot() { return *robot_; }
  Controller& controller() { return *controller_; }
  const SimulationSetup& setup() const { return setup_; }
  /// Sensor data of the last control tick (what the controller received).
  const SensorData& sensors() const { return sensors_; }
  /// The simulator's ground truth at the same tick (for logging and scoring; never given to
  /// the controller).
  const GroundTruth& groundTruth() const { return truth_; }

  /// Called after every step that completed without stopping the run (for scoring that needs
  /// more than RunResult, e.g. the true foot poses of a walk). Not called from update(); must
  /// not throw. Set before run().
  using StepObserver = std::function<void(Simulation&)>;
  void setStepObserver(StepObserver observer) { observer_ = std::move(observer); }

  /// Advances one step (see the file comment). Returns false when the run must stop
  /// (status() tells why). Never throws; logs to `log` if not null.
  bool step(CsvLog* log = nullptr);
  /// Steps until the duration or a stop; `progress(fraction)` is called every 1000 steps.
  RunResult run(CsvLog* log = nullptr, const std::function<void(double)>& progress = {});

  RunStatus status() const { return result_.status; }
  const RunResult& result() const { return result_; }
  /// Steps of the whole run: round(duration / h).
  std::int64_t totalSteps() const { return total_steps_; }

 private:
  SimulationSetup setup_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<Sensors> sensor_reader_;
  std::unique_ptr<Controller> controller_;
  SensorData sensors_;
  GroundTruth truth_;
  JointCommand command_;
  std::vector<int> push_links_;
  std::vector<std::int64_t> push_begin_, push_end_;
  std::int64_t control_steps_ = 1, log_steps_ = 1, total_steps_ = 0;
  double initial_height_ = 0.0;
  Eigen::Vector3d initial_com_ = Eigen::Vector3d::Zero();
  RunResult result_;
  bool stopped_ = false;
  StepObserver observer_;
  // Scoring accumulators and buffers (sized at construction).
  void score(const Eigen::Vector3d& com, double tilt);
  void finishScores();
  double torque_square_sum_ = 0.0, tilt_square_sum_ = 0.0;
  std::int64_t scored_steps_ = 0;
  std::vector<Eigen::Vector2d> com_trace_;  ///< horizontal CoM every trace_stride_ steps
  std::int64_t trace_stride_ = 1;
  std::vector<std::int64_t> score_end_;     ///< last step of each push's scoring window
  SupportPolygon support_polygon_;
  Eigen::Matrix2Xd support_points_;         ///< (2 x World::kMaxRecordedContacts)
  // Logging: sole frames and logged link poses (world) of the row being written; the first
  // row, held back until the first step has computed the contact forces.
  void readSoles(std::vector<Eigen::Isometry3d>& soles) const;
  void readLogLinks(std::vector<Eigen::Isometry3d>& poses) const;
  std::vector<Eigen::Isometry3d> soles_, first_soles_;
  std::vector<int> log_link_indices_;  ///< robot link index of each of run.log_links
  std::vector<Eigen::Isometry3d> link_poses_, first_link_poses_;
  SensorData first_row_;
  GroundTruth first_truth_;  ///< ground truth of the first row (written after the first step)
  bool first_row_pending_ = false;
};

}  // namespace walk::sim
