#include "analysis/thermo.hpp"

#include <cmath>
#include <functional>
#include <map>

#include "analysis/measure.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

namespace {

using Getter = std::function<double(const Simulation&)>;

const std::map<std::string, Getter>& getters() {
  static const std::map<std::string, Getter> table = {
      {"step", [](const Simulation& s) { return static_cast<double>(s.step); }},
      {"time", [](const Simulation& s) { return s.time; }},
      {"dt", [](const Simulation& s) { return s.timestep(); }},
      {"atoms", [](const Simulation& s) { return static_cast<double>(s.particles.size()); }},
      {"particles", [](const Simulation& s) { return static_cast<double>(s.particles.size()); }},
      {"ke", [](const Simulation& s) { return kinetic_energy(s); }},
      {"px", [](const Simulation& s) { return momentum(s).x; }},
      {"py", [](const Simulation& s) { return momentum(s).y; }},
      {"ncontacts", [](const Simulation& s) { return static_cast<double>(contact_count(s)); }},
      {"cn", [](const Simulation& s) { return coordination_number(s); }},
      {"ufr", [](const Simulation& s) { return unbalanced_force_ratio(s); }},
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
