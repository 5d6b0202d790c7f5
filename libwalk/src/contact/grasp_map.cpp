#include "walk/core/contact/grasp_map.hpp"

#include "walk/core/math/skew.hpp"

namespace walk {

Matrix63d graspMap(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& p_ref) {
  Matrix63d G;
  G.topRows<3>() = R;
  G.bottomRows<3>().noalias() = skew(p - p_ref) * R;
  return G;
}

Matrix63d graspMap(const ContactPoint& contact, const Eigen::Vector3d& p_ref) {
  return graspMap(contact.position, contact.orientation, p_ref);
}

Matrix63d graspMapWorld(const Eigen::Vector3d& p, const Eigen::Vector3d& p_ref) {
  Matrix63d G;
  G.topRows<3>().setIdentity();
  G.bottomRows<3>() = skew(p - p_ref);
  return G;
}

Matrix6d wrenchGraspMap(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& p_ref) {
  Matrix6d G;
  G.topLeftCorner<3, 3>() = R;
  G.topRightCorner<3, 3>().setZero();
  G.bottomLeftCorner<3, 3>().noalias() = skew(p - p_ref) * R;
  G.bottomRightCorner<3, 3>() = R;
  return G;
}

Matrix6d wrenchGraspMap(const SurfaceContact& contact, const Eigen::Vector3d& p_ref) {
  return wrenchGraspMap(contact.position, contact.orientation, p_ref);
}

bool graspMatrix(std::span<const ContactPoint> contacts, const Eigen::Vector3d& p_ref,
                 Eigen::Ref<Eigen::MatrixXd> G, bool world_axes) {
  const Eigen::Index k = static_cast<Eigen::Index>(contacts.size());
  if (G.rows() != 6 || G.cols() != 3 * k) return false;
  for (Eigen::Index i = 0; i < k; ++i) {
    const ContactPoint& c = contacts[static_cast<std::size_t>(i)];
    G.middleCols<3>(3 * i) =
        world_axes ? graspMapWorld(c.position, p_ref) : graspMap(c.position, c.orientation, p_ref);
  }
  return true;
}

}  // namespace walk
