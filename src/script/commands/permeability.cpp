// permeability [target K]: the pore network's Darcy permeability in x and y, the hydraulic
// conductivity for water, and the pipe diameter that gives a target conductivity
// (manual/commands/permeability.md).
#include "fluid/permeability.hpp"

#include <memory>
#include <optional>
#include <sstream>

#include "fluid/pore_network.hpp"
#include "script/args.hpp"
#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem::script {

namespace {

constexpr const char* kUsage = "permeability [target K]";
// The hydraulic conductivities a target may ask for (m/s): from clays (1e-11) to gravels (1),
// with room on both sides.
constexpr double kMinTarget = 1e-15, kMaxTarget = 1e3;

void permeability_command(Context& ctx, const Args& args) {
  const Keywords kw(args, 0, {{"target", 1}});
  std::optional<double> target;
  if (kw.has("target")) {
    target = kw.number("target", 0.0);
    if (!(*target >= kMinTarget && *target <= kMaxTarget)) {
      std::ostringstream os;
      os << "target (a hydraulic conductivity, m/s) must be in [" << kMinTarget << ", "
         << kMaxTarget << "], got " << kw.word("target", "");
      throw Error(os.str());
    }
  }
  Simulation& sim = ctx.sim;
  // The running cylinder shear's network, or one made now, as a shear would make it, from the
  // water of the last `undrained cylinder` (the defaults without one) and dropped afterwards.
  const PorePressure* water = sim.find_force<PorePressure>();
  std::unique_ptr<PoreNetwork> made;
  const PoreNetwork* network = nullptr;
  if (water) {
    network = &water->network();
  } else {
    require_sample(sim, "permeability");
    PoreNetworkSettings settings = sim.lab().cylinder;
    settings.thickness = sim.thickness();
    sim.update_outlines();
    made = std::make_unique<PoreNetwork>(settings);
    made->start(sim.particles(), sim.shapes(), sim.walls());
    network = made.get();
  }
  const PoreNetworkSettings& c = network->settings();
  const Permeability k = network_permeability(*network, sim.walls());
  const double mean_k = k.mean();
  std::ostringstream os;
  os << "permeability of the " << (water ? "running" : "current sample's") << " pore network ("
     << network->pore_count() << " pores, " << pipe_model_name(c.pipes) << " pipes of "
     << c.diameter << " m): kx " << k.kx << " m^2, ky " << k.ky
     << " m^2; hydraulic conductivity for water Kx " << hydraulic_conductivity(k.kx) << " m/s, Ky "
     << hydraulic_conductivity(k.ky) << " m/s";
  ctx.log.line(os.str());
  if (target) {
    const double target_k = *target * kWaterViscosity / (kWaterDensity * kStandardGravity);
    std::ostringstream t;
    t << "permeability: pipes of " << diameter_for_permeability(c.diameter, mean_k, target_k)
      << " m give K " << *target << " m/s (k " << target_k << " m^2, the mean of x and y)";
    ctx.log.line(t.str());
  }
}

}  // namespace

void register_command_permeability(Registry& registry) {
  registry.add({"permeability",
                "the pore network's Darcy permeability in x and y, and the pipes for a target",
                permeability_command});
}

}  // namespace polydem::script
