#include "fluid/pressure_solver.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <cmath>
#include <numeric>

#include "fluid/pressure_solver_parts.hpp"
#include "util/error.hpp"

namespace polydem {

PressureSolver::PressureSolver(SolverKind kind, double tolerance, int refactor_iterations)
    : kind_(kind),
      tolerance_(tolerance),
      refactor_iterations_(refactor_iterations),
      factor_(std::make_unique<Factor>()),
      held_update_(std::make_unique<HeldUpdate>()) {}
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
  held_update_->clear(links_.pores);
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
  if (held_update_->active) held_update_->apply(z_);
  const std::size_t n = links_.pores;
  const double* __restrict storage =
      (matrix_storage_ ? *matrix_storage_ : balance.storage_new).data();
  const double* __restrict storage_new = balance.storage_new.data();
  const double* __restrict factor_volume = preconditioner_volumes().data();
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

const std::vector<double>& PressureSolver::preconditioner_volumes() const {
  return held_update_->active ? held_update_->volumes : factor_volumes_;
}

void PressureSolver::residual_of_correction(const std::vector<double>& storage, double kw) {
  const std::vector<double>& volumes = preconditioner_volumes();
  for (std::size_t i = 0; i < links_.pores; ++i) {
    const double change = storage[i] - volumes[i];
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

}  // namespace polydem
