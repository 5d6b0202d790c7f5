// Ipopt backend of the QP interface: the QP as a TNLP with constant Jacobian and Hessian.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <walk/core/error.hpp>
#include <walk/core/qp/qp_solver.hpp>

namespace walk {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// min 1/2 x'Hx + g'x s.t. lb <= Cx <= ub, lx <= x <= ux, dense Jacobian C and lower triangle of H.
class QpTnlp final : public Ipopt::TNLP {
 public:
  QpTnlp(const QpProblemRef& p, double infinity, const Eigen::VectorXd* start)
      : p_(p), infinity_(infinity), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(p_.g.size());
    m = static_cast<Index>(p_.C.rows());
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = bound(p_.lx[i]);
      x_u[i] = bound(p_.ux[i]);
    }
    for (Index j = 0; j < m; ++j) {
      g_l[j] = bound(p_.lb[j]);
      g_u[j] = bound(p_.ub[j]);
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (init_z || init_lambda) return false;
    if (init_x) {
      for (Index i = 0; i < n; ++i) {
        double v = start_ != nullptr ? (*start_)[i] : 0.0;
        // Project the start into finite bounds.
        if (std::abs(p_.lx[i]) < infinity_) v = std::max(v, p_.lx[i]);
        if (std::abs(p_.ux[i]) < infinity_) v = std::min(v, p_.ux[i]);
        x[i] = v;
      }
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    obj_value = 0.5 * xv.dot(p_.H * xv) + p_.g.dot(xv);
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(grad_f, n) = p_.H * xv + p_.g;
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (m == 0) return true;
    Eigen::Map<const Eigen::VectorXd> xv(x, n);
    Eigen::Map<Eigen::VectorXd>(g, m) = p_.C * xv;
    return true;
  }

  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    Index k = 0;
    for (Index j = 0; j < m; ++j) {
      for (Index i = 0; i < n; ++i, ++k) {
        if (values == nullptr) {
          iRow[k] = j;
          jCol[k] = i;
        } else {
          values[k] = p_.C(j, i);
        }
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    Index k = 0;
    for (Index r = 0; r < n; ++r) {
      for (Index c = 0; c <= r; ++c, ++k) {
        if (values == nullptr) {
          iRow[k] = r;
          jCol[k] = c;
        } else {
          values[k] = obj_factor * 0.5 * (p_.H(r, c) + p_.H(c, r));
        }
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    // Ipopt: grad f + C' lambda - z_L + z_U = 0, so y_bounds = z_U - z_L, y_constraints = lambda.
    y_bounds_ = Eigen::Map<const Eigen::VectorXd>(z_U, n) - Eigen::Map<const Eigen::VectorXd>(z_L, n);
    y_constraints_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    have_solution_ = true;
  }

  Eigen::VectorXd x_, y_bounds_, y_constraints_;
  bool have_solution_ = false;

 private:
  double bound(double v) const {
    if (v >= infinity_) return 2e19;
    if (v <= -infinity_) return -2e19;
    return v;
  }

  const QpProblemRef& p_;
  double infinity_;
  const Eigen::VectorXd* start_;
};

}  // namespace

struct IpoptQpSolver::Impl {
  int max_variables = 0;
  int max_constraints = 0;
  QpSettings settings;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Eigen::VectorXd previous_x;
  int previous_m = -1;
};

IpoptQpSolver::IpoptQpSolver(int max_variables, int max_constraints, QpSettings settings)
    : impl_(std::make_unique<Impl>()) {
  if (max_variables < 1 || max_constraints < 0) {
    throw Error("IpoptQpSolver: max_variables must be >= 1 and max_constraints >= 0, got " +
                std::to_string(max_variables) + " and " + std::to_string(max_constraints));
  }
  impl_->max_variables = max_variables;
  impl_->max_constraints = max_constraints;
  impl_->settings = settings;
  impl_->app = IpoptApplicationFactory();
  auto opts = impl_->app->Options();
  opts->SetIntegerValue("print_level", 0);
  opts->SetStringValue("sb", "yes");
  opts->SetNumericValue("tol", 1e-3 * settings.tolerance);
  opts->SetNumericValue("constr_viol_tol", settings.tolerance);
  opts->SetNumericValue("acceptable_tol", 1e-8);
  opts->SetIntegerValue("max_iter", std::max(settings.max_iterations, 1));
  opts->SetStringValue("dependency_detector", "mumps");
  opts->SetStringValue("hessian_constant", "yes");
  opts->SetStringValue("jac_c_constant", "yes");
  opts->SetStringValue("jac_d_constant", "yes");
  opts->SetStringValue("fixed_variable_treatment", "make_constraint");
  if (impl_->app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw Error("IpoptQpSolver: Ipopt failed to initialise");
  }
}

IpoptQpSolver::~IpoptQpSolver() = default;

int IpoptQpSolver::maxVariables() const { return impl_->max_variables; }
int IpoptQpSolver::maxConstraints() const { return impl_->max_constraints; }

QpStatus IpoptQpSolver::solve(const QpProblemRef& p, QpResult& result, bool warm_start) {
  const Eigen::Index n = p.g.size();
  const Eigen::Index m = p.C.rows();
  const double inf = impl_->settings.infinity;
  result.iterations = 0;
  auto invalid = [&]() {
    result.status = QpStatus::InvalidInput;
    return result.status;
  };
  // Same validation as the active-set backend.
  if (n < 1 || n > impl_->max_variables || m > impl_->max_constraints) return invalid();
  if (p.H.rows() != n || p.H.cols() != n || (m > 0 && p.C.cols() != n)) return invalid();
  if (p.lb.size() != m || p.ub.size() != m || p.lx.size() != n || p.ux.size() != n) return invalid();
  if (!p.H.allFinite() || !p.g.allFinite() || !p.C.allFinite()) return invalid();
  if (!qpHessianSymmetric(p.H)) return invalid();
  for (Eigen::Index j = 0; j < m; ++j) {
    if (!(p.lb[j] <= p.ub[j]) || p.lb[j] >= inf || p.ub[j] <= -inf) return invalid();
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(p.lx[i] <= p.ux[i]) || p.lx[i] >= inf || p.ux[i] <= -inf) return invalid();
  }
  result.x = Eigen::VectorXd::Zero(n);
  result.y_constraints = Eigen::VectorXd::Zero(m);
  result.y_bounds = Eigen::VectorXd::Zero(n);
  result.active_constraints = Eigen::VectorXi::Zero(m);
  result.active_bounds = Eigen::VectorXi::Zero(n);
  // Convexity check shared with the active-set backend.
  Eigen::LLT<Eigen::MatrixXd> llt(p.H);
  if (llt.info() != Eigen::Success || !qpCholeskyFactorRegular(llt.matrixLLT())) {
    result.status = QpStatus::NotConvex;
    return result.status;
  }

  const bool warm = warm_start && impl_->previous_x.size() == n && impl_->previous_m == m;
  Ipopt::SmartPtr<QpTnlp> tnlp = new QpTnlp(p, inf, warm ? &impl_->previous_x : nullptr);
  Ipopt::ApplicationReturnStatus status;
  try {
    status = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  } catch (...) {
    status = Ipopt::NonIpopt_Exception_Thrown;
  }
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: result.status = QpStatus::Optimal; break;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed: result.status = QpStatus::Infeasible; break;
    // More equality rows than variables: Ipopt gives up even when they are consistent
    // (redundant), which says nothing on feasibility.
    case Ipopt::Not_Enough_Degrees_Of_Freedom: result.status = QpStatus::NumericalFailure; break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: result.status = QpStatus::IterationLimit; break;
    default: result.status = QpStatus::NumericalFailure; break;
  }
  auto stats = impl_->app->Statistics();
  if (Ipopt::IsValid(stats)) result.iterations = stats->IterationCount();
  if (tnlp->have_solution_ && tnlp->x_.allFinite()) {
    result.x = tnlp->x_;
    if (tnlp->y_constraints_.allFinite()) result.y_constraints = tnlp->y_constraints_;
    if (tnlp->y_bounds_.allFinite()) result.y_bounds = tnlp->y_bounds_;
  }
  const Eigen::VectorXd& x = result.x;
  const Eigen::VectorXd hx = p.H * x;
  result.objective = 0.5 * x.dot(hx) + p.g.dot(x);
  Eigen::VectorXd stat = hx + p.g + result.y_bounds;
  double viol = 0.0;
  if (m > 0) {
    stat += p.C.transpose() * result.y_constraints;
    const Eigen::VectorXd cx = p.C * x;
    for (Eigen::Index j = 0; j < m; ++j) {
      viol = std::max(viol, std::max(p.lb[j] - cx[j], cx[j] - p.ub[j]));
      // Active where the row is at a finite bound (within the feasibility tolerance).
      // Interior point: a side is reported active within 1e-6 (relative), an approximation.
      const double tol = 1e-6 * (1.0 + std::abs(cx[j]));
      if (p.lb[j] == p.ub[j]) {
        result.active_constraints[j] = qp_active::kEquality;
      } else if (std::abs(cx[j] - p.lb[j]) <= tol) {
        result.active_constraints[j] = qp_active::kLower;
      } else if (std::abs(cx[j] - p.ub[j]) <= tol) {
        result.active_constraints[j] = qp_active::kUpper;
      }
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    viol = std::max(viol, std::max(p.lx[i] - x[i], x[i] - p.ux[i]));
    const double tol = 1e-6 * (1.0 + std::abs(x[i]));
    if (p.lx[i] == p.ux[i]) {
      result.active_bounds[i] = qp_active::kEquality;
    } else if (std::abs(x[i] - p.lx[i]) <= tol) {
      result.active_bounds[i] = qp_active::kLower;
    } else if (std::abs(x[i] - p.ux[i]) <= tol) {
      result.active_bounds[i] = qp_active::kUpper;
    }
  }
  result.kkt_residual = stat.cwiseAbs().maxCoeff();
  result.primal_residual = viol;
  if (result.status == QpStatus::Optimal) {
    impl_->previous_x = result.x;
    impl_->previous_m = static_cast<int>(m);
  }
  return result.status;
}

}  // namespace walk
