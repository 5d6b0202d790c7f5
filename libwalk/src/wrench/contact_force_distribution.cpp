// Contact-force distribution QP (see contact_force_distribution.hpp).
//
// EIGEN_RUNTIME_NO_MALLOC makes Eigen's allocation guard effective for the code of this file.
#define EIGEN_RUNTIME_NO_MALLOC

#include <walk/core/wrench/contact_force_distribution.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

#include <walk/core/contact/grasp_map.hpp>
#include <walk/core/error.hpp>

namespace walk {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

struct ContactForceDistribution::Workspace {
  Workspace(int max_forces)
      : max_forces(max_forces),
        H(3 * max_forces, 3 * max_forces),
        g(3 * max_forces),
        C(5 * max_forces, 3 * max_forces),
        lb(5 * max_forces),
        ub(5 * max_forces),
        lx(3 * max_forces),
        ux(3 * max_forces),
        G(6, 3 * max_forces),
        SG(6, 3 * max_forces),
        f_prev(3 * max_forces),
        rotation(max_forces),
        position(max_forces),
        prev_point(3, max_forces),
        prev_vertex(3, max_forces),
        prev_point_valid(max_forces, 0),
        prev_vertex_valid(max_forces, 0),
        layout(2 * max_forces, 0),
        prev_layout(2 * max_forces, 0) {
    prev_point.setZero();
    prev_vertex.setZero();
    results.reserve(max_forces + 32);
    result_sizes.reserve(max_forces + 32);
    for (int k = 1; k <= max_forces; ++k) {
      QpResult& r = resultFor(3 * k, 4 * k);
      r.x.resize(3 * k);
      r.y_bounds.resize(3 * k);
      r.active_bounds.resize(3 * k);
      r.y_constraints.resize(4 * k);
      r.active_constraints.resize(4 * k);
    }
  }

  int max_forces;
  Eigen::MatrixXd H;   // (3K x 3K) G'SG + (alpha + beta) I
  Eigen::VectorXd g;   // (3K) -(G'S w + beta f_prev)
  Eigen::MatrixXd C;   // (m x 3K) pyramid rows and surface normal-sum rows
  Eigen::VectorXd lb, ub;  // (m)
  Eigen::VectorXd lx, ux;  // (3K) normal-force bounds
  Eigen::MatrixXd G;   // (6 x 3K) grasp matrix, forces in contact axes
  Eigen::MatrixXd SG;  // (6 x 3K) S G
  Eigen::VectorXd f_prev;  // (3K) previous forces in contact axes
  std::vector<Eigen::Matrix3d> rotation;  // world_R_contact per force
  std::vector<Eigen::Vector3d> position;  // world position per force [m]
  Eigen::Matrix3Xd prev_point;   // (3 x max) previous point forces, world
  Eigen::Matrix3Xd prev_vertex;  // (3 x max) previous vertex forces, world
  std::vector<char> prev_point_valid, prev_vertex_valid;
  std::vector<int> layout, prev_layout;  // active contact indices, to decide on a warm start
  int layout_size = 0, prev_layout_size = -1;
  // QP results per problem size (n, m): a QpResult allocates when its size changes, so one is
  // kept per size met (preallocated for point contacts only: n = 3K, m = 4K).
  std::vector<QpResult> results;
  std::vector<std::pair<int, int>> result_sizes;

  QpResult& resultFor(int n, int m) {
    for (std::size_t i = 0; i < result_sizes.size(); ++i) {
      if (result_sizes[i] == std::make_pair(n, m)) return results[i];
    }
    if (results.size() < results.capacity()) {
      results.emplace_back();
      result_sizes.emplace_back(n, m);
      return results.back();
    }
    result_sizes.back() = {n, m};
    return results.back();
  }
};

namespace {

bool validContact(double mu, double f_min, double f_max) {
  return std::isfinite(mu) && mu > 0.0 && std::isfinite(f_min) && f_min >= 0.0 &&
         !std::isnan(f_max) && f_max >= f_min;
}

bool isActive(std::span<const bool> flags, std::size_t i) { return flags.empty() || flags[i]; }

}  // namespace

ContactForceDistribution::ContactForceDistribution(int max_forces,
                                                   ContactForceDistributionSettings settings)
    : settings_(settings) {
  if (max_forces < 1) {
    throw Error("ContactForceDistribution: max_forces must be >= 1, got " +
                std::to_string(max_forces));
  }
  solver_ = makeQpSolver(settings.backend, 3 * max_forces, 5 * max_forces, settings.qp);
  ws_ = std::make_unique<Workspace>(max_forces);
}

ContactForceDistribution::~ContactForceDistribution() = default;

int ContactForceDistribution::maxForces() const { return ws_->max_forces; }

void ContactForceDistribution::reset() {
  std::fill(ws_->prev_point_valid.begin(), ws_->prev_point_valid.end(), 0);
  std::fill(ws_->prev_vertex_valid.begin(), ws_->prev_vertex_valid.end(), 0);
  ws_->prev_layout_size = -1;
}

QpStatus ContactForceDistribution::solvePassivity(const ContactSet& contacts,
                                                  const Eigen::Vector3d& force,
                                                  const Eigen::Vector3d& torque,
                                                  const PassivityWeights& weights,
                                                  ContactForces& out) {
  Eigen::Matrix<double, 6, 1> w;
  w << force, torque;
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  S.diagonal() << weights.force, weights.force, weights.force, weights.torque, weights.torque,
      weights.torque;
  return solve(contacts, w, S, weights.regularization, 0.0, out);
}

QpStatus ContactForceDistribution::solveBalance(const ContactSet& contacts,
                                                const Eigen::Matrix<double, 6, 1>& b_desired,
                                                const BalanceWeights& weights,
                                                ContactForces& out) {
  const Eigen::Matrix<double, 6, 6> S = weights.S.asDiagonal();
  return solve(contacts, b_desired, S, weights.alpha, weights.beta, out);
}

QpStatus ContactForceDistribution::solve(const ContactSet& contacts,
                                         const Eigen::Matrix<double, 6, 1>& w_desired,
                                         const Eigen::Matrix<double, 6, 6>& S, double alpha,
                                         double beta, ContactForces& out) {
  Workspace& w = *ws_;
  const int n_points = static_cast<int>(contacts.points.size());
  const int n_surfaces = static_cast<int>(contacts.surfaces.size());
  int n_vertices = 0;
  for (const SurfaceContact& s : contacts.surfaces) n_vertices += s.vertexCount();

  // Output buffers (resized only when the contact counts change).
  if (out.point_forces.cols() != n_points) out.point_forces.resize(3, n_points);
  if (out.vertex_forces.cols() != n_vertices) out.vertex_forces.resize(3, n_vertices);
  if (out.surface_wrenches.cols() != n_surfaces) out.surface_wrenches.resize(6, n_surfaces);
  out.point_forces.setZero();
  out.vertex_forces.setZero();
  out.surface_wrenches.setZero();
  out.wrench.setZero();
  out.wrench_error = -w_desired;
  out.iterations = 0;
  out.hot_started = false;
  out.variables = 0;
  out.objective = 0.0;

  auto invalid = [&]() {
    out.status = QpStatus::InvalidInput;
    return out.status;
  };
  if (!contacts.point_active.empty() && contacts.point_active.size() != contacts.points.size())
    return invalid();
  if (!contacts.surface_active.empty() &&
      contacts.surface_active.size() != contacts.surfaces.size())
    return invalid();
  if (!w_desired.allFinite() || !S.allFinite() || !contacts.reference.allFinite()) return invalid();
  if (!(alpha >= 0.0) || !(beta >= 0.0) || !(alpha + beta > 0.0) || !std::isfinite(alpha + beta))
    return invalid();

  // Variable blocks: active point contacts, then the vertices of active surfaces.
  int K = 0;
  int m = 0;
  w.layout_size = 0;
  for (int i = 0; i < n_points; ++i) {
    if (!isActive(contacts.point_active, i)) continue;
    const ContactPoint& c = contacts.points[i];
    if (!validContact(c.mu, c.f_min, c.f_max) || !c.position.allFinite() ||
        !c.orientation.allFinite())
      return invalid();
    if (K >= w.max_forces) return invalid();
    w.rotation[K] = c.orientation;
    w.position[K] = c.position;
    ++K;
    w.layout[w.layout_size++] = i;
  }
  for (int s = 0; s < n_surfaces; ++s) {
    if (!isActive(contacts.surface_active, s)) continue;
    const SurfaceContact& c = contacts.surfaces[s];
    if (!validContact(c.mu, c.f_min, c.f_max) || c.vertexCount() < 1 ||
        !c.position.allFinite() || !c.orientation.allFinite() || !c.vertices.allFinite())
      return invalid();
    if (K + c.vertexCount() > w.max_forces) return invalid();
    for (int v = 0; v < c.vertexCount(); ++v) {
      w.rotation[K] = c.orientation;
      w.position[K] = c.vertexWorld(v);
      ++K;
    }
    w.layout[w.layout_size++] = n_points + s;
  }
  const int n = 3 * K;
  out.variables = n;
  if (K == 0) {
    // No active contact: zero force is the only choice.
    out.objective = w_desired.dot(S * w_desired);
    out.status = QpStatus::Optimal;
    w.prev_layout_size = -1;
    return out.status;
  }

  // Grasp matrix and previous forces in contact axes.
  auto G = w.G.leftCols(n);
  auto fp = w.f_prev.head(n);
  fp.setZero();
  for (int k = 0; k < K; ++k) G.middleCols<3>(3 * k) = graspMap(w.position[k], w.rotation[k], contacts.reference);
  if (beta > 0.0) {
    int k = 0;
    for (int i = 0; i < n_points; ++i) {
      if (!isActive(contacts.point_active, i)) continue;
      if (i < w.max_forces && w.prev_point_valid[i])
        fp.segment<3>(3 * k) = w.rotation[k].transpose() * w.prev_point.col(i);
      ++k;
    }
    int vertex = 0;
    for (int s = 0; s < n_surfaces; ++s) {
      const int nv = contacts.surfaces[s].vertexCount();
      if (isActive(contacts.surface_active, s)) {
        for (int v = 0; v < nv; ++v, ++k) {
          const int idx = vertex + v;
          if (idx < w.max_forces && w.prev_vertex_valid[idx])
            fp.segment<3>(3 * k) = w.rotation[k].transpose() * w.prev_vertex.col(idx);
        }
      }
      vertex += nv;
    }
  }

  // Cost: H = G'SG + (alpha + beta) I, g = -(G'S w_d + beta f_prev) (half the cost, minus const).
  auto H = w.H.topLeftCorner(n, n);
  auto SG = w.SG.leftCols(n);
  SG.noalias() = S * G;
  H.noalias() = G.transpose() * SG;
  H.diagonal().array() += alpha + beta;
  auto gv = w.g.head(n);
  gv.noalias() = SG.transpose() * w_desired;  // (-(A b) would evaluate into a heap temporary)
  gv = -gv - beta * fp;

  // Constraints: 4 pyramid rows per force, normal bounds as variable bounds, one row per
  // active surface with bounds on the total normal force.
  int rows = 4 * K;
  for (int s = 0; s < n_surfaces; ++s) {
    if (!isActive(contacts.surface_active, s)) continue;
    const SurfaceContact& c = contacts.surfaces[s];
    if (c.f_min > 0.0 || std::isfinite(c.f_max)) ++rows;
  }
  m = rows;
  auto C = w.C.topLeftCorner(m, n);
  C.setZero();
  w.lb.head(4 * K).setConstant(-kInf);
  w.ub.head(4 * K).setZero();
  w.lx.head(n).setConstant(-kInf);
  w.ux.head(n).setConstant(kInf);
  {
    int k = 0;
    auto pyramid = [&](int kk, double mu) {
      const int r = 4 * kk, c0 = 3 * kk;
      C(r, c0) = 1.0;
      C(r, c0 + 2) = -mu;
      C(r + 1, c0) = -1.0;
      C(r + 1, c0 + 2) = -mu;
      C(r + 2, c0 + 1) = 1.0;
      C(r + 2, c0 + 2) = -mu;
      C(r + 3, c0 + 1) = -1.0;
      C(r + 3, c0 + 2) = -mu;
    };
    for (int i = 0; i < n_points; ++i) {
      if (!isActive(contacts.point_active, i)) continue;
      const ContactPoint& c = contacts.points[i];
      pyramid(k, c.mu);
      w.lx[3 * k + 2] = c.f_min;
      w.ux[3 * k + 2] = c.f_max;
      ++k;
    }
    int row = 4 * K;
    for (int s = 0; s < n_surfaces; ++s) {
      if (!isActive(contacts.surface_active, s)) continue;
      const SurfaceContact& c = contacts.surfaces[s];
      const bool sum_row = c.f_min > 0.0 || std::isfinite(c.f_max);
      for (int v = 0; v < c.vertexCount(); ++v, ++k) {
        pyramid(k, c.mu);
        w.lx[3 * k + 2] = 0.0;
        w.ux[3 * k + 2] = c.f_max;
        if (sum_row) C(row, 3 * k + 2) = 1.0;
      }
      if (sum_row) {
        w.lb[row] = c.f_min;
        w.ub[row] = c.f_max;
        ++row;
      }
    }
  }

  // Warm start only for an unchanged contact layout.
  bool same_layout = settings_.warm_start && w.layout_size == w.prev_layout_size;
  for (int i = 0; same_layout && i < w.layout_size; ++i) same_layout = w.layout[i] == w.prev_layout[i];

  const QpProblemRef problem{H, gv, C, w.lb.head(m), w.ub.head(m), w.lx.head(n), w.ux.head(n)};
  QpResult& result = w.resultFor(n, m);
  const QpStatus status = solver_->solve(problem, result, same_layout);
  out.status = status;
  out.iterations = result.iterations;
  out.hot_started = result.hot_started;

  const bool have_x = result.x.size() == n && result.x.allFinite() &&
                      (status == QpStatus::Optimal || status == QpStatus::IterationLimit);
  if (!have_x) {
    w.prev_layout_size = -1;
    return status;
  }
  const auto f = result.x.head(n);

  // Forces in world axes, surface wrenches, achieved wrench.
  out.wrench.noalias() = G * f;
  out.wrench_error = out.wrench - w_desired;
  out.objective = out.wrench_error.dot(S * out.wrench_error) + alpha * f.squaredNorm() +
                  beta * (f - fp).squaredNorm();
  {
    int k = 0;
    for (int i = 0; i < n_points; ++i) {
      if (!isActive(contacts.point_active, i)) continue;
      out.point_forces.col(i).noalias() = w.rotation[k] * f.segment<3>(3 * k);
      ++k;
    }
    int vertex = 0;
    for (int s = 0; s < n_surfaces; ++s) {
      const SurfaceContact& c = contacts.surfaces[s];
      if (isActive(contacts.surface_active, s)) {
        for (int v = 0; v < c.vertexCount(); ++v, ++k) {
          const Eigen::Vector3d fw = w.rotation[k] * f.segment<3>(3 * k);
          out.vertex_forces.col(vertex + v) = fw;
          out.surface_wrenches.col(s).head<3>() += fw;
          out.surface_wrenches.col(s).tail<3>() += (w.position[k] - c.position).cross(fw);
        }
      }
      vertex += c.vertexCount();
    }
  }

  // Keep this solution as f_prev and the layout for the warm start.
  for (int i = 0; i < n_points && i < w.max_forces; ++i) {
    w.prev_point.col(i) = out.point_forces.col(i);
    w.prev_point_valid[i] = isActive(contacts.point_active, i) ? 1 : 0;
  }
  {
    int vertex = 0;
    for (int s = 0; s < n_surfaces; ++s) {
      const int nv = contacts.surfaces[s].vertexCount();
      for (int v = 0; v < nv; ++v) {
        if (vertex + v >= w.max_forces) break;
        w.prev_vertex.col(vertex + v) = out.vertex_forces.col(vertex + v);
        w.prev_vertex_valid[vertex + v] = isActive(contacts.surface_active, s) ? 1 : 0;
      }
      vertex += nv;
    }
  }
  for (int i = 0; i < w.layout_size; ++i) w.prev_layout[i] = w.layout[i];
  w.prev_layout_size = w.layout_size;
  return status;
}

}  // namespace walk
