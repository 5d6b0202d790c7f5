// walk::ConfigWriter: the YAML it writes reads back to the same values (through walk's loader
// and, independently, through yaml-cpp directly).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>

#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace {

using walk::ConfigFile;
using walk::ConfigNode;
using walk::ConfigWriter;
using walk::NumberCheck;

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ConfigWriter, DoublesRoundTripBitExactly) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::vector<double> values = {0.0, -0.0, 0.1, 1.0 / 3.0, 72711.0, 1e-300, 4.9e-324, 1.7976931348623157e308,
                                -2.5e-7, 0.814, 9.81};
  while (values.size() < 2000) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  ConfigWriter w;
  w.write("values", values);
  const std::string text = w.str();
  const auto back = ConfigFile::parse(text, "out.yaml").root().required<std::vector<double>>("values");
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    ASSERT_TRUE(sameBits(back[i], values[i])) << i << ": " << values[i] << " -> " << back[i];
  }
  // yaml-cpp reads the same numbers.
  const YAML::Node y = YAML::Load(text);
  for (std::size_t i = 0; i < values.size(); i += 97) {
    EXPECT_EQ(y["values"][i].as<double>(), values[i]) << i;
  }
}

TEST(ConfigWriter, NonFiniteDoublesAreYamlSpecialValues) {
  ConfigWriter w;
  w.write("pos", std::numeric_limits<double>::infinity())
      .write("neg", -std::numeric_limits<double>::infinity())
      .write("nan", std::numeric_limits<double>::quiet_NaN());
  const ConfigNode r = ConfigFile::parse(w.str(), "out.yaml").root();
  EXPECT_EQ(r.required<double>("pos", NumberCheck().orInfinity()),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.required<double>("neg", NumberCheck().orInfinity()),
            -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(r.required<double>("nan", NumberCheck().orNaN())));
  const YAML::Node y = YAML::Load(w.str());
  EXPECT_TRUE(std::isinf(y["pos"].as<double>()));
  EXPECT_TRUE(std::isnan(y["nan"].as<double>()));
}

TEST(ConfigWriter, StringsThatLookLikeOtherTypesOrNeedEscapesRoundTrip) {
  const std::vector<std::string> strings = {
      "plain",  "two words", "1.5",   "42",     "true", "no",   "null", "~",    "",
      " lead",  "trail ",    "a: b",  "x #c",   "#c",   "- x",  "-",    "[a]",  "{a}",
      "a,b",    "quote\"s",  "back\\slash", "line\nbreak", "tab\there", "'single'", "&anchor",
      "*alias", "!tag",      "%pct",  "@at",    "`bq`", "ünïcødé", ".inf", "-.5", "key:"};
  ConfigWriter w;
  w.write("list", strings);
  w.beginMap("keys");
  for (std::size_t i = 0; i < strings.size(); ++i) {
    if (!strings[i].empty()) w.write(strings[i], static_cast<int>(i));
  }
  w.end();
  const std::string text = w.str();
  const ConfigNode r = ConfigFile::parse(text, "out.yaml").root();
  EXPECT_EQ(r.required<std::vector<std::string>>("list"), strings) << text;
  const ConfigNode keys = r.child("keys");
  for (std::size_t i = 0; i < strings.size(); ++i) {
    if (!strings[i].empty()) EXPECT_EQ(keys.required<int>(strings[i]), int(i)) << strings[i];
  }
  // Independently: yaml-cpp sees strings, and a number-like string is quoted (tag "!").
  const YAML::Node y = YAML::Load(text);
  for (std::size_t i = 0; i < strings.size(); ++i) {
    EXPECT_EQ(y["list"][i].as<std::string>(), strings[i]);
  }
  EXPECT_EQ(y["list"][2].Tag(), "!");  // "1.5" stays a string
  // And walk refuses to read a written string as a number.
  EXPECT_THROW(r.child("list")[2].as<double>(), walk::Error);
}

struct Gains {
  double kp = 100.0;
  double kd = 20.0;
  Eigen::Vector3d axis_weights = Eigen::Vector3d(1, 1, 0.5);
};
void load(const ConfigNode& n, Gains& g) {
  n.optional("kp", g.kp);
  n.optional("kd", g.kd);
  n.optional("axis_weights", g.axis_weights);
}
void save(ConfigWriter& w, const Gains& g) {
  w.write("kp", g.kp).write("kd", g.kd).write("axis_weights", g.axis_weights);
}

struct Controller {
  std::string name = "dcm";
  int horizon = 10;
  bool enabled = true;
  double f_max = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
  Eigen::VectorXd weights = Eigen::VectorXd::Zero(0);
  std::vector<Gains> legs;
  std::map<std::string, double> limits;
  Gains gains;
};
void load(const ConfigNode& n, Controller& c) {
  n.optional("name", c.name);
  n.optional("horizon", c.horizon);
  n.optional("enabled", c.enabled);
  n.optional("f_max", c.f_max, NumberCheck::positive().orInfinity());
  n.optional("inertia", c.inertia);
  n.optional("weights", c.weights);
  n.optional("legs", c.legs);
  n.optional("limits", c.limits);
  n.optional("gains", c.gains);
}
void save(ConfigWriter& w, const Controller& c) {
  w.write("name", c.name).write("horizon", c.horizon).write("enabled", c.enabled);
  w.write("f_max", c.f_max).write("inertia", c.inertia).write("weights", c.weights);
  w.write("legs", c.legs).write("limits", c.limits).write("gains", c.gains);
}

TEST(ConfigWriter, ConfigStructRoundTripEqualsTheOriginal) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  Controller c;
  c.name = "mpc: convex";
  c.horizon = 17;
  c.enabled = false;
  c.inertia << u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng);
  c.weights = Eigen::VectorXd::NullaryExpr(12, [&] { return u(rng); });
  for (int i = 0; i < 4; ++i) {
    Gains g;
    g.kp = u(rng);
    g.kd = u(rng);
    g.axis_weights = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.legs.push_back(g);
  }
  c.limits = {{"knee", u(rng)}, {"hip", u(rng)}};
  c.gains.kp = 1e-9;

  ConfigWriter w;
  w.comment("controller used for the run\nsecond line");
  w.write("controller", c);
  const std::string text = w.str();

  Controller back;
  back.legs.clear();
  const ConfigFile f = ConfigFile::parse(text, "dump.yaml");
  walk::loadConfig(f.root().child("controller"), back);
  EXPECT_NO_THROW(f.finish());
  EXPECT_EQ(back.name, c.name);
  EXPECT_EQ(back.horizon, c.horizon);
  EXPECT_EQ(back.enabled, c.enabled);
  EXPECT_EQ(back.f_max, c.f_max);
  EXPECT_EQ(back.inertia, c.inertia);  // exact: full precision
  EXPECT_EQ(back.weights, c.weights);
  ASSERT_EQ(back.legs.size(), c.legs.size());
  for (std::size_t i = 0; i < c.legs.size(); ++i) {
    EXPECT_EQ(back.legs[i].kp, c.legs[i].kp);
    EXPECT_EQ(back.legs[i].axis_weights, c.legs[i].axis_weights);
  }
  EXPECT_EQ(back.limits, c.limits);
  EXPECT_EQ(back.gains.kp, 1e-9);
  EXPECT_NE(text.find("# controller used for the run\n# second line\ncontroller:\n"),
            std::string::npos)
      << text;
  // The same document through yaml-cpp.
  const YAML::Node y = YAML::Load(text);
  EXPECT_EQ(y["controller"]["legs"][2]["kd"].as<double>(), c.legs[2].kd);
  EXPECT_EQ(y["controller"]["inertia"][1][2].as<double>(), c.inertia(1, 2));
}

TEST(ConfigWriter, ConfigToYamlWritesTheStructAtTheTopLevel) {
  Gains g;
  g.kp = 123.25;
  const std::string text = walk::configToYaml(g, "gains used");
  EXPECT_EQ(text.rfind("# gains used\nkp: 123.25\n", 0), 0u) << text;
  Gains back;
  back.kp = 0;
  walk::loadConfig(ConfigFile::parse(text, "g.yaml").root(), back);
  EXPECT_EQ(back.kp, g.kp);
  EXPECT_EQ(back.axis_weights, g.axis_weights);
}

TEST(ConfigWriter, NestedListsAndMapsInLists) {
  ConfigWriter w;
  w.beginList("steps");
  for (int i = 0; i < 3; ++i) {
    w.beginMap().write("time", 0.8 * i).write("position", Eigen::Vector3d(0.2 * i, 0.1, 0));
    w.beginList("tags").item("a").item(i).end();
    w.end();
  }
  w.end();
  w.beginList("grid").beginList().item(1).item(2).end().beginList().end().end();
  w.beginMap("empty").end();
  w.write("nothing", std::vector<double>{});
  const std::string text = w.str();
  const ConfigNode r = ConfigFile::parse(text, "out.yaml").root();
  const ConfigNode steps = r.child("steps");
  ASSERT_EQ(steps.size(), 3u) << text;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(steps[i].required<double>("time"), 0.8 * i);
    EXPECT_EQ(steps[i].required<Eigen::Vector3d>("position"), Eigen::Vector3d(0.2 * i, 0.1, 0));
    EXPECT_EQ(steps[i].child("tags")[1].as<int>(), i);
    steps[i].child("tags")[0].as<std::string>();
  }
  const ConfigNode grid = r.child("grid");
  ASSERT_EQ(grid.size(), 2u);
  EXPECT_EQ(grid[0].as<std::vector<int>>(), (std::vector<int>{1, 2}));
  EXPECT_EQ(grid[1].size(), 0u);
  EXPECT_TRUE(r.child("empty").isMap());
  EXPECT_EQ(r.child("empty").size(), 0u);
  EXPECT_TRUE(r.child("nothing").isSequence());
  EXPECT_NO_THROW(r.finish());
  EXPECT_TRUE(YAML::Load(text)["steps"][2]["position"].IsSequence());
}

TEST(ConfigWriter, DumpOfALoadedDocumentReadsBackTheSame) {
  const char* text = R"(
robot: {name: biped, mass: 42.5}
plan:
  steps:
    - {time: 0, position: [0, -0.1, 0], note: 'x: y'}
    - {time: 0.8, position: [0.2, 0.1, 0], label: "12"}
  f_max: .inf
  empty:
)";
  const ConfigFile original = ConfigFile::parse(text, "in.yaml");
  const std::string dumped = original.toYaml();
  const ConfigFile again = ConfigFile::parse(dumped, "dumped.yaml");
  EXPECT_EQ(again.toYaml(), dumped);  // a fixed point
  const ConfigNode p = again.root().child("plan");
  EXPECT_EQ(p.child("steps")[1].required<Eigen::Vector3d>("position"), Eigen::Vector3d(0.2, 0.1, 0));
  EXPECT_EQ(p.child("steps")[0].required<std::string>("note"), "x: y");
  EXPECT_EQ(p.child("steps")[1].required<std::string>("label"), "12");
  EXPECT_THROW(p.child("steps")[1].required<int>("label"), walk::Error);  // still a string
  EXPECT_TRUE(p.child("empty").isNull());
  EXPECT_EQ(again.root().child("robot").required<double>("mass"), 42.5);
  // A subtree copied into a writer.
  ConfigWriter w;
  w.write("copied_plan", original.root().child("plan"));
  const ConfigNode c = ConfigFile::parse(w.str(), "w.yaml").root().child("copied_plan");
  EXPECT_EQ(c.child("steps")[0].required<Eigen::Vector3d>("position"), Eigen::Vector3d(0, -0.1, 0));
}

TEST(ConfigWriter, OptionalValuesWriteNullWhenEmpty) {
  ConfigWriter w;
  w.write("unset", std::optional<double>()).write("set", std::optional<double>(0.25));
  const ConfigNode r = ConfigFile::parse(w.str(), "o.yaml").root();
  EXPECT_TRUE(r.child("unset").isNull());
  std::optional<double> unset = 1.0, set;
  r.optional("unset", unset);
  r.optional("set", set);
  EXPECT_FALSE(unset.has_value());
  EXPECT_EQ(set, 0.25);
}

TEST(ConfigWriter, MisuseIsALogicError) {
  {
    ConfigWriter w;
    w.beginMap("open");
    EXPECT_THROW(w.str(), std::logic_error);
  }
  {
    ConfigWriter w;
    w.beginList("xs");
    EXPECT_THROW(w.write("k", 1), std::logic_error);
  }
  {
    ConfigWriter w;
    EXPECT_THROW(w.item(1), std::logic_error);
    EXPECT_THROW(w.end(), std::logic_error);
    w.write("a", 1);
    EXPECT_THROW(w.write("a", 2), std::logic_error);
  }
}

TEST(ConfigWriter, SaveWritesAFileAndReportsUnwritablePaths) {
  ConfigWriter w;
  w.write("mass", 9.0);
  // In this build tree (not /tmp, which another build tree's run of this test would share).
  const auto dir = std::filesystem::path(WALK_BINARY_DIR) / "test_config_writer";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "save.yaml").string();
  w.save(path);
  EXPECT_EQ(ConfigFile::load(path).root().required<double>("mass"), 9.0);
  try {
    w.save("/nonexistent/dir/out.yaml");
    ADD_FAILURE() << "no error";
  } catch (const walk::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/out.yaml"), std::string::npos);
  }
}

TEST(ConfigWriter, DoublesAreFloatsForYaml11ReadersToo) {
  // PyYAML's (YAML 1.1) float pattern needs a decimal point and a signed exponent.
  const std::regex yaml11_float(R"([-+]?([0-9][0-9_]*)?\.[0-9_]*([eE][-+][0-9]+)?)");
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::vector<double> values = {0.0, -0.0, 1.0, 9.0, 72711.0, 1e20, 1e-6, 5e-324, 0.1};
  while (values.size() < 500) {
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  for (const double v : values) {
    const std::string text = walk::formatConfigDouble(v);
    EXPECT_TRUE(std::regex_match(text, yaml11_float)) << text;
    EXPECT_TRUE(sameBits(std::strtod(text.c_str(), nullptr), v)) << text;
  }
  EXPECT_EQ(walk::formatConfigDouble(0.1), "0.1");  // shortest, not 0.10000000000000001
  EXPECT_EQ(walk::formatConfigDouble(-std::numeric_limits<double>::infinity()), "-.inf");
}

}  // namespace
