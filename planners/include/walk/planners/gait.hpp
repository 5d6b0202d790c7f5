#pragma once
/// \file
/// A periodic quadruped gait as segments, per-leg offsets and stance durations (MIT Cheetah's
/// offset-duration gait, seed 000), and the contact table it yields.
///
/// The gait cycle of period T = segments * segment_duration is divided into `segments` equal
/// segments. Leg i (order FR, FL, HR, HL) touches down at segment offsets[i] and stays in stance
/// for durations[i] segments, then swings for segments - durations[i]. With the phase in segments
/// s = t / segment_duration (t: time in the cycle), leg i's progress is
///   p_i = (s - offsets[i]) mod segments,   stance iff p_i < durations[i],
/// so its stance fraction is durations[i] / segments.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace walk {

class ConfigNode;
class ConfigWriter;

/// Contact table over a horizon: (4 x N), entry (leg, k) = 1 if the leg is in stance during
/// horizon step k, 0 if it swings. Legs FR, FL, HR, HL.
using ContactTable = Eigen::Matrix<int, 4, Eigen::Dynamic>;

/// Offset-duration gait. Plain data; validate() checks it.
struct Gait {
  /// Name of the gait ("trot", ...), for messages and logs.
  std::string name = "stand";
  /// Number of segments per gait cycle (>= 1).
  int segments = 10;
  /// Duration of one segment, s (> 0). MIT: dt * iterations between MPC solves ~ 0.026-0.033 s.
  double segment_duration = 0.03;
  /// Segment at which each leg's stance begins, in [0, segments). Legs FR, FL, HR, HL.
  std::array<int, 4> offsets = {0, 0, 0, 0};
  /// Stance duration of each leg in segments, in [0, segments].
  std::array<int, 4> durations = {10, 10, 10, 10};

  /// Cycle period T = segments * segment_duration, s.
  double period() const { return segments * segment_duration; }
  /// Stance time of leg i per cycle, s.
  double stanceTime(int leg) const { return durations[leg] * segment_duration; }
  /// Swing time of leg i per cycle, s.
  double swingTime(int leg) const { return (segments - durations[leg]) * segment_duration; }
  /// Stance fraction durations[i] / segments.
  double stanceFraction(int leg) const { return double(durations[leg]) / segments; }

  /// Progress of leg i in segments, in [0, segments), at time t (s) in the cycle (any t).
  double progress(int leg, double t) const;
  /// True if leg i is in stance at time t (s) in the cycle.
  bool inStance(int leg, double t) const;

  /// Throws walk::Error naming the field if the gait is inconsistent.
  void validate() const;
};

/// The named gaits with MIT's tables: stand, trot, walk, pace, bound, pronk, gallop (segments
/// 10, segment_duration given). Throws walk::Error for an unknown name, listing the known ones.
Gait namedGait(const std::string& name, double segment_duration = 0.03);
/// Names accepted by namedGait().
std::vector<std::string> namedGaitNames();

/// Strict YAML loading (walk::ConfigNode convention, found by argument-dependent lookup): the
/// map must have exactly the keys name (string), segments (integer >= 1), segment_duration
/// (number > 0, s), offsets (4 integers in [0, segments), legs FR, FL, HR, HL) and durations
/// (4 integers in [0, segments]). Errors are walk::Error naming file:line:column and key path
/// (e.g. "offsets[2]"), with what was expected and what was found; unknown keys are rejected by
/// finish() (walk::loadConfig).
void load(const ConfigNode& node, Gait& gait);
/// Writes the gait as the YAML map that load() reads.
void save(ConfigWriter& writer, const Gait& gait);

/// Loads a gait from a YAML file with load() and rejects unknown keys. Throws walk::Error
/// naming the file, line, column and key.
Gait loadGait(const std::string& file);

}  // namespace walk
