#include "walk/sim/csv_log.hpp"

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
               int digits)
    : path_(path), digits_(digits) {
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
  buffer_.reserve(kFlushSize + 65536);
  std::string h = "t,base_x,base_y,base_z,base_qw,base_qx,base_qy,base_qz,base_vx,base_vy,"
                  "base_vz,base_wx,base_wy,base_wz,com_x,com_y,com_z";
  for (const char* p : {"q_", "qd_", "tau_"}) {
    for (const auto& j : joints) h.append(",").append(p).append(j);
  }
  for (const auto& f : feet) {
    for (const char* c : {"_fx", "_fy", "_fz", "_tx", "_ty", "_tz"}) {
      h.append(",").append(f).append(c);
    }
  }
  h += ",zmp_x,zmp_y,zmp_z,imu_gx,imu_gy,imu_gz,imu_ax,imu_ay,imu_az";
  for (const auto& r : references) h.append(",ref_").append(r);
  buffer_ += h;
  buffer_ += '\n';
}

CsvLog::~CsvLog() {
  if (file_) {
    flushBuffer();
    std::fclose(file_);
  }
}

void CsvLog::number(double v) {
  char tmp[text::kNumberTextMax];
  char* end = digits_ > 0 ? text::writeGeneral(tmp, v, digits_) : text::writeShortest(tmp, v);
  buffer_.append(tmp, static_cast<std::size_t>(end - tmp));
}

void CsvLog::flushBuffer() {
  if (!file_ || buffer_.empty()) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) failed_ = true;
  buffer_.clear();
}

void CsvLog::write(const SensorData& s, const Eigen::VectorXd& references) {
  auto num = [&](double v) {
    buffer_ += ',';
    number(v);
  };
  number(s.time);
  const Eigen::Vector3d p = s.base_pose.translation();
  const Eigen::Quaterniond q(s.base_pose.linear());
  for (double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) num(v);
  for (int i = 0; i < 3; ++i) num(s.base_twist.linear[i]);
  for (int i = 0; i < 3; ++i) num(s.base_twist.angular[i]);
  for (int i = 0; i < 3; ++i) num(s.com[i]);
  for (Eigen::Index i = 0; i < s.q.size(); ++i) num(s.q[i]);
  for (Eigen::Index i = 0; i < s.qd.size(); ++i) num(s.qd[i]);
  for (Eigen::Index i = 0; i < s.tau.size(); ++i) num(s.tau[i]);
  for (const FootWrench& f : s.feet) {
    for (int i = 0; i < 3; ++i) num(f.force[i]);
    for (int i = 0; i < 3; ++i) num(f.torque[i]);
  }
  if (s.zmp_valid) {
    for (int i = 0; i < 3; ++i) num(s.zmp[i]);
  } else {
    buffer_ += ",,,";
  }
  for (int i = 0; i < 3; ++i) num(s.imu.gyro[i]);
  for (int i = 0; i < 3; ++i) num(s.imu.accel[i]);
  for (Eigen::Index i = 0; i < references.size(); ++i) num(references[i]);
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() >= kFlushSize) flushBuffer();
}

void CsvLog::close() {
  if (!file_) return;
  flushBuffer();
  const bool bad = std::fclose(file_) != 0 || failed_;
  file_ = nullptr;
  if (bad) throw Error("log: writing '" + path_ + "' failed");
}

}  // namespace walk::sim
