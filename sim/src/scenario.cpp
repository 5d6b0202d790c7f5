#include "walk/sim/scenario.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <urdf_model/model.h>

#include "urdf_scan.hpp"
#include "walk/core/config/config_writer.hpp"
#include "walk/core/data_path.hpp"
#include "walk/core/error.hpp"

namespace walk::sim {

namespace {

namespace fs = std::filesystem;

// Resolves a robot path in the documented order (scenario.hpp): absolute as given; relative:
// beside the scenario file, then each walk data folder (dataRoots(): $WALK_DATA_DIR, then the
// data of this walk). Returns the absolute path; `found_in` says where it was found.
std::string resolveUrdf(const ConfigNode& node, const std::string& value,
                        const std::string& directory, std::string& found_in) {
  const fs::path p(value);
  std::error_code ec;
  if (p.is_absolute()) {
    if (!fs::is_regular_file(p, ec)) node.fail("robot file '" + value + "' does not exist");
    found_in = "absolute path";
    return value;
  }
  const fs::path local = fs::absolute(fs::path(directory) / p, ec).lexically_normal();
  if (fs::is_regular_file(local, ec)) {
    found_in = "scenario folder";
    return local.string();
  }
  std::string looked = local.string() + " (scenario folder)";
  for (const DataRoot& root : dataRoots()) {
    const fs::path candidate = (fs::path(root.path) / p).lexically_normal();
    if (fs::is_regular_file(candidate, ec)) {
      found_in = root.kind;
      return candidate.string();
    }
    looked += ", " + candidate.string() + " (" + root.kind + ")";
  }
  node.fail("robot file '" + value + "' not found; looked at " + looked);
}

// The robot file's text; a walk::Error for anything but a readable regular file of at most
// kMaxUrdfBytes (a scenario may name /dev/zero).
constexpr std::uintmax_t kMaxUrdfBytes = std::uintmax_t{64} << 20;

std::string readText(const ConfigNode& node, const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) node.fail("robot file '" + path + "' is not a regular file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxUrdfBytes) {
    node.fail("robot file '" + path + "': " + (ec ? ec.message() : std::to_string(size) +
              " bytes, more than the " + std::to_string(kMaxUrdfBytes) + " a URDF may have"));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in) node.fail("cannot read robot file '" + path + "'");
  return s.str();
}

void loadContact(const ConfigNode& n, ContactConfig& c) {
  n.optional("stiffness", c.stiffness, NumberCheck::positive());
  n.optional("damping", c.damping, NumberCheck::nonNegative());
  n.optional("friction", c.friction, NumberCheck::nonNegative());
  n.optional("max_contacts", c.max_contacts, NumberCheck::between(1, 64));
}

void loadWorld(const ConfigNode& n, WorldConfig& w) {
  n.expectMap();
  n.optional("time_step", w.time_step, NumberCheck::positive());
  n.optional("gravity", w.gravity);
  n.optionalChoice<StepMethod>("method", w.method,
                               {{"dantzig", StepMethod::Dantzig},
                                {"quickstep", StepMethod::QuickStep}});
  n.optional("iterations", w.iterations, NumberCheck::atLeast(1));
  n.optional("sor", w.sor, NumberCheck::between(1e-6, 1.999999));
  n.optional("exact_interval", w.exact_interval, NumberCheck::atLeast(0));
  n.optional("warm_start", w.warm_start, NumberCheck::between(0, 1));
  n.optional("joint_erp", w.joint_erp, NumberCheck::between(0, 1));
  n.optional("joint_cfm", w.joint_cfm, NumberCheck::nonNegative());
  if (auto c = n.optionalChild("contact")) {
    c->expectMap();
    loadContact(*c, w.contact);
  }
}

void loadTerrain(const ConfigNode& n, TerrainConfig& t) {
  n.expectMap();
  n.optionalChoice<TerrainType>("type", t.type,
                                {{"plane", TerrainType::Plane},
                                 {"slope", TerrainType::Slope},
                                 {"stairs", TerrainType::Stairs},
                                 {"rough", TerrainType::Rough},
                                 {"ramp", TerrainType::Ramp},
                                 {"platforms", TerrainType::Platforms},
                                 {"tilting", TerrainType::Tilting}});
  n.optional("height", t.height);
  switch (t.type) {
    case TerrainType::Plane: break;
    case TerrainType::Slope:
      n.optional("slope_angle", t.slope_angle, NumberCheck::between(-1.57, 1.57));
      n.optional("slope_direction", t.slope_direction);
      break;
    case TerrainType::Stairs:
      n.optional("stair_start", t.stair_start);
      n.optional("stair_rise", t.stair_rise, NumberCheck::positive());
      n.optional("stair_run", t.stair_run, NumberCheck::positive());
      n.optional("stair_count", t.stair_count, NumberCheck::between(1, kMaxStairCount));
      n.optional("stair_landing", t.stair_landing, NumberCheck::positive());
      n.optional("stair_width", t.stair_width, NumberCheck::positive());
      break;
    case TerrainType::Rough:
      n.optional("rough_cell", t.rough_cell, NumberCheck::positive());
      n.optional("rough_extent", t.rough_extent, NumberCheck::positive());
      n.optional("rough_amplitude", t.rough_amplitude, NumberCheck::nonNegative());
      n.optional("rough_seed", t.rough_seed);
      n.optional("rough_offset", t.rough_offset,
                 NumberCheck::between(-kMaxTerrainSize, kMaxTerrainSize));
      n.optional("rough_flat_start", t.rough_flat_start,
                 NumberCheck::between(0.0, kMaxTerrainSize));
      break;
    case TerrainType::Ramp:
      n.optional("ramp_start", t.ramp_start);
      n.optional("ramp_length", t.ramp_length, NumberCheck::positive());
      n.optional("ramp_angle", t.ramp_angle, NumberCheck::between(-kMaxRampAngle, kMaxRampAngle));
      n.optional("ramp_width", t.ramp_width, NumberCheck::positive());
      n.optional("ramp_landing", t.ramp_landing, NumberCheck::positive());
      break;
    case TerrainType::Platforms:
      if (auto list = n.optionalChild("platforms")) {
        list->expectSequence();
        if (list->size() < 1 || list->size() > static_cast<std::size_t>(kMaxPlatforms)) {
          list->fail("expected a list of 1.." + std::to_string(kMaxPlatforms) +
                     " platforms, got " + std::to_string(list->size()));
        }
        t.platforms.clear();
        for (const ConfigNode& e : list->elements()) {
          e.expectMap();
          PlatformConfig p;
          e.required("position", p.position, NumberCheck::between(-kMaxTerrainSize, kMaxTerrainSize));
          e.optional("size", p.size, NumberCheck::between(0, kMaxTerrainSize));
          if (!(p.size.minCoeff() > 0)) e.fail("size", "expected edge lengths > 0 m");
          e.optional("amplitude", p.amplitude, NumberCheck::between(0, kMaxPlatformAmplitude));
          e.optional("frequency", p.frequency, NumberCheck::between(0, kMaxPlatformFrequency));
          e.optional("phase", p.phase, NumberCheck::between(-1e3, 1e3));
          t.platforms.push_back(p);
        }
      }
      break;
    case TerrainType::Tilting:
      n.optional("tilt_axis", t.tilt_axis, NumberCheck::between(-1e3, 1e3));
      n.optional("tilt_angle", t.tilt_angle, NumberCheck::between(-1.57, 1.57));
      n.optional("tilt_start", t.tilt_start, NumberCheck::between(0, 1e9));
      n.optional("tilt_duration", t.tilt_duration, NumberCheck::positive());
      n.optional("tilt_extent", t.tilt_extent, NumberCheck::positive());
      break;
  }
}

void loadImu(const ConfigNode& n, ImuConfig& c) {
  n.expectMap();
  n.optional("link", c.link);
  n.optional("position", c.position);
  n.optional("rpy", c.rpy);
  n.optional("gyro_noise", c.gyro_noise, NumberCheck::between(0, kMaxImuSigma));
  n.optional("gyro_bias", c.gyro_bias, NumberCheck::between(0, kMaxImuSigma));
  n.optional("accel_noise", c.accel_noise, NumberCheck::between(0, kMaxImuSigma));
  n.optional("accel_bias", c.accel_bias, NumberCheck::between(0, kMaxImuSigma));
}

// log.links: true (every link of the robot, `links`, in name order), false (none) or a list of
// distinct link names.
void loadLogLinks(const ConfigNode& n, const std::vector<std::string>& links,
                  std::vector<std::string>& logged) {
  const std::string expected = "true, false or a list of link names";
  if (n.isScalar()) {
    bool all = false;
    try {
      n.read(all);
    } catch (const Error&) {
      n.failExpected(expected);
    }
    logged = all ? links : std::vector<std::string>{};
    return;
  }
  if (!n.isSequence()) n.failExpected(expected);
  logged.clear();
  for (const ConfigNode& e : n.elements()) {
    const std::string name = e.as<std::string>();
    if (!std::binary_search(links.begin(), links.end(), name)) {
      e.fail("the robot has no link '" + name + "'");
    }
    if (std::find(logged.begin(), logged.end(), name) != logged.end()) {
      e.fail("link '" + name + "' is listed twice");
    }
    logged.push_back(name);
  }
}

void loadPush(const ConfigNode& n, Push& p) {
  n.expectMap();
  n.choice("type", {"push"});
  n.optional("link", p.link);
  n.optional("point", p.point);
  if (!(p.point.cwiseAbs().maxCoeff() <= kMaxPushPoint)) {
    n.fail("point", "expected coordinates within +-1e3 m of the link frame");
  }
  n.required("direction", p.direction);
  if (!p.direction.allFinite() || p.direction.cwiseAbs().maxCoeff() == 0.0) {
    n.fail("direction", "expected a finite non-zero vector");
  }
  n.required("magnitude", p.magnitude, NumberCheck::between(0, kMaxPushForce));
  n.required("start", p.start, NumberCheck::nonNegative());
  n.required("duration", p.duration, NumberCheck::positive());
}

// Also gives the robot's link names (sorted), for the keys that name links.
void loadRobot(const ConfigNode& n, const std::string& directory, const PostureResolver& postures,
               RobotConfig& r, std::string& urdf_found_in, std::vector<std::string>& links) {
  n.expectMap();
  const ConfigNode urdf_node = n.child("urdf");
  r.urdf = resolveUrdf(urdf_node, urdf_node.as<std::string>(), directory, urdf_found_in);
  n.optionalChoice<BaseType>("base", r.base,
                             {{"floating", BaseType::Floating}, {"fixed", BaseType::Fixed}});
  n.optionalChoice<ActuatorMode>("actuation", r.actuation,
                                 {{"servo", ActuatorMode::Servo}, {"torque", ActuatorMode::Torque}});
  // Joint order of the URDF (document order), for joints given by name.
  const detail::UrdfScan scan = detail::scanUrdf(readText(urdf_node, r.urdf), r.urdf);
  const std::vector<std::string>& names = scan.joint_order;
  links.clear();
  for (const auto& [name, link] : scan.model->links_) links.push_back(name);
  const Eigen::Index nq = static_cast<Eigen::Index>(names.size());
  r.q = Eigen::VectorXd::Zero(nq);
  double base_height = 0.0;
  if (auto p = n.optionalChild("posture")) {
    const std::string name = p->as<std::string>();
    std::optional<Posture> posture;
    if (postures) posture = postures(name, r.urdf);
    if (!posture) p->fail("unknown posture '" + name + "' for robot " + r.urdf);
    if (posture->q.size() != nq) {
      p->fail("posture '" + name + "' has " + std::to_string(posture->q.size()) +
              " joints, the robot " + std::to_string(nq));
    }
    r.q = posture->q;
    base_height = posture->base_height;
  }
  // Initial joint positions within the physical range (ODE asserts on 1e308 rad).
  const NumberCheck joint_range = NumberCheck::between(-kMaxJointPosition, kMaxJointPosition);
  if (auto j = n.optionalChild("joints")) {
    if (j->isSequence()) {
      Eigen::VectorXd q;
      j->read(q, joint_range);
      if (q.size() != nq) {
        j->fail("expected a list of " + std::to_string(nq) + " joint positions, got " +
                std::to_string(q.size()));
      }
      r.q = q;
    } else {
      j->expectMap();
      for (const std::string& key : j->keys()) {
        const auto it = std::find(names.begin(), names.end(), key);
        if (it == names.end()) j->fail(key, "the robot has no joint '" + key + "'");
        r.q[it - names.begin()] = j->required<double>(key, joint_range);
      }
    }
  }
  Eigen::Vector3d position(0, 0, base_height), rpy = Eigen::Vector3d::Zero();
  n.optional("base_position", position);
  n.optional("base_rpy", rpy);
  r.base_pose = Eigen::Isometry3d::Identity();
  r.base_pose.translation() = position;
  r.base_pose.linear() = rotationFromRpy(rpy);
  n.optional("base_linear_velocity", r.base_linear_velocity);
  n.optional("base_angular_velocity", r.base_angular_velocity);
  n.optional("feet", r.feet);
  if (auto m = n.optionalChild("mass_scale")) {
    m->expectMap();
    for (const std::string& link : m->keys()) {
      if (!scan.model->getLink(link)) m->fail(link, "the robot has no link '" + link + "'");
      const double factor = m->required<double>(link, NumberCheck::between(0, kMaxMassScale));
      if (!(factor > 0)) m->fail(link, "expected a factor in (0, 100], got 0");
      r.mass_scale[link] = factor;
    }
  }
  r.qd = Eigen::VectorXd::Zero(nq);
}

Scenario loadFrom(ConfigFile& file, const std::string& source, const std::string& directory,
                  const ControllerRegistry& registry, const PostureResolver& postures,
                  const std::vector<std::string>& overrides) {
  file.applyOverrides(overrides);
  const ConfigNode root = file.root();
  root.expectMap();
  Scenario s;
  s.path = source;
  s.name = fs::path(source).stem().string();
  root.optional("name", s.name);
  // The name names the log and summary files in the output folder.
  if (s.name.empty() || s.name == "." || s.name == ".." ||
      s.name.find_first_of("/\\") != std::string::npos) {
    root.fail("name", "expected a file name (not empty, no '/', not '.' or '..'), got '" +
                          s.name + "'");
  }
  SimulationSetup& setup = s.setup;
  root.required("duration", setup.run.duration, NumberCheck::positive());
  root.optional("seed", setup.seed);
  std::vector<std::string> links;
  loadRobot(root.child("robot"), directory, postures, setup.robot, s.robot_found_in, links);
  if (auto w = root.optionalChild("world")) loadWorld(*w, setup.world);
  if (auto t = root.optionalChild("terrain")) loadTerrain(*t, setup.world.terrain);
  if (auto sn = root.optionalChild("sensors")) {
    sn->expectMap();
    if (auto imu = sn->optionalChild("imu")) loadImu(*imu, setup.imu);
  }
  if (auto l = root.optionalChild("log")) {
    l->expectMap();
    l->optional("rate", setup.run.log_rate, NumberCheck::positive());
    l->optional("digits", setup.run.log_digits, NumberCheck::between(0, 17));
    if (auto k = l->optionalChild("links")) loadLogLinks(*k, links, setup.run.log_links);
  }
  if (auto f = root.optionalChild("fall")) {
    f->expectMap();
    f->optional("height_ratio", setup.run.fall_height_ratio, NumberCheck::between(0, 0.999));
    f->optional("tilt", setup.run.fall_tilt, NumberCheck::positive());
    f->optional("stop", setup.run.stop_on_fall);
    f->optional("non_foot_contact", setup.run.fall_on_non_foot_contact);
  }
  if (auto sc = root.optionalChild("scoring")) {
    sc->expectMap();
    sc->optional("settle_tolerance", setup.run.settle_tolerance, NumberCheck::positive());
  }
  if (auto d = root.optionalChild("divergence")) {
    d->expectMap();
    d->optional("max_position", setup.run.max_position, NumberCheck::positive());
    d->optional("max_velocity", setup.run.max_velocity, NumberCheck::positive());
    d->optional("max_angular_velocity", setup.run.max_angular_velocity, NumberCheck::positive());
  }
  if (auto d = root.optionalChild("disturbances")) {
    d->expectSequence();
    for (const ConfigNode& e : d->elements()) {
      Push p;
      loadPush(e, p);
      setup.pushes.push_back(p);
    }
  }
  const ConfigNode c = root.child("controller");
  c.expectMap();
  s.controller_type = c.required<std::string>("type");
  c.optional("rate", setup.run.control_rate, NumberCheck::positive());
  if (!registry.has(s.controller_type)) {
    std::string known;
    for (const auto& name : registry.names()) known += (known.empty() ? "" : ", ") + name;
    c.fail("type", "unknown controller '" + s.controller_type + "' (known: " + known + ")");
  }
  if (auto cc = c.optionalChild("config")) {
    s.controller_config = *cc;
    s.controller = registry.create(s.controller_type, *cc);
  } else {
    s.controller = registry.create(s.controller_type, ConfigFile::parse("{}", "<empty>").root());
  }
  file.finish();  // every key read: reject the unknown ones
  // Cross-field checks with the key paths of the fields.
  validate(setup.world);
  validate(setup.robot);
  validate(setup.run, setup.world.time_step);
  s.source_yaml = file.toYaml();
  return s;
}

}  // namespace

Scenario loadScenario(const std::string& path, const ControllerRegistry& registry,
                      const PostureResolver& postures,
                      const std::vector<std::string>& overrides) {
  ConfigFile file = ConfigFile::load(path);
  const std::string directory = fs::path(path).parent_path().string();
  try {
    return loadFrom(file, path, directory.empty() ? "." : directory, registry, postures,
                    overrides);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find(path) != std::string::npos) throw;
    throw Error(path + ": " + what);
  }
}

Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& directory, const ControllerRegistry& registry,
                       const PostureResolver& postures,
                       const std::vector<std::string>& overrides) {
  ConfigFile file = ConfigFile::parse(yaml, source);
  try {
    return loadFrom(file, source, directory, registry, postures, overrides);
  } catch (const Error& e) {
    const std::string what = e.what();
    if (what.find(source) != std::string::npos) throw;
    throw Error(source + ": " + what);
  }
}

std::string dumpScenario(const Scenario& s) {
  const SimulationSetup& u = s.setup;
  ConfigWriter w;
  w.comment("scenario actually used (" + s.path + "), every default filled in");
  w.write("name", s.name).write("duration", u.run.duration).write("seed", u.seed);
  w.beginMap("robot");
  w.write("urdf", u.robot.urdf);
  w.write("base", std::string(u.robot.base == BaseType::Floating ? "floating" : "fixed"));
  w.write("base_position", Eigen::Vector3d(u.robot.base_pose.translation()));
  const Eigen::Matrix3d R = u.robot.base_pose.linear();
  w.write("base_rpy", Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)),
                                      std::atan2(R(1, 0), R(0, 0))));
  w.write("base_linear_velocity", u.robot.base_linear_velocity);
  w.write("base_angular_velocity", u.robot.base_angular_velocity);
  w.write("joints", u.robot.q);
  w.write("feet", u.robot.feet);
  w.write("actuation", actuatorModeName(u.robot.actuation));
  if (!u.robot.mass_scale.empty()) w.write("mass_scale", u.robot.mass_scale);
  w.end();
  w.beginMap("world");
  w.write("time_step", u.world.time_step).write("gravity", u.world.gravity);
  w.write("method", stepMethodName(u.world.method)).write("iterations", u.world.iterations);
  w.write("sor", u.world.sor).write("exact_interval", u.world.exact_interval);
  w.write("warm_start", u.world.warm_start);
  w.write("joint_erp", u.world.joint_erp).write("joint_cfm", u.world.joint_cfm);
  w.beginMap("contact");
  w.write("stiffness", u.world.contact.stiffness).write("damping", u.world.contact.damping);
  w.write("friction", u.world.contact.friction);
  w.write("max_contacts", u.world.contact.max_contacts);
  w.end();
  w.end();
  const TerrainConfig& t = u.world.terrain;
  w.beginMap("terrain");
  w.write("type", terrainTypeName(t.type)).write("height", t.height);
  if (t.type == TerrainType::Slope) {
    w.write("slope_angle", t.slope_angle).write("slope_direction", t.slope_direction);
  } else if (t.type == TerrainType::Stairs) {
    w.write("stair_start", t.stair_start).write("stair_rise", t.stair_rise);
    w.write("stair_run", t.stair_run).write("stair_count", t.stair_count);
    w.write("stair_landing", t.stair_landing).write("stair_width", t.stair_width);
  } else if (t.type == TerrainType::Rough) {
    w.write("rough_cell", t.rough_cell).write("rough_extent", t.rough_extent);
    w.write("rough_amplitude", t.rough_amplitude).write("rough_seed", t.rough_seed);
    w.write("rough_offset", t.rough_offset).write("rough_flat_start", t.rough_flat_start);
  } else if (t.type == TerrainType::Ramp) {
    w.write("ramp_start", t.ramp_start).write("ramp_length", t.ramp_length);
    w.write("ramp_angle", t.ramp_angle).write("ramp_width", t.ramp_width);
    w.write("ramp_landing", t.ramp_landing);
  } else if (t.type == TerrainType::Platforms) {
    w.beginList("platforms");
    for (const PlatformConfig& p : t.platforms) {
      w.beginMap().write("position", p.position).write("size", p.size);
      w.write("amplitude", p.amplitude).write("frequency", p.frequency);
      w.write("phase", p.phase).end();
    }
    w.end();
  } else if (t.type == TerrainType::Tilting) {
    w.write("tilt_axis", t.tilt_axis).write("tilt_angle", t.tilt_angle);
    w.write("tilt_start", t.tilt_start).write("tilt_duration", t.tilt_duration);
    w.write("tilt_extent", t.tilt_extent);
  }
  w.end();
  w.beginMap("sensors").beginMap("imu");
  w.write("link", u.imu.link).write("position", u.imu.position).write("rpy", u.imu.rpy);
  w.write("gyro_noise", u.imu.gyro_noise).write("gyro_bias", u.imu.gyro_bias);
  w.write("accel_noise", u.imu.accel_noise).write("accel_bias", u.imu.accel_bias);
  w.end().end();
  w.beginMap("controller");
  w.write("type", s.controller_type).write("rate", u.run.control_rate);
  if (s.controller_config) w.write("config", *s.controller_config);
  w.end();
  w.beginMap("log").write("rate", u.run.log_rate).write("digits", u.run.log_digits);
  w.write("links", u.run.log_links).end();
  w.beginMap("fall");
  w.write("height_ratio", u.run.fall_height_ratio).write("tilt", u.run.fall_tilt);
  w.write("stop", u.run.stop_on_fall).write("non_foot_contact", u.run.fall_on_non_foot_contact);
  w.end();
  w.beginMap("scoring").write("settle_tolerance", u.run.settle_tolerance).end();
  w.beginMap("divergence");
  w.write("max_position", u.run.max_position).write("max_velocity", u.run.max_velocity);
  w.write("max_angular_velocity", u.run.max_angular_velocity);
  w.end();
  w.beginList("disturbances");
  for (const Push& p : u.pushes) {
    w.beginMap().write("type", std::string("push")).write("link", p.link).write("point", p.point);
    w.write("direction", p.direction).write("magnitude", p.magnitude);
    w.write("start", p.start).write("duration", p.duration).end();
  }
  w.end();
  return w.str();
}

}  // namespace walk::sim
