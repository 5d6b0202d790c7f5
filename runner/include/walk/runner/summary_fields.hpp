#pragma once
/// \file
/// The fields of a run's JSON summary (walk/sim/run_summary.hpp), read back by the comparison.
///
/// Fields are addressed by key path, as in scenario overrides: `max_base_tilt`,
/// `final_com[2]`, `disturbances[0].settle_time`. The comparison uses `status`, `survived`,
/// `total_mass`, `initial_com` [x, y, z] and `initial_support_polygon` [[x, y], ...]; a summary
/// written before a field existed simply lacks it, which the caller reports (no guessing).

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "walk/runner/pass_rule.hpp"

namespace walk::runner {

class SummaryFields {
 public:
  /// Reads a summary file; walk::Error naming the file when it is missing or not a JSON object.
  static SummaryFields load(const std::string& path);
  /// Summary text; `source` names it in errors.
  static SummaryFields parse(const std::string& text, const std::string& source);

  /// The field at `key_path`: a boolean, a number or a string; std::monostate when absent or
  /// when it is a list, a map or null.
  FieldValue field(const std::string& key_path) const;
  /// True if the summary has the key path (any type).
  bool has(const std::string& key_path) const;
  /// A list of 3 numbers, else std::nullopt.
  std::optional<Eigen::Vector3d> vector3(const std::string& key_path) const;
  /// A list of [x, y] pairs (2 x k), else std::nullopt.
  std::optional<Eigen::Matrix2Xd> points2(const std::string& key_path) const;

  /// `status` ("completed", "fell", "diverged", "controller_failed"), "" if absent.
  std::string status() const;
  /// `survived` if the summary has it as a boolean; otherwise status == "completed", with
  /// `*derived` (if given) set to true.
  bool survived(bool* derived = nullptr) const;

  const std::string& source() const { return source_; }

 private:
  struct Json;
  std::shared_ptr<const Json> json_;
  std::string source_;
};

}  // namespace walk::runner
