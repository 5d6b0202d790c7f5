// Status names, backend parsing and the backend factory.
#include <walk/core/qp/qp_solver.hpp>

#include <cmath>

#include <walk/core/error.hpp>

namespace walk {

bool qpHessianSymmetric(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  const double tolerance = 1e-10 * H.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < H.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < H.rows(); ++i) {
      if (!(std::abs(H(i, j) - H(j, i)) <= tolerance)) return false;
    }
  }
  return true;
}

bool qpCholeskyFactorRegular(const Eigen::Ref<const Eigen::MatrixXd>& L) {
  const double dmax = L.diagonal().cwiseAbs().maxCoeff();
  const double dmin = L.diagonal().cwiseAbs().minCoeff();
  return dmin > 1e-8 * dmax && std::isfinite(dmax);
}

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::IterationLimit: return "iteration_limit";
    case QpStatus::NotConvex: return "not_convex";
    case QpStatus::InvalidInput: return "invalid_input";
    case QpStatus::NumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

const char* toString(QpBackend backend) {
  switch (backend) {
    case QpBackend::ActiveSet: return "active_set";
    case QpBackend::Ipopt: return "ipopt";
  }
  return "unknown";
}

QpBackend parseQpBackend(const std::string& name) {
  if (name == "active_set") return QpBackend::ActiveSet;
  if (name == "ipopt") return QpBackend::Ipopt;
  throw Error("qp_backend: expected 'active_set' or 'ipopt', got '" + name + "'");
}

std::unique_ptr<QpSolver> makeQpSolver(QpBackend backend, int max_variables, int max_constraints,
                                       QpSettings settings) {
  switch (backend) {
    case QpBackend::ActiveSet:
      return std::make_unique<ActiveSetQpSolver>(max_variables, max_constraints, settings);
    case QpBackend::Ipopt:
      return std::make_unique<IpoptQpSolver>(max_variables, max_constraints, settings);
  }
  throw Error("makeQpSolver: unknown QpBackend value");
}

}  // namespace walk
