#include "fluid/pressure_solver.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <cmath>
#include <numeric>

#include "util/error.hpp"

namespace polydem {

namespace {

// sum_k value[k] y[index[k]] over k in [begin, end), in four partial sums: the triangular solves
// are bound by the latency of this chain (a row has ~8 entries), not by the arithmetic.
inline double gather_dot(const double* value, const int* index, const double* y, int begin,
                         int end) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = begin;
  for (; k + 4 <= end; k += 4) {
    s0 += value[k] * y[index[k]];
    s1 += value[k + 1] * y[index[k + 1]];
    s2 += value[k + 2] * y[index[k + 2]];
    s3 += value[k + 3] * y[index[k + 3]];
  }
  for (; k < end; ++k) s0 += value[k] * y[index[k]];
  return (s0 + s1) + (s2 + s3);
}

// gather_dot of a column of exactly L entries, the same sums in the same order (four partial
// sums from 0.0, the last L % 4 terms into the first, then (s0 + s1) + (s2 + s3)): the same bits,
// fully unrolled, without the loops' counters and the branches that end them.
template <int L>
inline double gather_fixed(const double* value, const int* index, const double* y) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  constexpr int whole = L / 4 * 4;
  for (int k = 0; k < whole; ++k) s[k % 4] += value[k] * y[index[k]];
  for (int k = whole; k < L; ++k) s[0] += value[k] * y[index[k]];
  return (s[0] + s[1]) + (s[2] + s[3]);
}

// The backward solve's columns from back[first] to back[last), all of L entries.
template <int L>
inline void backward_run(const int* back, int first, int last, const int* begin,
                         const double* value, const int* row, const double* inverse_d, double* y) {
  for (int c = first; c < last; ++c) {
    const int j = back[c];
    const int b = begin[j];
    y[j] = y[j] * inverse_d[j] - gather_fixed<L>(value + b, row + b, y);
  }
}

// Columns longer than this take gather_dot's loops.
constexpr int kFixedColumnLength = 8;

}  // namespace

struct PressureSolver::Factor {
  Eigen::SparseMatrix<double> matrix;  // full symmetric A, column-major
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
  std::vector<int> diagonal_slot;             // value index of A(i, i)
  std::vector<std::array<int, 2>> pipe_slot;  // value indices of A(a, b), A(b, a)
  // The factor P A P^T = L D L^T as plain arrays, for the solves of every step: L strictly lower
  // (unit diagonal) by columns (column j in l_begin[j] .. l_begin[j + 1], rows l_row, and the
  // column of every entry in l_column), 1 / D and the permutation P. One copy only: the factor
  // is the largest array the network reads every step (16,020 entries at 2,142 pores); the
  // forward solve by columns instead of a second copy by rows made a 1,000-grain cylinder step
  // 2-3% faster (README).
  std::vector<int> l_begin, l_row, l_column, permutation;
  std::vector<double> l_value, inverse_d, work;
  // The order in which the backward solve takes the columns (order_backward), and its runs of
  // columns of one length: run r is back_column[run_start[r]] .. back_column[run_start[r + 1]],
  // of run_length[r] entries each.
  std::vector<int> back_column, run_start, run_length;

  void keep_factor() {
    const auto& l = ldlt.matrixL().nestedExpression();
    const Eigen::Index n = l.cols();
    l_begin.assign(l.outerIndexPtr(), l.outerIndexPtr() + n + 1);
    l_row.assign(l.innerIndexPtr(), l.innerIndexPtr() + l_begin[n]);
    l_value.assign(l.valuePtr(), l.valuePtr() + l_begin[n]);
    l_column.resize(static_cast<std::size_t>(l_begin[n]));
    for (Eigen::Index j = 0; j < n; ++j)
      std::fill(l_column.begin() + l_begin[j], l_column.begin() + l_begin[j + 1],
                static_cast<int>(j));
    const Eigen::VectorXd d = ldlt.vectorD();  // returned by value: copy once
    inverse_d.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) inverse_d[i] = 1.0 / d[i];
    const auto& p = ldlt.permutationP().indices();
    permutation.assign(p.data(), p.data() + p.size());
    work.resize(n);
    order_backward();
  }

  // The backward solve computes y_j from the y of the rows of column j, which are ancestors of
  // j in the elimination tree (the parent of j is its column's first row). Any order that takes
  // a column after its parent gives every y_j from the same final values by the same
  // operations: the same bits as the order j = n-1 .. 0. This one takes the columns by height in
  // the tree (a column after every ancestor), and within a height by length, so that the loops
  // of gather_dot run for the same count many columns in a row. In the order j the lengths
  // (mostly 2 to 8) change from one column to the next, and the branch that ends the loop is
  // mispredicted at most columns. Measured on the 1,000-grain cylinder benchmark at 1 thread:
  // the whole step 2.7% faster (README). Reading the columns through l_begin rather than from a
  // copy in this order costs nothing measurable (0.4%, within the noise), so there is no copy.
  void order_backward() {
    const int n = static_cast<int>(inverse_d.size());
    std::vector<int> height(static_cast<std::size_t>(n), 0);
    for (int j = 0; j < n; ++j)  // a parent has a larger index than its children
      if (l_begin[j + 1] > l_begin[j]) {
        const int parent =
            *std::min_element(l_row.begin() + l_begin[j], l_row.begin() + l_begin[j + 1]);
        height[parent] = std::max(height[parent], height[j] + 1);
      }
    back_column.resize(static_cast<std::size_t>(n));
    std::iota(back_column.begin(), back_column.end(), 0);
    std::sort(back_column.begin(), back_column.end(), [&](int a, int b) {
      if (height[a] != height[b]) return height[a] > height[b];
      const int la = l_begin[a + 1] - l_begin[a], lb = l_begin[b + 1] - l_begin[b];
      return la != lb ? la < lb : a > b;
    });
    run_start.clear();
    run_length.clear();
    for (int c = 0; c < n; ++c) {
      const int j = back_column[c];
      const int length = l_begin[j + 1] - l_begin[j];
      if (run_length.empty() || length != run_length.back()) {
        run_start.push_back(c);
        run_length.push_back(length);
      }
    }
    run_start.push_back(n);
  }

  // x = A^-1 b with the kept factor: y = P b; L y = y by columns (once y_j is final, column j is
  // subtracted from the rows below it); D^-1 and L^T y = y by columns, y_j = y_j / D_j minus a
  // gather of the rows below it, the columns in the order of order_backward; x = P^T y.
  // The forward solve is one loop over the entries in column order, each reading y of its
  // column (final by then: only earlier columns write it), not a loop per column: a loop whose
  // length changes from column to column ends in a mispredicted branch at most columns, and the
  // contact loop of the step, which runs next on the same core, then finds the predictor's
  // history overwritten. The same subtractions in the same order: the same bits. Measured on the
  // 1,000-grain cylinder benchmark at 1 thread: the whole step about 3% faster, most of it in
  // the contact and particle loops (README).
  void solve(const std::vector<double>& b, std::vector<double>& x) {
    const std::size_t n = inverse_d.size();
    double* y = work.data();
    const int* row = l_row.data();
    const double* value = l_value.data();
    const int* column = l_column.data();
    const int entries = l_begin[n];
    for (std::size_t i = 0; i < n; ++i) y[permutation[i]] = b[i];
    // Four entries a turn (the same subtractions in the same order: a store to y is read by any
    // later entry that reads it); the turn's counter and branch were a quarter of the solve.
    int k = 0;
    for (; k + 4 <= entries; k += 4) {
      y[row[k]] -= value[k] * y[column[k]];
      y[row[k + 1]] -= value[k + 1] * y[column[k + 1]];
      y[row[k + 2]] -= value[k + 2] * y[column[k + 2]];
      y[row[k + 3]] -= value[k + 3] * y[column[k + 3]];
    }
    for (; k < entries; ++k) y[row[k]] -= value[k] * y[column[k]];
    // By runs of one length (the order of order_backward): a column of at most
    // kFixedColumnLength entries, most of them (1,600 of the 2,142 of the 1,000-grain
    // benchmark), is one unrolled gather_fixed; the others take gather_dot.
    const int* back = back_column.data();
    const int* begin = l_begin.data();
    const double* inv = inverse_d.data();
    static_assert(kFixedColumnLength == 8, "a case for every length up to kFixedColumnLength");
    for (std::size_t r = 0; r + 1 < run_start.size(); ++r) {
      const int first = run_start[r], last = run_start[r + 1];
      switch (run_length[r]) {
        case 0:
          backward_run<0>(back, first, last, begin, value, row, inv, y);
          break;
        case 1:
          backward_run<1>(back, first, last, begin, value, row, inv, y);
          break;
        case 2:
          backward_run<2>(back, first, last, begin, value, row, inv, y);
          break;
        case 3:
          backward_run<3>(back, first, last, begin, value, row, inv, y);
          break;
        case 4:
          backward_run<4>(back, first, last, begin, value, row, inv, y);
          break;
        case 5:
          backward_run<5>(back, first, last, begin, value, row, inv, y);
          break;
        case 6:
          backward_run<6>(back, first, last, begin, value, row, inv, y);
          break;
        case 7:
          backward_run<7>(back, first, last, begin, value, row, inv, y);
          break;
        case 8:
          backward_run<8>(back, first, last, begin, value, row, inv, y);
          break;
        default:
          for (int c = first; c < last; ++c) {
            const int j = back[c];
            y[j] = y[j] * inv[j] - gather_dot(value, row, y, begin[j], begin[j + 1]);
          }
      }
    }
    for (std::size_t i = 0; i < n; ++i) x[i] = y[permutation[i]];
  }
};

PressureSolver::PressureSolver(SolverKind kind, double tolerance, int refactor_iterations)
    : kind_(kind),
      tolerance_(tolerance),
      refactor_iterations_(refactor_iterations),
      factor_(std::make_unique<Factor>()) {}
PressureSolver::~PressureSolver() = default;
PressureSolver::PressureSolver(PressureSolver&&) noexcept = default;
PressureSolver& PressureSolver::operator=(PressureSolver&&) noexcept = default;

void PressureSolver::set_links(FlowLinks links) {
  // The same graph (a remesh that kept the triangles): the symbolic analysis and the last
  // increment stay; the conductances are new, so the factor is renewed at the next step.
  if (links.pores == links_.pores && links.pipe_pores == links_.pipe_pores &&
      factor_->matrix.rows() == static_cast<Eigen::Index>(links.pores) && links.pores > 0) {
    links_ = std::move(links);
    have_factor_ = false;
    matrix_dt_ = NAN;
    return;
  }
  links_ = std::move(links);
  const int n = static_cast<int>(links_.pores);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(links_.pores + 2 * links_.pipe_pores.size());
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, 1.0);
  for (const auto& pair : links_.pipe_pores) {
    entries.emplace_back(pair[0], pair[1], 1.0);
    entries.emplace_back(pair[1], pair[0], 1.0);
  }
  Factor& f = *factor_;
  f.matrix.resize(n, n);
  f.matrix.setFromTriplets(entries.begin(), entries.end());
  f.matrix.makeCompressed();
  const double* base = f.matrix.valuePtr();
  f.diagonal_slot.resize(links_.pores);
  for (int i = 0; i < n; ++i)
    f.diagonal_slot[i] = static_cast<int>(&f.matrix.coeffRef(i, i) - base);
  f.pipe_slot.resize(links_.pipe_pores.size());
  for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
    const auto& pair = links_.pipe_pores[k];
    f.pipe_slot[k] = {static_cast<int>(&f.matrix.coeffRef(pair[0], pair[1]) - base),
                      static_cast<int>(&f.matrix.coeffRef(pair[1], pair[0]) - base)};
  }
  f.ldlt.analyzePattern(f.matrix);
  have_factor_ = false;
  matrix_dt_ = NAN;
  for (auto* v : {&rhs_, &increment_, &r_, &z_, &u_kw_, &storage_kw_, &error_, &stored_})
    v->assign(links_.pores, 0.0);
}

// The pipes' part (off-diagonals, and dt sum C on the diagonal) depends on dt only: written when
// dt changes.
void PressureSolver::set_flow(double dt) {
  if (dt == matrix_dt_) return;
  Factor& f = *factor_;
  double* value = f.matrix.valuePtr();
  flow_diagonal_.assign(links_.pores, 0.0);
  for (std::size_t k = 0; k < links_.drain_pore.size(); ++k)
    flow_diagonal_[links_.drain_pore[k]] += dt * links_.drain_conductance[k];
  for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
    const double c = dt * links_.pipe_conductance[k];
    flow_diagonal_[links_.pipe_pores[k][0]] += c;
    flow_diagonal_[links_.pipe_pores[k][1]] += c;
    value[f.pipe_slot[k][0]] = -c;
    value[f.pipe_slot[k][1]] = -c;
  }
  matrix_dt_ = dt;
}

void PressureSolver::factorise(const std::vector<double>& volume, double kw, double dt) {
  set_flow(dt);
  Factor& f = *factor_;
  double* value = f.matrix.valuePtr();
  for (std::size_t i = 0; i < links_.pores; ++i)
    value[f.diagonal_slot[i]] = volume[i] / kw + flow_diagonal_[i];
  f.ldlt.factorize(f.matrix);
  if (f.ldlt.info() != Eigen::Success)
    throw Error("pore pressure: the flow matrix is not positive definite");
  f.keep_factor();
  factor_volumes_ = volume;
  factor_kw_ = kw;
  factor_dt_ = dt;
  have_factor_ = true;
}

void PressureSolver::restore_factor(const std::vector<double>& volumes, double kw, double dt) {
  factorise(volumes, kw, dt);
}

void PressureSolver::restore_increment(const std::vector<double>& increment) {
  if (increment.size() != links_.pores)
    throw Error("pore pressure: one increment per pore expected");
  increment_ = increment;
}

// The water of pore i after a step with pressure increment d, minus before it:
// W_i' - W_i = (V_i' - V_i) + (S_i' - S_i) u_i / Kw + S_i' d_i / Kw.
struct PressureSolver::WaterBalance {
  const std::vector<double>& volume_old;
  const std::vector<double>& volume_new;
  const std::vector<double>& storage_old;
  const std::vector<double>& storage_new;
  const std::vector<double>& u_kw;  // u_i / Kw
  double kw;

  double term(std::size_t i, double increment) const {
    return (volume_new[i] - volume_old[i]) + (storage_new[i] - storage_old[i]) * u_kw[i] +
           storage_new[i] * increment / kw;
  }
  double sum(const std::vector<double>& increment) const {
    double total = 0.0;
    for (std::size_t i = 0; i < increment.size(); ++i) total += term(i, increment[i]);
    return total;
  }
};

// The kept factor is that of A0 = diag(S0/Kw) + (the pipes' part), S0 the storage volumes at the
// factorisation; this step's matrix is A = A0 + D, D = diag((S' - S0)/Kw). After a correction
// x += z, z = A0^-1 r, the residual is r - A z = -D z, a diagonal product (residual_of_correction
// puts it in r_ when another correction needs it). A is
// an M-matrix (positive diagonal, off-diagonals -dt C <= 0, rows dominated by S'/Kw > 0), so
// A^-1 >= 0 elementwise and A^-1 (S'/Kw) <= 1: every pore's error of x, A^-1 r, is at most
// max_i |r_i| / (S'_i/Kw) = max_i |S'_i - S0_i| / S'_i |z_i|. Returns that bound (Pa).
// Also sums, after the addition, the water balance's defect of the new increment (the pass over
// the pores is made anyway; the last correction's sum is the step's).
// The pass is two loops: the first has the two divisions of a pore and no sum across pores, so
// that the compiler makes it a vector loop (two quotients an instruction, each exactly rounded
// as alone: the same bits); the second takes the maximum and the sum, in pore order.
double PressureSolver::correct(const WaterBalance& balance, double& defect) {
  factor_->solve(r_, z_);
  const std::size_t n = links_.pores;
  const double* __restrict storage =
      (matrix_storage_ ? *matrix_storage_ : balance.storage_new).data();
  const double* __restrict storage_new = balance.storage_new.data();
  const double* __restrict factor_volume = factor_volumes_.data();
  const double* __restrict z = z_.data();
  double* __restrict increment = increment_.data();
  double* __restrict error = error_.data();
  double* __restrict stored = stored_.data();
  const double kw = balance.kw;
  std::size_t i = 0;
#if defined(__SSE2__)
  // GCC 12 leaves this loop scalar ("no vectype"): two pores an instruction by hand, the same
  // exactly rounded operations of each pore.
  const __m128d kw2 = _mm_set1_pd(kw);
  for (; i + 2 <= n; i += 2) {
    const __m128d zi = _mm_loadu_pd(z + i);
    const __m128d x = _mm_add_pd(_mm_loadu_pd(increment + i), zi);
    _mm_storeu_pd(increment + i, x);
    const __m128d s = _mm_loadu_pd(storage + i);
    _mm_storeu_pd(error + i,
                  _mm_mul_pd(_mm_div_pd(_mm_sub_pd(s, _mm_loadu_pd(factor_volume + i)), s), zi));
    _mm_storeu_pd(stored + i, _mm_div_pd(_mm_mul_pd(_mm_loadu_pd(storage_new + i), x), kw2));
  }
#endif
  for (; i < n; ++i) {
    const double x = increment[i] + z[i];
    increment[i] = x;
    error[i] = (storage[i] - factor_volume[i]) / storage[i] * z[i];
    stored[i] = storage_new[i] * x / kw;
  }
  const double* __restrict volume_old = balance.volume_old.data();
  const double* __restrict volume_new = balance.volume_new.data();
  const double* __restrict storage_old = balance.storage_old.data();
  const double* __restrict u_kw = balance.u_kw.data();
  double bound = 0.0;
  double sum = 0.0;
  for (i = 0; i < n; ++i) {
    bound = std::max(bound, std::fabs(error[i]));
    // balance.term(i, increment[i]), the same operations.
    sum +=
        (volume_new[i] - volume_old[i]) + (storage_new[i] - storage_old[i]) * u_kw[i] + stored[i];
  }
  defect = sum;
  return bound;
}

// b's pipe terms, -dt sum_j C_ij (u_i - u_j), added to rhs_ in the order of the pipes.
void PressureSolver::add_pipe_flows(const std::vector<double>& u, double dt) {
  for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
    const int a = links_.pipe_pores[k][0], b = links_.pipe_pores[k][1];
    const double c = dt * links_.pipe_conductance[k];
    const double flow = c * (u[a] - u[b]);
    rhs_[a] -= flow;
    rhs_[b] += flow;
  }
}

void PressureSolver::residual_of_correction(const std::vector<double>& storage, double kw) {
  for (std::size_t i = 0; i < links_.pores; ++i) {
    const double change = storage[i] - factor_volumes_[i];
    r_[i] = -(change / kw) * z_[i];
  }
}

SolveReport PressureSolver::step(const std::vector<double>& volume_old,
                                 const std::vector<double>& volume_new,
                                 const std::vector<double>& storage_old,
                                 const std::vector<double>& storage_new, std::vector<double>& u,
                                 double kw, double dt,
                                 const std::array<double, kWallCount>& drain_pressure,
                                 std::array<double, kWallCount>& drain_flow,
                                 const Cavitation* cavitation) {
  if (cavitation)
    return step_cavitating(volume_old, volume_new, storage_old, storage_new, u, kw, dt,
                           drain_pressure, drain_flow, *cavitation);
  const std::size_t n = links_.pores;
  SolveReport report;
  const bool kept = kind_ == SolverKind::kKeptFactor;
  if (kept && (!have_factor_ || dt != factor_dt_ || kw != factor_kw_)) {
    factorise(storage_new, kw, dt);
    report.factorised = true;
  }
  set_flow(dt);
  // Right-hand side b (see the header) and, for the kept factor, the residual r = b - A x of the
  // last step's increment x, A = diag(S'/Kw + dt sum C) - (dt C off the diagonal): a pass over
  // the pores and one over the pipes, without the matrix.
  // u/Kw and S'/Kw are kept for the water balance below (the same quotients: divisions are the
  // slowest operations of these passes); the residual of a drained pore is made again once its
  // drains are in b.
  // The sum of S'/Kw (the water balance's below) is taken in this pass, in the same order.
  // The quotients first, in a loop of their own that the compiler vectorises (two divisions an
  // instruction, the same bits); the sum of S'/Kw is then taken in the pass below.
  {
    const double* __restrict u_in = u.data();
    const double* __restrict s_in = storage_new.data();
    double* __restrict u_out = u_kw_.data();
    double* __restrict s_out = storage_kw_.data();
    for (std::size_t i = 0; i < n; ++i) {
      u_out[i] = u_in[i] / kw;
      s_out[i] = s_in[i] / kw;
    }
  }
  const std::vector<double>& x = increment_;
  double storage = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    storage += storage_kw_[i];
    rhs_[i] = (volume_old[i] - volume_new[i]) + (storage_old[i] - storage_new[i]) * u_kw_[i];
    if (kept) r_[i] = rhs_[i] - (storage_kw_[i] + flow_diagonal_[i]) * x[i];
  }
  for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
    const int i = links_.drain_pore[k];
    rhs_[i] -= dt * links_.drain_conductance[k] * (u[i] - drain_pressure[links_.drain_side[k]]);
  }
  if (kept)
    for (const int i : links_.drain_pore)
      r_[i] = rhs_[i] - (storage_kw_[i] + flow_diagonal_[i]) * x[i];
  // The pipes' part of r; that of b only when b itself is solved (Cholesky, or the kept factor
  // renewed below): the residual does not read it, and most steps need no more than r.
  if (kept) {
    const std::array<int, 2>* pipe = links_.pipe_pores.data();
    const double* conductance = links_.pipe_conductance.data();
    double* __restrict r = r_.data();
    const double* __restrict xv = x.data();
    const double* __restrict uv = u.data();
    for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
      const int a = pipe[k][0], b = pipe[k][1];
      const double c = dt * conductance[k];
      const double flow = c * (uv[a] - uv[b]);
      r[a] += c * xv[b] - flow;
      r[b] += c * xv[a] + flow;
    }
  } else {
    add_pipe_flows(u, dt);
  }

  // The water balance's defect sum_i (W_i' - W_i) of the increment (the shift below).
  const WaterBalance balance{volume_old, volume_new, storage_old, storage_new, u_kw_, kw};
  double defect = 0.0;
  if (kind_ == SolverKind::kCholesky) {
    factorise(storage_new, kw, dt);
    report.factorised = true;
    factor_->solve(rhs_, increment_);
    defect = balance.sum(increment_);
  } else {
    // From the last step's increment x (the increments of a steady shear change slowly): one
    // correction x += A0^-1 (b - A x), then more while the bound on the error exceeds the
    // tolerance; a factor too old for refactor_iterations further corrections is renewed at S'
    // and the step solved exactly with it. Each correction's pass sums the defect of the
    // increment it leaves, the same terms in the same order as balance.sum.
    double bound = correct(balance, defect);
    while (bound > tolerance_ && report.iterations < refactor_iterations_) {
      residual_of_correction(storage_new, kw);
      bound = correct(balance, defect);
      ++report.iterations;
    }
    if (bound > tolerance_) {
      add_pipe_flows(u, dt);
      factorise(storage_new, kw, dt);
      report.factorised = true;
      factor_->solve(rhs_, increment_);
      defect = balance.sum(increment_);
      bound = 0.0;
    }
    report.error = bound;
  }

  // Water balance: sum_i (W_i' - W_i) + dt * outflow = 0, restored by a uniform shift of d.
  for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
    const int i = links_.drain_pore[k];
    const double c = dt * links_.drain_conductance[k];
    defect += c * (u[i] + increment_[i] - drain_pressure[links_.drain_side[k]]);
    storage += c;
  }
  const double shift = -defect / storage;
  for (std::size_t i = 0; i < n; ++i) u[i] += increment_[i] + shift;

  drain_flow.fill(0.0);
  for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
    const int i = links_.drain_pore[k];
    const int side = links_.drain_side[k];
    drain_flow[side] += links_.drain_conductance[k] * (u[i] - drain_pressure[side]);
  }
  return report;
}

// The penalty that holds a pore at the vapour pressure: its storage in the matrix gets this many
// times its own row's scale (S'/Kw plus its pipes), so that its increment is PV - u to about
// 1e-8 before it is set exactly; kept-factor corrections and refactorisations treat it as any
// other change of the diagonal.
constexpr double kHeldPenalty = 1e8;
// At most this many solves of the active set per step; a set that still changes is kept as the
// last solve left it (its water balance is exact whatever the set).
constexpr int kMaxCavitationRounds = 16;

SolveReport PressureSolver::step_cavitating(const std::vector<double>& volume_old,
                                            const std::vector<double>& volume_new,
                                            const std::vector<double>& storage_old,
                                            const std::vector<double>& storage_new,
                                            std::vector<double>& u, double kw, double dt,
                                            const std::array<double, kWallCount>& drain_pressure,
                                            std::array<double, kWallCount>& drain_flow,
                                            const Cavitation& cav) {
  const std::size_t n = links_.pores;
  const std::vector<double>& vapour_old = *cav.vapour_old;
  std::vector<double>& vapour = *cav.vapour_new;
  const double pv = cav.pressure;
  SolveReport report;
  const bool kept = kind_ == SolverKind::kKeptFactor;
  set_flow(dt);
  held_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) held_[i] = vapour_old[i] > 0.0;
  held_storage_.resize(n);
  outflow_.resize(n);
  for (std::size_t i = 0; i < n; ++i) u_kw_[i] = u[i] / kw;
  const WaterBalance balance{volume_old, volume_new, storage_old, storage_new, u_kw_, kw};
  matrix_storage_ = &held_storage_;
  struct Restore {
    const std::vector<double>*& slot;
    ~Restore() { slot = nullptr; }
  } restore{matrix_storage_};
  for (int round = 0;; ++round) {
    report.cavitation_rounds = round + 1;
    for (std::size_t i = 0; i < n; ++i)
      held_storage_[i] =
          held_[i] ? storage_new[i] + kHeldPenalty * (storage_new[i] + kw * flow_diagonal_[i])
                   : storage_new[i];
    // b (the header's, with the vapour a free pore must fill first, and the held pores' pull to
    // PV) and, for the kept factor, r = b - A x from the last increment.
    const std::vector<double>& x = increment_;
    for (std::size_t i = 0; i < n; ++i) {
      storage_kw_[i] = held_storage_[i] / kw;
      rhs_[i] = (volume_old[i] - volume_new[i]) + (storage_old[i] - storage_new[i]) * u_kw_[i] -
                vapour_old[i];
      if (held_[i]) rhs_[i] += (storage_kw_[i] - storage_new[i] / kw) * (pv - u[i]);
    }
    for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
      const int i = links_.drain_pore[k];
      rhs_[i] -= dt * links_.drain_conductance[k] * (u[i] - drain_pressure[links_.drain_side[k]]);
    }
    for (std::size_t i = 0; i < n; ++i)
      r_[i] = rhs_[i] - (storage_kw_[i] + flow_diagonal_[i]) * x[i];
    for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
      const int a = links_.pipe_pores[k][0], b = links_.pipe_pores[k][1];
      const double c = dt * links_.pipe_conductance[k];
      const double flow = c * (u[a] - u[b]);
      rhs_[a] -= flow;
      rhs_[b] += flow;
      r_[a] += c * x[b] - flow;
      r_[b] += c * x[a] + flow;
    }
    const bool same_factor =
        kept && have_factor_ && dt == factor_dt_ && kw == factor_kw_ && factor_held_ == held_;
    double defect = 0.0;
    double bound = INFINITY;
    if (same_factor) {
      bound = correct(balance, defect);
      int corrections = 0;
      while (bound > tolerance_ && corrections < refactor_iterations_) {
        residual_of_correction(held_storage_, kw);
        bound = correct(balance, defect);
        ++corrections;
      }
      report.iterations += corrections;
    }
    if (bound > tolerance_) {
      factorise(held_storage_, kw, dt);
      factor_held_ = held_;
      report.factorised = true;
      factor_->solve(rhs_, increment_);
      bound = 0.0;
    }
    report.error = std::max(report.error, bound);
    for (std::size_t i = 0; i < n; ++i)
      if (held_[i]) increment_[i] = pv - u[i];

    // Flows out of each pore at u' (before the shift), and the free pores' water balance: their
    // uniform shift makes sum over them of (W_i' - W_i) + dt (their outflow) = 0.
    std::fill(outflow_.begin(), outflow_.end(), 0.0);
    double free_defect = 0.0, free_storage = 0.0;
    for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
      const int i = links_.drain_pore[k];
      const double c = dt * links_.drain_conductance[k];
      outflow_[i] += c * (u[i] + increment_[i] - drain_pressure[links_.drain_side[k]]);
      if (!held_[i]) free_storage += c;
    }
    for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
      const int a = links_.pipe_pores[k][0], b = links_.pipe_pores[k][1];
      const double c = dt * links_.pipe_conductance[k];
      const double flow = c * ((u[a] + increment_[a]) - (u[b] + increment_[b]));
      outflow_[a] += flow;
      outflow_[b] -= flow;
      // A shift of the free pores changes the flow through a pipe to a held pore.
      if (held_[a] != held_[b]) free_storage += c;
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (held_[i]) continue;
      free_defect += balance.term(i, increment_[i]) + vapour_old[i] + outflow_[i];
      free_storage += storage_new[i] / kw;
    }
    const double shift = free_storage > 0.0 ? -free_defect / free_storage : 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (!held_[i]) increment_[i] += shift;
    // The held pores' vapour: what their own balance leaves, with the flows after the shift.
    vapour.assign(n, 0.0);
    std::vector<double>& held_outflow = r_;  // a work vector: r_ is not needed any more here
    std::fill(held_outflow.begin(), held_outflow.end(), 0.0);
    for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
      const int i = links_.drain_pore[k];
      if (held_[i])
        held_outflow[i] +=
            dt * links_.drain_conductance[k] * (pv - drain_pressure[links_.drain_side[k]]);
    }
    for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
      const int a = links_.pipe_pores[k][0], b = links_.pipe_pores[k][1];
      if (!held_[a] && !held_[b]) continue;
      const double c = dt * links_.pipe_conductance[k];
      const double flow = c * ((u[a] + increment_[a]) - (u[b] + increment_[b]));
      held_outflow[a] += flow;
      held_outflow[b] -= flow;
    }
    bool changed = false;
    int cavitated = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (held_[i]) {
        vapour[i] = vapour_old[i] + balance.term(i, increment_[i]) + held_outflow[i];
        if (!(vapour[i] > 0.0)) changed = true;
      } else if (u[i] + increment_[i] < pv) {
        changed = true;
      }
    }
    if (!changed || round + 1 >= kMaxCavitationRounds) {
      for (std::size_t i = 0; i < n; ++i) cavitated += vapour[i] > 0.0;
      report.cavitated = cavitated;
      break;
    }
    for (std::size_t i = 0; i < n; ++i)
      held_[i] = held_[i] ? vapour[i] > 0.0 : u[i] + increment_[i] < pv;
  }
  for (std::size_t i = 0; i < n; ++i) u[i] += increment_[i];
  drain_flow.fill(0.0);
  for (std::size_t k = 0; k < links_.drain_pore.size(); ++k) {
    const int i = links_.drain_pore[k];
    const int side = links_.drain_side[k];
    drain_flow[side] += links_.drain_conductance[k] * (u[i] - drain_pressure[side]);
  }
  return report;
}

}  // namespace polydem
