#pragma once
// The pore network of the undrained cylinder method (manual/physics.md, Pore network), as one
// object a step loop drives: mesh (fluid/pore_mesh.hpp), geometry and volume gradient
// (fluid/pore_geometry.hpp), rate form and forces (fluid/pore_forces.hpp), implicit pressure solve
// (fluid/pressure_solver.hpp), remap (fluid/pore_remap.hpp). It knows particles, shapes and walls
// only, never a Simulation.
//
// Use in a step of the central-difference loop (kick, drift, forces at the new positions):
//   start(particles, shapes, walls)                  once, when the undrained shear begins
//   drift: x += dt v, walls move, world outlines updated
//   bool due = network.advance(particles, walls, dt);  // volumes and pressures at x_{n+1}
//   if (due || network.steps_since_remesh() >= N) network.remesh(particles, walls);
//   network.add_particle_forces(force, torque)            // the next kick's forces
//   wall forces += network.wall_forces()                     // (along each wall's axis)
//   after Particles::permute(order): network.permute_particles(order)
// All of it is serial (fluid/pore_forces.cpp says why), and every sum runs in a fixed order, so
// results depend neither on the thread count nor on the storage order.
// N: the laboratory's default is 1000 steps (sim/laboratory.hpp). The rate form then drifts by
// about 1.4e-5 of a triangle's area rms (bench_fluid; 6.4e-7 over 200 steps). A remesh of 1000
// grains takes about ten drained steps and keeps the triangles when they are still Delaunay,
// but the contact loop runs slower for the next hundred steps after it
// (manual/commands/undrained.md).
//
// Volumes between remeshes follow the rate form, V_i += dt * sum_q G_iq qdot_q with the
// velocities of the drift and G = dV/dq cached from the last remesh (exact to first order in the
// displacement since then), and the second-order terms of the total void that do not average out
// (fluid/wall_drift.hpp) exactly: the void inside the walls is exact at every step; a remesh
// restores exact volumes pore by pore.
//
// Water and degenerate pores: V_i is the void as fluid/pore_geometry.hpp counts it (grain
// overlaps twice), which is what the forces G^T u need and what can be zero or negative in a
// triangle that overlapping grains fill. The pressure responds to the storage volume
// S_i = max(V_i, F_i), F_i = kMinVoidFraction (1e-6) * t * area of the triangle at the last remesh
// (at least 1e-3 of the mean triangle's), and the water of pore i is W_i = V_i + S_i u_i / Kw,
// = V_i (1 + u_i / Kw) in every ordinary pore. W = sum_i W_i is what the solver and the remesh
// conserve; the floor changes no volume, only how compressible a nearly solid pore is. Such a
// pore follows the rate form like any other, exerts the same forces (the power balance holds for
// all pores), and its pressure is set by its pipes: its water stiffness is capped by them at
// (l t)^2 / (dt C) (added_stiffness), whatever its volume. Pipe lengths are floored at
// kMinPipeLength * spacing. Nothing divides by a void volume that can vanish.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "boundary/walls.hpp"
#include "core/particles.hpp"
#include "core/shape.hpp"
#include "fluid/pore_geometry.hpp"
#include "fluid/pore_mesh.hpp"
#include "fluid/pore_remap.hpp"
#include "fluid/pore_throats.hpp"
#include "fluid/pressure_solver.hpp"
#include "fluid/wall_drift.hpp"

namespace polydem {

// The largest pore pressure a deck may set, in magnitude (Pa): `undrained cylinder ... u0` and a
// drain's reservoir pressure. 1 GPa is beyond any laboratory test, and keeps W = V (1 + u/Kw)
// far from overflow.
constexpr double kMaxPorePressure = 1e9;
// The stiffest water `undrained cylinder ... kw` takes (Pa), 100 times real water's 2.2e9. Well
// below it the effective stress path no longer moves with Kw (the study's dense 200 kPa sample at
// 0.2% strain: p' and q within 0.1% at Kw 2.2e9, 2.2e10 and 2.2e11), and beyond it the lateral
// servo, which holds the total stress through the mean pore pressure, feeds the fastest
// collective motion of grains and water: some shears at Kw 2.2e12 and 1e13 blew up at 0.4 and
// 0.5 of its limit (kCoupledStepFraction, manual/validation.md). The constant-volume method is
// the Kw -> infinity limit.
constexpr double kMaxWaterBulkModulus = 2.2e11;

// The water of the cylinder method: what `undrained cylinder kw KW viscosity MU diameter D u0 U0
// [remesh N]` sets (the laboratory keeps it for the next shear), and what the network adds (the
// slab's thickness, its wall spacing and the solver's settings).
struct PoreNetworkSettings {
  double kw = 2.2e9;          // bulk modulus of water (Pa)
  double viscosity = 1.0e-3;  // Pa s
  double diameter = 450e-6;   // pipe diameter (m)
  double u0 = 10e3;           // initial absolute pore pressure (Pa)
  // Steps between remeshes (and whenever a pore turns over or a grain reaches a wall). 1000:
  // a remesh costs the contact loop of the next hundred steps more than its own time
  // (manual/commands/undrained.md has the measurements and the effect on the results).
  long remesh_every = 1000;
  // `cavitation PV`: the absolute pressure at which a pore's water turns to vapour
  // (fluid/pressure_solver.hpp, Cavitation); -infinity: none (the water takes any tension).
  double vapour_pressure = -std::numeric_limits<double>::infinity();
  bool cavitates() const { return std::isfinite(vapour_pressure); }
  double thickness = 1.0;  // slab thickness t (m)
  double spacing = 0.0;    // wall-point spacing (m); <= 0: the mean particle size at start
  SolverKind solver = SolverKind::kKeptFactor;
  // Kept factor (fluid/pressure_solver.hpp): bound on every pore's pressure error (Pa); 10 Pa
  // moves a grain by 10 Pa * (l t) ~ 1e-2 N next to contact forces of ~100 N at 200 kPa, and W
  // is exact whatever it is. The factor is renewed when refactor_iterations corrections do not
  // reach it. Against 0.1 Pa (measured on the study's dense 200 kPa sample, 6,000 steps): second
  // corrections 40 instead of 557 per 1,000 steps, the step 3% faster, the mean pore pressure
  // the same to 1 Pa and the extremes to 3 Pa.
  double tolerance = 10.0;
  int refactor_iterations = 1;
  // `pipes throat`: each pipe's diameter from its throat's aperture, D the calibration
  // (fluid/pore_throats.hpp); uniform (the default, the reference study's): every pipe D.
  PipeModel pipes = PipeModel::kUniform;
};

// The ranges of the water's settings, one rule for every place a user's value enters (`undrained
// cylinder`, `drain`, the restarts' laboratory and pore network sections): wide
// enough for any water, air-water mixture or pipe a study would use, narrow enough that
// W = V (1 + u/Kw) and C = pi d^4 / (128 mu L) stay far from overflow.
struct SettingRange {
  const char* name;  // the deck keyword
  const char* what;  // its meaning and unit, for messages
  double lo, hi;     // lo <= value <= hi (NaN is out)
  bool holds(double value) const { return value >= lo && value <= hi; }
};
constexpr SettingRange kWaterBulkModulusRange{"kw", "the bulk modulus of the water, Pa", 1e3,
                                              kMaxWaterBulkModulus};
constexpr SettingRange kViscosityRange{"viscosity", "Pa s", 1e-7, 1e6};
constexpr SettingRange kPipeDiameterRange{"diameter", "of the pipes, m", 1e-9, 1.0};
constexpr SettingRange kPorePressureRange{"u0", "Pa", -kMaxPorePressure, kMaxPorePressure};
// "kw (the bulk modulus of the water, Pa) must be in [1000, 2.2e+11]".
std::string range_text(const SettingRange& range);
// The first of kw, viscosity, diameter and u0 out of its range (null when none), and its value.
const SettingRange* water_setting_out_of_range(const PoreNetworkSettings& settings,
                                               double* value = nullptr);

// The vapour pressure of `cavitation PV`, when set: within u0's range and below u0 (the water
// starts liquid). Empty when it holds (or without cavitation), else what is wrong.
std::string cavitation_problem(const PoreNetworkSettings& settings);

// The water must exist: its amount W = V (1 + u/Kw) is positive only where 1 + u/Kw > 0, for the
// back pressure u0 and every open reservoir's pressure (water of Kw 1e3 Pa at u0 = -5e3 Pa would
// be -4 V). Empty when it holds, else what is wrong (`what` names the pressure: "u0").
std::string water_amount_problem(double kw, double pressure, const char* what);

// A wall's reservoir: open (pores along the wall exchange water with it at `pressure`) or closed.
struct Drain {
  bool open = false;
  double pressure = 0.0;  // Pa
};

// What the last remesh did, for the log and for choosing the remesh interval.
struct RemeshReport {
  RemapStats remap;
  // Rate-form volume minus exact volume of the pores that kept their triangle, over the
  // triangle's area times t (a void-fraction error): max and root mean square.
  double max_volume_drift = 0.0;
  double rms_volume_drift = 0.0;
  // The uniform shift of the pressures that made W exact (pore_remap.hpp), Pa.
  double pressure_shift = 0.0;
};

class PoreNetwork {
public:
  explicit PoreNetwork(const PoreNetworkSettings& settings);

  // First mesh at the current state; every pore at u0. shapes: for the default spacing.
  void start(const Particles& particles, const std::vector<Shape>& shapes, const Walls& walls);

  // After the drift (positions x_{n+1} = x_n + dt v): volumes by the rate form with the same
  // velocities, then the implicit pressure solve for u_{n+1}. Returns true when a pore has turned
  // over at the new positions: remesh before using the forces.
  bool advance(const Particles& particles, const Walls& walls, double dt);
  // The same with the walls' velocity over the drift given apart (the walls at their positions
  // after it): the step loop runs this in the next step, after the servo has set new velocities.
  bool advance(const Particles& particles, const Walls& walls,
               const std::array<double, kWallCount>& wall_velocity, double dt);

  // New triangulation at the current positions, exact volumes and gradient, water remapped.
  void remesh(const Particles& particles, const Walls& walls);

  // Adds the pore-pressure forces and torques to every particle (storage indices; from zero,
  // each is a sum in pore order: fluid/pore_forces.hpp).
  void add_particle_forces(Vec2* force, double* torque) const;
  // Force of the water on each wall along its axis (+x left/right, +y bottom/top), N.
  std::array<double, kWallCount> wall_forces() const;
  // What a step reads of the network, in one pass over the pores: add_particle_forces, and the
  // same bits as wall_forces, mean_pressure and sealed_wall_stiffness.
  struct Loads {
    std::array<double, kWallCount> wall{};
    double mean_pressure = 0.0;
    std::array<double, kWallCount> sealed_stiffness{};
  };
  Loads add_loads(Vec2* force, double* torque) const;

  // Opening or closing a drain takes effect at the next advance.
  void set_drain(int side, const Drain& drain);
  const Drain& drain(int side) const { return drains_[side]; }

  // After Particles::permute(order): the mesh and the gradient follow the particles.
  void permute_particles(const std::vector<int>& order);

  // Added stiffness for the time step, per particle (translation N/m, rotation N m/rad): the
  // water's stiffness seen through one implicit step, each pore's share relaxed by its own pipes,
  //   k_p = sum_i |dV_i/dx_p|^2 / (S_i / Kw + dt sum_j C_ij + dt C_drain,i),
  // which is Kw (l t)^2 / V per pore without flow (manual/physics.md, Time step) and at most (l
  // t)^2 / (dt C) with it. fluid/pore_stiffness.hpp has the exact value (G^T A^-1 G) to check it
  // against.
  void added_stiffness(double dt, std::vector<double>& translation,
                       std::vector<double>& rotation) const;

  // The stiffness of the whole water against one wall's motion once the pressure has evened out
  // (sealed sample, no flow to a reservoir): (sum_i dV_i/dx_wall)^2 / sum_i (S_i / Kw), about
  // Kw (L t)^2 / V_void, N/m. The pipes spread a wall's squeeze over the sample in a few hundred
  // steps, so a wall servo must be stable against this.
  std::array<double, kWallCount> sealed_wall_stiffness() const;

  // Cheap readings.
  const PoreNetworkSettings& settings() const { return settings_; }
  std::size_t pore_count() const { return mesh_.pore_count(); }
  double water() const;                 // W = sum_i (V_i - Phi_i + S_i u_i / Kw), m^3
  double vapour_volume() const;         // sum_i Phi_i, m^3 (0 without cavitation)
  std::size_t cavitated_pores() const;  // pores holding vapour
  double void_volume() const;           // sum_i V_i, m^3 (the void inside the walls)
  double storage_volume() const;        // sum_i S_i, m^3
  double mean_pressure() const;         // storage-weighted mean of u, Pa (absolute)
  double min_pressure() const;          // Pa
  double max_pressure() const;          // Pa
  const std::array<double, kWallCount>& drain_flow() const { return drain_flow_; }          // m^3/s
  const std::array<double, kWallCount>& drained_volume() const { return drained_volume_; }  // m^3
  long steps_since_remesh() const { return steps_since_remesh_; }
  const SolveReport& last_solve() const { return last_solve_; }
  const RemeshReport& last_remesh() const { return last_remesh_; }

  // Read access for dumps, tests and measurements.
  const PoreMesh& mesh() const { return mesh_; }
  // The mesh vertices at the particles' and walls' current positions.
  std::vector<Vec2> vertex_positions(const Particles& particles, const Walls& walls) const;
  // Steps at which the turnover guard could not exclude a turned-over pore, so that the exact
  // test ran (and, when it found none, the guard was renewed at the current positions).
  long turnover_checks() const { return turnover_checks_; }
  const VolumeGradient& gradient() const { return gradient_; }
  std::size_t particle_count() const { return particle_count_; }  // of the gradient
  const std::vector<double>& pressure() const { return pressure_; }
  const std::vector<double>& volume() const { return volume_; }    // rate-form V_i (m^3)
  const std::vector<double>& storage() const { return storage_; }  // S_i (m^3)
  // Phi_i (m^3): each pore's vapour; empty without cavitation.
  const std::vector<double>& vapour() const { return vapour_; }
  const FlowLinks& links() const { return solver_.links(); }
  // Every pipe's conductance (mesh().pipes' order) and every wall face's, open or not
  // (mesh().wall_faces' order), m^3/(Pa s), as the last remesh set them.
  const std::vector<double>& pipe_conductances() const { return pipe_conductance_; }
  const std::vector<double>& face_conductances() const { return face_conductance_; }
  const PressureSolver& solver() const { return solver_; }

  // Imposes pressures (tests, restarts): one value per pore.
  void set_pressure(const std::vector<double>& u);

  // Everything a restart needs to continue bit-identically, particles referred to by id (so it
  // does not matter how the particles are sorted when it is read back).
  struct State;
  State state(const Particles& particles) const;
  static PoreNetwork from_state(const State& state, const Particles& particles, const Walls& walls);

private:
  void set_links();
  std::vector<double> step_compliance(double dt) const;
  // From sum_i S_i and the sums of S_i u_i and S_i (mean_pressure and add_loads).
  std::array<double, kWallCount> sealed_stiffness_of(double storage) const;
  double mean_pressure_of(double storage_pressure, double storage) const;
  void set_storage();
  // The gradient of a remesh or a restart, for `particle_count` particles, and its wall sums.
  void set_gradient(VolumeGradient gradient, std::size_t particle_count);

  PoreNetworkSettings settings_;
  PoreMesh mesh_;
  TurnoverGuard guard_;  // of the last remesh, restart or renewal (pore_mesh.hpp)
  long turnover_checks_ = 0;
  VolumeGradient gradient_;
  std::size_t particle_count_ = 0;  // of the last remesh (the gradient's particle indices)
  // Per wall side: sum_i dV_i/d(wall position), fixed between remeshes (sealed_wall_stiffness).
  std::array<double, kWallCount> wall_gradient_sum_{};
  std::vector<double> floor_;                                // F_i
  std::vector<double> volume_;                               // V_i, rate form
  std::vector<double> storage_;                              // S_i = max(V_i, F_i)
  std::vector<double> pressure_;                             // u_i, absolute (Pa)
  std::vector<double> vapour_;                               // Phi_i (cavitation only)
  std::vector<double> pipe_conductance_, face_conductance_;  // per pipe, per wall face
  std::array<Drain, kWallCount> drains_{};
  bool drains_changed_ = false;
  std::array<double, kWallCount> drain_flow_{};
  std::array<double, kWallCount> drained_volume_{};
  PressureSolver solver_;
  WallDrift wall_drift_;
  SolveReport last_solve_;
  RemeshReport last_remesh_;
  long steps_since_remesh_ = 0;
  // Work vectors.
  std::vector<double> next_volume_, next_storage_, next_vapour_;
};

struct PoreNetwork::State {
  PoreNetworkSettings settings;
  // Mesh: vertices (particle id > 0 or 0 for a wall point), triangles, wall segments, spacing.
  std::vector<int> vertex_particle_id;
  std::vector<MeshVertex> vertices;  // particle index ignored; restored from the id
  std::vector<std::array<int, 3>> triangles;
  std::array<int, kWallCount> wall_segments{};
  double spacing = 0.0;
  // Gradient rows with particle ids, and the pore data of the last remesh.
  std::vector<int> row_begin, row_particle_id, wall_begin, wall_side;
  std::vector<Vec2> d_position;
  std::vector<double> d_angle, d_wall;
  std::vector<double> floor, pipe_conductance, face_conductance;
  // Pore state.
  std::vector<double> volume, pressure;
  std::vector<double> vapour;  // empty without cavitation
  std::array<Drain, kWallCount> drains{};
  std::array<double, kWallCount> drain_flow{}, drained_volume{};
  long steps_since_remesh = 0;
  // WallDrift, grains by particle id.
  std::array<double, kWallCount> drift_walls{};
  std::array<int, 4> drift_corner_pore{{-1, -1, -1, -1}};
  std::array<double, 4> drift_corner_applied{};
  // Solver: the kept factor's storage volumes (empty: renewed at the next step) and the last
  // increment (the next step's first guess).
  std::vector<double> factor_volumes, solver_increment;
  double factor_kw = 0.0, factor_dt = 0.0;
  std::vector<char> factor_held;  // with cavitation: the pores the factor holds at PV
};

}  // namespace polydem
