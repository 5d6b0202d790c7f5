// Strict configuration loading: typed reads and every error case of walk::ConfigNode.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "support/error_of.hpp"
#include "walk/core/config/config.hpp"
#include "walk/core/error.hpp"

namespace {

using walk::ConfigFile;
using walk::ConfigNode;
using walk::NumberCheck;
using walk::test::errorOf;

ConfigFile doc(const std::string& text) { return ConfigFile::parse(text, "test.yaml"); }

// A config struct following the walk convention.
struct Foot {
  double length = 0.19;
  double width = 0.095;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};

void load(const ConfigNode& n, Foot& f) {
  n.optional("length", f.length, NumberCheck::positive());
  n.optional("width", f.width, NumberCheck::positive());
  n.optional("offset", f.offset);
}

enum class Side { Left, Right };

struct Step {
  Side side = Side::Left;
  double time = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

void load(const ConfigNode& n, Step& s) {
  n.optionalChoice("side", s.side, {{"left", Side::Left}, {"right", Side::Right}});
  n.required("time", s.time, NumberCheck::nonNegative());
  n.required("position", s.position);
}

struct Plan {
  double step_time = 0.8;
  int samples = 10;
  bool verbose = false;
  std::string format = "csv";
  Foot foot;
  std::vector<Step> steps;
};

void load(const ConfigNode& n, Plan& p) {
  n.optional("step_time", p.step_time, NumberCheck::positive());
  n.optional("samples", p.samples, NumberCheck::positive());
  n.optional("verbose", p.verbose);
  n.optionalChoice("format", p.format, {"csv", "json"});
  n.optional("foot", p.foot);
  n.required("steps", p.steps);
}

const char* kPlan = R"(# a footstep plan
step_time: 0.7
samples: 25
verbose: true
format: json
foot:
  length: 0.2
  offset: [0.01, -0.02, 0]
steps:
  - {side: right, time: 0.0, position: [0, -0.1, 0]}
  - side: left
    time: 0.8
    position: [0.2, 0.1, 0.0]
  - time: 1.6
    position: [0.4, -0.1, 0]
)";

TEST(ConfigNode, LoadsAConfigStructWithDefaultsAndNestedStructs) {
  Plan p;
  walk::loadConfig(doc(kPlan).root(), p);
  EXPECT_EQ(p.step_time, 0.7);
  EXPECT_EQ(p.samples, 25);
  EXPECT_TRUE(p.verbose);
  EXPECT_EQ(p.format, "json");
  EXPECT_EQ(p.foot.length, 0.2);
  EXPECT_EQ(p.foot.width, 0.095);  // default kept
  EXPECT_EQ(p.foot.offset, Eigen::Vector3d(0.01, -0.02, 0));
  ASSERT_EQ(p.steps.size(), 3u);
  EXPECT_EQ(p.steps[0].side, Side::Right);
  EXPECT_EQ(p.steps[1].side, Side::Left);
  EXPECT_EQ(p.steps[2].side, Side::Left);  // default kept
  EXPECT_EQ(p.steps[1].time, 0.8);
  EXPECT_EQ(p.steps[1].position, Eigen::Vector3d(0.2, 0.1, 0.0));
}

TEST(ConfigNode, ScalarTypesAndYamlNumberForms) {
  const ConfigFile f = doc(
      "a: 1.5\nb: -2\nc: 1e-3\nd: +.5\ne: 7.\nf: .inf\ng: -.inf\nh: .nan\ni: 42\n"
      "j: false\nk: some text\nl: 'quoted: text'\nm: 0.1\n");
  const ConfigNode r = f.root();
  EXPECT_EQ(r.required<double>("a"), 1.5);
  EXPECT_EQ(r.required<double>("b"), -2.0);
  EXPECT_EQ(r.required<double>("c"), 1e-3);
  EXPECT_EQ(r.required<double>("d"), 0.5);
  EXPECT_EQ(r.required<double>("e"), 7.0);
  EXPECT_EQ(r.required<double>("f", NumberCheck::positive().orInfinity()),
            std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.required<double>("g", NumberCheck().orInfinity()),
            -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(r.required<double>("h", NumberCheck().orNaN())));
  EXPECT_EQ(r.required<int>("i"), 42);
  EXPECT_EQ(r.required<std::size_t>("i"), 42u);
  EXPECT_FALSE(r.required<bool>("j"));
  EXPECT_EQ(r.required<std::string>("k"), "some text");
  EXPECT_EQ(r.required<std::string>("l"), "quoted: text");
  // Parsed to the nearest double, as a compiler would.
  EXPECT_EQ(r.required<double>("m"), 0.1);
  EXPECT_NO_THROW(r.finish());
}

TEST(ConfigNode, OptionalKeepsDefaultAndReturnsFallback) {
  const ConfigNode r = doc("present: 3.0\n").root();
  double a = 1.0, b = 2.0;
  r.optional("present", a);
  r.optional("absent", b);
  EXPECT_EQ(a, 3.0);
  EXPECT_EQ(b, 2.0);
  EXPECT_EQ(r.optional<double>("absent", 5.0), 5.0);
  EXPECT_EQ(r.optional("name", "fallback"), "fallback");
  EXPECT_TRUE(r.has("present"));
  EXPECT_FALSE(r.has("absent"));
}

TEST(ConfigNode, EigenVectorsMatricesAndStdContainers) {
  const ConfigNode r = doc(
                           "v2: [1, 2]\nv3: [1, 2, 3]\nvx: [1, 2, 3, 4, 5]\n"
                           "m3: [[1, 2, 3], [4, 5, 6], [7, 8, 10]]\nmx: [[1, 2], [3, 4], [5, 6]]\n"
                           "list: [0.5, 1.5]\nnames: [a, b]\ntable: {x: 1, y: 2}\narr: [1, 2, 3]\n")
                           .root();
  EXPECT_EQ(r.required<Eigen::Vector2d>("v2"), Eigen::Vector2d(1, 2));
  EXPECT_EQ(r.required<Eigen::Vector3d>("v3"), Eigen::Vector3d(1, 2, 3));
  const Eigen::VectorXd vx = r.required<Eigen::VectorXd>("vx");
  ASSERT_EQ(vx.size(), 5);
  EXPECT_EQ(vx(4), 5.0);
  const Eigen::Matrix3d m3 = r.required<Eigen::Matrix3d>("m3");
  EXPECT_EQ(m3(0, 2), 3.0);  // rows as written
  EXPECT_EQ(m3(2, 0), 7.0);
  EXPECT_EQ(m3(2, 2), 10.0);
  const Eigen::MatrixXd mx = r.required<Eigen::MatrixXd>("mx");
  ASSERT_EQ(mx.rows(), 3);
  ASSERT_EQ(mx.cols(), 2);
  EXPECT_EQ(mx(2, 1), 6.0);
  EXPECT_EQ(r.required<std::vector<double>>("list"), (std::vector<double>{0.5, 1.5}));
  EXPECT_EQ(r.required<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "b"}));
  const auto table = r.required<std::map<std::string, int>>("table");
  EXPECT_EQ(table.at("y"), 2);
  EXPECT_EQ((r.required<std::array<int, 3>>("arr")), (std::array<int, 3>{1, 2, 3}));
  EXPECT_NO_THROW(r.finish());
}

// ---- error cases ------------------------------------------------------------------------------

TEST(ConfigErrors, UnknownTopLevelKeyNamesKeyFileLineAndSuggestion) {
  const ConfigFile f = doc("step_time: 0.7\nstep_tme: 0.3\nsteps: []\n");
  Plan p;
  const std::string msg = errorOf([&] { walk::loadConfig(f.root(), p); });
  EXPECT_CONTAINS(msg, "test.yaml:2:1");
  EXPECT_CONTAINS(msg, "unknown key 'step_tme'");
  EXPECT_CONTAINS(msg, "did you mean 'step_time'");
}

TEST(ConfigErrors, UnknownNestedKeyNamesFullPathWithListIndex) {
  const ConfigFile f = doc(
      "steps:\n"
      "  - {time: 0, position: [0, 0, 0]}\n"
      "  - time: 1\n"
      "    position: [0, 0, 0]\n"
      "    positon: [1, 1, 1]\n"
      "foot:\n"
      "  lenght: 0.2\n");
  Plan p;
  const std::string msg = errorOf([&] { walk::loadConfig(f.root(), p); });
  EXPECT_CONTAINS(msg, "test.yaml: 2 entries were not read");
  EXPECT_CONTAINS(msg, "test.yaml:5:5: unknown key 'steps[1].positon'");
  EXPECT_CONTAINS(msg, "test.yaml:7:3: unknown key 'foot.lenght'");
  EXPECT_CONTAINS(msg, "did you mean 'length'");
}

TEST(ConfigErrors, MissingRequiredKeyNamesPathAndExpectation) {
  const ConfigFile f = doc("steps:\n  - time: 0.5\n");
  Plan p;
  const std::string msg = errorOf([&] { walk::loadConfig(f.root(), p); });
  EXPECT_CONTAINS(msg, "test.yaml:2:5");
  EXPECT_CONTAINS(msg, "missing required key 'steps[0].position'");
  EXPECT_CONTAINS(msg, "a list of 3 numbers");
}

TEST(ConfigErrors, WrongTypesNameExpectedAndGot) {
  const ConfigNode r = doc(
                           "num: abc\nquoted: '1.5'\nmap: {a: 1}\nlist: [1, 2]\nint: 1.5\n"
                           "flag: yes\nvec: [1, 2]\nvecs: [1, x, 3]\nname: [a]\nneg: -3\n")
                           .root();
  std::string msg = errorOf([&] { r.required<double>("num"); });
  EXPECT_CONTAINS(msg, "test.yaml:1:6: key 'num': expected a finite number, got 'abc'");
  msg = errorOf([&] { r.required<double>("quoted"); });
  EXPECT_CONTAINS(msg, "got the quoted string \"1.5\"");
  msg = errorOf([&] { r.required<double>("map"); });
  EXPECT_CONTAINS(msg, "key 'map': expected a finite number, got a map (keys: a)");
  msg = errorOf([&] { r.required<Eigen::Vector2d>("map"); });
  EXPECT_CONTAINS(msg, "expected a list of 2 finite numbers, got a map");
  msg = errorOf([&] { r.required<double>("list"); });
  EXPECT_CONTAINS(msg, "got a list of 2 elements");
  msg = errorOf([&] { r.required<int>("int"); });
  EXPECT_CONTAINS(msg, "key 'int': expected an integer, got '1.5'");
  msg = errorOf([&] { r.required<bool>("flag"); });
  EXPECT_CONTAINS(msg, "key 'flag': expected true or false, got 'yes'");
  msg = errorOf([&] { r.required<Eigen::Vector3d>("vec"); });
  EXPECT_CONTAINS(msg, "key 'vec': expected a list of 3 finite numbers, got a list of 2 elements");
  msg = errorOf([&] { r.required<Eigen::Vector3d>("vecs"); });
  EXPECT_CONTAINS(msg, "test.yaml:8:11: key 'vecs[1]': expected a finite number, got 'x'");
  msg = errorOf([&] { r.required<std::string>("name"); });
  EXPECT_CONTAINS(msg, "key 'name': expected a string, got a list of 1 element");
  msg = errorOf([&] { r.required<unsigned>("neg"); });
  EXPECT_CONTAINS(msg, "key 'neg': expected an integer >= 0, got -3");
  msg = errorOf([&] { r.child("num").child("x"); });
  EXPECT_CONTAINS(msg, "key 'num': expected a map (with key 'x'), got 'abc'");
}

TEST(ConfigErrors, NonFiniteNumbersRejectedUnlessAllowed) {
  const ConfigNode r = doc("a: .nan\nb: .inf\nc: [0, .nan, 1]\nd: inf\ne: 1e999\n").root();
  std::string msg = errorOf([&] { r.required<double>("a"); });
  EXPECT_CONTAINS(msg, "test.yaml:1:4: key 'a': expected a finite number, got .nan");
  msg = errorOf([&] { r.required<double>("b"); });
  EXPECT_CONTAINS(msg, "key 'b': expected a finite number, got .inf");
  msg = errorOf([&] { r.required<double>("b", NumberCheck().orNaN()); });
  EXPECT_CONTAINS(msg, "got .inf");
  msg = errorOf([&] { r.required<double>("a", NumberCheck().orInfinity()); });
  EXPECT_CONTAINS(msg, "got .nan");
  msg = errorOf([&] { r.required<Eigen::Vector3d>("c"); });
  EXPECT_CONTAINS(msg, "key 'c[1]': expected a finite number, got .nan");
  msg = errorOf([&] { r.required<std::vector<double>>("c"); });
  EXPECT_CONTAINS(msg, "key 'c[1]'");
  msg = errorOf([&] { r.required<double>("d"); });
  EXPECT_CONTAINS(msg, "got 'inf' (write .inf)");
  msg = errorOf([&] { r.required<double>("e"); });
  EXPECT_CONTAINS(msg, "out of range");
  // Allowed explicitly.
  EXPECT_TRUE(std::isinf(r.required<double>("b", NumberCheck::positive().orInfinity())));
  EXPECT_TRUE(std::isnan(r.required<Eigen::Vector3d>("c", NumberCheck().orNaN())(1)));
}

TEST(ConfigErrors, BoundsAreChecked) {
  const ConfigNode r = doc("mass: -1\nhorizon: 0\nmu: 1.5\n").root();
  std::string msg = errorOf([&] { r.required<double>("mass", NumberCheck::positive()); });
  EXPECT_CONTAINS(msg, "key 'mass': expected a finite number > 0, got -1");
  msg = errorOf([&] { r.required<int>("horizon", NumberCheck::positive()); });
  EXPECT_CONTAINS(msg, "key 'horizon': expected an integer > 0, got 0");
  msg = errorOf([&] { r.required<double>("mu", NumberCheck::between(0, 1)); });
  EXPECT_CONTAINS(msg, "expected a finite number in [0, 1], got 1.5");
  EXPECT_EQ(r.required<double>("mu", NumberCheck::atLeast(1.5)), 1.5);
  msg = errorOf([&] { r.required<double>("mu", NumberCheck::greaterThan(1.5)); });
  EXPECT_CONTAINS(msg, "> 1.5");
}

TEST(ConfigErrors, ChoiceListsTheAllowedStrings) {
  const ConfigNode r = doc("format: xml\nside: up\n").root();
  std::string msg = errorOf([&] { r.choice("format", {"csv", "json"}); });
  EXPECT_CONTAINS(msg, "test.yaml:1:9: key 'format': expected one of 'csv', 'json', got 'xml'");
  msg = errorOf([&] {
    r.choice<Side>("side", {{"left", Side::Left}, {"right", Side::Right}});
  });
  EXPECT_CONTAINS(msg, "key 'side': expected one of 'left', 'right', got 'up'");
  msg = errorOf([&] { r.choice("mode", {"a", "b"}); });
  EXPECT_CONTAINS(msg, "missing required key 'mode' (expected one of 'a', 'b')");
}

TEST(ConfigErrors, MalformedYamlNamesFileAndLine) {
  std::string msg = errorOf([] { ConfigFile::parse("a: 1\nb: [1, 2\nc: 3\n", "bad.yaml"); });
  EXPECT_CONTAINS(msg, "bad.yaml:");
  EXPECT_CONTAINS(msg, "malformed YAML");
  msg = errorOf([] { ConfigFile::parse("a: 1\n  b: 2\n", "bad.yaml"); });
  EXPECT_CONTAINS(msg, "bad.yaml:2:");
  msg = errorOf([] { ConfigFile::parse("a: 1\nb: 2\na: 3\n", "dup.yaml"); });
  EXPECT_CONTAINS(msg, "dup.yaml:3:1: duplicate key 'a' (first given at line 1)");
  msg = errorOf([] { ConfigFile::parse("a:\n  b: 1\n  b: 2\n", "dup.yaml"); });
  EXPECT_CONTAINS(msg, "duplicate key 'a.b'");
  msg = errorOf([] { ConfigFile::parse("a: 1\n---\nb: 2\n", "two.yaml"); });
  EXPECT_CONTAINS(msg, "two.yaml: expected one YAML document, found 2");
  msg = errorOf([] { ConfigFile::parse("[1, 2]: x\n", "key.yaml"); });
  EXPECT_CONTAINS(msg, "map keys must be plain strings");
}

TEST(ConfigErrors, MissingFileNamesThePath) {
  const std::string path = "/nonexistent/walk/plan.yaml";
  const std::string msg = errorOf([&] { ConfigFile::load(path); });
  EXPECT_CONTAINS(msg, path);
  EXPECT_CONTAINS(msg, "No such file");
  const std::string dir_msg = errorOf([] { ConfigFile::load("/tmp"); });
  EXPECT_CONTAINS(dir_msg, "directory");
}

TEST(ConfigErrors, ListElementsNotReadAreReported) {
  const ConfigNode r = doc("xs: [1, 2, 3]\n").root();
  const ConfigNode xs = r.child("xs");
  EXPECT_EQ(xs[0].as<int>(), 1);
  const std::string msg = errorOf([&] { r.finish(); });
  EXPECT_CONTAINS(msg, "list element 'xs[1]' was not read");
  EXPECT_CONTAINS(msg, "'xs[2]'");
  const std::string range = errorOf([&] { xs[3]; });
  EXPECT_CONTAINS(range, "key 'xs': index 3 out of range for a list of 3 elements");
}

TEST(ConfigErrors, FailAtAKeyUsesItsLine) {
  const ConfigNode r = doc("lower: 2\nupper: 1\n").root();
  const double lo = r.required<double>("lower");
  const double hi = r.required<double>("upper");
  ASSERT_GT(lo, hi);
  const std::string msg = errorOf([&] { r.fail("upper", "must be >= lower (2)"); });
  EXPECT_CONTAINS(msg, "test.yaml:2:8: key 'upper': must be >= lower (2)");
}

TEST(ConfigNode, KeyPathsAndOptionalValues) {
  const ConfigNode r = doc(
                           "plan:\n  steps:\n    - {position: [1, 2, 3]}\n    - {position: [4, 5, 6]}\n"
                           "horizon: ~\nsamples: 12\n")
                           .root();
  EXPECT_EQ(r.at("plan.steps[1].position").as<Eigen::Vector3d>(), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(r.at("plan.steps[1].position").path(), "plan.steps[1].position");
  EXPECT_EQ(r.at("plan.steps[1].position").line(), 4);
  EXPECT_FALSE(r.find("plan.steps[2].position").has_value());
  EXPECT_FALSE(r.find("plan.stepz").has_value());
  EXPECT_CONTAINS(errorOf([&] { r.at("plan.steps[0].yaw"); }),
                  "missing required key 'plan.steps[0].yaw'");
  EXPECT_CONTAINS(errorOf([&] { r.at("plan.steps[7]"); }), "index 7 out of range");
  r.at("plan.steps[0].position").ignoreAll();
  // std::optional: null is "not set", a value is read as usual, absent keeps the default.
  std::optional<int> horizon = 5, samples, absent = 3;
  r.optional("horizon", horizon);
  r.optional("samples", samples);
  r.optional("absent", absent);
  EXPECT_FALSE(horizon.has_value());
  EXPECT_EQ(samples, 12);
  EXPECT_EQ(absent, 3);
  EXPECT_NO_THROW(r.finish());
  EXPECT_CONTAINS(errorOf([&] { r.required<std::optional<int>>("nothing"); }),
                  "(expected an integer or null)");
}

// ---- YAML features ----------------------------------------------------------------------------

TEST(ConfigNode, TagsBlockScalarsAnchorsAndMergeKeys) {
  const ConfigFile f = doc(R"(
s: !!str 5
f: !!float 2
text: |
  two
  lines
defaults: &defaults {kp: 100, kd: 10, ki: 1}
leg:
  <<: *defaults
  kd: 20
arm:
  <<: [{kp: 1}, *defaults]
alias: *defaults
unused: 1
)");
  const ConfigNode r = f.root();
  EXPECT_EQ(r.required<std::string>("s"), "5");
  EXPECT_THROW(r.required<int>("s"), walk::Error);  // explicitly a string
  EXPECT_EQ(r.required<double>("f"), 2.0);
  EXPECT_EQ(r.required<std::string>("text"), "two\nlines\n");
  const ConfigNode leg = r.child("leg");
  EXPECT_EQ(leg.required<int>("kp"), 100);  // merged
  EXPECT_EQ(leg.required<int>("kd"), 20);   // explicit key wins over the merge
  EXPECT_EQ(leg.required<int>("ki"), 1);
  EXPECT_FALSE(leg.has("<<"));
  EXPECT_EQ(r.child("arm").required<int>("kp"), 1);  // the first map of the list wins
  EXPECT_EQ(r.child("arm").required<int>("kd"), 10);
  EXPECT_EQ(r.child("alias").required<int>("kd"), 10);
  // A merged key that nothing reads is reported like any other.
  r.ignore("defaults");
  r.child("arm").ignoreAll();
  r.child("alias").ignoreAll();
  const std::string msg = errorOf([&] { r.finish(); });
  EXPECT_CONTAINS(msg, "unknown key 'unused'");
  EXPECT_EQ(msg.find("'leg."), std::string::npos) << msg;
  EXPECT_THROW(doc("a: !custom 3\n"), walk::Error);
  EXPECT_CONTAINS(errorOf([] { doc("a:\n  <<: 3\n"); }), "a merge key takes a map");
}

// ---- consumption ------------------------------------------------------------------------------

TEST(ConfigNode, IgnoreAndSubtreeFinish) {
  const ConfigNode r = doc("notes: {anything: [1, 2]}\nsub: {a: 1, b: 2}\n").root();
  r.ignore("notes");
  const ConfigNode sub = r.child("sub");
  EXPECT_EQ(sub.required<int>("a"), 1);
  const std::string msg = errorOf([&] { sub.finish(); });
  EXPECT_CONTAINS(msg, "unknown key 'sub.b'");
  EXPECT_CONTAINS(msg, "keys read here: a");
  EXPECT_EQ(sub.required<int>("b"), 2);
  EXPECT_NO_THROW(r.finish());
}

TEST(ConfigNode, NullValuesAndEmptyDocuments) {
  const ConfigFile empty = doc("");
  Foot foot;
  EXPECT_NO_THROW(walk::loadConfig(empty.root(), foot));
  EXPECT_EQ(foot.length, 0.19);
  const ConfigNode r = doc("foot:\nmass:\n").root();
  EXPECT_NO_THROW(r.optional("foot", foot));  // an empty map: defaults kept
  const std::string msg = errorOf([&] { r.required<double>("mass"); });
  EXPECT_CONTAINS(msg, "key 'mass': expected a finite number, got nothing (an empty value)");
  const std::string missing = errorOf([&] { empty.root().required<double>("mass"); });
  EXPECT_CONTAINS(missing, "test.yaml: missing required key 'mass'");
}

TEST(ConfigNode, LoadsFromAFile) {
  // In this build tree (not /tmp, which another build tree's run of this test would share).
  const auto dir = std::filesystem::path(WALK_BINARY_DIR) / "test_config_node";
  std::filesystem::create_directories(dir);
  const auto path = dir / "loads_from_a_file.yaml";
  {
    std::ofstream out(path);
    out << kPlan;
  }
  Plan p;
  walk::loadConfigFile(path.string(), p, {"samples=30"});
  EXPECT_EQ(p.samples, 30);
  EXPECT_EQ(p.steps.size(), 3u);
  std::ofstream(path) << "samples: 3\nsteps: []\nextra: 1\n";
  const std::string msg = errorOf([&] { walk::loadConfigFile(path.string(), p); });
  EXPECT_CONTAINS(msg, path.string() + ":3:1: unknown key 'extra'");
  std::filesystem::remove(path);
}

}  // namespace
