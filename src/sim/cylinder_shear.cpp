// What a shear needs before its steps (prepare_shear, sim/laboratory.hpp): for the cylinder
// method the pore network, made along the walls at the current state, and the time step its
// water allows.
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "fluid/drainage.hpp"
#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem {

namespace {
// The flow pressure, as a fraction of the mean effective stress, beyond which the log warns
// (manual/commands/undrained.md, The drainage number: at 0.16 the cylinder method's u was 3 kPa
// from constant volume's at 1% on the 1000-grain dense sample at 200 kPa, at 0.63 12 kPa).
constexpr double kEvenPoresFlowPressure = 0.2;

// The water of a cylinder shear must exist (fluid/pore_network.hpp, water_amount_problem): at the
// back pressure and at every open reservoir's pressure.
void check_water_amount(const Laboratory& lab) {
  std::string problem = water_amount_problem(lab.cylinder.kw, lab.cylinder.u0, "u0");
  for (int side = 0; side < kWallCount && problem.empty(); ++side)
    if (lab.drains[side].open)
      problem = water_amount_problem(lab.cylinder.kw, lab.drains[side].pressure,
                                     "the reservoir pressure");
  if (!problem.empty()) throw Error("undrained cylinder: " + problem);
}

// The void must hold water: in a packing without one (squares on a touching grid) the pores are
// slivers whose stiffness Kw (l t)^2 / V sends the water's time step towards zero (2e-9 s for
// 2.8e-16 m^3 of void in 1e-4 m^3), while the pressures swing by 1e8 Pa. Real packings of
// polygons keep a void of 0.1 of the box or more.
void check_void(const PoreNetwork& network, double box_volume) {
  const double porosity = network.void_volume() / box_volume;
  if (porosity >= kMinCylinderPorosity) return;
  std::ostringstream os;
  os << "undrained cylinder: the sample has no void to hold water: its pores hold "
     << network.void_volume() << " m^3, " << porosity << " of the box (at least "
     << kMinCylinderPorosity
     << " is needed); undrained constant_volume, which needs no water, shears it";
  throw Error(os.str());
}

}  // namespace

void set_drainage(Simulation& sim, Drainage drainage, const PoreNetworkSettings& water) {
  Laboratory& lab = sim.lab();
  lab.drainage = drainage;
  lab.cylinder = water;
  const PorePressure* made = sim.find_force<PorePressure>();
  if (!made) return;
  const PoreNetworkSettings& has = made->network().settings();
  const bool same =
      drainage == Drainage::Cylinder && has.kw == water.kw && has.viscosity == water.viscosity &&
      has.diameter == water.diameter && has.pipes == water.pipes && has.u0 == water.u0 &&
      made->remesh_every() == water.remesh_every &&
      (has.vapour_pressure == water.vapour_pressure || (!has.cavitates() && !water.cavitates()));
  if (same) return;
  sim.remove_force(PorePressure::kKind);
  sim.log().line(std::string("the pore network of the last cylinder shear is discarded: the next "
                             "shear is ") +
                 drainage_name(drainage) +
                 (drainage == Drainage::Cylinder ? " of other water" : ""));
  if (lab.shearing && lab.shear_drainage == Drainage::Cylinder) lab.shearing = false;
  if (lab.cyclic.running && lab.shear_drainage == Drainage::Cylinder) lab.cyclic.running = false;
}

std::string prepare_shear(Simulation& sim, const ShearOptions& options) {
  // Before the run's first force evaluation, which reads the walls' velocities.
  if (options.resume_ended) sim.boundary().set_face_velocities(sim.lab().shear_end_velocity);
  if (options.drainage != Drainage::Cylinder) {
    if (!options.resume) sim.remove_force(PorePressure::kKind);
    return "";
  }
  if (options.resume && sim.find_force<PorePressure>()) return "";
  if (options.resume)
    throw Error(
        "shear resume: there is no pore network for this cylinder shear (the restart file had "
        "none, or the walls, the particles or the water were changed since, which discards it)");
  require_sample(sim, "shear");
  check_water_amount(sim.lab());
  const PoreNetworkSettings& c = sim.lab().cylinder;
  PoreNetworkSettings settings = c;
  settings.thickness = sim.thickness();
  sim.update_outlines();
  auto made = std::make_unique<PorePressure>(settings, c.remesh_every);
  made->start(sim.particles(), sim.shapes(), sim.walls(), sim.lab().drains);
  check_void(made->network(), sim.boundary().area() * settings.thickness);
  PorePressure& water = *made;
  sim.add_force(std::move(made));
  // The water's stiffness may need a shorter step than the contacts' (timestep auto only).
  const double contacts = sim.timestep();
  double bound_at_contacts = 0.0;  // the water's bound at the contacts' step, for the log
  const double limited = water_limited_timestep(sim, water, contacts, &bound_at_contacts);
  {
    std::ostringstream os;
    os << "pore network: " << water.network().pore_count() << " pores, Kw " << c.kw
       << " Pa; the water allows a step of " << bound_at_contacts << " s, the contacts' step is "
       << contacts << " s";
    sim.log().line(os.str());
  }
  {
    // How even the pores stay (manual/commands/undrained.md, The drainage number).
    const double teq = slowest_equalisation(water.network(), sim.particles(), sim.walls()).time();
    std::ostringstream os;
    const double uflow = flow_pressure(teq, c.kw, options.rate);
    // The walls' effective mean stress (their contacts') at the start.
    const double p0 = 0.5 * (sim.boundary().axis_stress(0, sim.thickness()) +
                             sim.boundary().axis_stress(1, sim.thickness()));
    os << "pore network: its pressures even out in " << teq << " s (the slowest pattern), the "
       << "shear reaches 1% in " << 0.01 / options.rate << " s: drainage number "
       << drainage_number(teq, options.rate) << "; flow pressure " << uflow << " Pa";
    if (p0 > 0.0) {
      os << ", " << uflow / p0 << " of the mean stress";
      if (uflow > kEvenPoresFlowPressure * p0)
        os << " (above " << kEvenPoresFlowPressure
           << ": the pores will not stay even; see the drainage number in undrained's page)";
    }
    sim.log().line(os.str());
  }
  std::ostringstream os;
  if (limited < contacts && !sim.timestep_is_auto()) {
    os << "the fixed time step " << contacts << " s is longer than the " << limited
       << " s the pore water's stiffness allows: the run may be unstable (timestep auto "
          "shortens it)";
  } else if (limited < contacts) {
    water.set_step_limit(limited);
    os << "the pore water's stiffness shortens the time step from " << contacts << " s to "
       << limited << " s";
  }
  return os.str();
}

}  // namespace polydem
