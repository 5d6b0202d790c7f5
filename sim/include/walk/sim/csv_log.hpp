#pragma once
/// \file
/// The CSV log of a run: one row per logged tick, a header naming every column.
///
/// Columns: t; base_x, base_y, base_z, base_qw, base_qx, base_qy, base_qz (base link pose,
/// world); base_vx..base_vz, base_wx..base_wz (origin velocity and angular velocity, world);
/// com_x..com_z, com_vx..com_vz (whole-body CoM position [m] and velocity [m/s], world);
/// q_<joint>, qd_<joint>, tau_<joint> for every joint; for every foot: <foot>_fx, _fy, _fz,
/// _tx, _ty, _tz (ground wrench at the sole origin, sole frame), <foot>_world_fx, _world_fy,
/// _world_fz (the same force in world axes, f_w = R_sole f_sole: summed over the feet it is the
/// total ground force) and <foot>_px, _py, _pz (sole origin, world [m]); zmp_x, zmp_y, zmp_z
/// (measured, world; empty when no foot is loaded); imu_gx..imu_gz, imu_ax..imu_az (IMU frame);
/// ref_<name> for each controller reference; then, for every logged link (log.links):
/// link_<link>_x, _y, _z, _qw, _qx, _qy, _qz (the link frame's origin [m] and orientation,
/// world; the same pose walk::forwardKinematics gives for that link). Numbers are written as
/// printf's "%.<digits>g" (9 significant digits by default, walk::text::writeGeneral) or, with
/// digits 0, as the shortest text that reads back to the same double; two identical runs give
/// byte-identical files either way.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdio>
#include <string>
#include <vector>

#include "walk/sim/ground_truth.hpp"
#include "walk/sim/sensors.hpp"

namespace walk::sim {

/// Writes the CSV log to a file, buffered. Not copyable.
class CsvLog {
 public:
  /// Opens `path` for writing and writes the header; walk::Error naming the path on failure,
  /// or if digits is not in 0..17 (0: shortest round-trip text, else significant digits).
  /// `links`: the logged links (SimulationConfig::log_links), in their columns' order.
  CsvLog(const std::string& path, const std::vector<std::string>& joints,
         const std::vector<std::string>& feet, const std::vector<std::string>& references,
         int digits = 9, const std::vector<std::string>& links = {});
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  /// Appends one row: the base and CoM columns from `truth`, the others from `s`, the sole
  /// frames (world pose of each foot's sole, in the feet's order; as many as s.feet) and the
  /// logged links' world poses (as many as the header's links). Allocates nothing after the
  /// first rows; never throws (a row of another size is not written and makes close() fail).
  void write(const SensorData& s, const GroundTruth& truth,
             const std::vector<Eigen::Isometry3d>& soles, const Eigen::VectorXd& references,
             const std::vector<Eigen::Isometry3d>& links = {});
  /// Flushes and closes; walk::Error if writing failed (disk full...).
  void close();
  /// Number of rows written.
  long rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  // Writes v and a separator at end_; the row's room was ensured by write().
  void number(double v, char separator);
  void flushBuffer();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;  // sized once; [0, end_) holds unwritten text
  std::size_t end_ = 0;
  std::size_t row_room_ = 0;  // bytes a row can take at most
  std::size_t links_ = 0;     // logged links (7 columns each)
  long rows_ = 0;
  int digits_ = 9;
  bool failed_ = false;
};

}  // namespace walk::sim
