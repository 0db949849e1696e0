#include "analysis/thermo.hpp"

#include <cmath>
#include <functional>
#include <map>

#include "analysis/fabric.hpp"
#include "analysis/measure.hpp"
#include "analysis/soil.hpp"
#include "analysis/water_permeability.hpp"
#include "boundary/servo.hpp"
#include "sim/simulation.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

using Getter = std::function<double(const Simulation&)>;

const Boundary& active_walls(const Simulation& s) {
  if (!s.boundary().present()) throw Error("needs walls: give `walls box ...` first");
  return s.boundary();
}

const std::map<std::string, Getter>& getters() {
  static const std::map<std::string, Getter> table = {
      {"step", [](const Simulation& s) { return static_cast<double>(s.step()); }},
      {"time", [](const Simulation& s) { return s.time(); }},
      {"dt", [](const Simulation& s) { return s.timestep(); }},
      {"dtcrit", [](const Simulation& s) { return s.critical_timestep(); }},
      {"dtmulti", [](const Simulation& s) { return s.multi_contact_timestep(); }},
      {"atoms", [](const Simulation& s) { return static_cast<double>(s.particles().size()); }},
      {"particles", [](const Simulation& s) { return static_cast<double>(s.particles().size()); }},
      {"ke", [](const Simulation& s) { return kinetic_energy(s); }},
      {"px", [](const Simulation& s) { return momentum(s).x; }},
      {"py", [](const Simulation& s) { return momentum(s).y; }},
      {"ncontacts", [](const Simulation& s) { return static_cast<double>(contact_count(s)); }},
      {"cn", [](const Simulation& s) { return coordination_number(s); }},
      {"ufr", [](const Simulation& s) { return unbalanced_force_ratio(s); }},
      // Biaxial laboratory (analysis/soil.hpp, manual/thermo_keywords.md).
      {"npart", [](const Simulation& s) { return static_cast<double>(s.particles().size()); }},
      {"ea", [](const Simulation& s) { return lab_strains(s).axial; }},
      {"el", [](const Simulation& s) { return lab_strains(s).lateral; }},
      {"ev", [](const Simulation& s) { return lab_strains(s).volumetric; }},
      {"e", [](const Simulation& s) { return void_ratio(s); }},
      {"sxx", [](const Simulation& s) { return love_weber_stress(s).xx; }},
      {"syy", [](const Simulation& s) { return love_weber_stress(s).yy; }},
      {"sxy", [](const Simulation& s) { return love_weber_stress(s).xy; }},
      // Effective stress from the particles (Love-Weber), and from the walls (suffix b).
      {"s1", [](const Simulation& s) { return principal_stresses(love_weber_stress(s)).s1; }},
      {"s3", [](const Simulation& s) { return principal_stresses(love_weber_stress(s)).s3; }},
      {"p", [](const Simulation& s) { return particle_mean_stress(s); }},
      {"q", [](const Simulation& s) { return deviator_stress(love_weber_stress(s)); }},
      {"s1b", [](const Simulation& s) { return principal_stresses(boundary_stress(s)).s1; }},
      {"s3b", [](const Simulation& s) { return principal_stresses(boundary_stress(s)).s3; }},
      {"pb", [](const Simulation& s) { return mean_stress(boundary_stress(s)); }},
      {"qb", [](const Simulation& s) { return deviator_stress(boundary_stress(s)); }},
      // What inertia and damping carry, and the water's stress:
      // total = Love-Weber + water's (force terms') + dynamic.
      {"dxx", [](const Simulation& s) { return dynamic_stress(s).xx; }},
      {"dyy", [](const Simulation& s) { return dynamic_stress(s).yy; }},
      {"dxy", [](const Simulation& s) { return dynamic_stress(s).xy; }},
      {"dyn", [](const Simulation& s) { return dynamic_stress_ratio(s); }},
      {"uxx", [](const Simulation& s) { return force_term_stress(s).xx; }},
      {"uyy", [](const Simulation& s) { return force_term_stress(s).yy; }},
      {"uxy", [](const Simulation& s) { return force_term_stress(s).xy; }},
      {"txx", [](const Simulation& s) { return total_boundary_stress(s).xx; }},
      {"tyy", [](const Simulation& s) { return total_boundary_stress(s).yy; }},
      {"u", [](const Simulation& s) { return excess_pore_pressure(s); }},
      // The pore water of the cylinder method (0 without it).
      {"umin", [](const Simulation& s) { return pore_water(s).umin; }},
      {"umax", [](const Simulation& s) { return pore_water(s).umax; }},
      {"npores", [](const Simulation& s) { return pore_water(s).pores; }},
      {"water", [](const Simulation& s) { return pore_water(s).water; }},
      {"qdrain", [](const Simulation& s) { return pore_water(s).drain_flow; }},
      {"vapour", [](const Simulation& s) { return pore_water(s).vapour; }},
      {"cavfrac", [](const Simulation& s) { return pore_water(s).cavitated_fraction; }},
      {"uspread", [](const Simulation& s) { return pore_pressure_spread(s); }},
      {"teq", [](const Simulation& s) { return equalisation_time(s); }},
      {"drainage", [](const Simulation& s) { return drainage_number(s); }},
      {"uflow", [](const Simulation& s) { return flow_pressure(s); }},
      {"kx", [](const Simulation& s) { return running_permeability(s, 0); }},
      {"ky", [](const Simulation& s) { return running_permeability(s, 1); }},
      {"ptot", [](const Simulation& s) { return total_mean_stress(s); }},
      {"wxx",
       [](const Simulation& s) { return pair_stress(active_walls(s), kPairX, s.thickness()); }},
      {"wyy",
       [](const Simulation& s) { return pair_stress(active_walls(s), kPairY, s.thickness()); }},
      // s3/s1 of the walls, lateral over axial (K0 after `consolidate P k0`).
      {"k0",
       [](const Simulation& s) {
         const Boundary& b = active_walls(s);
         const double axial = pair_stress(b, kPairY, s.thickness());
         return axial > 0.0 ? pair_stress(b, kPairX, s.thickness()) / axial : 0.0;
       }},
      {"inertial", [](const Simulation& s) { return inertial_number(s); }},
      // The cyclic test (sim/laboratory.hpp): cycles since its start, the phase in the cycle,
      // the cycle count at which the liquefaction criterion was reached (0: not reached).
      {"cycle", [](const Simulation& s) { return cycles_done(s); }},
      {"phase", [](const Simulation& s) { return cycle_phase(s); }},
      {"ncycliq", [](const Simulation& s) { return s.lab().cyclic.cycles_to_criterion; }},
      // The axial strain rate in force (1/s; 0 when no shear runs).
      {"erate", [](const Simulation& s) { return axial_rate_in_force(s); }},
      {"ac", [](const Simulation& s) { return contact_fabric_anisotropy(s); }},
      // Rothenburg-Bathurst (analysis/fabric.hpp): force anisotropies and directions (degrees).
      {"an", [](const Simulation& s) { return contact_fabric(s).an; }},
      {"at", [](const Simulation& s) { return contact_fabric(s).at; }},
      {"thetac", [](const Simulation& s) { return contact_fabric(s).theta_c / kDegree; }},
      {"thetan", [](const Simulation& s) { return contact_fabric(s).theta_n / kDegree; }},
      {"thetat", [](const Simulation& s) { return contact_fabric(s).theta_t / kDegree; }},
      {"width", [](const Simulation& s) { return active_walls(s).width(); }},
      {"height", [](const Simulation& s) { return active_walls(s).height(); }},
      {"area", [](const Simulation& s) { return active_walls(s).area(); }},
  };
  return table;
}

}  // namespace

bool thermo_value(const Simulation& sim, const std::string& name, double& value) {
  const auto& table = getters();
  const auto it = table.find(name);
  if (it == table.end()) return false;
  value = it->second(sim);
  return true;
}

std::vector<std::string> thermo_keywords() {
  std::vector<std::string> names;
  for (const auto& [name, getter] : getters()) names.push_back(name);
  return names;
}

}  // namespace polydem
