// PressureSolver::step_cavitating: the step with cavitation's active set
// (fluid/pressure_solver.hpp, Cavitation).
#include <cmath>

#include "fluid/pressure_solver.hpp"
#include "fluid/pressure_solver_parts.hpp"
#include "util/error.hpp"

namespace polydem {

// The penalty that holds a pore at the vapour pressure: its storage in the matrix gets this many
// times its own row's scale (S'/Kw plus its pipes), so that its increment is PV - u to about
// 1e-8 before it is set exactly; kept-factor corrections and refactorisations treat it as any
// other change of the diagonal.
constexpr double kHeldPenalty = 1e8;
// At most this many solves of the active set per step; a set that still changes is kept as the
// last solve left it (its water balance is exact whatever the set).
constexpr int kMaxCavitationRounds = 16;
// The kept factor's held-set update (PressureSolver::HeldUpdate) takes at most this many pores
// whose holding differs from the factor's; beyond them the factor is renewed. Each costs one
// solve with the factor when it joins (its column) and n multiply-adds per correction.
constexpr std::size_t kMaxHeldUpdate = 24;
// A capacitance matrix less well conditioned than this (PartialPivLU's estimate of the
// reciprocal condition number, after scaling to a unit diagonal) renews the factor instead.
constexpr double kMinCapacitanceCondition = 1e-10;

bool PressureSolver::prepare_held_update(double kw, double dt) {
  HeldUpdate& h = *held_update_;
  h.active = false;
  const std::size_t n = links_.pores;
  if (factor_held_.size() != n || h.slot.size() != n) return false;
  h.pores.clear();
  for (std::size_t i = 0; i < n; ++i)
    if ((held_[i] != 0) != (factor_held_[i] != 0)) {
      if (h.pores.size() == kMaxHeldUpdate) return false;
      h.pores.push_back(static_cast<int>(i));
    }
  if (h.pores.empty()) return true;
  // The columns of the pores that have none yet: g_j = A0^-1 e_j, and A0's off-diagonal part of
  // row j times it.
  for (const int j : h.pores) {
    if (h.slot[j] >= 0) continue;
    h.unit.assign(n, 0.0);
    h.unit[j] = 1.0;
    std::vector<double> column(n);
    factor_->solve(h.unit, column);
    double off = 0.0;
    for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
      const int a = links_.pipe_pores[k][0], b = links_.pipe_pores[k][1];
      if (a == j) off -= dt * links_.pipe_conductance[k] * column[b];
      if (b == j) off -= dt * links_.pipe_conductance[k] * column[a];
    }
    h.slot[j] = static_cast<int>(h.columns.size());
    h.columns.push_back(std::move(column));
    h.off_sum.push_back(off);
  }
  // C = E^-1 + U^T G with its diagonal from A0's rows (HeldUpdate), scaled to a unit diagonal.
  const Eigen::Index k = static_cast<Eigen::Index>(h.pores.size());
  h.capacitance.resize(k, k);
  h.scale.resize(static_cast<std::size_t>(k));
  for (Eigen::Index a = 0; a < k; ++a) {
    const int j = h.pores[a];
    const double e = (held_storage_[j] - factor_volumes_[j]) / kw;
    const double d0 = factor_volumes_[j] / kw + flow_diagonal_[j];
    const double t = held_storage_[j] / kw + flow_diagonal_[j];
    const double diagonal = (t - e * h.off_sum[h.slot[j]]) / (e * d0);
    if (!(std::fabs(diagonal) > 0.0) || !std::isfinite(diagonal)) return false;
    h.scale[a] = 1.0 / std::sqrt(std::fabs(diagonal));
    h.capacitance(a, a) = diagonal;
  }
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = 0; b < k; ++b) {
      if (a != b) h.capacitance(a, b) = h.columns[h.slot[h.pores[b]]][h.pores[a]];
      h.capacitance(a, b) *= h.scale[a] * h.scale[b];
    }
  h.lu.compute(h.capacitance);
  if (!(h.lu.rcond() > kMinCapacitanceCondition)) return false;
  h.volumes = factor_volumes_;
  for (const int j : h.pores) h.volumes[j] = held_storage_[j];
  h.active = true;
  return true;
}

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
    // The pipes' part of r; that of b only when b itself is solved (a renewed factor, below),
    // as in step().
    for (std::size_t k = 0; k < links_.pipe_pores.size(); ++k) {
      const int a = links_.pipe_pores[k][0], b = links_.pipe_pores[k][1];
      const double c = dt * links_.pipe_conductance[k];
      const double flow = c * (u[a] - u[b]);
      r_[a] += c * x[b] - flow;
      r_[b] += c * x[a] + flow;
    }
    const bool same_factor =
        kept && have_factor_ && dt == factor_dt_ && kw == factor_kw_ && prepare_held_update(kw, dt);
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
    held_update_->active = false;
    if (bound > tolerance_) {
      add_pipe_flows(u, dt);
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
