// Measurements of the pore network (src/fluid/) on a real packing, for choosing how the step loop
// will drive it: cost of the per-step path and of a remesh, the rate form's volume drift against
// the remesh interval, the pressure solver's iterations, and the stiffness the water adds.
//
//   build/bench/bench_fluid --restart FILE [--steps S] [--remesh N] [--solver kept|cholesky]
//                           [--kw KW] [--rate R] [--tolerance PA] [--stiffness]
//
// FILE is a restart of a consolidated sample (write_restart, or polydem_bench --tile). The DEM
// runs drained steps (the network does not push back): top and bottom walls close at axial
// strain rate R (default 1/s, the study's), the side walls stay. After each step the network
// follows the motion (PoreNetwork::advance with the velocities of the drift, then the forces as
// the step loop will ask for them); every N steps (default 100) and when a pore turns over it
// remeshes. The particles' storage sort is followed (PoreNetwork::permute_particles). Run under
//   valgrind --tool=callgrind build/bench/bench_fluid ...
// and read the inclusive instruction counts of Simulation::run (the drained DEM steps),
// PoreNetwork::advance, PoreNetwork::add_particle_forces and PoreNetwork::remesh.
// --stiffness: the water's stiffness per particle, exact (fluid/pore_stiffness.hpp) and the
// estimate, against the contact stiffness, and the time step they allow.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fluid/pore_network.hpp"
#include "fluid/pore_stiffness.hpp"
#include "io/restart.hpp"
#include "sim/component.hpp"
#include "sim/simulation.hpp"
#include "util/log.hpp"

using namespace polydem;

namespace {

struct Options {
  std::string restart;
  long steps = 1000;
  long remesh = 100;
  SolverKind solver = SolverKind::kKeptFactor;
  double kw = 2.2e9;
  double rate = 1.0;
  double tolerance = 0.1;
  bool stiffness = false;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    const char* value = k + 1 < argc ? argv[k + 1] : nullptr;
    if (a == "--stiffness") {
      o.stiffness = true;
      continue;
    }
    if (value == nullptr) break;
    ++k;
    if (a == "--restart")
      o.restart = value;
    else if (a == "--steps")
      o.steps = std::atol(value);
    else if (a == "--remesh")
      o.remesh = std::atol(value);
    else if (a == "--kw")
      o.kw = std::atof(value);
    else if (a == "--tolerance")
      o.tolerance = std::atof(value);
    else if (a == "--rate")
      o.rate = std::atof(value);
    else if (a == "--solver")
      o.solver = std::strcmp(value, "cholesky") ? SolverKind::kKeptFactor : SolverKind::kCholesky;
  }
  if (o.restart.empty()) {
    std::fprintf(stderr,
                 "usage: bench_fluid --restart FILE [--steps S] [--remesh N] "
                 "[--solver kept|cholesky] [--kw KW] [--rate R] [--stiffness]\n");
    std::exit(1);
  }
  return o;
}

// The storage order after a sort: order[k] = old index of the particle now at k.
bool follow_sort(const Simulation& sim, std::vector<int>& ids, PoreNetwork& net) {
  if (ids == sim.particles().id) return false;
  std::vector<int> old_index(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) old_index[ids[i] - 1] = static_cast<int>(i);
  std::vector<int> order(ids.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = old_index[sim.particles().id[k] - 1];
  net.permute_particles(order);
  ids = sim.particles().id;
  return true;
}

// The network's forces as the step loop will ask for them (results unused: the DEM is drained).
void forces(const PoreNetwork& net, std::vector<Vec2>& force, std::vector<double>& torque) {
  std::fill(force.begin(), force.end(), Vec2{});
  std::fill(torque.begin(), torque.end(), 0.0);
  net.add_particle_forces(force.data(), torque.data());
  const auto walls = net.wall_forces();
  if (!std::isfinite(walls[0])) std::abort();
}

// The network following the drained DEM: at the end of each step (after the drift) the rate
// form and the solve, a remesh every `remesh` steps or when a pore turns over, then the forces
// as the step loop will ask for them.
class FollowNetwork : public Stage {
public:
  FollowNetwork(PoreNetwork& net, long remesh, std::size_t n, std::vector<int> ids)
      : net_(net), remesh_(remesh), ids_(std::move(ids)), force_(n), torque_(n) {}
  std::string name() const override { return "follow"; }
  void end_of_step(Simulation& sim) override {
    if (follow_sort(sim, ids_, net_)) ++sorts;
    if (!(dt_ > 0.0)) dt_ = sim.timestep();  // auto: recomputed at each call; fixed in a run
    const bool inverted = net_.advance(sim.particles(), sim.walls(), dt_);
    iterations += net_.last_solve().iterations;
    factorisations += net_.last_solve().factorised;
    if (inverted || net_.steps_since_remesh() >= remesh_) {
      inversions += inverted;
      net_.remesh(sim.particles(), sim.walls());
      ++remeshes;
      const RemeshReport& r = net_.last_remesh();
      max_drift = std::max(max_drift, r.max_volume_drift);
      rms_drift = std::max(rms_drift, r.rms_volume_drift);
      max_shift = std::max(max_shift, std::fabs(r.pressure_shift));
      if (std::getenv("BENCH_FLUID_VERBOSE"))
        std::printf(
            "remesh at step %ld: shift %.4g Pa, drift max %.3g rms %.3g, %d pores remapped\n",
            sim.step(), r.pressure_shift, r.max_volume_drift, r.rms_volume_drift,
            r.remap.changed_new);
    }
    forces(net_, force_, torque_);
  }
  long iterations = 0, factorisations = 0, remeshes = 0, inversions = 0, sorts = 0;
  double max_drift = 0.0, rms_drift = 0.0, max_shift = 0.0;

private:
  PoreNetwork& net_;
  long remesh_;
  double dt_ = 0.0;
  std::vector<int> ids_;
  std::vector<Vec2> force_;
  std::vector<double> torque_;
};

void stiffness_report(const Simulation& sim, const PoreNetwork& net) {
  const Particles& p = sim.particles();
  double kn = 0.0;
  for (const Material& m : sim.materials()) kn = std::max(kn, m.kn);
  const double dt0 = sim.timestep();
  std::printf("contact stiffness kn %.3g N/m, drained time step %.4g s (safety %.2g)\n", kn, dt0,
              sim.timestep_safety());
  std::vector<int> all(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) all[i] = static_cast<int>(i);
  // The time step that the contact stiffness and the water together allow, at a trial dt:
  // safety * 2 min_p sqrt(m_p / (kn + k_p(dt))), and the rotational analogue.
  // water_safety: the fraction of the stability limit 2 sqrt(m / (kn + k_f)) kept (the contacts
  // keep sim.timestep_safety() of theirs, for accuracy).
  auto allowed = [&](double dt, bool exact, double water_safety, double* ratio_max,
                     double* ratio_median) {
    std::vector<double> k(p.size()), kr(p.size());
    if (exact) {
      const auto s = exact_added_stiffness(net, dt, all, true);
      for (std::size_t i = 0; i < p.size(); ++i) {
        k[i] = s[i].largest_translation();
        kr[i] = s[i].angle;
      }
    } else {
      net.added_stiffness(dt, k, kr);
    }
    double contact = INFINITY, water = INFINITY;
    std::vector<double> ratio(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double r = p.radius[i];
      contact =
          std::min({contact, std::sqrt(p.mass[i] / kn), std::sqrt(p.inertia[i] / (kn * r * r))});
      water = std::min({water, std::sqrt(p.mass[i] / (kn + k[i])),
                        std::sqrt(p.inertia[i] / (kn * r * r + kr[i]))});
      ratio[i] = k[i] / kn;
    }
    std::sort(ratio.begin(), ratio.end());
    if (ratio_max) *ratio_max = ratio.back();
    if (ratio_median) *ratio_median = ratio[ratio.size() / 2];
    return std::min(sim.timestep_safety() * 2.0 * contact, water_safety * 2.0 * water);
  };
  const double safety = sim.timestep_safety();
  {
    const auto none = exact_added_stiffness(net, dt0, all, false);
    std::vector<double> r;
    for (const auto& s : none) r.push_back(s.largest_translation() / kn);
    std::sort(r.begin(), r.end());
    std::printf("water alone (no flow): k_f / kn median %.3g, 90%% %.3g, max %.3g\n",
                r[r.size() / 2], r[r.size() * 9 / 10], r.back());
  }
  for (double dt : {dt0, dt0 / 2, dt0 / 4, dt0 / 8, dt0 / 16}) {
    double max_exact, median_exact, max_estimate, median_estimate;
    const double a_exact = allowed(dt, true, safety, &max_exact, &median_exact);
    const double a_estimate = allowed(dt, false, safety, &max_estimate, &median_estimate);
    std::printf(
        "dt %.4g s: with flow k_f / kn median %.3g max %.3g (estimate median %.3g max %.3g);"
        " allowed dt %.4g s (estimate %.4g s)\n",
        dt, median_exact, max_exact, median_estimate, max_estimate, a_exact, a_estimate);
  }
  // Fixed points dt = allowed(dt), from the drained step down.
  auto fixed_point = [&](bool exact, double water_safety) {
    double dt = dt0;
    for (int k = 0; k < 40; ++k) {
      const double next = std::min(dt0, allowed(dt, exact, water_safety, nullptr, nullptr));
      if (std::fabs(next - dt) < 1e-3 * dt) return next;
      dt = next;
    }
    return dt;
  };
  for (double water_safety : {safety, 0.3, 0.5}) {
    const double exact = fixed_point(true, water_safety),
                 estimate = fixed_point(false, water_safety);
    std::printf(
        "time step with the water, %.2g of its stability limit: %.4g s = drained / %.3g "
        "(estimate: %.4g s = drained / %.3g)\n",
        water_safety, exact, dt0 / exact, estimate, dt0 / estimate);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  read_restart(sim, o.restart);
  PoreNetworkSettings settings;
  settings.kw = o.kw;
  settings.thickness = sim.thickness();
  settings.solver = o.solver;
  settings.tolerance = o.tolerance;
  PoreNetwork net(settings);
  net.start(sim.particles(), sim.shapes(), sim.walls());
  std::printf("particles %zu, pores %zu, pipes %zu, wall faces %zu, spacing %.4g m\n",
              sim.particles().size(), net.pore_count(), net.mesh().pipes.size(),
              net.mesh().wall_faces.size(), net.settings().spacing);
  if (o.stiffness) {
    stiffness_report(sim, net);
    return 0;
  }
  const double v = 0.5 * o.rate * sim.walls().height();
  sim.modify_walls([&](Walls& w) { w.velocity = {0.0, 0.0, v, -v}; });
  FollowNetwork follow(net, o.remesh, sim.particles().size(), sim.particles().id);
  const double w0 = net.water();
  sim.run(o.steps, &follow);
  const double dt = sim.timestep();
  const long iterations = follow.iterations, factorisations = follow.factorisations;
  const long remeshes = follow.remeshes, inversions = follow.inversions, sorts = follow.sorts;
  const double max_drift = follow.max_drift, rms_drift = follow.rms_drift;
  const double max_shift = follow.max_shift;
  std::printf(
      "steps %ld (dt %.4g s, axial rate %g /s), remeshes %ld (%ld for a turned-over pore), "
      "storage sorts %ld\n",
      o.steps, dt, o.rate, remeshes, inversions, sorts);
  std::printf("solver %s: %.3f iterations per step, %ld factorisations\n",
              o.solver == SolverKind::kCholesky ? "cholesky" : "cg",
              static_cast<double>(iterations) / o.steps, factorisations);
  std::printf(
      "remesh drift of the rate form: max %.3g, worst rms %.3g (void fraction); largest "
      "uniform pressure shift %.3g Pa\n",
      max_drift, rms_drift, max_shift);
  std::printf("mean u %.6g Pa, min %.6g, max %.6g; water relative change %.3g\n",
              net.mean_pressure(), net.min_pressure(), net.max_pressure(), (net.water() - w0) / w0);
  return 0;
}
