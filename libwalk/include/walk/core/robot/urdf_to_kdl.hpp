#pragma once
/// \file
/// URDF (urdfdom) to KDL tree conversion, written for walk (kdl_parser would pull in ROS).
///
/// Convention (as kdl_parser): the tree's root segment is the URDF root link; every other link
/// becomes a segment whose joint is its parent joint and whose frame-to-tip is the joint origin.
/// KDL keeps no inertia for the root segment, so the root link's inertia is returned apart.

#include <kdl/rigidbodyinertia.hpp>
#include <kdl/tree.hpp>
#include <string>

namespace urdf {
class ModelInterface;
}

namespace walk {

/// A KDL tree and the inertia of its root link (which KDL::Tree cannot hold).
struct KdlRobot {
  KDL::Tree tree;
  KDL::RigidBodyInertia root_inertia;  ///< root link inertia about the root frame
  bool root_has_inertia = false;
};

/// Convert a parsed URDF model. Throws walk::Error (prefixed by `source`) on a joint type KDL
/// cannot represent (floating, planar) or a degenerate joint axis.
KdlRobot urdfToKdl(const urdf::ModelInterface& model, const std::string& source);

/// Parse URDF text with urdfdom; throws walk::Error naming `source` and urdfdom's complaint.
KdlRobot urdfTextToKdl(const std::string& xml, const std::string& source);

}  // namespace walk
