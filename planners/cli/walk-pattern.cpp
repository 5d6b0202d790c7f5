// walk-pattern: walking pattern of a footstep plan by ZMP preview control or DCM planning.
//
//   walk-pattern [PLAN.yaml] [--generator preview|dcm] [--out FILE] [--format csv|json]
//                [--dump-plan] [--set key.path=value]... [--dynamic-filter]
//
// Without PLAN.yaml the built-in default plan is used (planners/plans/default.yaml holds the
// same plan). Every plan parameter can be overridden with --set (e.g. --set
// timing.single_support=0.7, --set steps[0].position=[0.25,-0.1]) or --key.path=value.
// --dynamic-filter corrects the CoM for the multibody ZMP of the shipped biped
// (models/robots/biped.urdf, whole-body IK) and adds its multibody ZMP (mb_zmp_x, mb_zmp_y)
// to the CSV and its error statistics to the JSON summary.
// Output: CSV of the sampled pattern (9 decimals) or a JSON summary, to FILE ("-" for stdout); a
// one-line summary goes to stdout (stderr when the output itself goes to stdout). Exit status 0 on
// success, 1 on a plan or output error, 2 on a command-line error; one message on stderr.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "walk/core/error.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"
#include "walk/planners/dynamic_filter.hpp"
#include "walk/planners/footstep_plan.hpp"
#include "walk/planners/pattern_generator.hpp"
#include "walk/planners/walking_pattern.hpp"

namespace {

const char* kUsage =
    "usage: walk-pattern [PLAN.yaml] [--generator preview|dcm] [--out FILE] [--format csv|json]\n"
    "                    [--dump-plan] [--set key.path=value]... [--dynamic-filter] [--help]\n"
    "\n"
    "Generates the walking pattern (CoM, ZMP, feet, support phase) of a footstep plan by\n"
    "ZMP preview control of the cart-table model (default) or by DCM planning.\n"
    "\n"
    "  PLAN.yaml            footstep plan (default: the built-in plan, 10 steps of 0.2 m)\n"
    "  --generator NAME     preview (Kajita's preview control, default) or dcm (DCM planner\n"
    "                       with continuous double support)\n"
    "  --out FILE           write the output to FILE ('-' for stdout)\n"
    "  --format csv|json    CSV of every sample (default) or a JSON summary\n"
    "  --dump-plan          print the plan actually used (after overrides) as YAML and exit\n"
    "  --set key.path=value override a plan parameter (repeatable), e.g.\n"
    "                       --set timing.single_support=0.7 --set com_height=0.75\n"
    "                       --set steps[2].position=[0.6,-0.1]; also --key.path=value\n"
    "  --dynamic-filter     correct the CoM for the multibody ZMP of the shipped biped\n"
    "                       (whole-body IK); adds mb_zmp_x, mb_zmp_y to the CSV\n"
    "  --help               this text\n";

struct UsageError {
  std::string message;
};

struct Options {
  std::string plan;
  std::string out;
  std::string format = "csv";
  std::string generator = "preview";
  bool dump_plan = false;
  bool dynamic_filter = false;
  std::vector<std::string> overrides;
};

Options parse(int argc, char** argv, bool& help) {
  Options o;
  help = false;
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) throw UsageError{"option " + flag + " needs a value"};
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      help = true;
    } else if (a == "--out" || a == "-o") {
      o.out = value(i, a);
    } else if (a.rfind("--out=", 0) == 0) {
      o.out = a.substr(6);
    } else if (a == "--format") {
      o.format = value(i, a);
    } else if (a.rfind("--format=", 0) == 0) {
      o.format = a.substr(9);
    } else if (a == "--generator") {
      o.generator = value(i, a);
    } else if (a.rfind("--generator=", 0) == 0) {
      o.generator = a.substr(12);
    } else if (a == "--dump-plan") {
      o.dump_plan = true;
    } else if (a == "--dynamic-filter") {
      o.dynamic_filter = true;
    } else if (a == "--set") {
      o.overrides.push_back(value(i, a));
    } else if (a.rfind("--set=", 0) == 0) {
      o.overrides.push_back(a.substr(6));
    } else if (a.size() > 2 && a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) {
      o.overrides.push_back(a.substr(2));  // --key.path=value
    } else if (a.size() > 1 && a[0] == '-' && a != "-") {
      throw UsageError{"unknown option '" + a + "'"};
    } else if (o.plan.empty()) {
      o.plan = a;
    } else {
      throw UsageError{"more than one plan file given ('" + o.plan + "' and '" + a + "')"};
    }
  }
  if (o.format != "csv" && o.format != "json") {
    throw UsageError{"--format: expected 'csv' or 'json', got '" + o.format + "'"};
  }
  const auto& names = walk::patternGeneratorNames();
  if (std::find(names.begin(), names.end(), o.generator) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "'" : ", '") + n + "'";
    throw UsageError{"--generator: expected one of " + known + ", got '" + o.generator + "'"};
  }
  if (o.dynamic_filter && o.generator != "preview") {
    throw UsageError{"--dynamic-filter works with --generator preview only"};
  }
  for (const std::string& s : o.overrides) {
    if (s.find('=') == std::string::npos) {
      throw UsageError{"--set: expected key.path=value, got '" + s + "'"};
    }
  }
  return o;
}

// Appends the shortest text that reads back to the same double.
void append(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

/// Multibody ZMP statistics of the dynamic filter (before and after).
struct FilterReport {
  bool on = false;
  Eigen::Matrix2Xd before, after;  ///< multibody ZMP (2 x n)
  double peak_before = 0, peak_after = 0, rms_before = 0, rms_after = 0;
};

// Appends v with 9 decimals (1 nm, 1 nm/s, 1 nrad), trailing zeros dropped: integer
// arithmetic, several times faster than the shortest round-trip text of every double.
void appendFixed(std::string& out, double v) {
  if (!std::isfinite(v) || std::abs(v) >= 9e9) {
    append(out, v);
    return;
  }
  long long scaled = std::llround(v * 1e9);
  if (scaled < 0) {
    out += '-';
    scaled = -scaled;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), scaled / 1000000000);
  out.append(buf, r.ptr);
  long long fraction = scaled % 1000000000;
  if (fraction == 0) return;
  char digits[9];
  for (int i = 8; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + fraction % 10);
    fraction /= 10;
  }
  int used = 9;
  while (digits[used - 1] == '0') --used;
  out += '.';
  out.append(digits, static_cast<std::size_t>(used));
}

std::string csv(const walk::WalkingPattern& p, const FilterReport& filter) {
  std::string out;
  out.reserve(static_cast<std::size_t>(p.size()) * 300 + 256);
  out +=
      "t,com_x,com_y,com_z,com_vx,com_vy,com_vz,com_ax,com_ay,com_az,zmp_ref_x,zmp_ref_y,"
      "zmp_x,zmp_y,right_x,right_y,right_z,right_yaw,left_x,left_y,left_z,left_yaw,support";
  out += filter.on ? ",mb_zmp_x,mb_zmp_y\n" : "\n";
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    appendFixed(out, p.time(k));
    auto col = [&](const auto& m) {
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        out += ',';
        appendFixed(out, m(i, k));
      }
    };
    col(p.com_position);
    col(p.com_velocity);
    col(p.com_acceleration);
    col(p.zmp_reference);
    col(p.zmp);
    col(p.foot_pose[0]);
    col(p.foot_pose[1]);
    out += ',';
    out += walk::supportName(p.support[static_cast<std::size_t>(k)]);
    if (filter.on) col(filter.after);
    out += '\n';
  }
  return out;
}

/// What the summary reports of the generator that made the pattern.
struct GeneratorReport {
  std::string name;
  double duration = 0.0;
  const walk::PreviewGains* gains = nullptr;  ///< preview control only
};

std::string json(const walk::FootstepPlan& plan, const GeneratorReport& g,
                 const walk::WalkingPattern& p, const FilterReport& filter,
                 const std::string& source) {
  const walk::ZmpErrorStats e = walk::zmpErrorStats(p);
  const Eigen::Index last = p.size() - 1;
  nlohmann::ordered_json j;
  j["plan"] = source;
  j["generator"] = g.name;
  j["steps"] = plan.steps.size();
  j["duration"] = g.duration;
  j["samples"] = p.size();
  j["sample_period"] = plan.sample_period;
  j["preview_samples"] = plan.previewSamples();
  if (g.gains != nullptr) {
    j["gains"] = {{"integral", g.gains->integral},
                  {"state", {g.gains->state(0), g.gains->state(1), g.gains->state(2)}}};
  }
  j["zmp_error"] = {{"max", e.max}, {"rms", e.rms}, {"max_x", e.max_x}, {"max_y", e.max_y}};
  if (filter.on) {
    j["dynamic_filter"] = {{"robot", walk::robots::bipedUrdfPath()},
                           {"multibody_zmp_error_peak_before", filter.peak_before},
                           {"multibody_zmp_error_peak_after", filter.peak_after},
                           {"multibody_zmp_error_rms_before", filter.rms_before},
                           {"multibody_zmp_error_rms_after", filter.rms_after}};
  }
  j["com_final"] = {p.com_position(0, last), p.com_position(1, last), p.com_position(2, last)};
  j["zmp_reference_final"] = {p.zmp_reference(0, last), p.zmp_reference(1, last)};
  return j.dump(2) + "\n";
}

void writeOutput(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fflush(stdout);
    return;
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    throw walk::Error("--out: cannot open '" + path + "' for writing: " + std::strerror(errno));
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw walk::Error("--out: cannot write '" + path + "'");
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    bool help = false;
    options = parse(argc, argv, help);
    if (help) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "walk-pattern: %s (see walk-pattern --help)\n", e.message.c_str());
    return 2;
  }
  try {
    const walk::FootstepPlan plan = walk::loadFootstepPlan(options.plan, options.overrides);
    if (options.dump_plan) {
      const std::string yaml = walk::footstepPlanToYaml(plan);
      writeOutput(options.out.empty() ? "-" : options.out, yaml);
      return 0;
    }
    // Preview control keeps its own generator type (the dynamic filter and the gains need it);
    // every other generator comes from the common factory.
    std::optional<walk::WalkingPatternGenerator> preview;
    GeneratorReport report{options.generator};
    walk::WalkingPattern pattern;
    if (options.generator == "preview") {
      preview.emplace(plan);
      preview->generate();
      pattern = preview->pattern();
      report.duration = preview->schedule().duration();
      report.gains = &preview->controller().gains();
    } else {
      const auto generator = walk::makePatternGenerator(options.generator, plan);
      generator->generate();
      pattern = generator->pattern();
      report.duration = plan.duration();
    }
    FilterReport filter;
    std::string filter_text;
    if (options.dynamic_filter) {
      const walk::RobotModel robot = walk::RobotModel::fromUrdfFile(walk::robots::bipedUrdfPath());
      walk::DynamicFilter dynamic(robot, walk::robots::bipedNominalStance(), plan.sample_period);
      const walk::MultibodyZmpStatus status =
          dynamic.filter(*preview, pattern, filter.before, filter.after);
      if (!status.ok) {
        throw walk::Error(
            "--dynamic-filter: whole-body IK of " + walk::robots::bipedUrdfPath() +
            " failed at t = " + std::to_string(status.failed_sample * plan.sample_period) +
            " s (feet or CoM out of the robot's reach)");
      }
      filter.on = true;
      auto rms = [&](const Eigen::Matrix2Xd& z) {
        return std::sqrt((z - pattern.zmp_reference).colwise().squaredNorm().mean());
      };
      filter.peak_before = walk::peakZmpError(filter.before, pattern.zmp_reference);
      filter.peak_after = walk::peakZmpError(filter.after, pattern.zmp_reference);
      filter.rms_before = rms(filter.before);
      filter.rms_after = rms(filter.after);
      char buf[160];
      std::snprintf(buf, sizeof(buf),
                    "; multibody ZMP error peak %.3f -> %.3f mm, rms %.3f -> %.3f mm",
                    1e3 * filter.peak_before, 1e3 * filter.peak_after, 1e3 * filter.rms_before,
                    1e3 * filter.rms_after);
      filter_text = buf;
    }
    const std::string source = options.plan.empty() ? "<built-in default plan>" : options.plan;
    if (options.format == "json" && options.out.empty()) options.out = "-";
    if (!options.out.empty()) {
      writeOutput(options.out, options.format == "csv" ? csv(pattern, filter)
                                                       : json(plan, report, pattern, filter, source));
    }
    const walk::ZmpErrorStats e = walk::zmpErrorStats(pattern);
    std::FILE* summary = options.out == "-" ? stderr : stdout;
    std::fprintf(summary,
                 "walk-pattern: %s (%s): %zu steps, %.3f s, %ld samples (T = %g s, preview %d "
                 "samples); cart-table ZMP error max %.3f mm, rms %.3f mm%s%s%s\n",
                 source.c_str(), report.name.c_str(), plan.steps.size(), report.duration,
                 static_cast<long>(pattern.size()), plan.sample_period, plan.previewSamples(),
                 1e3 * e.max, 1e3 * e.rms, filter_text.c_str(),
                 options.out.empty() || options.out == "-" ? "" : "; wrote ",
                 options.out.empty() || options.out == "-" ? "" : options.out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk-pattern: error: %s\n", e.what());
    return 1;
  }
}
