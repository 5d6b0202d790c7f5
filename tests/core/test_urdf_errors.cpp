// Bad URDF input: every case gives a walk::Error whose message names what is wrong.

#include <gtest/gtest.h>
#include <malloc.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "walk/core/error.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/core/robot/urdf_parse.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define WALK_TEST_HAS_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define WALK_TEST_HAS_LSAN 1
#endif
#endif
#ifdef WALK_TEST_HAS_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace walk {
namespace {

// The message of the walk::Error that loading `xml` throws ("" when it does not throw).
std::string loadError(const std::string& xml, const std::string& source = "bad.urdf") {
  try {
    (void)RobotModel::fromUrdfString(xml, source);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kLink = R"(<inertial><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)";

std::string twoLinks(const std::string& parent, const std::string& child_inertial) {
  return std::string("<robot name=\"r\"><link name=\"base\">") + kLink + "</link><link name=\"arm\">" +
         child_inertial + "</link><joint name=\"j\" type=\"revolute\"><parent link=\"" + parent +
         "\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
         "velocity=\"1\"/></joint></robot>";
}

TEST(UrdfErrors, MissingFileNamesThePath) {
  try {
    (void)RobotModel::fromUrdfFile("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos) << e.what();
  }
}

TEST(UrdfErrors, MalformedXml) {
  const std::string message = loadError("<robot name=\"r\"><link name=\"base\">", "broken.urdf");
  EXPECT_NE(message.find("broken.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("invalid URDF"), std::string::npos) << message;
}

TEST(UrdfErrors, JointWithUnknownParentNamesTheLink) {
  const std::string message = loadError(twoLinks("nowhere", kLink));
  EXPECT_NE(message.find("nowhere"), std::string::npos) << message;
}

TEST(UrdfErrors, MovingLinkWithoutInertialNamesTheLink) {
  const std::string message = loadError(twoLinks("base", ""));
  EXPECT_NE(message.find("'arm'"), std::string::npos) << message;
  EXPECT_NE(message.find("inertial"), std::string::npos) << message;
}

TEST(UrdfErrors, NegativeMassNamesTheLink) {
  const std::string message = loadError(twoLinks(
      "base", R"(<inertial><mass value="-2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>)"));
  EXPECT_NE(message.find("'arm'"), std::string::npos) << message;
}

TEST(UrdfErrors, UnknownFrameAndJointNames) {
  const auto model = RobotModel::fromUrdfString(twoLinks("base", kLink), "ok.urdf");
  EXPECT_EQ(model.nq(), 1);
  try {
    (void)model.frameIndex("foot");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("foot"), std::string::npos);
  }
  EXPECT_THROW((void)model.jointIndex("knee"), Error);
}

TEST(UrdfErrors, FloatingJointIsRejected) {
  std::string xml = twoLinks("base", kLink);
  xml.replace(xml.find("revolute"), 8, "floating");
  const std::string message = loadError(xml);
  EXPECT_NE(message.find("'j'"), std::string::npos) << message;
}

// ---- inputs that crashed the loader or the physics engine (issue 15, fuzzing) ---------------

void expectContains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
}

std::string inertial(const std::string& mass, const std::string& ixx, const std::string& iyy,
                     const std::string& izz) {
  return "<inertial><mass value=\"" + mass + "\"/><inertia ixx=\"" + ixx + "\" ixy=\"0\" ixz=\"0\" iyy=\"" +
         iyy + "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>";
}

TEST(UrdfErrors, LongChainLoadsWithoutRecursion) {
  // 8000 links in one chain: the URDF -> KDL conversion iterates (it recursed per link).
  const int links = 8000;
  std::string xml = "<robot name=\"chain\">";
  for (int k = 0; k < links; ++k) {
    xml += "<link name=\"l" + std::to_string(k) + "\">" + std::string(kLink) + "</link>";
  }
  for (int k = 1; k < links; ++k) {
    xml += "<joint name=\"j" + std::to_string(k) + "\" type=\"revolute\"><parent link=\"l" +
           std::to_string(k - 1) + "\"/><child link=\"l" + std::to_string(k) +
           "\"/><origin xyz=\"0 0 0.01\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" "
           "effort=\"1\" velocity=\"1\"/></joint>";
  }
  xml += "</robot>";
  const RobotModel model = RobotModel::fromUrdfString(xml, "chain.urdf", BaseType::Fixed);
  EXPECT_EQ(model.nq(), links - 1);
  EXPECT_EQ(model.bodies().size(), static_cast<std::size_t>(links));
  EXPECT_EQ(model.jointNames().back(), "j" + std::to_string(links - 1));
  EXPECT_NEAR(model.totalMass(), links * 1.0, 1e-6);
  ASSERT_EQ(model.legs().size(), 1u);
  EXPECT_EQ(model.legs()[0].joints.size(), static_cast<std::size_t>(links - 1));
}

TEST(UrdfErrors, DeepNestingIsRejectedBeforeParsing) {
  // 100,000 nested unknown elements overflowed the stack of the recursive XML parser.
  std::string xml = "<robot name=\"r\">\n<link name=\"base\">" + std::string(kLink) + "</link>\n";
  const int depth = 100000;
  xml.reserve(xml.size() + 8 * depth);
  for (int k = 0; k < depth; ++k) xml += "<a>";
  for (int k = 0; k < depth; ++k) xml += "</a>";
  xml += "</robot>";
  const std::string message = loadError(xml, "deep.urdf");
  expectContains(message, "deep.urdf");
  expectContains(message, "line 3");
  expectContains(message, "nested deeper than 64");
}

TEST(UrdfErrors, OversizedFileIsRejectedBeforeReading) {
  // A sparse file one byte over the limit: rejected from its size, without reading it.
  const std::string path = std::string(WALK_BINARY_DIR) + "/oversized_test.urdf";
  std::filesystem::resize_file((std::ofstream(path), path), kUrdfLimits.max_bytes + 1);
  std::string message;
  try {
    (void)RobotModel::fromUrdfFile(path);
  } catch (const Error& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  expectContains(message, path);
  expectContains(message, "larger than the limit");
}

TEST(UrdfErrors, XmlErrorsNameTheLine) {
  const std::string xml = "<robot name=\"r\">\n  <link name=\"base\">\n    <inertial>\n  </link>\n</robot>";
  const std::string message = loadError(xml, "broken.urdf");
  expectContains(message, "broken.urdf: line ");
  expectContains(message, "malformed XML");
  const std::string unterminated = loadError("<robot name=\"r\">\n\n<link name=\"base", "cut.urdf");
  expectContains(unterminated, "cut.urdf: line 3");
}

TEST(UrdfErrors, JointLoopIsRejected) {
  // A knee's child set to the pelvis: urdfdom takes the orphaned shank as the root and the
  // model reported the mass of the shank and foot only.
  const auto link = [](const std::string& name) { return "<link name=\"" + name + "\">" + std::string(kLink) + "</link>"; };
  const auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  };
  const std::string xml = "<robot name=\"r\">" + link("pelvis") + link("thigh") + link("shank") + link("foot") +
                          joint("hip", "pelvis", "thigh") + joint("knee", "thigh", "pelvis") +
                          joint("ankle", "shank", "foot") + "</robot>";
  const std::string message = loadError(xml, "loop.urdf");
  expectContains(message, "loop.urdf");
  expectContains(message, "joint loop");
  expectContains(message, "'hip'");
  expectContains(message, "'knee'");
}

TEST(UrdfErrors, RejectedJointLoopLeavesNoMemoryBehind) {
  // urdfdom's links own their children: a loop a -> b -> a outlived the rejected model (the
  // fuzzer's LeakSanitizer found it on tests/fuzz/regressions/urdf/joint_loop.error.urdf).
  const auto link = [](const std::string& name) { return "<link name=\"" + name + "\">" + std::string(kLink) + "</link>"; };
  const auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  };
  const std::string xml = "<robot name=\"r\">" + link("base") + link("a") + link("b") +
                          joint("j1", "base", "a") + joint("j2", "a", "b") + joint("j3", "b", "a") +
                          "</robot>";
  ASSERT_NE(loadError(xml, "loop.urdf").find("joint loop"), std::string::npos);
#ifdef WALK_TEST_HAS_LSAN
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 0) << "LeakSanitizer reported a leak";
#else
  // Bytes in use by malloc grow by the leaked links on every rejection (about 1.5 kB).
  const std::size_t before = mallinfo2().uordblks;
  for (int k = 0; k < 200; ++k) (void)loadError(xml, "loop.urdf");
  const std::size_t after = mallinfo2().uordblks;
  EXPECT_LT(after, before + 20'000) << "bytes in use grew from " << before << " to " << after;
#endif
}

TEST(UrdfErrors, LinkWithTwoParentJointsIsRejected) {
  // urdfdom keeps both joints of a link named as the child twice; the model was a graph.
  const auto link = [](const std::string& name) { return "<link name=\"" + name + "\">" + std::string(kLink) + "</link>"; };
  const auto joint = [](const std::string& name, const std::string& parent, const std::string& child) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  };
  const std::string xml = "<robot name=\"r\">" + link("base") + link("arm") + link("tool") +
                          joint("shoulder", "base", "arm") + joint("mount", "base", "tool") +
                          joint("weld", "tool", "arm") + "</robot>";
  const std::string message = loadError(xml, "two.urdf");
  expectContains(message, "two.urdf");
  expectContains(message, "link 'arm' is the child of two joints");
  expectContains(message, "'shoulder'");
  expectContains(message, "'weld'");
}

TEST(UrdfErrors, UnparsableNumbersReportUrdfdomsMessage) {
  // urdfdom logs the error but still returns a model (with ixx = 0, or mass = 0).
  std::string message = loadError(twoLinks("base", inertial("1", "abc", "0.1", "0.1")));
  expectContains(message, "ixx");
  expectContains(message, "arm");
  message = loadError(twoLinks("base", inertial("abc", "0.1", "0.1", "0.1")));
  expectContains(message, "mass [abc]");
  EXPECT_EQ(message.find("0.000000"), std::string::npos) << message;
}

TEST(UrdfErrors, MessagesCutHugeValues) {
  // A bad value of a megabyte is named, not echoed whole.
  const std::string huge(1 << 20, '7');
  const std::string message = loadError(twoLinks("base", inertial(huge + "x", "0.1", "0.1", "0.1")));
  expectContains(message, "mass [777");
  EXPECT_LT(message.size(), 1000u) << message.substr(0, 400);
}

TEST(UrdfErrors, InertiaMustBeAPhysicalRigidBody) {
  std::string message = loadError(twoLinks("base", inertial("1", "0", "0", "0")));
  expectContains(message, "'arm'");
  expectContains(message, "positive definite");
  message = loadError(twoLinks("base", inertial("1", "0.1", "0.1", "0.5")));
  expectContains(message, "'arm'");
  expectContains(message, "triangle inequality");
  message = loadError(twoLinks("base", inertial("0", "0.1", "0.1", "0.1")));
  expectContains(message, "'arm'");
  expectContains(message, "massless");
  // A thin disc (I1 + I2 = I3) is a rigid body.
  EXPECT_EQ(loadError(twoLinks("base", inertial("1", "0.1", "0.1", "0.2"))), "");
  // The same plate as CAD exports print it, to six digits: I1 + I2 is 4e-6 short of I3.
  EXPECT_EQ(loadError(twoLinks("base", inertial("1", "1.23444e-4", "1.23444e-4", "2.46889e-4"))), "");
  // 1 % short is not rounding.
  expectContains(loadError(twoLinks("base", inertial("1", "0.1", "0.1", "0.202"))), "triangle inequality");
}

TEST(UrdfErrors, HugeValuesAreOutsideThePhysicalRange) {
  struct Case {
    std::string from, to, owner, quantity;
  };
  const std::string ok = twoLinks("base", kLink);
  const Case cases[] = {
      {"<mass value=\"1\"/>", "<mass value=\"1e308\"/>", "link 'base'", "mass"},
      {"ixx=\"0.1\"", "ixx=\"1e300\"", "link 'base'", "inertia ixx"},
      {"effort=\"1\"", "effort=\"1e300\"", "joint 'j'", "effort limit"},
      {"velocity=\"1\"", "velocity=\"1e300\"", "joint 'j'", "velocity limit"},
      {"lower=\"-1\"", "lower=\"-1e308\"", "joint 'j'", "lower limit"},
      {"<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1\"/><origin xyz=\"1e308 0 0\"/>", "joint 'j'", "origin xyz x"},
      {"</inertial></link><link name=\"arm\">",
       "</inertial><collision><geometry><box size=\"1e300 1 1\"/></geometry></collision></link><link name=\"arm\">",
       "link 'base'", "box size x"},
      {"<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1\"/><dynamics damping=\"1e300\"/>", "joint 'j'", "damping"},
  };
  for (const Case& c : cases) {
    std::string xml = ok;
    const std::size_t at = xml.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    xml.replace(at, c.from.size(), c.to);
    const std::string message = loadError(xml, "huge.urdf");
    SCOPED_TRACE(c.to);
    expectContains(message, "huge.urdf");
    expectContains(message, c.owner);
    expectContains(message, c.quantity);
    expectContains(message, "physical range");
  }
}

}  // namespace
}  // namespace walk
