#include "walk/planners/footstep_plan.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <sstream>

#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace walk {

namespace {

std::string num(double v) { return formatConfigDouble(v); }

/// One inconsistency of a plan: the key path and what is wrong.
struct PlanIssue {
  std::string key;
  std::string message;
};

/// Corners-free overlap test of two sole rectangles (separating axis theorem); touching soles
/// do not overlap.
bool solesOverlap(const FootPose& a, const FootPose& b, const SoleSize& sole) {
  const Eigen::Vector2d half(sole.length / 2.0, sole.width / 2.0);
  const Eigen::Matrix2d ra = Eigen::Rotation2Dd(a.yaw).toRotationMatrix();
  const Eigen::Matrix2d rb = Eigen::Rotation2Dd(b.yaw).toRotationMatrix();
  const Eigen::Vector2d d = b.position - a.position;
  const double margin = 1e-12;
  for (const Eigen::Matrix2d* r : {&ra, &rb}) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d axis = r->col(i);
      // Half extents of both rectangles projected on the axis.
      const double ea =
          half(0) * std::abs(axis.dot(ra.col(0))) + half(1) * std::abs(axis.dot(ra.col(1)));
      const double eb =
          half(0) * std::abs(axis.dot(rb.col(0))) + half(1) * std::abs(axis.dot(rb.col(1)));
      if (std::abs(axis.dot(d)) >= ea + eb - margin) return false;
    }
  }
  return true;
}

/// Lateral coordinate of `other` in the frame of `reference` (y left of the reference foot).
double lateralOffset(const FootPose& reference, const FootPose& other) {
  const Eigen::Vector2d d = other.position - reference.position;
  return -std::sin(reference.yaw) * d.x() + std::cos(reference.yaw) * d.y();
}

std::optional<PlanIssue> positive(const std::string& key, double v) {
  if (!std::isfinite(v) || v <= 0.0)
    return PlanIssue{key, "expected a finite number > 0, got " + num(v)};
  return std::nullopt;
}

std::optional<PlanIssue> findIssue(const FootstepPlan& p) {
  const std::pair<const char*, double> positives[] = {
      {"com_height", p.com_height},
      {"gravity", p.gravity},
      {"sample_period", p.sample_period},
      {"weights.qe", p.weights.qe},
      {"weights.r", p.weights.r},
      {"timing.single_support", p.timing.single_support},
      {"timing.double_support", p.timing.double_support},
      {"timing.initial_double_support", p.timing.initial_double_support},
      {"timing.final_double_support", p.timing.final_double_support},
      {"sole.length", p.sole.length},
      {"sole.width", p.sole.width},
  };
  for (const auto& [key, v] : positives) {
    if (auto issue = positive(key, v)) return issue;
  }
  using L = FootstepPlanLimits;
  struct Range {
    const char* key;
    double value, lo, hi;
    const char* unit;
  };
  const Range ranges[] = {
      {"com_height", p.com_height, L::kMinComHeight, L::kMaxComHeight, " m"},
      {"gravity", p.gravity, 0.0, L::kMaxGravity, " m/s^2"},
      {"sample_period", p.sample_period, 0.0, L::kMaxSamplePeriod, " s"},
      {"timing.single_support", p.timing.single_support, 0.0, L::kMaxPhase, " s"},
      {"timing.double_support", p.timing.double_support, 0.0, L::kMaxPhase, " s"},
      {"timing.initial_double_support", p.timing.initial_double_support, 0.0, L::kMaxPhase, " s"},
      {"timing.final_double_support", p.timing.final_double_support, 0.0, L::kMaxPhase, " s"},
      {"sole.length", p.sole.length, 0.0, L::kMaxCoordinate, " m"},
      {"sole.width", p.sole.width, 0.0, L::kMaxCoordinate, " m"},
  };
  for (const Range& r : ranges) {
    if (r.value < r.lo || r.value > r.hi) {
      return PlanIssue{r.key, "expected a number in [" + num(r.lo) + ", " + num(r.hi) + "]" +
                                  r.unit + " (a physical range), got " + num(r.value)};
    }
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(p.weights.qx[i]) || p.weights.qx[i] < 0.0) {
      return PlanIssue{"weights.qx[" + std::to_string(i) + "]",
                       "expected a finite number >= 0, got " + num(p.weights.qx[i])};
    }
  }
  if (!std::isfinite(p.swing_height) || p.swing_height < 0.0 ||
      p.swing_height > L::kMaxCoordinate) {
    return PlanIssue{"swing_height", "expected a number in [0, " + num(L::kMaxCoordinate) +
                                         "] m, got " + num(p.swing_height)};
  }
  const double t = p.sample_period;
  if (p.preview_samples < 0) {
    return PlanIssue{"preview_samples",
                     "expected an integer >= 1, got " + std::to_string(p.preview_samples)};
  }
  if (p.preview_samples == 0 && (!std::isfinite(p.preview_horizon) || p.preview_horizon < t)) {
    return PlanIssue{"preview_horizon", "expected a finite number >= sample_period (" + num(t) +
                                            " s), got " + num(p.preview_horizon)};
  }
  if (p.preview_samples > L::kMaxPreviewSamples) {
    return PlanIssue{"preview_samples", "expected at most " +
                                            std::to_string(L::kMaxPreviewSamples) + ", got " +
                                            std::to_string(p.preview_samples)};
  }
  if (p.preview_samples == 0 && p.preview_horizon / t > L::kMaxPreviewSamples) {
    return PlanIssue{"preview_horizon", "expected at most " +
                                            std::to_string(L::kMaxPreviewSamples) +
                                            " samples of sample_period (" + num(t) + " s), got " +
                                            num(p.preview_horizon) + " s"};
  }
  // Every phase lasts at least one sample.
  const std::pair<const char*, double> phases[] = {
      {"timing.single_support", p.timing.single_support},
      {"timing.double_support", p.timing.double_support},
      {"timing.initial_double_support", p.timing.initial_double_support},
      {"timing.final_double_support", p.timing.final_double_support},
  };
  for (const auto& [key, v] : phases) {
    if (v < t * (1.0 - 1e-9)) {
      return PlanIssue{key, "expected a duration >= sample_period (" + num(t) + " s), got " +
                                num(v) + " (inconsistent with the sampling)"};
    }
  }
  // Positions within +-kMaxCoordinate, headings within +-kMaxYaw (NaN fails both).
  auto finitePose = [](const Eigen::Vector2d& position, double yaw) {
    return std::abs(position.x()) <= L::kMaxCoordinate &&
           std::abs(position.y()) <= L::kMaxCoordinate && std::abs(yaw) <= L::kMaxYaw;
  };
  const std::string pose_range = "expected a position within +-" + num(L::kMaxCoordinate) +
                                 " m and a yaw within +-" + num(L::kMaxYaw) + " rad";
  if (!finitePose(p.initial_right.position, p.initial_right.yaw)) {
    return PlanIssue{"initial_feet.right", pose_range};
  }
  if (!finitePose(p.initial_left.position, p.initial_left.yaw)) {
    return PlanIssue{"initial_feet.left", pose_range};
  }
  if (solesOverlap(p.initial_right, p.initial_left, p.sole)) {
    return PlanIssue{"initial_feet.left.position", "the left sole overlaps the right sole"};
  }
  if (lateralOffset(p.initial_right, p.initial_left) <= 0.0) {
    return PlanIssue{"initial_feet.left.position",
                     "the left foot is not on the left of the right foot (crossed legs)"};
  }
  if (p.steps.empty()) return PlanIssue{"steps", "expected at least one step, got none"};
  FootPose feet[2] = {p.initial_right, p.initial_left};
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const Footstep& s = p.steps[i];
    const std::string key = "steps[" + std::to_string(i) + "]";
    if (!finitePose(s.position, s.yaw)) return PlanIssue{key, pose_range};
    if (!(std::abs(s.z) <= L::kMaxCoordinate)) {
      return PlanIssue{key + ".z", "expected a height within +-" + num(L::kMaxCoordinate) +
                                       " m, got " + num(s.z)};
    }
    if (!(std::abs(s.pitch) <= L::kMaxPitch)) {
      return PlanIssue{key + ".pitch", "expected a sole pitch within +-" + num(L::kMaxPitch) +
                                           " rad, got " + num(s.pitch)};
    }
    if (i > 0 && s.foot == p.steps[i - 1].foot) {
      return PlanIssue{key + ".foot",
                       std::string("expected '") +
                           footName(s.foot == Foot::Right ? Foot::Left : Foot::Right) +
                           "' (the feet alternate), got '" + footName(s.foot) + "'"};
    }
    const int swing = static_cast<int>(s.foot);
    const FootPose& stance = feet[1 - swing];
    const FootPose landing{s.position, s.yaw};
    if (solesOverlap(stance, landing, p.sole)) {
      std::ostringstream os;
      os << "the " << footName(s.foot) << " sole at (" << num(s.position.x()) << ", "
         << num(s.position.y()) << ") overlaps the stance foot ("
         << footName(static_cast<Foot>(1 - swing)) << " at (" << num(stance.position.x()) << ", "
         << num(stance.position.y()) << "))";
      return PlanIssue{key + ".position", os.str()};
    }
    const double side = lateralOffset(stance, landing);
    if ((s.foot == Foot::Left && side <= 0.0) || (s.foot == Foot::Right && side >= 0.0)) {
      return PlanIssue{key + ".position", std::string("the ") + footName(s.foot) +
                                              " foot lands on the wrong side of the stance foot "
                                              "(crossed legs)"};
    }
    feet[swing] = landing;
  }
  if (p.duration() / t > L::kMaxSamples) {
    return PlanIssue{"sample_period", "the plan lasts " + num(p.duration()) + " s: more than " +
                                          num(L::kMaxSamples) + " samples of " + num(t) + " s"};
  }
  return std::nullopt;
}

/// The node at a key path such as "steps[3].position" below `root` (as far as it exists).
ConfigNode nodeAt(const ConfigNode& root, const std::string& path) {
  ConfigNode node = root;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::size_t index = std::stoul(path.substr(i + 1, close - i - 1));
      if (!node.isSequence() || index >= node.size()) return node;
      node = node[index];
      i = close + 1;
      continue;
    }
    std::size_t end = path.find_first_of(".[", i);
    if (end == std::string::npos) end = path.size();
    const std::string key = path.substr(i, end - i);
    if (!node.isMap() || !node.has(key)) return node;
    node = node.child(key);
    i = end;
  }
  return node;
}

const std::vector<std::pair<std::string, Foot>> kFootNames = {{"right", Foot::Right},
                                                              {"left", Foot::Left}};

void loadPose(const ConfigNode& n, FootPose& pose) {
  n.expectMap();
  n.required("position", pose.position);
  n.required("yaw", pose.yaw);
}

/// True if `key` is present with a value other than null (null stands for "not given").
bool given(const ConfigNode& n, const std::string& key) {
  if (!n.has(key)) return false;
  const auto c = n.optionalChild(key);
  return c && !c->isNull();
}

}  // namespace

const char* footName(Foot foot) { return foot == Foot::Right ? "right" : "left"; }

int FootstepPlan::previewSamples() const {
  if (preview_samples > 0) return preview_samples;
  return static_cast<int>(std::lround(preview_horizon / sample_period));
}

double FootstepPlan::duration() const {
  return timing.initial_double_support +
         static_cast<double>(steps.size()) * (timing.double_support + timing.single_support) +
         timing.double_support + timing.final_double_support;
}

FootstepPlan straightFootstepPlan(int steps, double length, double width) {
  FootstepPlan plan;
  plan.initial_right.position = Eigen::Vector2d(0.0, -width / 2.0);
  plan.initial_left.position = Eigen::Vector2d(0.0, width / 2.0);
  for (int i = 0; i < steps; ++i) {
    Footstep s;
    s.foot = (i % 2 == 0) ? Foot::Right : Foot::Left;
    s.position = Eigen::Vector2d(length * (i + 1), s.foot == Foot::Right ? -width / 2 : width / 2);
    plan.steps.push_back(s);
  }
  return plan;
}

FootstepPlan defaultFootstepPlan() { return straightFootstepPlan(10, 0.2, 0.2); }

void validate(const FootstepPlan& plan) {
  if (const auto issue = findIssue(plan)) {
    throw Error("footstep plan: key '" + issue->key + "': " + issue->message);
  }
}

void load(const ConfigNode& n, FootstepPlan& p) {
  n.expectMap();
  const NumberCheck pos = NumberCheck::positive();
  n.required("com_height", p.com_height, pos);
  n.required("gravity", p.gravity, pos);
  n.required("sample_period", p.sample_period, pos);
  const bool horizon = given(n, "preview_horizon");
  const bool samples = given(n, "preview_samples");
  if (horizon && samples) {
    n.fail("preview_samples",
           "give the preview as preview_horizon [s] or preview_samples, "
           "not both");
  }
  if (samples) {
    n.required("preview_samples", p.preview_samples, NumberCheck::atLeast(1));
  } else {
    n.required("preview_horizon", p.preview_horizon, pos);
    p.preview_samples = 0;
  }
  n.ignore("preview_horizon");  // a null placeholder left by an override
  n.ignore("preview_samples");

  const ConfigNode w = n.child("weights");
  w.expectMap();
  w.required("qe", p.weights.qe, pos);
  w.required("qx", p.weights.qx, NumberCheck::nonNegative());
  w.required("r", p.weights.r, pos);

  const ConfigNode t = n.child("timing");
  t.expectMap();
  t.required("single_support", p.timing.single_support, pos);
  t.required("double_support", p.timing.double_support, pos);
  t.required("initial_double_support", p.timing.initial_double_support, pos);
  t.required("final_double_support", p.timing.final_double_support, pos);

  n.required("swing_height", p.swing_height, NumberCheck::nonNegative());
  const ConfigNode sole = n.child("sole");
  sole.expectMap();
  sole.required("length", p.sole.length, pos);
  sole.required("width", p.sole.width, pos);

  const ConfigNode feet = n.child("initial_feet");
  feet.expectMap();
  loadPose(feet.child("right"), p.initial_right);
  loadPose(feet.child("left"), p.initial_left);

  const ConfigNode steps = n.child("steps");
  steps.expectSequence();
  p.steps.clear();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ConfigNode s = steps[i];
    s.expectMap();
    Footstep step;
    step.foot = s.choice<Foot>("foot", kFootNames);
    s.required("position", step.position);
    s.required("yaw", step.yaw);
    s.optional("z", step.z);
    s.optional("pitch", step.pitch);
    p.steps.push_back(step);
  }

  if (const auto issue = findIssue(p)) nodeAt(n, issue->key).fail(issue->message);
}

void save(ConfigWriter& w, const FootstepPlan& p) {
  w.write("com_height", p.com_height);
  w.write("gravity", p.gravity);
  w.write("sample_period", p.sample_period);
  if (p.preview_samples > 0) {
    w.write("preview_samples", p.preview_samples);
  } else {
    w.write("preview_horizon", p.preview_horizon);
  }
  w.beginMap("weights").write("qe", p.weights.qe).write("qx", p.weights.qx);
  w.write("r", p.weights.r).end();
  w.beginMap("timing");
  w.write("single_support", p.timing.single_support);
  w.write("double_support", p.timing.double_support);
  w.write("initial_double_support", p.timing.initial_double_support);
  w.write("final_double_support", p.timing.final_double_support);
  w.end();
  w.write("swing_height", p.swing_height);
  w.beginMap("sole").write("length", p.sole.length).write("width", p.sole.width).end();
  w.beginMap("initial_feet");
  w.beginMap("right").write("position", p.initial_right.position);
  w.write("yaw", p.initial_right.yaw).end();
  w.beginMap("left").write("position", p.initial_left.position);
  w.write("yaw", p.initial_left.yaw).end();
  w.end();
  w.beginList("steps");
  for (const Footstep& s : p.steps) {
    w.beginMap().write("foot", footName(s.foot)).write("position", s.position);
    w.write("yaw", s.yaw);
    if (s.z != 0.0) w.write("z", s.z);
    if (s.pitch != 0.0) w.write("pitch", s.pitch);
    w.end();
  }
  w.end();
}

std::string footstepPlanToYaml(const FootstepPlan& plan) {
  ConfigWriter w;
  w.comment("walk footstep plan (planners/include/walk/planners/footstep_plan.hpp)");
  save(w, plan);
  return w.str();
}

FootstepPlan loadFootstepPlan(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigFile file = path.empty() ? ConfigFile::parse(footstepPlanToYaml(defaultFootstepPlan()),
                                                     "<built-in default plan>")
                                 : ConfigFile::load(path);
  for (const std::string& o : overrides) {
    // Setting one form of the preview horizon replaces the other one (null = not given).
    const std::string key = o.substr(0, o.find('='));
    const ConfigNode root = file.root();
    if (key == "preview_samples" && root.has("preview_horizon")) {
      file.applyOverride("preview_horizon=~");
    }
    if (key == "preview_horizon" && root.has("preview_samples")) {
      file.applyOverride("preview_samples=~");
    }
    file.applyOverride(o);
  }
  FootstepPlan plan;
  loadConfig(file.root(), plan);
  return plan;
}

FootstepPlan transformed(const FootstepPlan& plan, const Eigen::Vector2d& offset, double angle) {
  FootstepPlan out = plan;
  const Eigen::Rotation2Dd r(angle);
  auto move = [&](Eigen::Vector2d& p, double& yaw) {
    p = r * p + offset;
    yaw += angle;
  };
  move(out.initial_right.position, out.initial_right.yaw);
  move(out.initial_left.position, out.initial_left.yaw);
  for (Footstep& s : out.steps) move(s.position, s.yaw);
  return out;
}

}  // namespace walk
