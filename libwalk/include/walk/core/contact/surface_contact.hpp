#pragma once
/// \file
/// A surface contact: a flat patch (foot sole) that can transmit a force and a moment.
///
/// Frames as for ContactPoint: the contact frame C has origin `position` (e.g. the sole centre
/// or the ankle projection on the sole) and axes world_R_contact = `orientation`, z = normal.
/// The sole is the convex polygon with `vertices` (2 x n_v, contact-frame x, y coordinates [m],
/// z = 0 in the contact plane). The admissible contact wrenches are those produced by forces at
/// the vertices that each satisfy the friction pyramid; f_min, f_max bound the total normal force.

#include <limits>

#include <Eigen/Core>

#include "walk/core/contact/contact_point.hpp"

namespace walk {

struct SurfaceContact {
  /// Origin of the contact frame in world coordinates [m].
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// world_R_contact; its third column is the unit contact normal (world axes).
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  /// Coulomb friction coefficient, > 0.
  double mu = 0.7;
  /// Lower bound of the total normal force [N], >= 0.
  double f_min = 0.0;
  /// Upper bound of the total normal force [N]; +infinity for no bound.
  double f_max = std::numeric_limits<double>::infinity();
  /// Sole vertices in the contact frame's x-y plane (2 x n_v) [m], e.g. the four sole corners.
  Eigen::Matrix2Xd vertices;

  /// Unit contact normal in world axes.
  Eigen::Vector3d normal() const { return orientation.col(2); }
  /// Number of vertices n_v.
  int vertexCount() const { return static_cast<int>(vertices.cols()); }
  /// Vertex i in world coordinates: position + R (v_x, v_y, 0) [m].
  Eigen::Vector3d vertexWorld(int i) const {
    return position + orientation.leftCols<2>() * vertices.col(i);
  }
  /// Point contact at vertex i with this contact's orientation and mu, f_min = 0 and
  /// f_max = this f_max (a vertex can carry all of the load).
  ContactPoint vertexContact(int i) const;

  /// Rectangular sole of length (contact x) by width (contact y) [m], centred on the contact
  /// origin with the given offset of the centre (contact x, y) [m]; vertices counter-clockwise
  /// from the (+x, +y) corner.
  static Eigen::Matrix2Xd rectangle(double length, double width,
                                    const Eigen::Vector2d& centre = Eigen::Vector2d::Zero());
};

}  // namespace walk
