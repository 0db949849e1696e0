#pragma once
// The implicit, water-conserving pressure update of the pore network (PHYSICS.md section 4).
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
//  - kConjugateGradient (default): conjugate gradients preconditioned by an LDL^T factor
//    (Eigen SimplicialLDLT, AMD ordering) of A at the last refactorisation. A changes between
//    steps only through S'/Kw, so the factor stays a near-exact inverse. The first guess is the
//    last step's increment. Stops when the preconditioned residual (the estimated error of u')
//    is at most `tolerance` Pa in every pore; refactorises after a step that needed more than
//    `refactor_iterations`, when dt or Kw change, and after every set_links. Measured on the
//    study's dense sample (1000 grains, 2144 pores, shear at 1/s, dt 5.6e-7 s): at 0.1 Pa a step
//    takes 1.02 iterations and the factor is renewed every ~40 steps (one factorisation costs
//    about six solves); at 1e-3 Pa it takes ~1.7 and the factor would be renewed nearly every
//    step unless refactor_iterations is raised to 2.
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

enum class SolverKind { kConjugateGradient, kCholesky };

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
  int iterations = 0;       // conjugate-gradient iterations (0 for Cholesky)
  double error = 0.0;       // final max |preconditioned residual| (Pa), CG only
  bool factorised = false;  // a factorisation was done in this step
};

class PressureSolver {
public:
  explicit PressureSolver(SolverKind kind = SolverKind::kConjugateGradient, double tolerance = 0.1,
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
                   std::array<double, kWallCount>& drain_flow);

  // Preconditioner state (kConjugateGradient): the storage volumes, Kw and dt of the last
  // factorisation. A restart stores them and calls restore_factor with the same values, so that
  // the continued run takes the same iterations.
  const std::vector<double>& factor_volumes() const { return factor_volumes_; }
  bool has_factor() const { return have_factor_; }  // false: renewed at the next step
  double factor_dt() const { return factor_dt_; }
  double factor_kw() const { return factor_kw_; }
  void restore_factor(const std::vector<double>& volumes, double kw, double dt);
  // The last step's pressure increment, the next step's first guess (also saved in restarts).
  const std::vector<double>& last_increment() const { return increment_; }
  void restore_increment(const std::vector<double>& increment);

private:
  void fill_matrix(const std::vector<double>& volume, double kw, double dt);
  void factorise(const std::vector<double>& volume, double kw, double dt);
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;
  int conjugate_gradient(const std::vector<double>& b, std::vector<double>& x, double& error);

  struct Factor;  // Eigen's matrix and SimplicialLDLT, out of the header
  SolverKind kind_;
  double tolerance_;
  int refactor_iterations_;
  FlowLinks links_;
  std::unique_ptr<Factor> factor_;
  std::vector<double> factor_volumes_;
  double factor_dt_ = 0.0;
  double factor_kw_ = 0.0;
  bool have_factor_ = false;
  double matrix_dt_ = 0.0;             // dt of the pipes' part now in the matrix (NaN: none)
  std::vector<double> flow_diagonal_;  // dt sum_j C_ij + dt C_drain,i
  // Work vectors, kept to avoid allocation per step.
  std::vector<double> rhs_, increment_, r_, z_, p_, ap_;
};

}  // namespace polydem
