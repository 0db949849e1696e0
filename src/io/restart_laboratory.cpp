// Restart section /laboratory: the biaxial lab's memory between commands (sim/laboratory.hpp),
// so that a deck can `read_restart` a consolidated sample and shear it. Added through the
// extension API (optional: a file without it gives the lab of a new simulation).
#include <cmath>
#include <vector>

#include "io/restart_state_sections.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

// Every drainage mode, for reading the names back; a new mode adds itself here.
constexpr Drainage kDrainageModes[] = {Drainage::Drained, Drainage::ConstantVolume,
                                       Drainage::Cylinder};

Drainage read_drainage(const RestartGroup& g, const std::string& name) {
  const std::string text = g.get_string(name);
  for (Drainage mode : kDrainageModes)
    if (text == drainage_name(mode)) return mode;
  g.fail(name, "unknown drainage mode '" + text + "'");
}

void write_laboratory(const Simulation& sim, const RestartGroup& g) {
  const Laboratory& lab = sim.lab;
  g.set_string("drainage", drainage_name(lab.drainage));
  g.set_double("consolidation_pressure", lab.consolidation_pressure);
  g.set_integer("sheared", lab.sheared ? 1 : 0);
  g.set_integer("shearing", lab.shearing ? 1 : 0);
  g.set_string("shear_drainage", drainage_name(lab.shear_drainage));
  g.set_double("shear_rate", lab.shear_rate);
  g.set_double("shear_strain", lab.shear_strain);
  g.set_double("shear_max_speed", lab.shear_max_speed);
  g.set_double("sigma3", lab.sigma3);
  g.set_double("height0", lab.height0);
  g.set_double("width0", lab.width0);
  g.set_double("area0", lab.area0);
  g.set_double("lateral_stress0", lab.lateral_stress0);
  g.set_double("servo_integral", lab.servo_integral);
  const CylinderSettings& c = lab.cylinder;
  g.set_doubles("cylinder", {c.kw, c.viscosity, c.diameter, c.u0, static_cast<double>(c.remesh_every)});
  std::vector<double> drains;
  for (const Drain& d : lab.drains) {
    drains.push_back(d.open ? 1.0 : 0.0);
    drains.push_back(d.pressure);
  }
  g.set_doubles("drains", drains);
}

RestartInstall read_laboratory(const RestartGroup& g) {
  Laboratory lab;
  lab.drainage = read_drainage(g, "drainage");
  lab.consolidation_pressure = g.get_double("consolidation_pressure");
  lab.sheared = g.get_integer("sheared") != 0;
  lab.shearing = g.get_integer("shearing") != 0;
  lab.shear_drainage = read_drainage(g, "shear_drainage");
  lab.shear_rate = g.get_double("shear_rate");
  // Added after the first files were written: absent means no resumable shear target.
  if (g.has_attribute("shear_strain")) lab.shear_strain = g.get_double("shear_strain");
  if (g.has_attribute("shear_max_speed")) lab.shear_max_speed = g.get_double("shear_max_speed");
  lab.sigma3 = g.get_double("sigma3");
  lab.height0 = g.get_double("height0");
  lab.width0 = g.get_double("width0");
  lab.area0 = g.get_double("area0");
  lab.lateral_stress0 = g.get_double("lateral_stress0");
  if (g.has_attribute("servo_integral")) lab.servo_integral = g.get_double("servo_integral");
  // Added with the cylinder method: absent means the defaults and closed walls.
  if (g.has_attribute("cylinder")) {
    const std::vector<double> c = g.get_doubles("cylinder", 5);
    lab.cylinder = {c[0], c[1], c[2], c[3], static_cast<long>(c[4])};
    if (!(c[0] > 0.0) || !(c[1] > 0.0) || !(c[2] > 0.0) || !std::isfinite(c[3]) || !(c[4] >= 1.0))
      g.fail("cylinder", "kw, viscosity and diameter must be positive, u0 finite, remesh >= 1");
  }
  if (g.has_attribute("drains")) {
    const std::vector<double> d = g.get_doubles("drains", 2 * kWallCount);
    for (int s = 0; s < kWallCount; ++s) {
      if (!std::isfinite(d[2 * s + 1])) g.fail("drains", "a reservoir pressure is not finite");
      lab.drains[s] = {d[2 * s] != 0.0, d[2 * s + 1]};
    }
  }
  return [lab](Simulation& sim) { sim.lab = lab; };
}

}  // namespace

RestartSection laboratory_restart_section() {
  return {"laboratory", false, write_laboratory, read_laboratory,
          [](Simulation& sim) { sim.lab = Laboratory{}; }};
}

}  // namespace polydem
