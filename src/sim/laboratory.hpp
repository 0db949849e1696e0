#pragma once
// The biaxial laboratory: what the lab remembers between commands (consolidation pressure,
// drainage mode, the reference state of the current shear) and the two stages that drive the
// walls, isotropic consolidation and axial shear. The stages do O(1) work per step (walls
// only); anything over particles or contacts runs only every `check_every` steps.
#include <array>
#include <cstddef>
#include <functional>
#include <string>

#include "boundary/servo.hpp"
#include "fluid/pore_network.hpp"
#include "sim/component.hpp"
#include "sim/stress_path.hpp"

namespace polydem {

class Simulation;

// Drainage mode of a shear: drained, undrained by constant volume, or undrained by the
// cylinder method (a pore network of compressible water, manual/physics.md, Pore network).
enum class Drainage { Drained, ConstantVolume, Cylinder };
const char* drainage_name(Drainage d);

// The stress path of a shear (sim/stress_path.hpp): axial compression at a constant lateral
// stress (or the drainage's lateral rule), axial extension (the axial faces move apart at the
// rate, the lateral rule as in compression), or compression at a constant mean stress
// p = (s_axial + s_lateral)/2 (drained: the lateral target 2 p0 - s_axial).
enum class ShearPath { Compression, Extension, ConstantMean };
const char* shear_path_name(ShearPath path);  // "compression", "extension", "constant_p"
// The path of a name; false for an unknown one.
bool shear_path_from_name(const std::string& name, ShearPath& path);

// The consolidation paths: both axes at P; the axial one at P with the lateral faces still
// (zero lateral strain, K0); the axial one at P with the lateral stress at K times the axial.
enum class ConsolidationPath { Isotropic, K0, Ratio };
// A held stress ratio s3/s1: in (0, 1] (the axial stress the major one). Empty when it is.
std::string stress_ratio_problem(double ratio);

// ---- cyclic loading (sim/cyclic_stage.cpp) ----

// What a cyclic test remembers (Laboratory::cyclic): all of it state, saved in restarts.
struct CyclicRecord {
  bool running = false;            // a cyclic test has started and not ended
  bool strain_controlled = false;  // ea = A sin(2 pi t / T); else q = q_mean + q_amp sin(...)
  double q_mean = 0.0;             // Pa
  double q_amp = 0.0;              // Pa (csr CSR: 2 CSR p'0)
  double strain_amp = 0.0;         // A
  double period = 0.0;             // T (s)
  long cycles = 0;                 // N
  double ru_limit = 0.0;           // u / s3'0 of the criterion; 0: none
  double da_limit = 0.0;           // double-amplitude axial strain of the criterion; 0: none
  double start_time = 0.0;         // the simulation time at the start (s)
  double mean_stress0 = 0.0;       // p'0 = (wxx + wyy)/2 at the start (Pa)
  double max_speed = -1.0;         // vmax of the axial servo (m/s); <= 0: the default cap
  double max_inertial = 0.0;       // inertial I of the axial servo; 0: none
  double speed_cap = 0.0;          // the axial servo's cap in force under it (m/s); 0: none yet
  double axial_integral = 0.0;     // the axial servo's integral term (Pa)
  long extremes_cycle = -1;        // the cycle ea_min and ea_max are of
  double ea_min = 0.0, ea_max = 0.0;
  double cycles_to_criterion = 0.0;  // the cycle count at which the criterion was reached; 0: not
  int criterion = 0;                 // 0 none, 1 u / s3'0, 2 double-amplitude strain
};

// Lab state. Every field is state: a restart must save and restore all of them.
struct Laboratory {
  Drainage drainage = Drainage::Drained;  // mode for the next shear (`drained`, `undrained`)
  double consolidation_pressure = -1.0;   // Pa, of the last `consolidate`; < 0: none yet
  // s3/s1 the last `consolidate` ended at: 1 isotropic, K of `ratio K`, the measured K0 of
  // `k0`. A drained shear's default lateral stress is consolidation_ratio * P.
  double consolidation_ratio = 1.0;

  // The current or last shear. Strains are measured from height0/width0/area0.
  bool sheared = false;  // a shear has started since the walls were made
  // A shear has started and not ended: set by the shear stage's setup, cleared when its last
  // step reaches the target strain (with the end record below) and when its run ends. So the
  // state after any step is one a restart reads back: a shear is running or it has ended.
  bool shearing = false;
  Drainage shear_drainage = Drainage::Drained;
  ShearPath shear_path = ShearPath::Compression;
  // The mean wall stress (s_axial + s_lateral)/2 at the start of a constant_p shear (Pa).
  double mean_stress0 = 0.0;
  double shear_rate = 0.0;  // axial strain rate R (1/s)
  // `inertial I` of the shear: the axial rate is capped so that the inertial number stays at
  // I (0: no cap); and the axial strain rate in force (1/s): R, or less under the cap.
  double shear_max_inertial = 0.0;
  double axial_rate = 0.0;
  double shear_strain = 0.0;      // target axial strain S of the shear
  double shear_max_speed = -1.0;  // `vmax` of the shear (m/s); <= 0: the default cap
  double sigma3 = 0.0;            // lateral target stress of a drained shear (Pa)
  double height0 = 0.0;           // H0, W0, A0 at the start of the shear (m, m, m^2)
  double width0 = 0.0;
  double area0 = 0.0;
  double lateral_stress0 = 0.0;  // s3' (lateral wall stress) at the start (Pa)
  double servo_integral = 0.0;   // integral term of the lateral servo (Pa, boundary/servo.hpp)
  // Where the last shear ended at its target strain, for `shear resume strain S`: the walls'
  // height and width (m; 0 while a shear runs and before one has ended) and the velocities its
  // last step gave the walls before they stopped (m/s).
  double shear_end_height = 0.0;
  double shear_end_width = 0.0;
  std::array<double, kWallCount> shear_end_velocity{};
  // Of the last `undrained cylinder` (fluid/pore_network.hpp): the water of the next cylinder
  // shear (its kw, viscosity, diameter, u0 and remesh interval; the rest is the network's).
  PoreNetworkSettings cylinder;
  // The walls' reservoirs (`drain WALL pressure P | none`), applied to the pore network.
  std::array<Drain, kWallCount> drains{};
  // The current or last cyclic test (`cyclic`); its strains and u use the reference state above.
  CyclicRecord cyclic;
};

// Throws polydem::Error when there is no box (`what`, "the void ratio", needs one), or, for a
// sample, no box or no particles (`what`, "consolidate", "shear", needs both).
void require_box(const Simulation& sim, const char* what);
void require_sample(const Simulation& sim, const char* what);

// Mean particle size d: mean equivalent-disk diameter 2 sqrt(A/pi) of the particles (m);
// 0 without particles (core/particles.hpp).
double mean_particle_size(const Simulation& sim);

// Sum of the particles' shape areas As (m^2).
double solid_area(const Simulation& sim);

// Density of the grains' solid, their total mass over their area times the thickness (kg/m^3);
// 0 without particles.
double grain_density(const Simulation& sim);

// Normal stiffness (N/m) the servo assumes per contact: the walls' kn, or the largest material
// kn, through the normal law's effective stiffness at the mean particle size.
double servo_stiffness(const Simulation& sim);

// Servo cap: `max_speed` when positive, else kDefaultServoStepFraction * d / dt.
double servo_max_speed(const Simulation& sim, double max_speed, double dt);

// The servo settings of a stage at the current state: the time step, the stiffness, whether the
// contacts have dashpots, the cap.
ServoSettings make_servo(const Simulation& sim, double alpha, double max_speed);

// Steps a consolidated sample is held with the walls still before it counts as converged.
constexpr long kDefaultConsolidationHold = 5000;

struct ConsolidationOptions {
  double pressure = 0.0;  // target isotropic (or, on the other paths, axial) stress P (Pa)
  ConsolidationPath path = ConsolidationPath::Isotropic;
  double ratio = 1.0;       // K of ConsolidationPath::Ratio
  double tolerance = 0.01;  // |sigma_pair - P| <= tolerance * P on both pairs
  double ufr_limit = 0.01;  // unbalanced force ratio below this
  int checks_needed = 3;    // consecutive passing checks
  long check_every = 100;   // steps between checks
  // Steps the walls are then held still while every check must keep passing (0: no hold).
  long hold_steps = kDefaultConsolidationHold;
  double alpha = kDefaultServoAlpha;
  double max_speed = -1.0;  // m/s; <= 0: the default cap
};

// Consolidation: isotropic, both pairs servo at P; K0, the axial pair servo at P with the
// lateral faces still; ratio, the axial pair at P and the lateral at K times the axial stress
// (sim/stress_path.hpp). It goes on until the stresses are within the tolerance (isotropic:
// both at P; K0: the axial; ratio: the axial at P and s3/s1 within tolerance * K of K)
// and the unbalanced force ratio below its limit on `checks_needed` consecutive checks; then
// the walls stop and are held still for `hold_steps` steps, during which every check must still
// pass (a sample that is still moving, or walls that were still pushing, relaxes out of the
// tolerance once they stop: the servo then resumes and the stage starts over). Converged at
// the end of a hold: the sample is in equilibrium at P with the walls at rest.
// The unbalanced force ratio is a measurement of the analysis layer: it is passed in.
class ConsolidationStage : public Stage {
public:
  using Measure = std::function<double(const Simulation&)>;
  ConsolidationStage(ConsolidationOptions options, Measure unbalanced_force_ratio);

  std::string name() const override { return "consolidate"; }
  void setup(Simulation& sim) override;
  void end_of_step(Simulation& sim) override;
  bool finished(const Simulation&) const override { return converged_; }
  // Follows what the stage waits for: the stresses, then the unbalanced force ratio (on a log
  // scale), then the hold.
  double progress(const Simulation& sim) const override;

  bool converged() const { return converged_; }
  bool holding() const { return hold_start_ >= 0; }
  // Times the hold failed and the servo resumed.
  int restarts() const { return restarts_; }
  // "wall stresses 199.1e3 / 201.3e3 Pa (target 200e3 +- 1%), unbalanced force ratio 0.02";
  // K0 and ratio paths add "s3/s1 K0 0.52" or "s3/s1 0.5 (target 0.5 +- 1%)".
  std::string report(const Simulation& sim) const;
  double max_speed() const { return servo_.max_speed; }
  // The lateral over the axial wall stress now (0 without an axial stress).
  static double stress_ratio(const Simulation& sim);

private:
  bool stresses_within_tolerance(const Simulation& sim) const;
  ConsolidationOptions options_;
  std::array<AxisControl, 2> axes_;  // the control of the x and y pairs
  Measure ufr_;
  ServoSettings servo_;
  int passed_ = 0;
  long hold_start_ = -1;  // step the hold began; < 0: servo running
  int restarts_ = 0;
  bool converged_ = false;
  double last_ufr_ = -1.0;
  double first_ufr_ = -1.0;  // the first check's, for progress
};

// Integral time of the lateral servo of a drained shear, in steps.
constexpr long kShearServoIntegralSteps = 1000;
// The inertial cap of a shear (`shear ... inertial I`) sets the axial rate every this many
// steps, from the particles' mean stress (an O(contacts) sum; a stage's per-step work is O(1)).
constexpr long kInertialCheckEvery = 100;
// ... but never below this fraction of R: a sample that has lost every contact (p' = 0) would
// otherwise stop shearing.
constexpr double kInertialRateFloor = 0.01;

struct ShearOptions {
  double rate = 0.0;    // axial strain rate R (1/s) on the initial height
  double strain = 0.0;  // final axial strain S
  Drainage drainage = Drainage::Drained;
  ShearPath path = ShearPath::Compression;
  double sigma3 = 0.0;  // lateral stress of a drained shear (Pa)
  double alpha = kDefaultServoAlpha;
  double max_speed = -1.0;  // lateral servo cap (m/s); <= 0: the default cap
  // Cap on the inertial number I = rate d sqrt(rho / p'): the axial rate is
  // min(R, I sqrt(p' / rho) / d), at least kInertialRateFloor R; 0: no cap, the rate is R.
  double max_inertial = 0.0;
  // Continue the shear recorded in sim.lab (from a checkpoint written during it) to its target:
  // the reference state and the wall velocities are those saved, not new ones.
  bool resume = false;
  // With resume: the shear had ended (its walls stopped), and goes on to a larger strain; its
  // walls start with the velocities its last step gave them (prepare_shear).
  bool resume_ended = false;
};

// Axial strain of the walls since the start of the last shear, (H0 - H) / H0; 0 before any
// (negative in extension).
double shear_axial_strain(const Simulation& sim);
// How far the last shear has gone along its path: the axial strain, its magnitude in extension.
double shear_path_strain(const Simulation& sim);

// The axial strain rate in force (1/s, negative in extension): that of the shear stage that
// runs (also on the step that ends it, whose thermo row and dumps show the rate the step was
// sheared at) or of a shear saved while it ran; 0 otherwise.
double axial_rate_in_force(const Simulation& sim);

// The options of the shear recorded in sim.lab(), for `shear resume`: to its target, or with
// strain > 0 to that axial strain (also for a shear that has ended, as long as the walls have
// not moved since). Throws polydem::Error when there is no shear to continue.
ShearOptions resume_options(const Simulation& sim, double strain = 0.0);

// Axial shear: top and bottom walls move towards each other at R * H0 / 2 each (so the axial
// strain ea = (H0 - H)/H0 grows as R t) until ea >= S. Lateral walls: drained, servo at
// sigma3; constant volume, moved each step so that W * H stays A0; cylinder, servo of the total
// stress (contacts plus pore water) at its value at the start (sim.lab().sigma3), with the water's
// stiffness in the gain. setup() records the reference state in sim.lab() and sets
// sim.lab().shearing. A cylinder shear needs the pore network (prepare_shear).
// What a shear needs before its steps are counted: for the cylinder method the pore network
// (started at the current state, every pore at u0, when there is none yet or the shear is not
// resumed; the water then changes the time step). Removes a network left by an earlier cylinder
// shear when this one is drained or at constant volume. Returns a warning (empty if none) when
// the water shortens the time step, or when a fixed step is longer than the water allows; the
// caller shows it.
std::string prepare_shear(Simulation& sim, const ShearOptions& options);

// A cylinder shear refuses a sample whose void is less than this fraction of its box
// (prepare_shear): there is no water to speak of, and its time step would vanish.
constexpr double kMinCylinderPorosity = 1e-3;

// The drainage of the next shear (`drained`, `undrained`) and its water, in sim.lab(). A pore
// network left by a cylinder shear stays only when it is the water now asked for (a deck that
// repeats its `undrained cylinder` line before `shear resume`); otherwise it is discarded, so that
// what exists agrees with what the laboratory records, and a running cylinder shear so recorded is
// over (Simulation::discard_geometry_terms says the same of new walls or particles).
void set_drainage(Simulation& sim, Drainage drainage, const PoreNetworkSettings& water);

// The inertial cap reads the particles' mean effective stress p' (Love-Weber, Pa), a measurement
// of the analysis layer: it is passed in, and needed only with max_inertial > 0.
class ShearStage : public Stage {
public:
  using Measure = std::function<double(const Simulation&)>;
  explicit ShearStage(ShearOptions options, Measure mean_stress = {});

  std::string name() const override { return "shear"; }
  void setup(Simulation& sim) override;
  void end_of_step(Simulation& sim) override;
  bool finished(const Simulation& sim) const override;
  double progress(const Simulation& sim) const override;
  // The strain still to go at the axial rate in force (the cap's last check) over the time step.
  double steps_left(const Simulation& sim) const override;

  // The inertial cap over this run of the stage: the lowest axial rate it set (1/s; R when it
  // never bound), and at how many of its checks it held the rate below R, or at the floor.
  double lowest_rate() const { return lowest_rate_; }
  long cap_checks() const { return cap_checks_; }
  long capped_checks() const { return capped_checks_; }
  long floor_checks() const { return floor_checks_; }

private:
  void set_wall_velocities(Simulation& sim);
  // The axial rate the cap allows in the current state (R without a cap).
  double capped_rate(const Simulation& sim);
  // The warning of the first check of the run at which the cap holds the rate at its floor.
  void warn_floor(const Simulation& sim, double mean_stress) const;
  ShearOptions options_;
  Measure mean_stress_;
  ServoSettings servo_;
  double particle_size_ = 0.0;  // d and rho of the sample (fixed while it shears)
  double density_ = 0.0;
  double lowest_rate_ = 0.0;
  long cap_checks_ = 0;
  long capped_checks_ = 0;
  long floor_checks_ = 0;
};

// The lateral faces of a shear or a cyclic test for the next step, by the drainage mode (after
// the axial faces' velocity is set: constant volume keeps the area of the next step): drained, the
// servo at the path's target (sigma3, or 2 p0 - s_axial on constant_p); constant volume, the
// constant-area rule (with cavitation's cap); cylinder, the total lateral stress of the start.
void drive_lateral(Simulation& sim, Drainage drainage, ServoSettings& servo);

struct CyclicOptions {
  bool strain_controlled = false;
  double q_mean = 0.0;      // Pa
  double q_amp = 0.0;       // Pa; or from csr
  double csr = 0.0;         // > 0: q_amp = 2 csr p'0 at the start
  double strain_amp = 0.0;  // A of a strain-controlled test
  double period = 0.0;      // T (s)
  long cycles = 20;         // N
  double ru_limit = 0.95;   // u / s3'0; 0: none
  double da_limit = 0.05;   // double-amplitude axial strain; 0: none
  Drainage drainage = Drainage::Drained;
  double sigma3 = 0.0;  // drained lateral stress (Pa)
  double alpha = kDefaultServoAlpha;
  double max_speed = -1.0;  // axial servo cap (m/s); <= 0: the default
  double max_inertial = 0.0;
  bool resume = false;  // continue the test recorded in sim.lab().cyclic
};
// The problem with a set of options, empty when none.
std::string cyclic_options_problem(const CyclicOptions& options);
// The options a cyclic record holds (the loading, its limits and caps; drainage, sigma3 and resume
// as defaulted), for `cyclic resume` and the restart reader's checks.
CyclicOptions cyclic_options_of(const CyclicRecord& record);
// The options of the cyclic test recorded in sim.lab() for `cyclic resume`; throws when none runs.
CyclicOptions resume_cyclic_options(const Simulation& sim);
// Cycles since the start of the last cyclic test, (t - t0) / T (0 before one), and the phase in
// the current cycle, its fractional part in [0, 1).
double cycles_done(const Simulation& sim);
double cycle_phase(const Simulation& sim);

// Cyclic loading: the axial faces at q(t) = q_mean + q_amp sin(2 pi t / T) above the lateral
// stress (the servo, coupling Offset) or at ea(t) = A sin(2 pi t / T); the lateral faces by the
// drainage (drive_lateral); until N cycles or a criterion: u / s3'0 >= ru (undrained), or a
// double-amplitude axial strain within a cycle >= da. `inertial I` caps the axial servo's speed
// so that the inertial number stays at I (the particles' mean stress passed in, as the shear's).
class CyclicStage : public Stage {
public:
  using Measure = std::function<double(const Simulation&)>;
  explicit CyclicStage(CyclicOptions options, Measure mean_stress = {});
  std::string name() const override { return "cyclic"; }
  void setup(Simulation& sim) override;
  void end_of_step(Simulation& sim) override;
  bool finished(const Simulation& sim) const override;
  double progress(const Simulation& sim) const override;
  double steps_left(const Simulation& sim) const override;
  std::string progress_note(const Simulation& sim) const override;  // "cycle 3.2 of 20"
  // "undrained constant_volume, q = 0 + 3e4 sin(2 pi t / 0.01) Pa (CSR 0.15): 3.2 cycles; ..."
  std::string report(const Simulation& sim) const;

private:
  void set_wall_velocities(Simulation& sim);
  void update_speed_cap(Simulation& sim);
  CyclicOptions options_;
  Measure mean_stress_;
  ServoSettings servo_;
  double default_cap_ = 0.0;
};

}  // namespace polydem
