#include "walk/core/math/discretization.hpp"

namespace walk {

bool discretizeExact(const Eigen::Ref<const Eigen::MatrixXd>& A,
                     const Eigen::Ref<const Eigen::MatrixXd>& B, double T,
                     Eigen::Ref<Eigen::MatrixXd> A_d, Eigen::Ref<Eigen::MatrixXd> B_d) {
  if (A.rows() != A.cols() || B.rows() != A.rows()) return false;
  ExactDiscretizer<> d(A.rows(), B.cols());
  return d.discretize(A, B, T, A_d, B_d);
}

}  // namespace walk
