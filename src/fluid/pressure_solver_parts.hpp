#pragma once
// The pressure solver's own pieces, shared by its two files (pressure_solver.cpp: the links, the
// factor, the step; pressure_solver_cavitation.cpp: the step with cavitation's active set): the
// kept LDL^T factor with its unrolled triangular solves, and the water balance of a step. Not for
// use outside src/fluid/pressure_solver*.cpp.
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <numeric>
#include <vector>

#include "fluid/pressure_solver.hpp"

namespace polydem {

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

  // The factor's values, and its pattern's arrays when the pattern is not the last factor's. A
  // refactorisation with the same symbolic analysis (the same links) has the same pattern: then
  // only the values are new, and the columns' order of the backward solve (order_backward, a
  // sort: 0.8 million instructions at 2,142 pores, 40% of a refactorisation) is kept.
  void keep_factor() {
    const auto& l = ldlt.matrixL().nestedExpression();
    const Eigen::Index n = l.cols();
    const int* outer = l.outerIndexPtr();
    const int* inner = l.innerIndexPtr();
    const auto& p = ldlt.permutationP().indices();
    const bool same_pattern = static_cast<Eigen::Index>(l_begin.size()) == n + 1 &&
                              std::equal(l_begin.begin(), l_begin.end(), outer) &&
                              static_cast<Eigen::Index>(l_row.size()) == outer[n] &&
                              std::equal(l_row.begin(), l_row.end(), inner) &&
                              static_cast<Eigen::Index>(permutation.size()) == p.size() &&
                              std::equal(permutation.begin(), permutation.end(), p.data());
    l_value.assign(l.valuePtr(), l.valuePtr() + outer[n]);
    const Eigen::VectorXd d = ldlt.vectorD();  // returned by value: copy once
    inverse_d.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) inverse_d[i] = 1.0 / d[i];
    if (same_pattern) return;
    l_begin.assign(outer, outer + n + 1);
    l_row.assign(inner, inner + l_begin[n]);
    l_column.resize(static_cast<std::size_t>(l_begin[n]));
    for (Eigen::Index j = 0; j < n; ++j)
      std::fill(l_column.begin() + l_begin[j], l_column.begin() + l_begin[j + 1],
                static_cast<int>(j));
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

// The kept factor's update for a held set that differs from the factor's (cavitation,
// pressure_solver_cavitation.cpp). The factor is that of A0; the matrix of a round is
// A = A0 + D + U E U^T, U the columns of the identity at the pores whose holding differs
// (`pores`), E their change of diagonal (a penalty added or taken away, huge either way) and D
// the other pores' small change of storage, which the corrections iterate on as without
// cavitation. The corrections solve with M = A0 + U E U^T by Woodbury's identity,
//   M^-1 r = y - G C^-1 (U^T y),   y = A0^-1 r,   G = A0^-1 U,   C = E^-1 + U^T G,
// so a pore that joins or leaves the held set costs one solve with the kept factor (its column
// of G, kept while the factor is) instead of a factorisation. C's diagonal is taken from A0's
// row of the column, A0_jj g_jj = 1 + sum_k dt C_jk g_kj: for a pore whose penalty is taken
// away, E^-1 + g_jj is the difference of two numbers of order 1/penalty, and the row gives it
// as t_j - E_j s_j over E_j A0_jj (t_j the matrix's diagonal, s_j the row's off-diagonal sum
// with g) without that cancellation.
struct PressureSolver::HeldUpdate {
  std::vector<int> pores;  // the pores whose holding differs from the factor's, in order
  std::vector<int> slot;   // per pore: its column in `columns` (-1: none yet)
  std::vector<std::vector<double>> columns;  // g_j = A0^-1 e_j of the factor in use
  std::vector<double> off_sum;               // sum_k A0_jk g_kj over k != j, per column
  std::vector<double> volumes;  // the storage volumes of M: the factor's, `pores` at A's
  Eigen::MatrixXd capacitance;  // C, scaled symmetrically to a unit diagonal
  std::vector<double> scale;    // that scaling, 1 / sqrt |C_jj|
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::VectorXd weights;
  std::vector<double> unit;  // e_j, for a column's solve
  bool active = false;       // the corrections use the update

  // A new factor: no column is valid.
  void clear(std::size_t n) {
    pores.clear();
    slot.assign(n, -1);
    columns.clear();
    off_sum.clear();
    active = false;
  }
  // z = A0^-1 r in, M^-1 r out.
  void apply(std::vector<double>& z) {
    const Eigen::Index k = static_cast<Eigen::Index>(pores.size());
    weights.resize(k);
    for (Eigen::Index a = 0; a < k; ++a) weights[a] = scale[a] * z[pores[a]];
    const Eigen::VectorXd lambda = lu.solve(weights);
    for (Eigen::Index a = 0; a < k; ++a) {
      const double l = scale[a] * lambda[a];
      const double* g = columns[slot[pores[a]]].data();
      for (std::size_t i = 0; i < z.size(); ++i) z[i] -= l * g[i];
    }
  }
};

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

}  // namespace polydem
