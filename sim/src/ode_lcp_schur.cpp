// Exact reduction of the mixed LCP of ODE's dWorldStep (ODE 0.16, double precision); the public
// face (switch, counts, the limits) is walk/sim/ode_lcp.hpp. Compiled only when the ODE found at
// configure time is 0.16.x in double precision (sim/CMakeLists.txt).
//
// dWorldStep hands its whole constraint problem A x = b + w (A = J M^-1 J' + CFM, lower
// triangle, row stride dPAD(n); b and x interleaved in `pairsbx`, lo and hi in `pairslh`) to
// the Dantzig solver dxSolveLCP. For a legged robot most of its rows are the unbounded
// equality rows of the hinges (5 of the biped's 7 rows per joint); the Dantzig pivoting
// nevertheless runs with the factor of all of them, at O(n^2) per pivot (walking biped:
// n = 84..96, 38 pivots per step, 69 % of the step).
//
// With U the unbounded rows (lo = -inf, hi = +inf, no friction index) and B the others, the
// U rows have w_U = 0, so x_U = A_UU^-1 (b_U - A_UB x_B), and x_B solves the LCP of the same
// bounds and friction indices with the Schur complement
//   S = A_BB - A_BU A_UU^-1 A_UB,   r = b_B - A_BU A_UU^-1 b_U.
// This is the same problem (A is positive definite with ODE's CFM, so both have one
// solution), solved here with a sparse Cholesky factor of A_UU (tree-structured joints: a
// minimum-degree order eliminates from the leaves with little or no fill) and ODE's own
// Dantzig solver on the small (|B| = 24..36) problem.
//
// The function below has dxSolveLCP's signature and so takes its place in libode's calls
// (ELF symbol interposition: libwalk_sim is ahead of libode in the lookup order). ODE's
// solver is found at the first call with dlsym(RTLD_NEXT), or else in the library that
// defines dWorldStep; when neither gives ODE's own function the process stops with a message
// (no solver is left to call). It falls back to ODE's solver on the whole problem whenever
// the reduction does not apply (no unbounded or no bounded rows, a friction index into an
// unbounded row, a caller that wants w, one of ODE's first nub rows not unbounded, a
// non-positive pivot) and when the reduction is switched off (WALK_ODE_LCP=dantzig or
// walk::sim::setOdeLcpReductionEnabled(false)).

#include <dlfcn.h>
#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <vector>

#include "ode_lcp_counts.hpp"

struct dxWorldProcessMemArena;
static_assert(sizeof(dReal) == sizeof(double), "the reduction is written for double-precision ODE");

// ODE 0.16's internal Dantzig entry point (ode/src/lcp.h), interposed (defined below).
void dxSolveLCP(dxWorldProcessMemArena* memarena, unsigned n, dReal* A, dReal* pairsbx,
                dReal* outer_w, unsigned nub, dReal* pairslh, int* findex);

namespace {

using SolveLcpFn = void (*)(dxWorldProcessMemArena*, unsigned, dReal*, dReal*, dReal*, unsigned,
                            dReal*, int*);

constexpr const char* kSolveLcpSymbol = "_Z10dxSolveLCPP22dxWorldProcessMemArenajPdS1_S1_jS1_Pi";

// ODE's own dxSolveLCP: the next definition after libwalk_sim's in the lookup order, or else
// the one of the library that defines dWorldStep (its own definition comes first in the
// lookup from its handle). Null when neither is found or both give this file's function.
SolveLcpFn findOdeSolveLcp() {
  void* const self = reinterpret_cast<void*>(&::dxSolveLCP);
  void* p = dlsym(RTLD_NEXT, kSolveLcpSymbol);
  if (!p || p == self) {
    p = nullptr;
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&dWorldStep), &info) != 0 && info.dli_fname) {
      if (void* lib = dlopen(info.dli_fname, RTLD_LAZY | RTLD_NOLOAD)) {
        p = dlsym(lib, kSolveLcpSymbol);
        dlclose(lib);
      }
    }
    if (p == self) p = nullptr;
  }
  return reinterpret_cast<SolveLcpFn>(p);
}

// Checked at the first call: without ODE's solver no step can be solved, reduced or not.
SolveLcpFn odeSolveLcp() {
  static const SolveLcpFn fn = [] {
    const SolveLcpFn f = findOdeSolveLcp();
    if (!f) {
      std::fprintf(stderr,
                   "walk::sim: ODE's dxSolveLCP (%s) was not found next to walk::sim's reduced "
                   "LCP solver; rebuild walk with -DWALK_ODE_LCP_REDUCTION=OFF\n",
                   kSolveLcpSymbol);
      std::abort();
    }
    return f;
  }();
  return fn;
}

inline unsigned padded(unsigned a) { return a > 1 ? (((a - 1) | 3U) + 1U) : a; }

// Per-thread workspace; the symbolic factor is kept while the unbounded rows and the
// structure of A_UU stay the same (exactly: the order and so the round-off depend on the
// current problem only, never on the steps or runs before). Its buffers are reserved for
// twice the rows of the largest problem so far (as the World reserves ODE's step memory), so
// a step allocates only when it has more rows than any before.
struct Workspace {
  std::size_t cap_n = 0, cap_nu = 0;  // rows and unbounded rows the buffers are reserved for
  std::vector<int> U, B, pos;
  std::vector<unsigned char> in_U;
  // Symbolic factor of A_UU.
  std::vector<int> cached_U;
  std::vector<unsigned char> seen;  // nu x nu, original U order: nonzeros of A_UU
  std::vector<unsigned char> mask;  // nu x nu, elimination order: L's structure (with fill)
  std::vector<int> perm;            // elimination order k -> U index
  std::vector<int> cols_start, cols;  // per row of L (elimination order): columns j < i
  std::vector<int> parent;          // elimination tree
  std::vector<double> L;            // nu x nu dense, elimination order
  // Numeric work.
  std::vector<double> Z, g, h, S, bxr, lhr;
  std::vector<int> fr, reach_start, reach, mark, zfirst, zlast;
  // analyse()'s work.
  std::vector<unsigned char> graph;
  std::vector<char> done;
  std::vector<int> nbrs, iperm;
};

// Reserves the buffers for n rows of which nu unbounded (nu = 0: the n-sized ones only).
void reserve(Workspace& w, std::size_t n, std::size_t nu) {
  if (n > w.cap_n) {
    w.cap_n = std::max<std::size_t>(2 * n, 64);
    const std::size_t N = w.cap_n;
    for (auto* v : {&w.U, &w.B, &w.pos, &w.cached_U, &w.fr, &w.reach_start, &w.zfirst, &w.zlast}) {
      v->reserve(N + 1);
    }
    w.in_U.reserve(N);
    w.bxr.reserve(2 * N);
    w.lhr.reserve(2 * N);
    w.S.reserve((N + 4) * N);
  }
  if (nu > w.cap_nu) {
    w.cap_nu = std::max<std::size_t>(2 * nu, 32);
    const std::size_t M = w.cap_nu;
    for (auto* v : {&w.seen, &w.mask, &w.graph}) v->reserve(M * M);
    w.L.reserve(M * M);
    w.cols.reserve(M * M);
    for (auto* v : {&w.perm, &w.cols_start, &w.parent, &w.mark, &w.nbrs, &w.iperm}) {
      v->reserve(M + 1);
    }
    w.done.reserve(M);
    w.g.reserve(M);
    w.h.reserve(M);
  }
  if (w.Z.capacity() < w.cap_n * w.cap_nu) {
    w.Z.reserve(w.cap_n * w.cap_nu);
    w.reach.reserve(w.cap_n * w.cap_nu);
  }
}

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

// Minimum-degree order of the graph `seen` (nu nodes) and the structure of its Cholesky
// factor.
void analyse(Workspace& w, int nu) {
  std::vector<unsigned char>& g = w.graph;
  g = w.seen;
  std::vector<char>& done = w.done;
  done.assign(static_cast<std::size_t>(nu), 0);
  w.perm.assign(static_cast<std::size_t>(nu), 0);
  std::vector<int>& nbrs = w.nbrs;
  for (int k = 0; k < nu; ++k) {
    int best = -1, best_deg = 0;
    for (int v = 0; v < nu; ++v) {
      if (done[v]) continue;
      int deg = 0;
      for (int u = 0; u < nu; ++u) deg += (!done[u] && u != v && g[v * nu + u]) ? 1 : 0;
      if (best < 0 || deg < best_deg) best = v, best_deg = deg;
    }
    if (best < 0) break;
    w.perm[k] = best;
    done[best] = 1;
    nbrs.clear();
    for (int u = 0; u < nu; ++u) {
      if (!done[u] && g[best * nu + u]) nbrs.push_back(u);
    }
    for (int a : nbrs) {
      for (int b : nbrs) g[a * nu + b] = 1;
    }
  }
  std::vector<int>& iperm = w.iperm;
  iperm.assign(static_cast<std::size_t>(nu), 0);
  for (int k = 0; k < nu; ++k) iperm[w.perm[k]] = k;
  // Structure of L: (i, j), i > j in elimination order, nonzero in the filled graph.
  w.mask.assign(static_cast<std::size_t>(nu) * nu, 0);
  for (int a = 0; a < nu; ++a) {
    for (int b = 0; b < nu; ++b) {
      if (a != b && g[a * nu + b]) {
        const int i = iperm[a], j = iperm[b];
        if (i > j) w.mask[i * nu + j] = 1;
      }
    }
  }
  w.cols_start.assign(static_cast<std::size_t>(nu) + 1, 0);
  w.cols.clear();
  w.parent.assign(static_cast<std::size_t>(nu), -1);
  for (int i = 0; i < nu; ++i) {
    w.cols_start[i] = static_cast<int>(w.cols.size());
    for (int j = 0; j < i; ++j) {
      if (w.mask[i * nu + j]) {
        w.cols.push_back(j);
        if (w.parent[j] < 0) w.parent[j] = i;
      }
    }
  }
  w.cols_start[nu] = static_cast<int>(w.cols.size());
  w.L.assign(static_cast<std::size_t>(nu) * nu, 0.0);
  w.cached_U = w.U;
}

// Solves with the reduction; false (nothing written) when it does not apply.
// noipa: the workspace is thread_local; specialised on it, every access would go through
// __tls_get_addr.
__attribute__((noipa)) bool solveReduced(Workspace& w, SolveLcpFn ode,
                                            dxWorldProcessMemArena* arena, unsigned n,
                                            unsigned nub, const dReal* A, dReal* pairsbx,
                                            const dReal* pairslh, const int* findex) {
  const unsigned s = padded(n);
  reserve(w, n, 0);
  w.U.clear();
  w.B.clear();
  w.pos.assign(n, -1);
  w.in_U.assign(n, 0);
  for (unsigned i = 0; i < n; ++i) {
    const double lo = pairslh[2 * i], hi = pairslh[2 * i + 1];
    const bool unbounded =
        (!findex || findex[i] < 0) && lo == -dInfinity && hi == dInfinity;
    w.in_U[i] = unbounded ? 1 : 0;
    auto& set = unbounded ? w.U : w.B;
    w.pos[i] = static_cast<int>(set.size());
    set.push_back(static_cast<int>(i));
  }
  const int nu = static_cast<int>(w.U.size()), nb = static_cast<int>(w.B.size());
  if (nu == 0 || nb == 0) return false;
  reserve(w, n, static_cast<std::size_t>(nu));
  // ODE takes its first nub rows as unbounded whatever their bounds say.
  for (unsigned i = 0; i < nub && i < n; ++i) {
    if (!w.in_U[i]) return false;
  }
  if (findex) {
    for (int r : w.B) {
      const int f = findex[r];
      if (f >= 0 && (static_cast<unsigned>(f) >= n || w.in_U[f])) return false;
    }
  }
  auto a = [&](int i, int j) -> double {
    return i >= j ? A[static_cast<std::size_t>(i) * s + j] : A[static_cast<std::size_t>(j) * s + i];
  };

  // Symbolic factor: (re)built when the unbounded rows or the nonzeros of A_UU change.
  bool rebuild = w.cached_U != w.U;
  if (rebuild) w.seen.assign(static_cast<std::size_t>(nu) * nu, 0);
  for (int p = 0; p < nu; ++p) {
    for (int q = 0; q < p; ++q) {
      const unsigned char nonzero = a(w.U[p], w.U[q]) != 0.0 ? 1 : 0;
      if (nonzero != w.seen[p * nu + q]) {
        w.seen[p * nu + q] = w.seen[q * nu + p] = nonzero;
        rebuild = true;
      }
    }
  }
  if (rebuild) analyse(w, nu);

  // Numeric Cholesky A_UU = L L' (elimination order), rows with their structure only.
  const int* cs = w.cols_start.data();
  const int* cl = w.cols.data();
  for (int i = 0; i < nu; ++i) {
    double* Li = &w.L[static_cast<std::size_t>(i) * nu];
    const int ui = w.U[w.perm[i]];
    for (int c = cs[i]; c < cs[i + 1]; ++c) Li[cl[c]] = a(ui, w.U[w.perm[cl[c]]]);
    double d = a(ui, ui);
    for (int c = cs[i]; c < cs[i + 1]; ++c) {
      const int j = cl[c];
      const double* Lj = &w.L[static_cast<std::size_t>(j) * nu];
      double v = Li[j];
      for (int e = cs[j]; e < cs[j + 1]; ++e) v -= Li[cl[e]] * Lj[cl[e]];
      v /= Lj[j];
      Li[j] = v;
      d -= v * v;
    }
    if (!(d > 0.0)) return false;
    Li[i] = std::sqrt(d);
  }

  // Z = L^-1 A_UB, column by column over the rows its right-hand side reaches in the
  // elimination tree.
  w.Z.assign(static_cast<std::size_t>(nb) * nu, 0.0);
  w.reach_start.assign(static_cast<std::size_t>(nb) + 1, 0);
  w.zfirst.assign(static_cast<std::size_t>(nb), 0);
  w.zlast.assign(static_cast<std::size_t>(nb), 0);
  w.reach.clear();
  w.mark.assign(static_cast<std::size_t>(nu), -1);
  for (int c = 0; c < nb; ++c) {
    double* z = &w.Z[static_cast<std::size_t>(c) * nu];
    const std::size_t begin = w.reach.size();
    w.reach_start[c] = static_cast<int>(begin);
    for (int k = 0; k < nu; ++k) {
      const double v = a(w.U[w.perm[k]], w.B[c]);
      if (v == 0.0) continue;
      z[k] = v;
      for (int x = k; x >= 0 && w.mark[x] != c; x = w.parent[x]) {
        w.mark[x] = c;
        w.reach.push_back(x);
      }
    }
    std::sort(w.reach.begin() + static_cast<std::ptrdiff_t>(begin), w.reach.end());
    w.zfirst[c] = w.reach.size() > begin ? w.reach[begin] : nu;
    w.zlast[c] = w.reach.size() > begin ? w.reach.back() : -1;
    for (std::size_t e = begin; e < w.reach.size(); ++e) {
      const int i = w.reach[e];
      const double* Li = &w.L[static_cast<std::size_t>(i) * nu];
      double v = z[i];
      for (int f = cs[i]; f < cs[i + 1]; ++f) v -= Li[cl[f]] * z[cl[f]];
      z[i] = v / Li[i];
    }
  }
  w.reach_start[nb] = static_cast<int>(w.reach.size());
  // g = L^-1 b_U.
  w.g.assign(static_cast<std::size_t>(nu), 0.0);
  for (int i = 0; i < nu; ++i) {
    const double* Li = &w.L[static_cast<std::size_t>(i) * nu];
    double v = pairsbx[2 * w.U[w.perm[i]]];
    for (int f = cs[i]; f < cs[i + 1]; ++f) v -= Li[cl[f]] * w.g[cl[f]];
    w.g[i] = v / Li[i];
  }

  // The reduced problem: S = A_BB - Z' Z, r = b_B - Z' g.
  const unsigned sr = padded(static_cast<unsigned>(nb));
  w.S.assign(static_cast<std::size_t>(sr) * nb, 0.0);
  w.bxr.assign(2 * static_cast<std::size_t>(nb), 0.0);
  w.lhr.resize(2 * static_cast<std::size_t>(nb));
  w.fr.assign(static_cast<std::size_t>(nb), -1);
  for (int r = 0; r < nb; ++r) {
    const double* zr = &w.Z[static_cast<std::size_t>(r) * nu];
    const int* rb = w.reach.data() + w.reach_start[r];
    const int* re = w.reach.data() + w.reach_start[r + 1];
    for (int c = 0; c <= r; ++c) {
      const double* zc = &w.Z[static_cast<std::size_t>(c) * nu];
      double v = a(w.B[r], w.B[c]);
      // Over the overlap of the two columns' row ranges (zero outside their reach).
      const int lo = std::max(w.zfirst[r], w.zfirst[c]), hi = std::min(w.zlast[r], w.zlast[c]);
      double dot = 0.0;
      for (int i = lo; i <= hi; ++i) dot += zr[i] * zc[i];
      v -= dot;
      w.S[static_cast<std::size_t>(r) * sr + c] = v;
      w.S[static_cast<std::size_t>(c) * sr + r] = v;
    }
    double br = pairsbx[2 * w.B[r]];
    for (const int* e = rb; e != re; ++e) br -= zr[*e] * w.g[*e];
    w.bxr[2 * r] = br;
    w.lhr[2 * r] = pairslh[2 * w.B[r]];
    w.lhr[2 * r + 1] = pairslh[2 * w.B[r] + 1];
    if (findex && findex[w.B[r]] >= 0) w.fr[r] = w.pos[findex[w.B[r]]];
  }
  ode(arena, static_cast<unsigned>(nb), w.S.data(), w.bxr.data(), nullptr, 0, w.lhr.data(),
      findex ? w.fr.data() : nullptr);

  // x_U = L'^-1 (g - Z x_B).
  w.h = w.g;
  for (int c = 0; c < nb; ++c) {
    const double xb = w.bxr[2 * c + 1];
    if (xb == 0.0) continue;
    const double* z = &w.Z[static_cast<std::size_t>(c) * nu];
    for (int e = w.reach_start[c]; e < w.reach_start[c + 1]; ++e) w.h[w.reach[e]] -= z[w.reach[e]] * xb;
  }
  for (int i = nu - 1; i >= 0; --i) {
    const double* Li = &w.L[static_cast<std::size_t>(i) * nu];
    const double xi = w.h[i] / Li[i];
    w.h[i] = xi;
    for (int f = cs[i]; f < cs[i + 1]; ++f) w.h[cl[f]] -= Li[cl[f]] * xi;
  }
  for (int c = 0; c < nb; ++c) pairsbx[2 * w.B[c] + 1] = w.bxr[2 * c + 1];
  for (int i = 0; i < nu; ++i) pairsbx[2 * w.U[w.perm[i]] + 1] = w.h[i];
  return true;
}

}  // namespace

// ODE 0.16's internal Dantzig entry point (ode/src/lcp.h), interposed.
__attribute__((visibility("default"))) void dxSolveLCP(dxWorldProcessMemArena* memarena,
                                                        unsigned n, dReal* A, dReal* pairsbx,
                                                        dReal* outer_w, unsigned nub,
                                                        dReal* pairslh, int* findex) {
  const SolveLcpFn ode = odeSolveLcp();
  if (!outer_w && walk::sim::detail::odeLcpReductionSwitchedOn() &&
      solveReduced(workspace(), ode, memarena, n, nub, A, pairsbx, pairslh, findex)) {
    walk::sim::detail::countOdeLcpSolve(true);
    return;
  }
  walk::sim::detail::countOdeLcpSolve(false);
  ode(memarena, n, A, pairsbx, outer_w, nub, pairslh, findex);
}
