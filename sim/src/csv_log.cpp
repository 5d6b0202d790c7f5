#include "walk/sim/csv_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "walk/core/error.hpp"
#include "walk/core/text/number_text.hpp"

namespace walk::sim {

namespace {
constexpr std::size_t kFlushSize = 1 << 20;
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& joints,
               const std::vector<std::string>& feet, const std::vector<std::string>& references,
               int digits, const std::vector<std::string>& links)
    : path_(path), links_(links.size()), digits_(digits) {
  if (digits < 0 || digits > 17) {
    throw Error("log: digits must be 0 (shortest round-trip text) or 1..17, got " +
                std::to_string(digits));
  }
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) {
    throw Error("log: cannot write '" + path + "': " + std::strerror(errno));
  }
  // We buffer ourselves: no stdio buffer (which would be allocated at the first write).
  std::setvbuf(file_, nullptr, _IONBF, 0);
  std::string h = "t,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,base_vx,base_vy,"
                  "base_vz,base_wx,base_wy,base_wz,com_x,com_y,com_z,com_vx,com_vy,com_vz";
  for (const char* p : {"q_", "qd_", "tau_"}) {
    for (const auto& j : joints) h.append(",").append(p).append(j);
  }
  for (const auto& f : feet) {
    for (const char* c : {"_fx", "_fy", "_fz", "_tx", "_ty", "_tz", "_world_fx", "_world_fy",
                          "_world_fz", "_px", "_py", "_pz"}) {
      h.append(",").append(f).append(c);
    }
  }
  h += ",zmp_x,zmp_y,zmp_z,imu_gx,imu_gy,imu_gz,imu_ax,imu_ay,imu_az";
  for (const auto& r : references) h.append(",ref_").append(r);
  for (const auto& l : links) {
    for (const char* c : {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"}) {
      h.append(",link_").append(l).append(c);
    }
  }
  h += '\n';
  const auto columns = static_cast<std::size_t>(std::count(h.begin(), h.end(), ',') + 1);
  row_room_ = columns * (text::kNumberTextMax + 1);
  buffer_.resize(std::max(kFlushSize, h.size()) + row_room_);
  std::memcpy(buffer_.data(), h.data(), h.size());
  end_ = h.size();
}

CsvLog::~CsvLog() {
  if (file_) {
    flushBuffer();
    std::fclose(file_);
  }
}

void CsvLog::number(double v, char separator) {
  char* at = buffer_.data() + end_;
  char* end = digits_ > 0 ? text::writeGeneral(at, v, digits_) : text::writeShortest(at, v);
  *end++ = separator;
  end_ = static_cast<std::size_t>(end - buffer_.data());
}

void CsvLog::flushBuffer() {
  if (!file_ || end_ == 0) return;
  if (std::fwrite(buffer_.data(), 1, end_, file_) != end_) failed_ = true;
  end_ = 0;
}

void CsvLog::write(const SensorData& s, const GroundTruth& truth,
                   const std::vector<Eigen::Isometry3d>& soles,
                   const Eigen::VectorXd& references,
                   const std::vector<Eigen::Isometry3d>& links) {
  // A row with more numbers than the header has columns (sensor data of another robot, more
  // references than named) is not written; close() then reports the failure.
  const auto numbers = static_cast<std::size_t>(29 + s.q.size() + s.qd.size() + s.tau.size() +
                                                12 * s.feet.size() + references.size() +
                                                7 * links.size());
  if (numbers * (text::kNumberTextMax + 1) > row_room_ || soles.size() != s.feet.size() ||
      links.size() != links_) {
    failed_ = true;
    return;
  }
  if (end_ + row_room_ > buffer_.size()) flushBuffer();
  auto num = [&](double v) { number(v, ','); };
  num(s.time);
  const Eigen::Vector3d p = truth.base_pose.translation();
  const Eigen::Quaterniond q(truth.base_pose.linear());
  for (double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) num(v);
  for (int i = 0; i < 3; ++i) num(truth.base_twist.linear[i]);
  for (int i = 0; i < 3; ++i) num(truth.base_twist.angular[i]);
  for (int i = 0; i < 3; ++i) num(truth.com[i]);
  for (int i = 0; i < 3; ++i) num(truth.com_velocity[i]);
  for (Eigen::Index i = 0; i < s.q.size(); ++i) num(s.q[i]);
  for (Eigen::Index i = 0; i < s.qd.size(); ++i) num(s.qd[i]);
  for (Eigen::Index i = 0; i < s.tau.size(); ++i) num(s.tau[i]);
  for (std::size_t foot = 0; foot < s.feet.size(); ++foot) {
    const FootWrench& f = s.feet[foot];
    for (int i = 0; i < 3; ++i) num(f.force[i]);
    for (int i = 0; i < 3; ++i) num(f.torque[i]);
    const Eigen::Vector3d world_force = soles[foot].linear() * f.force;
    for (int i = 0; i < 3; ++i) num(world_force[i]);
    for (int i = 0; i < 3; ++i) num(soles[foot].translation()[i]);
  }
  if (truth.zmp_valid) {
    for (int i = 0; i < 3; ++i) num(truth.zmp[i]);
  } else {
    std::memcpy(buffer_.data() + end_, ",,,", 3);
    end_ += 3;
  }
  for (int i = 0; i < 3; ++i) num(s.imu.gyro[i]);
  for (int i = 0; i < 3; ++i) num(s.imu.accel[i]);
  for (Eigen::Index i = 0; i < references.size(); ++i) num(references[i]);
  for (const Eigen::Isometry3d& pose : links) {
    const Eigen::Vector3d o = pose.translation();
    const Eigen::Quaterniond r(pose.linear());
    for (double v : {o.x(), o.y(), o.z(), r.w(), r.x(), r.y(), r.z()}) num(v);
  }
  buffer_[end_ - 1] = '\n';  // the last separator ends the row
  ++rows_;
  if (end_ >= kFlushSize) flushBuffer();
}

void CsvLog::close() {
  if (!file_) return;
  flushBuffer();
  const bool bad = std::fclose(file_) != 0 || failed_;
  file_ = nullptr;
  if (bad) throw Error("log: writing '" + path_ + "' failed");
}

}  // namespace walk::sim
