// Bad URDF input: every case gives a walk::Error whose message names what is wrong.

#include <gtest/gtest.h>

#include <string>

#include "walk/core/error.hpp"
#include "walk/core/robot/robot_model.hpp"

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

}  // namespace
}  // namespace walk
