#pragma once
// The implicit, water-conserving pressure update of the pore network (manual/physics.md, Water and
// the pressure solve).
//
// Water content of pore i: W_i = V_i (1 + u_i / Kw), u the absolute pore pressure. One step of
// length dt, backward Euler in the flow, pipes (i, j) of conductance C_ij and drain pipes from
// pore i to the reservoir of wall r (pressure P_r, conductance C_ir):
//   V_i' (1 + u_i'/Kw) - V_i (1 + u_i/Kw) = -dt sum_j C_ij (u_i' - u_j') - dt sum_r C_ir (u_i' -
//   P_r).
// For the increment d = u' - u this is A d = b with
//   A = diag(V'/Kw + dt sum_r C_ir) + dt L,   L the Laplacian of the pipe graph (weights C),
//   b_i = (V_i - V_i')(1 + u_i/Kw) - dt sum_j C_ij (u_i - u_j) - dt sum_r C_ir (u_i - P_r).
// A is symmetric positive definite for V' > 0: it is stable for any conductance and time step.
//
// Solvers (both deterministic: serial loops in a fixed order):
//  - kKeptFactor (default): an LDL^T factor (Eigen SimplicialLDLT, AMD ordering) of A0, the
//    matrix at the last refactorisation, is kept. From the last step's increment x, a correction
//    z = A0^-1 (b - A x) is added. A differs from A0 only in the diagonal S'/Kw, so the residual
//    left is -diag((S' - S0)/Kw) z, known without a matrix product, and A being an M-matrix
//    bounds every pore's error of x + z by max_i |S'_i - S0_i| / S'_i |z_i| (correct).
//    While that bound exceeds `tolerance` Pa, a further correction follows (at most
//    `refactor_iterations`); if the bound is still above it, A is refactorised at S' and the
//    step solved exactly. So every step's error is at most `tolerance` in every pore, at one
//    pass over the pipes (b - A x from the pipe list, without the matrix) and one pair of
//    triangular solves in most steps (a stationary iteration preconditioned by the kept
//    factor). Refactorised also when dt or Kw change and after every set_links.
//  - kCholesky: LDL^T factorisation of A every step (the symbolic analysis reused while the
//    links are unchanged).
// After either, a uniform shift of d (the one combination that changes the total water) makes
// the water balance sum_i (W_i' - W_i) = -dt (drain outflow) hold to round-off whatever the
// residual left: W is conserved exactly, the solver tolerance only affects how the water is
// distributed among pores.
#include <array>
#include <memory>
#include <vector>

#include "boundary/walls.hpp"

namespace polydem {

enum class SolverKind { kKeptFactor, kCholesky };

// The pipe graph of one mesh: what the solver needs, fixed between remeshes.
struct FlowLinks {
  std::size_t pores = 0;
  std::vector<std::array<int, 2>> pipe_pores;  // pore pairs, sorted
  std::vector<double> pipe_conductance;        // m^3 / (Pa s)
  std::vector<int> drain_pore;                 // pipes from a pore to a wall's reservoir
  std::vector<int> drain_side;
  std::vector<double> drain_conductance;
};

struct SolveReport {
  int iterations = 0;         // corrections after the first solve (0 for Cholesky)
  double error = 0.0;         // bound on every pore's error of u' (Pa), kKeptFactor only
  bool factorised = false;    // a factorisation was done in this step
  int cavitation_rounds = 0;  // solves of the cavitation's active set (0 without cavitation)
  int cavitated = 0;          // pores holding vapour after the step
};

// Cavitation (`undrained cylinder ... cavitation PV`): no pore's pressure falls below the vapour
// pressure PV; the volume its water no longer fills is vapour, Phi_i >= 0, and the water content
// of pore i is W_i = V_i - Phi_i + S_i u_i / Kw. A pore holding vapour stays at PV while its
// vapour condenses; its pressure rises only once Phi_i is 0 (u_i >= PV, Phi_i >= 0,
// (u_i - PV) Phi_i = 0). The step solves this as an active set: the pores at PV are held there
// (a penalty on the diagonal of 1e8 times its own, then set exactly), the others solved as
// without cavitation; a pore that falls below PV joins the set, one whose vapour would turn
// negative leaves it, and the step is solved again until the set stays the same. The water
// balance is exact: the free pores' pressures get the uniform shift, the held pores' vapour is
// what their own balance leaves.
// With the kept factor, a held set that differs from the factor's in at most
// kMaxHeldUpdate pores is solved with that factor and a low-rank update (Woodbury: the pores
// whose penalty is added or taken away, pressure_solver_cavitation.cpp) instead of a new
// factorisation; the step's error bound is the same (every pore within `tolerance`).
struct Cavitation {
  double pressure = 0.0;                            // PV (Pa, absolute)
  const std::vector<double>* vapour_old = nullptr;  // Phi_i at the start of the step (m^3)
  std::vector<double>* vapour_new = nullptr;        // Phi_i after it
};

class PressureSolver {
public:
  explicit PressureSolver(SolverKind kind = SolverKind::kKeptFactor, double tolerance = 10.0,
                          int refactor_iterations = 1);
  ~PressureSolver();
  PressureSolver(PressureSolver&&) noexcept;
  PressureSolver& operator=(PressureSolver&&) noexcept;

  // New pipe graph (remesh, drains opened or closed): pattern and symbolic analysis.
  void set_links(FlowLinks links);
  const FlowLinks& links() const { return links_; }

  // One step: u in: u_n, out: u_{n+1}. volume_old, volume_new: void volumes V, V';
  // storage_old, storage_new: storage volumes S, S' (> 0). drain_pressure[s]: reservoir pressure
  // of wall s (used by its drain pipes). drain_flow[s] gets the flow rate from the pores into
  // reservoir s (m^3/s, at u').
  SolveReport step(const std::vector<double>& volume_old, const std::vector<double>& volume_new,
                   const std::vector<double>& storage_old, const std::vector<double>& storage_new,
                   std::vector<double>& u, double kw, double dt,
                   const std::array<double, kWallCount>& drain_pressure,
                   std::array<double, kWallCount>& drain_flow,
                   const Cavitation* cavitation = nullptr);

  // Kept factor (kKeptFactor): the storage volumes, Kw and dt of the last factorisation. A
  // restart stores them and calls restore_factor with the same values, so that the continued run
  // solves with the same factor.
  const std::vector<double>& factor_volumes() const { return factor_volumes_; }
  bool has_factor() const { return have_factor_; }  // false: renewed at the next step
  double factor_dt() const { return factor_dt_; }
  double factor_kw() const { return factor_kw_; }
  void restore_factor(const std::vector<double>& volumes, double kw, double dt);
  // With cavitation: the pores the kept factor holds at PV (1) or not (0), saved and restored
  // with it (empty: none held, or no cavitation).
  const std::vector<char>& factor_held() const { return factor_held_; }
  void restore_factor_held(const std::vector<char>& held) { factor_held_ = held; }
  // The last step's pressure increment, the next step's first guess (also saved in restarts).
  const std::vector<double>& last_increment() const { return increment_; }
  void restore_increment(const std::vector<double>& increment);

private:
  void set_flow(double dt);
  void factorise(const std::vector<double>& volume, double kw, double dt);
  struct WaterBalance;  // the water balance's terms of one step (pressure_solver.cpp)
  // x += A0^-1 r, r = the new residual; returns the bound on the error of x (Pa) and sets
  // defect to the water balance's sum_i (W_i' - W_i) of the new x.
  double correct(const WaterBalance& balance, double& defect);
  // The residual that the last correction z_ left, -diag((S' - S0)/Kw) z_, into r_: made only
  // when a further correction follows (most steps need none).
  void residual_of_correction(const std::vector<double>& storage, double kw);
  // b's pipe terms into rhs_ (step(): only when b itself is solved).
  void add_pipe_flows(const std::vector<double>& u, double dt);
  // The kept factor's low-rank update for the pores whose holding differs from the factor's
  // (held_ against factor_held_, at the matrix storage held_storage_): true when the factor
  // can solve this round with it (no pore differs, or few enough), false when it must be
  // renewed.
  bool prepare_held_update(double kw, double dt);
  // The storage volumes of the matrix that the corrections solve with: the factor's, or those of
  // the factor with its held-set update.
  const std::vector<double>& preconditioner_volumes() const;
  // The step with cavitation (see Cavitation).
  SolveReport step_cavitating(const std::vector<double>& volume_old,
                              const std::vector<double>& volume_new,
                              const std::vector<double>& storage_old,
                              const std::vector<double>& storage_new, std::vector<double>& u,
                              double kw, double dt,
                              const std::array<double, kWallCount>& drain_pressure,
                              std::array<double, kWallCount>& drain_flow, const Cavitation& cav);

  struct Factor;      // Eigen's matrix and SimplicialLDLT, out of the header
  struct HeldUpdate;  // the held set's low-rank update of the kept factor
  SolverKind kind_;
  double tolerance_;
  int refactor_iterations_;
  FlowLinks links_;
  std::unique_ptr<Factor> factor_;
  std::unique_ptr<HeldUpdate> held_update_;
  std::vector<double> factor_volumes_;
  double factor_dt_ = 0.0;
  double factor_kw_ = 0.0;
  bool have_factor_ = false;
  double matrix_dt_ = 0.0;             // dt of the pipes' part now in the matrix (NaN: none)
  std::vector<double> flow_diagonal_;  // dt sum_j C_ij + dt C_drain,i
  // Work vectors, kept to avoid allocation per step.
  std::vector<double> rhs_, increment_, r_, z_, u_kw_, storage_kw_;
  // correct()'s quotients of a pore: its error bound and its stored water S' d / Kw.
  std::vector<double> error_, stored_;
  // Cavitation: the storage volumes of the matrix (S' plus the held pores' penalty; null: S'),
  // the held pores, and those of the kept factor.
  const std::vector<double>* matrix_storage_ = nullptr;
  std::vector<double> held_storage_, outflow_;
  std::vector<char> held_, factor_held_;
};

}  // namespace polydem
