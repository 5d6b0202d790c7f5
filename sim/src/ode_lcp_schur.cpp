// Exact reduction of the mixed LCP of ODE's dWorldStep (ODE 0.16, double precision); the public
// face (switch, counts, the limits) is walk/sim/ode_lcp.hpp. Compiled only when the ODE found at
// configure time is 0.16.x in double precision (sim/CMakeLists.txt).
//
// dWorldStep hands its whole constraint problem A x = b + w (A = J M^-1 J' + CFM, lower
// triangle, row stride dPAD(n); b and x interleaved in `pairsbx`, lo and hi in `pairslh`) to
// the Dantzig solver dxSolveLCP. For a legged robot most of its rows are the unbounded
// equality rows of the hinges (5 of a servo hinge's 6 rows, the 6th its motor); the Dantzig
// pivoting nevertheless runs with the factor of all of them, at O(n^2) per pivot (walking
// biped: n = 84..96, 38 pivots per step, 69 % of the step).
//
// With U the unbounded rows (lo = -inf, hi = +inf, no friction index) and B the others, the
// U rows have w_U = 0, so x_U = A_UU^-1 (b_U - A_UB x_B), and x_B solves the LCP of the same
// bounds and friction indices with the Schur complement
//   S = A_BB - A_BU A_UU^-1 A_UB,   r = b_B - A_BU A_UU^-1 b_U.
// This is the same problem (A is positive definite with ODE's CFM, so both have one
// solution), solved here with a sparse Cholesky factor of A_UU (tree-structured joints: a
// minimum-degree order of the joints' blocks eliminates from the leaves with little or no
// fill) and ODE's own Dantzig solver on the small problem.
//
// The box rows (a joint motor: fixed finite bounds, no friction row scaled by it) are first
// taken into U too: if that solution has each of them within its bounds, w = 0 there is
// allowed, so it solves the whole LCP, and it is the solution. Otherwise (a motor at its
// force limit) the solve is repeated with U = the unbounded rows. Each choice of U keeps its
// own factor. The walking biped: U = 72 rows and |B| = 9..24 contact rows, against U = 60
// and |B| = 24..36.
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
#include <array>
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

// The factor of A_UU for one choice of U. Its structure is that of blocks: the rows of one
// joint (a run of ODE's rows from an unbounded row on, see solveReduced) form a block, and
// two blocks are coupled when any entry of A between them is nonzero; the rows are eliminated
// block by block, each block dense. (Single entries may be exactly 0 on one step and not on
// the next, e.g. between a motor row and its joint's rows; the coupling of blocks does not
// flicker so.) The symbolic part is kept while U, its blocks and their coupling stay the
// same: the order, and so the round-off, depend on the current problem only, never on the
// steps or runs before.
struct Factor {
  std::vector<int> cached_U, cached_block;  // U and the block of each of its rows
  std::vector<unsigned char> coupled;       // nblock x nblock: blocks with a nonzero between
  std::vector<int> perm;               // elimination order k -> U index
  std::vector<int> cols_start, cols;   // per row of L (elimination order): columns j < i
  std::vector<int> segs_start, segs;   // the same columns as [begin, end) runs
  std::vector<double> L;               // nu x nu dense, elimination order
};

// Per-thread workspace. Its buffers are reserved for twice the rows of the largest problem
// so far (as the World reserves ODE's step memory), so a step allocates only when it has more
// rows than any before.
struct Workspace {
  std::size_t cap_n = 0, cap_nu = 0;  // rows and unbounded rows the buffers are reserved for
  std::vector<int> U, B, pos, run;    // the split of the current solve; each row's run
  std::vector<unsigned char> in_U, box, referenced;
  // [0]: U = the unbounded rows; [1]: the unbounded and the box rows (see solveReduced).
  std::array<Factor, 2> factor;
  // The blocks of the current U: block of each U row, first U row of each block, coupling.
  std::vector<int> block, block_start;
  std::vector<unsigned char> coupled;
  // Numeric work.
  std::vector<double> Z, g, S, bxr, lhr, rhs, x;
  std::vector<int> fr, zlo, zhi;  // the columns [zlo, zhi) of Z's rows outside which they are 0
  // analyse()'s work.
  std::vector<unsigned char> graph;
  std::vector<char> done;
  std::vector<int> nbrs, border, bpos;
};

// Reserves the buffers for n rows of which nu in U (nu = 0: the n-sized ones only).
void reserve(Workspace& w, std::size_t n, std::size_t nu) {
  if (n > w.cap_n) {
    w.cap_n = std::max<std::size_t>(2 * n, 64);
    const std::size_t N = w.cap_n;
    for (auto* v : {&w.U, &w.B, &w.pos, &w.run, &w.fr}) v->reserve(N + 1);
    for (auto& f : w.factor) {
      f.cached_U.reserve(N + 1);
      f.cached_block.reserve(N + 1);
    }
    for (auto* v : {&w.in_U, &w.box, &w.referenced}) v->reserve(N);
    w.rhs.reserve(N);
    w.x.reserve(N);
    w.bxr.reserve(2 * N);
    w.lhr.reserve(2 * N);
    w.S.reserve((N + 4) * N);
  }
  if (nu > w.cap_nu) {
    w.cap_nu = std::max<std::size_t>(2 * nu, 32);
    const std::size_t M = w.cap_nu;
    for (auto& f : w.factor) {
      f.coupled.reserve(M * M);
      f.L.reserve(M * M);
      f.cols.reserve(M * M);
      f.segs.reserve(2 * M * M);
      for (auto* v : {&f.perm, &f.cols_start, &f.segs_start}) v->reserve(M + 1);
    }
    for (auto* v : {&w.graph, &w.coupled}) v->reserve(M * M);
    for (auto* v : {&w.block, &w.block_start, &w.nbrs, &w.border, &w.bpos, &w.zlo, &w.zhi}) {
      v->reserve(M + 1);
    }
    w.done.reserve(M);
    w.g.reserve(M);
  }
  if (w.Z.capacity() < w.cap_n * w.cap_nu) w.Z.reserve(w.cap_n * w.cap_nu);
}

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

// Minimum-degree order of the block graph w.coupled (nblock blocks of the current U) and the
// structure of the Cholesky factor of A_UU: each row depends on the rows before it in its
// block and on all rows of the coupled blocks (with fill) eliminated before its block.
void analyse(Workspace& w, Factor& f, int nu) {
  const int nblock = static_cast<int>(w.block_start.size()) - 1;
  std::vector<unsigned char>& g = w.graph;
  g = w.coupled;
  std::vector<char>& done = w.done;
  done.assign(static_cast<std::size_t>(nblock), 0);
  w.border.assign(static_cast<std::size_t>(nblock), 0);
  std::vector<int>& nbrs = w.nbrs;
  for (int k = 0; k < nblock; ++k) {
    int best = -1, best_deg = 0;
    for (int v = 0; v < nblock; ++v) {
      if (done[v]) continue;
      int deg = 0;
      for (int u = 0; u < nblock; ++u) {
        if (!done[u] && u != v && g[v * nblock + u]) deg += w.block_start[u + 1] - w.block_start[u];
      }
      if (best < 0 || deg < best_deg) best = v, best_deg = deg;
    }
    w.border[k] = best;
    done[best] = 1;
    nbrs.clear();
    for (int u = 0; u < nblock; ++u) {
      if (!done[u] && g[best * nblock + u]) nbrs.push_back(u);
    }
    for (int a : nbrs) {
      for (int b : nbrs) g[a * nblock + b] = 1;
    }
  }
  // bpos: elimination position of each block; perm: the rows block by block.
  w.bpos.assign(static_cast<std::size_t>(nblock), 0);
  f.perm.clear();
  for (int k = 0; k < nblock; ++k) {
    const int b = w.border[k];
    w.bpos[b] = k;
    for (int p = w.block_start[b]; p < w.block_start[b + 1]; ++p) f.perm.push_back(p);
  }
  f.cols_start.assign(static_cast<std::size_t>(nu) + 1, 0);
  f.cols.clear();
  for (int i = 0; i < nu; ++i) {
    f.cols_start[i] = static_cast<int>(f.cols.size());
    const int bi = w.block[f.perm[i]];
    for (int j = 0; j < i; ++j) {
      const int bj = w.block[f.perm[j]];
      if (bj == bi || g[bi * nblock + bj]) f.cols.push_back(j);
    }
  }
  f.cols_start[nu] = static_cast<int>(f.cols.size());
  f.segs_start.assign(static_cast<std::size_t>(nu) + 1, 0);
  f.segs.clear();
  for (int i = 0; i < nu; ++i) {
    f.segs_start[i] = static_cast<int>(f.segs.size());
    for (int c = f.cols_start[i]; c < f.cols_start[i + 1]; ++c) {
      if (c > f.cols_start[i] && f.cols[c] == f.segs.back()) {
        ++f.segs.back();
      } else {
        f.segs.push_back(f.cols[c]);
        f.segs.push_back(f.cols[c] + 1);
      }
    }
  }
  f.segs_start[nu] = static_cast<int>(f.segs.size());
  f.L.assign(static_cast<std::size_t>(nu) * nu, 0.0);
  f.cached_U = w.U;
  f.cached_block = w.block;
  f.coupled = w.coupled;
}

// Solves the problem split into w.U and w.B (both non-empty, U ascending, w.pos the position
// of each row in its set) with f as the factor of A_UU: the LCP solution into w.x (n). False
// on a non-positive Cholesky pivot (w.x then unspecified).
bool solveSplit(Workspace& w, Factor& f, SolveLcpFn ode, dxWorldProcessMemArena* arena,
                unsigned n, const dReal* A, const dReal* pairsbx, const dReal* pairslh,
                const int* findex) {
  const unsigned s = padded(n);
  const int nu = static_cast<int>(w.U.size()), nb = static_cast<int>(w.B.size());
  reserve(w, n, static_cast<std::size_t>(nu));
  auto a = [&](int i, int j) -> double {
    return i >= j ? A[static_cast<std::size_t>(i) * s + j] : A[static_cast<std::size_t>(j) * s + i];
  };

  // The blocks of U (ascending, so a block's rows are consecutive in U) and their coupling:
  // A_UU's lower triangle read row by row from A's.
  w.block.resize(static_cast<std::size_t>(nu));
  w.block_start.clear();
  for (int p = 0; p < nu; ++p) {
    if (p == 0 || w.run[w.U[p]] != w.run[w.U[p - 1]]) w.block_start.push_back(p);
    w.block[p] = static_cast<int>(w.block_start.size()) - 1;
  }
  const int nblock = static_cast<int>(w.block_start.size());
  w.block_start.push_back(nu);
  w.coupled.assign(static_cast<std::size_t>(nblock) * nblock, 0);
  for (int p = 0; p < nu; ++p) {
    const dReal* Ap = A + static_cast<std::size_t>(w.U[p]) * s;
    const int bp = w.block[p];
    unsigned char* row = &w.coupled[static_cast<std::size_t>(bp) * nblock];
    for (int c = 0; c < bp; ++c) {
      if (row[c]) continue;  // coupled by an earlier row of the block
      for (int q = w.block_start[c]; q < w.block_start[c + 1]; ++q) {
        if (Ap[w.U[q]] != 0.0) {
          row[c] = 1;
          break;
        }
      }
    }
  }
  for (int b = 0; b < nblock; ++b) {
    for (int c = 0; c < b; ++c) w.coupled[c * nblock + b] = w.coupled[b * nblock + c];
  }
  // Symbolic factor: (re)built when U, its blocks or their coupling change.
  if (f.cached_U != w.U || f.cached_block != w.block || f.coupled != w.coupled) {
    analyse(w, f, nu);
  }

  // Numeric Cholesky A_UU = L L' (elimination order), rows with their structure only (the
  // structure's runs are contiguous in L's rows; elsewhere L is 0).
  const int* cs = f.cols_start.data();
  const int* cl = f.cols.data();
  const int* ss = f.segs_start.data();
  const int* sg = f.segs.data();
  for (int i = 0; i < nu; ++i) {
    double* Li = &f.L[static_cast<std::size_t>(i) * nu];
    const int ui = w.U[f.perm[i]];
    for (int c = cs[i]; c < cs[i + 1]; ++c) Li[cl[c]] = a(ui, w.U[f.perm[cl[c]]]);
    double d = a(ui, ui);
    for (int c = cs[i]; c < cs[i + 1]; ++c) {
      const int j = cl[c];
      const double* Lj = &f.L[static_cast<std::size_t>(j) * nu];
      double v = Li[j];
      for (int e = ss[j]; e < ss[j + 1]; e += 2) {
        for (int k = sg[e]; k < sg[e + 1]; ++k) v -= Li[k] * Lj[k];
      }
      v /= Lj[j];
      Li[j] = v;
      d -= v * v;
    }
    if (!(d > 0.0)) return false;
    Li[i] = std::sqrt(d);
  }

  // Z = L^-1 A_UB (nu x nb, row-major: row i is Z(i, :)), by forward substitution on all
  // columns at once; the row operations run over contiguous rows of Z, within the columns
  // [zlo, zhi) outside which a row is 0 (a contact's columns reach only the rows of the
  // joints between its body and the root).
  w.Z.resize(static_cast<std::size_t>(nu) * nb);
  w.zlo.resize(static_cast<std::size_t>(nu));
  w.zhi.resize(static_cast<std::size_t>(nu));
  for (int i = 0; i < nu; ++i) {
    double* zi = &w.Z[static_cast<std::size_t>(i) * nb];
    const int ui = w.U[f.perm[i]];
    int lo = nb, hi = 0;
    for (int c = 0; c < nb; ++c) {
      zi[c] = a(ui, w.B[c]);
      if (zi[c] != 0.0) lo = std::min(lo, c), hi = c + 1;
    }
    const double* Li = &f.L[static_cast<std::size_t>(i) * nu];
    for (int e = cs[i]; e < cs[i + 1]; ++e) {
      const int j = cl[e];
      const double lij = Li[j];
      if (lij == 0.0 || w.zlo[j] >= w.zhi[j]) continue;
      const double* zj = &w.Z[static_cast<std::size_t>(j) * nb];
      for (int c = w.zlo[j]; c < w.zhi[j]; ++c) zi[c] -= lij * zj[c];
      lo = std::min(lo, w.zlo[j]);
      hi = std::max(hi, w.zhi[j]);
    }
    const double inv = 1.0 / Li[i];
    for (int c = lo; c < hi; ++c) zi[c] *= inv;
    w.zlo[i] = lo;
    w.zhi[i] = hi;
  }
  // g = L^-1 b_U.
  w.g.resize(static_cast<std::size_t>(nu));
  for (int i = 0; i < nu; ++i) {
    const double* Li = &f.L[static_cast<std::size_t>(i) * nu];
    double v = pairsbx[2 * w.U[f.perm[i]]];
    for (int e = cs[i]; e < cs[i + 1]; ++e) v -= Li[cl[e]] * w.g[cl[e]];
    w.g[i] = v / Li[i];
  }

  // The reduced problem: S = A_BB - Z' Z (lower triangle, one rank-one update per row of Z,
  // skipping its zeros), r = b_B - Z' g; then mirrored to the upper triangle.
  const unsigned sr = padded(static_cast<unsigned>(nb));
  w.S.assign(static_cast<std::size_t>(sr) * nb, 0.0);
  w.bxr.assign(2 * static_cast<std::size_t>(nb), 0.0);
  w.lhr.resize(2 * static_cast<std::size_t>(nb));
  w.fr.assign(static_cast<std::size_t>(nb), -1);
  w.rhs.resize(static_cast<std::size_t>(nb));
  for (int r = 0; r < nb; ++r) {
    double* Sr = &w.S[static_cast<std::size_t>(r) * sr];
    for (int c = 0; c <= r; ++c) Sr[c] = a(w.B[r], w.B[c]);
    w.rhs[r] = pairsbx[2 * w.B[r]];
  }
  for (int i = 0; i < nu; ++i) {
    const double* zi = &w.Z[static_cast<std::size_t>(i) * nb];
    for (int r = w.zlo[i]; r < w.zhi[i]; ++r) {
      const double zir = zi[r];
      if (zir == 0.0) continue;
      double* Sr = &w.S[static_cast<std::size_t>(r) * sr];
      for (int c = w.zlo[i]; c <= r; ++c) Sr[c] -= zir * zi[c];
      w.rhs[r] -= zir * w.g[i];
    }
  }
  for (int r = 0; r < nb; ++r) {
    for (int c = 0; c < r; ++c) {
      w.S[static_cast<std::size_t>(c) * sr + r] = w.S[static_cast<std::size_t>(r) * sr + c];
    }
    w.bxr[2 * r] = w.rhs[r];
    w.lhr[2 * r] = pairslh[2 * w.B[r]];
    w.lhr[2 * r + 1] = pairslh[2 * w.B[r] + 1];
    if (findex && findex[w.B[r]] >= 0) w.fr[r] = w.pos[findex[w.B[r]]];
  }
  ode(arena, static_cast<unsigned>(nb), w.S.data(), w.bxr.data(), nullptr, 0, w.lhr.data(),
      findex ? w.fr.data() : nullptr);

  // x_U = L'^-1 (g - Z x_B).
  for (int c = 0; c < nb; ++c) w.rhs[c] = w.bxr[2 * c + 1];
  for (int i = 0; i < nu; ++i) {
    const double* zi = &w.Z[static_cast<std::size_t>(i) * nb];
    double v = 0.0;
    for (int c = w.zlo[i]; c < w.zhi[i]; ++c) v += zi[c] * w.rhs[c];
    w.g[i] -= v;
  }
  for (int i = nu - 1; i >= 0; --i) {
    const double* Li = &f.L[static_cast<std::size_t>(i) * nu];
    const double xi = w.g[i] / Li[i];
    w.g[i] = xi;
    for (int e = cs[i]; e < cs[i + 1]; ++e) w.g[cl[e]] -= Li[cl[e]] * xi;
  }
  w.x.resize(n);
  for (int c = 0; c < nb; ++c) w.x[w.B[c]] = w.bxr[2 * c + 1];
  for (int i = 0; i < nu; ++i) w.x[w.U[f.perm[i]]] = w.g[i];
  return true;
}

// Splits the rows into U (those with in_U set) and B, in ascending order.
void split(Workspace& w, unsigned n) {
  w.U.clear();
  w.B.clear();
  for (unsigned i = 0; i < n; ++i) {
    auto& set = w.in_U[i] ? w.U : w.B;
    w.pos[i] = static_cast<int>(set.size());
    set.push_back(static_cast<int>(i));
  }
}

// Solves with the reduction; false (nothing written) when it does not apply.
// noipa: the workspace is thread_local; specialised on it, every access would go through
// __tls_get_addr.
__attribute__((noipa)) bool solveReduced(Workspace& w, SolveLcpFn ode,
                                            dxWorldProcessMemArena* arena, unsigned n,
                                            unsigned nub, const dReal* A, dReal* pairsbx,
                                            const dReal* pairslh, const int* findex) {
  reserve(w, n, 0);
  w.pos.assign(n, -1);
  w.in_U.assign(n, 0);
  w.box.assign(n, 0);
  w.referenced.assign(n, 0);
  if (findex) {
    for (unsigned i = 0; i < n; ++i) {
      const int f = findex[i];
      if (f >= 0 && static_cast<unsigned>(f) >= n) return false;
      if (f >= 0) w.referenced[f] = 1;
    }
  }
  int nu = 0, nbox = 0;
  for (unsigned i = 0; i < n; ++i) {
    const double lo = pairslh[2 * i], hi = pairslh[2 * i + 1];
    const bool own_bounds = !findex || findex[i] < 0;
    const bool unbounded = own_bounds && lo == -dInfinity && hi == dInfinity;
    w.in_U[i] = unbounded ? 1 : 0;
    nu += unbounded ? 1 : 0;
    // A box row: fixed finite bounds (a joint motor's force limit), no friction row scaled
    // by it.
    const bool box = own_bounds && !w.referenced[i] && std::isfinite(lo) && std::isfinite(hi) &&
                     lo <= hi;
    w.box[i] = box ? 1 : 0;
    nbox += box ? 1 : 0;
  }
  const int nb = static_cast<int>(n) - nu;
  if (nu == 0 || nb == 0) return false;
  // Runs: a run starts at each unbounded row after a row that is not (ODE lists a joint's
  // rows together: a hinge's 5 unbounded rows, then its motor row).
  w.run.resize(n);
  for (unsigned i = 0, r = 0; i < n; ++i) {
    if (i > 0 && w.in_U[i] && !w.in_U[i - 1]) ++r;
    w.run[i] = static_cast<int>(r);
  }
  // ODE takes its first nub rows as unbounded whatever their bounds say.
  for (unsigned i = 0; i < nub && i < n; ++i) {
    if (!w.in_U[i]) return false;
  }
  if (findex) {
    for (unsigned i = 0; i < n; ++i) {
      if (findex[i] >= 0 && w.in_U[findex[i]]) return false;
    }
  }

  // First with the box rows taken as unbounded too: when their solution lies within their
  // bounds (w = 0 there), it satisfies the whole LCP, and so it is its solution (unique).
  bool solved = false;
  if (nbox > 0 && nbox < nb) {
    for (unsigned i = 0; i < n; ++i) w.in_U[i] = w.in_U[i] | w.box[i];
    split(w, n);
    if (solveSplit(w, w.factor[1], ode, arena, n, A, pairsbx, pairslh, findex)) {
      solved = true;
      for (unsigned i = 0; i < n && solved; ++i) {
        solved = !w.box[i] || (w.x[i] >= pairslh[2 * i] && w.x[i] <= pairslh[2 * i + 1]);
      }
    }
    for (unsigned i = 0; i < n; ++i) w.in_U[i] = w.in_U[i] & static_cast<unsigned char>(!w.box[i]);
    if (solved) walk::sim::detail::countOdeLcpBoxRowsFree();
  }
  if (!solved) {
    split(w, n);
    if (!solveSplit(w, w.factor[0], ode, arena, n, A, pairsbx, pairslh, findex)) return false;
  }
  for (unsigned i = 0; i < n; ++i) pairsbx[2 * i + 1] = w.x[i];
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
