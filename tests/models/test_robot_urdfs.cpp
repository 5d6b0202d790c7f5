// Properties of the two robots shipped with walk (models/robots/biped.urdf, quadruped.urdf)
// and of the walk::robots helpers (paths, dimensions, nominal stances).
//
// The URDFs are read with urdfdom directly and the stance kinematics are computed here from the
// joint origins with Eigen, independently of walk's RobotModel.

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "walk/core/robot/kinematics.hpp"
#include "walk/core/robot/robot_data.hpp"
#include "walk/core/robot/robot_model.hpp"
#include "walk/models/robots.hpp"

namespace {

using Eigen::Isometry3d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

std::string sourcePath(const std::string& relative) {
  return std::string(WALK_SOURCE_DIR) + "/" + relative;
}
const std::string kBipedFile = sourcePath("models/robots/biped.urdf");
const std::string kQuadrupedFile = sourcePath("models/robots/quadruped.urdf");

urdf::ModelInterfaceSharedPtr load(const std::string& path) {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) {
    ADD_FAILURE() << "urdfdom could not parse " << path;
  }
  return model;
}

// Names of the non-fixed joints in the document order of the file's <joint> elements (urdfdom
// keeps joints in a name-sorted map, so the order is read from the text itself).
std::vector<std::string> movableJointsInDocumentOrder(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  const std::regex element(R"(<joint\b[^>]*>)");
  const std::regex name_attr(R"(\bname\s*=\s*"([^"]*)\")");
  const std::regex type_attr(R"(\btype\s*=\s*"([^"]*)\")");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element);
       it != std::sregex_iterator(); ++it) {
    const std::string tag = it->str();
    std::smatch name, type;
    if (std::regex_search(tag, name, name_attr) && std::regex_search(tag, type, type_attr) &&
        type[1] != "fixed") {
      names.push_back(name[1]);
    }
  }
  return names;
}

Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Isometry3d toEigen(const urdf::Pose& pose) {
  Isometry3d t = Isometry3d::Identity();
  t.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  t.translation() = toEigen(pose.position);
  return t;
}

// World pose of every link with the base link at `base` and joint angles `q` (by joint name,
// missing names are zero): T_child = T_parent * T_origin * Rot(axis, q).
std::map<std::string, Isometry3d> linkPoses(const urdf::ModelInterface& model,
                                            const Isometry3d& base,
                                            const std::map<std::string, double>& q) {
  std::map<std::string, Isometry3d> poses;
  std::vector<urdf::LinkConstSharedPtr> stack{model.getRoot()};
  poses[model.getRoot()->name] = base;
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    for (const urdf::JointSharedPtr& joint : link->child_joints) {
      Isometry3d t = poses.at(link->name) * toEigen(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
        const auto angle = q.find(joint->name);
        const double value = angle == q.end() ? 0.0 : angle->second;
        t = t * Eigen::AngleAxisd(value, toEigen(joint->axis).normalized());
      }
      poses[joint->child_link_name] = t;
      stack.push_back(model.getLink(joint->child_link_name));
    }
  }
  return poses;
}

double totalMass(const urdf::ModelInterface& model) {
  double mass = 0.0;
  for (const auto& [name, link] : model.links_) {
    if (link->inertial) {
      mass += link->inertial->mass;
    }
  }
  return mass;
}

Vector3d centreOfMass(const urdf::ModelInterface& model,
                      const std::map<std::string, Isometry3d>& poses) {
  double mass = 0.0;
  Vector3d moment = Vector3d::Zero();
  for (const auto& [name, link] : model.links_) {
    if (link->inertial) {
      mass += link->inertial->mass;
      moment += link->inertial->mass * (poses.at(name) * toEigen(link->inertial->origin.position));
    }
  }
  return moment / mass;
}

Matrix3d inertiaMatrix(const urdf::Inertial& in) {
  Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return i;
}

// The eight corners, in the link frame, of the bounding box of a primitive collision/visual
// geometry placed at `origin`. Fails the test for meshes.
std::vector<Vector3d> geometryCorners(const urdf::Geometry& geometry, const urdf::Pose& origin) {
  Vector3d half;
  switch (geometry.type) {
    case urdf::Geometry::BOX:
      half = 0.5 * toEigen(static_cast<const urdf::Box&>(geometry).dim);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      half = Vector3d(c.radius, c.radius, 0.5 * c.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const double r = static_cast<const urdf::Sphere&>(geometry).radius;
      half = Vector3d(r, r, r);
      break;
    }
    default:
      ADD_FAILURE() << "geometry is not a box, cylinder or sphere";
      return {};
  }
  std::vector<Vector3d> corners;
  const Isometry3d t = toEigen(origin);
  for (int i = 0; i < 8; ++i) {
    const Vector3d local((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                         (i & 4 ? 1 : -1) * half.z());
    corners.push_back(t * local);
  }
  return corners;
}

std::vector<Vector3d> visualCorners(const urdf::Link& link) {
  std::vector<Vector3d> corners;
  for (const urdf::VisualSharedPtr& visual : link.visual_array) {
    const auto c = geometryCorners(*visual->geometry, visual->origin);
    corners.insert(corners.end(), c.begin(), c.end());
  }
  return corners;
}

// Every link: mass > 0, inertia symmetric positive definite, triangle inequalities on the
// principal moments and on the diagonal of the given frame, CoM inside the bounding box of the
// link's geometry, and each axial moment at most m * (largest squared distance of a geometry
// corner from that axis through the CoM): I = int r_perp^2 dm <= m max r_perp^2.
void expectPhysicalInertias(const urdf::ModelInterface& model) {
  for (const auto& [name, link] : model.links_) {
    SCOPED_TRACE("link " + name);
    ASSERT_TRUE(link->inertial) << "no <inertial>";
    const double m = link->inertial->mass;
    EXPECT_GT(m, 0.0);
    const Matrix3d inertia = inertiaMatrix(*link->inertial);
    const Vector3d p = Eigen::SelfAdjointEigenSolver<Matrix3d>(inertia).eigenvalues();
    EXPECT_GT(p.minCoeff(), 0.0) << "inertia not positive definite";
    const double tol = 1e-9 * p.sum();
    EXPECT_GE(p(0) + p(1), p(2) - tol);
    EXPECT_GE(p(1) + p(2), p(0) - tol);
    EXPECT_GE(p(0) + p(2), p(1) - tol);
    const Vector3d d = inertia.diagonal();
    EXPECT_GE(d(0) + d(1), d(2) - tol);
    EXPECT_GE(d(1) + d(2), d(0) - tol);
    EXPECT_GE(d(0) + d(2), d(1) - tol);

    const std::vector<Vector3d> corners = visualCorners(*link);
    ASSERT_FALSE(corners.empty()) << "no visual geometry to compare the inertia with";
    const Vector3d com = toEigen(link->inertial->origin.position);
    Vector3d lo = corners.front(), hi = corners.front();
    Vector3d bound = Vector3d::Zero();  // max perpendicular squared distance about x, y, z
    for (const Vector3d& c : corners) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
      const Vector3d r = c - com;
      bound = bound.cwiseMax(Vector3d(r.y() * r.y() + r.z() * r.z(), r.x() * r.x() + r.z() * r.z(),
                                      r.x() * r.x() + r.y() * r.y()));
    }
    EXPECT_TRUE((com.array() >= lo.array() - 1e-12).all() &&
                (com.array() <= hi.array() + 1e-12).all())
        << "CoM " << com.transpose() << " outside the geometry's box [" << lo.transpose() << "; "
        << hi.transpose() << "]";
    for (int k = 0; k < 3; ++k) {
      EXPECT_LE(d(k), m * bound(k) * (1.0 + 1e-9)) << "axis " << k;
    }
  }
}

// Collision geometry: every link in `touching` has at least one, and no link uses a mesh.
void expectCollisionShapes(const urdf::ModelInterface& model,
                           const std::vector<std::string>& touching) {
  for (const auto& [name, link] : model.links_) {
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      ASSERT_TRUE(collision->geometry) << name;
      EXPECT_NE(collision->geometry->type, urdf::Geometry::MESH) << name;
    }
  }
  for (const std::string& name : touching) {
    const urdf::LinkConstSharedPtr link = model.getLink(name);
    ASSERT_TRUE(link) << name;
    EXPECT_FALSE(link->collision_array.empty()) << name << " can touch the ground";
  }
}

// Lowest world z of a box, cylinder or sphere placed at `pose` (world <- geometry frame):
// box: c_z - sum_k |R_zk| h_k; cylinder along its z: c_z - |a_z| L/2 - r sqrt(1 - a_z^2);
// sphere: c_z - r.
double lowestPoint(const urdf::Geometry& geometry, const Isometry3d& pose) {
  const double cz = pose.translation().z();
  const Eigen::RowVector3d row = pose.linear().row(2);
  switch (geometry.type) {
    case urdf::Geometry::BOX:
      return cz - 0.5 * row.cwiseAbs().dot(toEigen(static_cast<const urdf::Box&>(geometry).dim));
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      const double az = std::min(1.0, std::abs(row(2)));
      return cz - az * 0.5 * c.length - c.radius * std::sqrt(1.0 - az * az);
    }
    case urdf::Geometry::SPHERE:
      return cz - static_cast<const urdf::Sphere&>(geometry).radius;
    default:
      ADD_FAILURE() << "geometry is not a box, cylinder or sphere";
      return 0.0;
  }
}

// Lowest world z of all collision geometry, leaving out the links in `except`.
double lowestCollisionPoint(const urdf::ModelInterface& model,
                            const std::map<std::string, Isometry3d>& poses,
                            const std::vector<std::string>& except) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& [name, link] : model.links_) {
    if (std::find(except.begin(), except.end(), name) != except.end()) {
      continue;
    }
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      lowest = std::min(
          lowest, lowestPoint(*collision->geometry, poses.at(name) * toEigen(collision->origin)));
    }
  }
  return lowest;
}

urdf::JointConstSharedPtr joint(const urdf::ModelInterface& model, const std::string& name) {
  urdf::JointConstSharedPtr j = model.getJoint(name);
  if (!j) {
    ADD_FAILURE() << "no joint " << name;
  }
  return j;
}

// Distance from point p to the line through a with direction u.
double pointLineDistance(const Vector3d& p, const Vector3d& a, const Vector3d& u) {
  return (p - a).cross(u.normalized()).norm();
}

// The axis of a joint as a world line (point, direction) at the given link poses.
std::pair<Vector3d, Vector3d> axisLine(const urdf::ModelInterface& model, const std::string& name,
                                       const std::map<std::string, Isometry3d>& poses) {
  const urdf::JointConstSharedPtr j = joint(model, name);
  const Isometry3d t = poses.at(j->child_link_name);
  return {t.translation(), t.linear() * toEigen(j->axis)};
}

std::map<std::string, double> byName(const std::vector<std::string>& names,
                                     const Eigen::VectorXd& q) {
  std::map<std::string, double> m;
  for (std::size_t i = 0; i < names.size(); ++i) {
    m[names[i]] = q(static_cast<Eigen::Index>(i));
  }
  return m;
}

void expectWithinLimits(const urdf::ModelInterface& model, const std::vector<std::string>& names,
                        const Eigen::VectorXd& q) {
  ASSERT_EQ(static_cast<std::size_t>(q.size()), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const urdf::JointConstSharedPtr j = joint(model, names[i]);
    EXPECT_GE(q(static_cast<Eigen::Index>(i)), j->limits->lower) << names[i];
    EXPECT_LE(q(static_cast<Eigen::Index>(i)), j->limits->upper) << names[i];
  }
}

const std::vector<std::string> kBipedJoints = {
    "r_hip_yaw", "r_hip_roll", "r_hip_pitch", "r_knee", "r_ankle_pitch", "r_ankle_roll",
    "l_hip_yaw", "l_hip_roll", "l_hip_pitch", "l_knee", "l_ankle_pitch", "l_ankle_roll"};
const std::vector<std::string> kQuadrupedJoints = {"FR_abad", "FR_hip",  "FR_knee", "FL_abad",
                                                   "FL_hip",  "FL_knee", "HR_abad", "HR_hip",
                                                   "HR_knee", "HL_abad", "HL_hip",  "HL_knee"};

// ---------------------------------------------------------------------------------------------
// Biped
// ---------------------------------------------------------------------------------------------

class BipedUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    model = load(kBipedFile);
    ASSERT_TRUE(model);
  }
  urdf::ModelInterfaceSharedPtr model;
};

// Every non-fixed joint is revolute, and there are twelve of them.
void expectTwelveRevoluteJoints(const urdf::ModelInterface& model) {
  int movable = 0;
  for (const auto& [name, j] : model.joints_) {
    if (j->type != urdf::Joint::FIXED) {
      ++movable;
      EXPECT_EQ(j->type, urdf::Joint::REVOLUTE) << name;
    }
  }
  EXPECT_EQ(movable, 12);
}

TEST_F(BipedUrdf, HelperPathFindsTheShippedFile) {
  const std::string path = walk::robots::bipedUrdfPath();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_TRUE(std::filesystem::equivalent(path, kBipedFile)) << path;
}

TEST_F(BipedUrdf, TwelveRevoluteJointsRightLegFirst) {
  EXPECT_EQ(model->getRoot()->name, "pelvis");
  EXPECT_EQ(movableJointsInDocumentOrder(kBipedFile), kBipedJoints);
  expectTwelveRevoluteJoints(*model);
  // Axes: yaw z, roll x, pitch y.
  const std::array<Vector3d, 6> axes = {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY(),
                                        Vector3d::UnitY(), Vector3d::UnitY(), Vector3d::UnitX()};
  for (std::size_t i = 0; i < kBipedJoints.size(); ++i) {
    EXPECT_TRUE(toEigen(joint(*model, kBipedJoints[i])->axis).isApprox(axes[i % 6]))
        << kBipedJoints[i];
  }
}

TEST_F(BipedUrdf, MassBetween40And45Kg) {
  const double mass = totalMass(*model);
  EXPECT_GE(mass, 40.0);
  EXPECT_LE(mass, 45.0);
}

TEST_F(BipedUrdf, LegDimensionsAndIntersectingAxes) {
  using namespace walk::robots;
  const auto zero = linkPoses(*model, Isometry3d::Identity(), {});
  for (const std::string side : {"r", "l"}) {
    SCOPED_TRACE(side);
    const double sign = side == "r" ? -1.0 : 1.0;
    const auto yaw = joint(*model, side + "_hip_yaw");
    EXPECT_EQ(yaw->parent_link_name, "pelvis");
    const Vector3d hip = toEigen(yaw->parent_to_joint_origin_transform.position);
    EXPECT_NEAR(hip.x(), 0.0, 1e-12);
    EXPECT_NEAR(hip.y(), sign * kBipedHipY, 1e-12);
    EXPECT_NEAR(hip.z(), kBipedHipZ, 1e-12);
    EXPECT_NEAR(std::abs(hip.y()), 0.1, 0.01);  // hip spacing about 0.2 m

    // Hip yaw, roll and pitch axes meet in one point, the hip centre.
    const Vector3d hip_world = zero.at(yaw->child_link_name).translation();
    for (const std::string name : {"_hip_yaw", "_hip_roll", "_hip_pitch"}) {
      const auto [a, u] = axisLine(*model, side + name, zero);
      EXPECT_NEAR(pointLineDistance(hip_world, a, u), 0.0, 1e-12) << name;
    }
    // Ankle pitch and roll axes meet at the ankle centre.
    const Vector3d ankle_world =
        zero.at(joint(*model, side + "_ankle_pitch")->child_link_name).translation();
    for (const std::string name : {"_ankle_pitch", "_ankle_roll"}) {
      const auto [a, u] = axisLine(*model, side + name, zero);
      EXPECT_NEAR(pointLineDistance(ankle_world, a, u), 0.0, 1e-12) << name;
    }
    // Thigh and shank lengths: hip centre -> knee axis -> ankle centre.
    const Vector3d knee_world =
        zero.at(joint(*model, side + "_knee")->child_link_name).translation();
    EXPECT_NEAR((knee_world - hip_world).norm(), kBipedThighLength, 1e-12);
    EXPECT_NEAR((ankle_world - knee_world).norm(), kBipedShankLength, 1e-12);
    EXPECT_NEAR(kBipedThighLength, 0.4, 1e-12);
    EXPECT_NEAR(kBipedShankLength, 0.4, 1e-12);

    // The sole is a leaf link fixed to the ankle-roll link, kBipedAnkleHeight below the ankle.
    const auto sole_joint = model->getLink(side + "_sole")->parent_joint;
    ASSERT_TRUE(sole_joint);
    EXPECT_EQ(sole_joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(sole_joint->parent_link_name, joint(*model, side + "_ankle_roll")->child_link_name);
    EXPECT_TRUE(model->getLink(side + "_sole")->child_joints.empty());
    const Isometry3d sole = zero.at(side + "_sole");
    EXPECT_TRUE(sole.linear().isApprox(Matrix3d::Identity(), 1e-12));
    EXPECT_TRUE(
        (sole.translation() - ankle_world).isApprox(Vector3d(0, 0, -kBipedAnkleHeight), 1e-12));
  }
}

TEST_F(BipedUrdf, SoleIsA19By95MmRectangleWithItsBottomAtTheSoleFrame) {
  using namespace walk::robots;
  EXPECT_NEAR(kBipedSoleLength, 0.19, 1e-12);
  EXPECT_NEAR(kBipedSoleWidth, 0.095, 1e-12);
  for (const std::string name : {"r_sole", "l_sole"}) {
    SCOPED_TRACE(name);
    const auto link = model->getLink(name);
    ASSERT_EQ(link->collision_array.size(), 1u);
    const auto& collision = *link->collision_array.front();
    ASSERT_EQ(collision.geometry->type, urdf::Geometry::BOX);
    const Vector3d size = toEigen(static_cast<const urdf::Box&>(*collision.geometry).dim);
    EXPECT_NEAR(size.x(), kBipedSoleLength, 1e-12);
    EXPECT_NEAR(size.y(), kBipedSoleWidth, 1e-12);
    // Corners: x in [-L/2, L/2], y in [-W/2, W/2], bottom face on z = 0 of the sole frame.
    const auto corners = geometryCorners(*collision.geometry, collision.origin);
    Vector3d lo = corners.front(), hi = corners.front();
    for (const Vector3d& c : corners) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    EXPECT_TRUE(lo.isApprox(Vector3d(-kBipedSoleLength / 2, -kBipedSoleWidth / 2, lo.z()), 1e-12));
    EXPECT_TRUE(
        hi.head<2>().isApprox(Eigen::Vector2d(kBipedSoleLength / 2, kBipedSoleWidth / 2), 1e-12));
    EXPECT_NEAR(lo.z(), 0.0, 1e-12);
  }
}

TEST_F(BipedUrdf, InertiasArePhysical) { expectPhysicalInertias(*model); }

TEST_F(BipedUrdf, GroundTouchingLinksHaveCollisionShapes) {
  expectCollisionShapes(
      *model, {"pelvis", "torso", "r_thigh", "l_thigh", "r_shank", "l_shank", "r_sole", "l_sole"});
}

TEST_F(BipedUrdf, JointLimitsAndMirrorSymmetry) {
  for (std::size_t i = 0; i < kBipedJoints.size(); ++i) {
    SCOPED_TRACE(kBipedJoints[i]);
    const auto j = joint(*model, kBipedJoints[i]);
    ASSERT_TRUE(j->limits);
    EXPECT_GE(j->limits->effort, 50.0);
    EXPECT_LE(j->limits->effort, 300.0);
    EXPECT_GT(j->limits->velocity, 1.0);
    EXPECT_LT(j->limits->lower, j->limits->upper);
    EXPECT_LE(j->limits->lower, 0.0);  // the zero configuration (straight legs) is allowed
    EXPECT_GE(j->limits->upper, 0.0);
  }
  EXPECT_GE(joint(*model, "r_knee")->limits->lower, 0.0);  // the knee bends one way only
  EXPECT_GE(joint(*model, "l_knee")->limits->lower, 0.0);
  // The left leg mirrors the right leg in y: origins (x, -y, z); yaw and roll ranges negated.
  for (std::size_t i = 0; i < 6; ++i) {
    SCOPED_TRACE(kBipedJoints[i]);
    const auto r = joint(*model, kBipedJoints[i]);
    const auto l = joint(*model, kBipedJoints[i + 6]);
    const Vector3d pr = toEigen(r->parent_to_joint_origin_transform.position);
    const Vector3d pl = toEigen(l->parent_to_joint_origin_transform.position);
    EXPECT_LT((pl - Vector3d(pr.x(), -pr.y(), pr.z())).norm(), 1e-12);
    const bool mirrored = i == 0 || i == 1 || i == 5;  // yaw, roll
    EXPECT_DOUBLE_EQ(l->limits->lower, mirrored ? -r->limits->upper : r->limits->lower);
    EXPECT_DOUBLE_EQ(l->limits->upper, mirrored ? -r->limits->lower : r->limits->upper);
    EXPECT_DOUBLE_EQ(l->limits->effort, r->limits->effort);
  }
}

TEST_F(BipedUrdf, NominalStanceHasFlatSolesOnTheGroundAndCoMNear08m) {
  using namespace walk::robots;
  const Eigen::VectorXd q = bipedNominalStance();
  ASSERT_EQ(q.size(), 12);
  expectWithinLimits(*model, kBipedJoints, q);
  EXPECT_GT(q(3), 0.3);  // knees visibly bent
  Isometry3d base = Isometry3d::Identity();
  base.translation() = Vector3d(0, 0, bipedNominalBaseHeight());
  const auto poses = linkPoses(*model, base, byName(kBipedJoints, q));
  for (const std::string side : {"r", "l"}) {
    SCOPED_TRACE(side);
    const Isometry3d sole = poses.at(side + "_sole");
    EXPECT_NEAR(sole.translation().z(), 0.0, 1e-12);
    EXPECT_TRUE(sole.linear().isApprox(Matrix3d::Identity(), 1e-12)) << sole.linear();
    // Directly below the hip centre.
    const Vector3d hip = poses.at(joint(*model, side + "_hip_yaw")->child_link_name).translation();
    EXPECT_NEAR(sole.translation().x(), hip.x(), 1e-12);
    EXPECT_NEAR(sole.translation().y(), hip.y(), 1e-12);
  }
  // Only the soles touch the ground, with their whole bottom face.
  EXPECT_GT(lowestCollisionPoint(*model, poses, {"r_sole", "l_sole"}), 0.01);
  EXPECT_NEAR(lowestCollisionPoint(*model, poses, {}), 0.0, 1e-12);

  const Vector3d com = centreOfMass(*model, poses);
  EXPECT_NEAR(com.z(), 0.80, 0.02);
  // Statically balanced: the CoM projects well inside the double-support rectangle.
  EXPECT_LT(std::abs(com.x()), 0.25 * kBipedSoleLength);
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Quadruped
// ---------------------------------------------------------------------------------------------

class QuadrupedUrdf : public ::testing::Test {
 protected:
  void SetUp() override {
    model = load(kQuadrupedFile);
    ASSERT_TRUE(model);
  }
  urdf::ModelInterfaceSharedPtr model;
};

struct LegSide {
  std::string name;
  double sx;  // +1 front, -1 hind
  double sy;  // +1 left, -1 right
};
const std::array<LegSide, 4> kLegs = {LegSide{"FR", 1, -1}, LegSide{"FL", 1, 1},
                                      LegSide{"HR", -1, -1}, LegSide{"HL", -1, 1}};

TEST_F(QuadrupedUrdf, HelperPathFindsTheShippedFile) {
  const std::string path = walk::robots::quadrupedUrdfPath();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  EXPECT_TRUE(std::filesystem::equivalent(path, kQuadrupedFile)) << path;
}

TEST_F(QuadrupedUrdf, TwelveRevoluteJointsInLegOrderFrFlHrHl) {
  EXPECT_EQ(model->getRoot()->name, "body");
  EXPECT_EQ(movableJointsInDocumentOrder(kQuadrupedFile), kQuadrupedJoints);
  expectTwelveRevoluteJoints(*model);
  const std::array<Vector3d, 3> axes = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitY()};
  for (std::size_t i = 0; i < kQuadrupedJoints.size(); ++i) {
    EXPECT_TRUE(toEigen(joint(*model, kQuadrupedJoints[i])->axis).isApprox(axes[i % 3]))
        << kQuadrupedJoints[i];
  }
}

TEST_F(QuadrupedUrdf, MassAbout9KgWithA33KgBody) {
  const double mass = totalMass(*model);
  EXPECT_GE(mass, 8.5);
  EXPECT_LE(mass, 9.5);
  EXPECT_NEAR(model->getLink("body")->inertial->mass, 3.3, 1e-9);
}

TEST_F(QuadrupedUrdf, LegDimensions) {
  using namespace walk::robots;
  EXPECT_NEAR(kQuadrupedAbadX, 0.19, 1e-12);
  EXPECT_NEAR(kQuadrupedAbadY, 0.049, 1e-12);
  EXPECT_NEAR(kQuadrupedAbadLinkLength, 0.062, 1e-12);
  EXPECT_NEAR(kQuadrupedThighLength, 0.209, 1e-12);
  EXPECT_NEAR(kQuadrupedShankLength, 0.195, 1e-12);
  EXPECT_NEAR(kQuadrupedFootRadius, 0.02, 1e-12);
  const auto zero = linkPoses(*model, Isometry3d::Identity(), {});
  for (const LegSide& leg : kLegs) {
    SCOPED_TRACE(leg.name);
    const auto abad = joint(*model, leg.name + "_abad");
    EXPECT_EQ(abad->parent_link_name, "body");
    const Vector3d abad_world = zero.at(abad->child_link_name).translation();
    EXPECT_TRUE(abad_world.isApprox(
        Vector3d(leg.sx * kQuadrupedAbadX, leg.sy * kQuadrupedAbadY, 0.0), 1e-12))
        << abad_world.transpose();
    // Hip joint: outward from the ab/ad axis by the ab/ad link length, in the thigh plane.
    const Vector3d hip_world =
        zero.at(joint(*model, leg.name + "_hip")->child_link_name).translation();
    EXPECT_TRUE((hip_world - abad_world)
                    .isApprox(Vector3d(0, leg.sy * kQuadrupedAbadLinkLength, 0), 1e-12));
    const Vector3d knee_world =
        zero.at(joint(*model, leg.name + "_knee")->child_link_name).translation();
    EXPECT_TRUE((knee_world - hip_world).isApprox(Vector3d(0, 0, -kQuadrupedThighLength), 1e-12));
    // Foot: leaf link fixed at the shank tip, frame at the sphere centre.
    const auto foot = model->getLink(leg.name + "_foot");
    ASSERT_TRUE(foot);
    ASSERT_TRUE(foot->parent_joint);
    EXPECT_EQ(foot->parent_joint->type, urdf::Joint::FIXED);
    EXPECT_EQ(foot->parent_joint->parent_link_name,
              joint(*model, leg.name + "_knee")->child_link_name);
    EXPECT_TRUE(foot->child_joints.empty());
    EXPECT_TRUE((zero.at(foot->name).translation() - knee_world)
                    .isApprox(Vector3d(0, 0, -kQuadrupedShankLength), 1e-12));
    ASSERT_EQ(foot->collision_array.size(), 1u);
    const auto& collision = *foot->collision_array.front();
    ASSERT_EQ(collision.geometry->type, urdf::Geometry::SPHERE);
    EXPECT_NEAR(static_cast<const urdf::Sphere&>(*collision.geometry).radius, kQuadrupedFootRadius,
                1e-12);
    EXPECT_LT(toEigen(collision.origin.position).norm(), 1e-12);
  }
}

TEST_F(QuadrupedUrdf, InertiasArePhysical) { expectPhysicalInertias(*model); }

TEST_F(QuadrupedUrdf, GroundTouchingLinksHaveCollisionShapes) {
  std::vector<std::string> touching{"body"};
  for (const LegSide& leg : kLegs) {
    for (const std::string part : {"_thigh", "_shank", "_foot"}) {
      touching.push_back(leg.name + part);
    }
  }
  expectCollisionShapes(*model, touching);
}

TEST_F(QuadrupedUrdf, EffortBetween18And24NmAndLimits) {
  for (const std::string& name : kQuadrupedJoints) {
    SCOPED_TRACE(name);
    const auto j = joint(*model, name);
    ASSERT_TRUE(j->limits);
    EXPECT_GE(j->limits->effort, 18.0);
    EXPECT_LE(j->limits->effort, 24.0);
    EXPECT_GT(j->limits->velocity, 1.0);
    EXPECT_LT(j->limits->lower, j->limits->upper);
    EXPECT_LE(j->limits->lower, 0.0);
    EXPECT_GE(j->limits->upper, 0.0);
  }
}

TEST_F(QuadrupedUrdf, NominalStancePutsFeetOnTheGroundBelowTheHips) {
  using namespace walk::robots;
  const Eigen::VectorXd q = quadrupedNominalStance();
  ASSERT_EQ(q.size(), 12);
  expectWithinLimits(*model, kQuadrupedJoints, q);
  EXPECT_NEAR(quadrupedNominalBaseHeight(), 0.30, 0.01);
  Isometry3d base = Isometry3d::Identity();
  base.translation() = Vector3d(0, 0, quadrupedNominalBaseHeight());
  const auto poses = linkPoses(*model, base, byName(kQuadrupedJoints, q));
  std::vector<std::string> feet;
  for (const LegSide& leg : kLegs) {
    SCOPED_TRACE(leg.name);
    feet.push_back(leg.name + "_foot");
    const Vector3d foot = poses.at(leg.name + "_foot").translation();
    EXPECT_NEAR(foot.z(), kQuadrupedFootRadius, 1e-12);  // sphere bottom on z = 0
    const Vector3d hip = poses.at(joint(*model, leg.name + "_hip")->child_link_name).translation();
    EXPECT_NEAR(foot.x(), hip.x(), 1e-12);
    EXPECT_NEAR(foot.y(), hip.y(), 1e-12);
    EXPECT_NEAR(foot.y(), leg.sy * (kQuadrupedAbadY + kQuadrupedAbadLinkLength), 1e-12);
    // Knees point backward: the knee is behind the hip-foot line.
    const Vector3d knee =
        poses.at(joint(*model, leg.name + "_knee")->child_link_name).translation();
    EXPECT_LT(knee.x(), hip.x() - 0.05);
  }
  EXPECT_NEAR(lowestCollisionPoint(*model, poses, {}), 0.0, 1e-12);
  EXPECT_GT(lowestCollisionPoint(*model, poses, feet), 0.01);
  const Vector3d com = centreOfMass(*model, poses);
  EXPECT_LT(std::abs(com.x()), 0.05);  // well inside the support rectangle (+-0.19)
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Cross-check with walk's own RobotModel (urdfdom -> KDL -> flat tree): the same joints, legs,
// masses, frame poses and CoM as the independent computation above.
// ---------------------------------------------------------------------------------------------

void expectRobotModelAgrees(const std::string& path, const std::vector<std::string>& joints,
                            const std::vector<std::string>& feet, const Eigen::VectorXd& stance,
                            double base_height) {
  const urdf::ModelInterfaceSharedPtr urdf_model = load(path);
  ASSERT_TRUE(urdf_model);
  const walk::RobotModel model = walk::RobotModel::fromUrdfFile(path);
  EXPECT_EQ(model.jointNames(), joints);
  EXPECT_NEAR(model.totalMass(), totalMass(*urdf_model), 1e-12);
  ASSERT_EQ(model.legs().size(), feet.size());
  const int per_leg = static_cast<int>(joints.size() / feet.size());
  for (std::size_t i = 0; i < feet.size(); ++i) {
    SCOPED_TRACE(feet[i]);
    EXPECT_EQ(model.legs()[i].foot_frame, feet[i]);
    std::vector<int> expected(static_cast<std::size_t>(per_leg));
    for (int k = 0; k < per_leg; ++k) {
      expected[static_cast<std::size_t>(k)] = static_cast<int>(i) * per_leg + k;
    }
    EXPECT_EQ(model.legs()[i].joints, expected);
  }
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto limits = joint(*urdf_model, joints[j])->limits;
    EXPECT_DOUBLE_EQ(model.jointLimits()[j].lower, limits->lower) << joints[j];
    EXPECT_DOUBLE_EQ(model.jointLimits()[j].upper, limits->upper) << joints[j];
    EXPECT_DOUBLE_EQ(model.jointLimits()[j].effort, limits->effort) << joints[j];
  }

  walk::RobotData data(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    // Trial 0: the nominal stance; then random base poses and joint angles within the limits.
    Isometry3d base = Isometry3d::Identity();
    Eigen::VectorXd q = stance;
    if (trial == 0) {
      base.translation().z() = base_height;
    } else {
      base.linear() = Eigen::AngleAxisd(std::numbers::pi * unit(rng),
                                        Vector3d(unit(rng), unit(rng), unit(rng)).normalized())
                          .toRotationMatrix();
      base.translation() = Vector3d(unit(rng), unit(rng), unit(rng));
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const auto& l = model.jointLimits()[j];
        q(static_cast<Eigen::Index>(j)) = l.lower + 0.5 * (unit(rng) + 1.0) * (l.upper - l.lower);
      }
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const auto poses = linkPoses(*urdf_model, base, byName(joints, q));
    walk::forwardKinematics(model, data, base, q);
    for (const auto& [name, pose] : poses) {
      const Isometry3d walk_pose = walk::framePose(model, data, model.frameIndex(name));
      EXPECT_LT((walk_pose.translation() - pose.translation()).norm(), 1e-12) << name;
      EXPECT_LT((walk_pose.linear() - pose.linear()).norm(), 1e-12) << name;
    }
    EXPECT_LT((walk::centerOfMass(model, data) - centreOfMass(*urdf_model, poses)).norm(), 1e-12);
  }
}

TEST(RobotModelCrossCheck, Biped) {
  expectRobotModelAgrees(walk::robots::bipedUrdfPath(), kBipedJoints, {"r_sole", "l_sole"},
                         walk::robots::bipedNominalStance(),
                         walk::robots::bipedNominalBaseHeight());
}

TEST(RobotModelCrossCheck, Quadruped) {
  expectRobotModelAgrees(walk::robots::quadrupedUrdfPath(), kQuadrupedJoints,
                         {"FR_foot", "FL_foot", "HR_foot", "HL_foot"},
                         walk::robots::quadrupedNominalStance(),
                         walk::robots::quadrupedNominalBaseHeight());
}

}  // namespace

namespace {

TEST(ShippedRobots, NominalPostureFoundByFileNotBySpelling) {
  namespace fs = std::filesystem;
  const auto biped = walk::robots::shippedNominalPosture(walk::robots::bipedUrdfPath());
  ASSERT_TRUE(biped.has_value());
  EXPECT_EQ(biped->q, walk::robots::bipedNominalStance());
  EXPECT_EQ(biped->base_height, walk::robots::bipedNominalBaseHeight());
  // The same file by another path spelling.
  const fs::path quad = walk::robots::quadrupedUrdfPath();
  const std::string other = (quad.parent_path() / "." / quad.filename()).string();
  const auto quadruped = walk::robots::shippedNominalPosture(other);
  ASSERT_TRUE(quadruped.has_value());
  EXPECT_EQ(quadruped->q, walk::robots::quadrupedNominalStance());
  EXPECT_EQ(quadruped->base_height, walk::robots::quadrupedNominalBaseHeight());
  // Any other file, or none.
  EXPECT_FALSE(walk::robots::shippedNominalPosture(quad.parent_path() / "generate_robots.py"));
  EXPECT_FALSE(walk::robots::shippedNominalPosture("/no/such/robot.urdf"));
}

}  // namespace
