// Restart section /laboratory: the biaxial lab's memory between commands (sim/laboratory.hpp),
// so that a deck can `read_restart` a consolidated sample and shear it. Added through the
// extension API (optional: a file without it gives the lab of a new simulation).
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/restart_checks.hpp"
#include "io/restart_state_sections.hpp"
#include "sim/simulation.hpp"

namespace polydem {

namespace {

// Larger than any remesh interval a run uses, and exact as a double and as a long.
constexpr double kMaxRemeshEvery = 1e15;

// Every drainage mode, for reading the names back; a new mode adds itself here.
constexpr Drainage kDrainageModes[] = {Drainage::Drained, Drainage::ConstantVolume,
                                       Drainage::Cylinder};

Drainage read_drainage(const RestartGroup& g, const std::string& name) {
  const std::string text = g.get_string(name);
  for (Drainage mode : kDrainageModes)
    if (text == drainage_name(mode)) return mode;
  g.fail(name, "unknown drainage mode '" + text + "'");
}

// The cyclic record (sim/laboratory.hpp, CyclicRecord) as one row of doubles, in this order.
constexpr std::size_t kCyclicValues = 20;

std::vector<double> cyclic_values(const CyclicRecord& c) {
  return {c.running ? 1.0 : 0.0,
          c.strain_controlled ? 1.0 : 0.0,
          c.q_mean,
          c.q_amp,
          c.strain_amp,
          c.period,
          static_cast<double>(c.cycles),
          c.ru_limit,
          c.da_limit,
          c.start_time,
          c.mean_stress0,
          c.max_speed,
          c.max_inertial,
          c.speed_cap,
          c.axial_integral,
          static_cast<double>(c.extremes_cycle),
          c.ea_min,
          c.ea_max,
          c.cycles_to_criterion,
          static_cast<double>(c.criterion)};
}

// Finite values; flags 0 or 1; whole counts; a running test with a period and cycles (the
// ranges of `cyclic`).
CyclicRecord read_cyclic(const RestartGroup& g) {
  const std::vector<double> v = g.get_doubles("cyclic", kCyclicValues);
  for (double x : v)
    if (!std::isfinite(x)) g.fail("cyclic", "must be finite (got " + value_text(x) + ")");
  const auto whole = [](double x, double lo, double hi) {
    return x >= lo && x <= hi && x == std::floor(x);
  };
  if (!whole(v[0], 0, 1) || !whole(v[1], 0, 1))
    g.fail("cyclic", "the running and strain-controlled flags must be 0 or 1");
  if (!whole(v[6], 0, kMaxRemeshEvery) || !whole(v[15], -1, kMaxRemeshEvery) || !whole(v[19], 0, 2))
    g.fail("cyclic",
           "the cycles, the extremes' cycle and the criterion must be whole numbers "
           "in their ranges");
  CyclicRecord c;
  c.running = v[0] == 1.0;
  c.strain_controlled = v[1] == 1.0;
  c.q_mean = v[2];
  c.q_amp = v[3];
  c.strain_amp = v[4];
  c.period = v[5];
  c.cycles = static_cast<long>(v[6]);
  c.ru_limit = v[7];
  c.da_limit = v[8];
  c.start_time = v[9];
  c.mean_stress0 = v[10];
  c.max_speed = v[11];
  c.max_inertial = v[12];
  c.speed_cap = v[13];
  c.axial_integral = v[14];
  c.extremes_cycle = static_cast<long>(v[15]);
  c.ea_min = v[16];
  c.ea_max = v[17];
  c.cycles_to_criterion = v[18];
  c.criterion = static_cast<int>(v[19]);
  if (c.running) {
    CyclicOptions o = cyclic_options_of(c);
    o.sigma3 = 1.0;  // the drained lateral stress is sigma3's, checked there
    const std::string problem = cyclic_options_problem(o);
    if (!problem.empty()) g.fail("cyclic", problem);
    if (!(c.max_inertial >= 0.0) || !(c.speed_cap >= 0.0))
      g.fail("cyclic", "the inertial cap and the speed cap must not be negative");
  }
  return c;
}

void write_laboratory(const Simulation& sim, const RestartGroup& g) {
  const Laboratory& lab = sim.lab();
  g.set_string("drainage", drainage_name(lab.drainage));
  g.set_double("consolidation_pressure", lab.consolidation_pressure);
  g.set_integer("sheared", lab.sheared ? 1 : 0);
  g.set_integer("shearing", lab.shearing ? 1 : 0);
  g.set_string("shear_drainage", drainage_name(lab.shear_drainage));
  // Written only off the defaults (compression, isotropic), so that the files of the decks that
  // ran before the stress paths stay the same to the byte.
  if (lab.consolidation_ratio != 1.0) g.set_double("consolidation_ratio", lab.consolidation_ratio);
  if (lab.shear_path != ShearPath::Compression)
    g.set_string("shear_path", shear_path_name(lab.shear_path));
  if (lab.shear_path == ShearPath::ConstantMean) g.set_double("mean_stress0", lab.mean_stress0);
  // Written once a cyclic test has started (it has a period), so older decks' files are the same.
  if (lab.cyclic.period > 0.0) g.set_doubles("cyclic", cyclic_values(lab.cyclic));
  g.set_double("shear_rate", lab.shear_rate);
  g.set_double("shear_strain", lab.shear_strain);
  g.set_double("shear_max_speed", lab.shear_max_speed);
  g.set_double("shear_max_inertial", lab.shear_max_inertial);
  g.set_double("axial_rate", lab.axial_rate);
  g.set_double("sigma3", lab.sigma3);
  g.set_double("height0", lab.height0);
  g.set_double("width0", lab.width0);
  g.set_double("area0", lab.area0);
  g.set_double("lateral_stress0", lab.lateral_stress0);
  g.set_double("servo_integral", lab.servo_integral);
  g.set_double("shear_end_height", lab.shear_end_height);
  g.set_double("shear_end_width", lab.shear_end_width);
  g.set_doubles("shear_end_velocity",
                {lab.shear_end_velocity.begin(), lab.shear_end_velocity.end()});
  const PoreNetworkSettings& c = lab.cylinder;
  g.set_doubles("cylinder",
                {c.kw, c.viscosity, c.diameter, c.u0, static_cast<double>(c.remesh_every)});
  if (c.cavitates()) g.set_double("cylinder_cavitation", c.vapour_pressure);
  // Added with the throat model; absent: uniform pipes (files of the default stay as they were).
  if (c.pipes != PipeModel::kUniform) g.set_string("cylinder_pipes", pipe_model_name(c.pipes));
  std::vector<double> drains;
  for (const Drain& d : lab.drains) {
    drains.push_back(d.open ? 1.0 : 0.0);
    drains.push_back(d.pressure);
  }
  g.set_doubles("drains", drains);
}

// The ranges of `undrained cylinder` (fluid/pore_network.hpp: kw, viscosity, diameter and u0,
// one rule), and remesh a whole number of steps >= 1 (checked before it becomes an integer: a
// NaN or a huge double does not convert).
PoreNetworkSettings read_cylinder(const RestartGroup& g) {
  const std::vector<double> c = g.get_doubles("cylinder", 5);
  PoreNetworkSettings settings;
  settings.kw = c[0];
  settings.viscosity = c[1];
  settings.diameter = c[2];
  settings.u0 = c[3];
  check_water_settings(g, "cylinder", settings);
  if (!(c[4] >= 1.0 && c[4] <= kMaxRemeshEvery) || c[4] != std::floor(c[4]))
    g.fail("cylinder",
           "remesh must be a whole number of steps from 1 to 1e15 (got " + value_text(c[4]) + ")");
  settings.remesh_every = static_cast<long>(c[4]);
  return settings;
}

// Per wall (left, right, bottom, top): open 0 or 1, then a finite reservoir pressure, as `drain`
// sets them.
std::array<Drain, kWallCount> read_drains(const RestartGroup& g) {
  const std::vector<double> d = g.get_doubles("drains", 2 * kWallCount);
  std::array<Drain, kWallCount> drains;
  for (int s = 0; s < kWallCount; ++s) {
    const double open = d[2 * s], pressure = d[2 * s + 1];
    if (!(open == 0.0 || open == 1.0))
      g.fail("drains", std::string("the ") + wall_name(s) +
                           " wall's open flag must be 0 or 1 (got " + value_text(open) + ")");
    if (!kPorePressureRange.holds(pressure))
      g.fail("drains",
             std::string("the ") + wall_name(s) + " wall's reservoir pressure must be in [" +
                 value_text(kPorePressureRange.lo) + ", " + value_text(kPorePressureRange.hi) +
                 "] Pa, as u0 (got " + value_text(pressure) + ")");
    drains[s] = {open == 1.0, pressure};
  }
  return drains;
}

// Finite values in the ranges `consolidate` and `shear` give them; a shear that has started
// has its reference state, and one that runs has its rate and target.
void check_laboratory(const RestartGroup& g, const Laboratory& lab) {
  const struct {
    const char* name;
    double value;
    bool started;  // positive once a shear has started (sheared)
  } values[] = {{"consolidation_pressure", lab.consolidation_pressure, false},
                {"shear_rate", lab.shear_rate, false},
                {"shear_strain", lab.shear_strain, false},
                {"shear_max_speed", lab.shear_max_speed, false},
                {"shear_max_inertial", lab.shear_max_inertial, false},
                {"axial_rate", lab.axial_rate, false},
                {"sigma3", lab.sigma3, false},
                {"height0", lab.height0, true},
                {"width0", lab.width0, true},
                {"area0", lab.area0, true},
                {"lateral_stress0", lab.lateral_stress0, false},
                {"servo_integral", lab.servo_integral, false},
                {"shear_end_height", lab.shear_end_height, false},
                {"shear_end_width", lab.shear_end_width, false}};
  for (const auto& v : values) {
    if (!std::isfinite(v.value)) g.fail(v.name, "must be finite (got " + value_text(v.value) + ")");
    if (v.started && lab.sheared && !(v.value > 0.0))
      g.fail(v.name, "must be positive once a shear has started (got " + value_text(v.value) + ")");
    if (v.started && !(v.value >= 0.0))
      g.fail(v.name, "must not be negative (got " + value_text(v.value) + ")");
  }
  if (!(lab.shear_rate >= 0.0) || (lab.shearing && !(lab.shear_rate > 0.0)))
    g.fail("shear_rate", "must be positive for a running shear, else 0 or positive (got " +
                             value_text(lab.shear_rate) + ")");
  if (!(lab.shear_max_inertial >= 0.0))
    g.fail("shear_max_inertial",
           "must be 0 (no cap) or positive (got " + value_text(lab.shear_max_inertial) + ")");
  // The rate in force: R without a cap; under it, from the floor to R.
  const bool capped = lab.shear_max_inertial > 0.0;
  if (lab.shearing && !(capped ? lab.axial_rate >= kInertialRateFloor * lab.shear_rate &&
                                     lab.axial_rate <= lab.shear_rate
                               : lab.axial_rate == lab.shear_rate))
    g.fail("axial_rate", "must be the shear_rate " + value_text(lab.shear_rate) +
                             (capped ? ", or at least " + value_text(kInertialRateFloor) +
                                           " of it under the inertial cap"
                                     : std::string()) +
                             ", for a running shear (got " + value_text(lab.axial_rate) + ")");
  if (!(lab.axial_rate >= 0.0))
    g.fail("axial_rate", "must not be negative (got " + value_text(lab.axial_rate) + ")");
  if (!(lab.shear_strain >= 0.0 && lab.shear_strain < 1.0) ||
      (lab.shearing && !(lab.shear_strain > 0.0)))
    g.fail("shear_strain",
           "must be in (0, 1) for a running shear (got " + value_text(lab.shear_strain) + ")");
  if (!(lab.sigma3 >= 0.0) ||
      (lab.shearing && lab.shear_drainage == Drainage::Drained && !(lab.sigma3 > 0.0)))
    g.fail("sigma3", "must be positive for a running drained shear, else 0 or positive (got " +
                         value_text(lab.sigma3) + ")");
  if (lab.shearing && !lab.sheared)
    g.fail("shearing", "a shear runs but none has started (sheared is 0)");
  if (lab.shearing && lab.cyclic.running)
    g.fail("cyclic", "a shear and a cyclic test cannot both run");
  if (!(lab.consolidation_ratio > 0.0 && std::isfinite(lab.consolidation_ratio)))
    g.fail("consolidation_ratio",
           "must be positive and finite (got " + value_text(lab.consolidation_ratio) + ")");
  if (lab.shear_path == ShearPath::ConstantMean &&
      !(lab.mean_stress0 > 0.0 && std::isfinite(lab.mean_stress0)))
    g.fail("mean_stress0", "must be positive and finite for a constant_p shear (got " +
                               value_text(lab.mean_stress0) + ")");
  if (lab.shear_path == ShearPath::ConstantMean && lab.shear_drainage != Drainage::Drained)
    g.fail("shear_path", "constant_p is a drained path (the shear is " +
                             std::string(drainage_name(lab.shear_drainage)) + ")");
  for (const auto& [name, value] : {std::pair{"shear_end_height", lab.shear_end_height},
                                    std::pair{"shear_end_width", lab.shear_end_width}})
    if (!(value >= 0.0) || (value > 0.0 && (lab.shearing || !lab.sheared)))
      g.fail(name, "must be 0, or positive only for a shear that has ended (got " +
                       value_text(value) + ")");
}

RestartInstall read_laboratory(const RestartGroup& g) {
  Laboratory lab;
  lab.drainage = read_drainage(g, "drainage");
  lab.consolidation_pressure = g.get_double("consolidation_pressure");
  lab.sheared = read_flag(g, "sheared");
  lab.shearing = read_flag(g, "shearing");
  lab.shear_drainage = read_drainage(g, "shear_drainage");
  lab.shear_rate = g.get_double("shear_rate");
  // Added with the stress paths: absent means isotropic consolidation and compression.
  if (g.has_attribute("consolidation_ratio"))
    lab.consolidation_ratio = g.get_double("consolidation_ratio");
  if (g.has_attribute("shear_path")) {
    const std::string path = g.get_string("shear_path");
    if (!shear_path_from_name(path, lab.shear_path))
      g.fail("shear_path",
             "unknown shear path '" + path + "' (compression, extension, constant_p)");
  }
  if (g.has_attribute("mean_stress0")) lab.mean_stress0 = g.get_double("mean_stress0");
  if (g.has_attribute("cyclic")) lab.cyclic = read_cyclic(g);
  // Added after the first files were written: absent means no resumable shear target.
  if (g.has_attribute("shear_strain")) lab.shear_strain = g.get_double("shear_strain");
  if (g.has_attribute("shear_max_speed")) lab.shear_max_speed = g.get_double("shear_max_speed");
  // Added with the inertial cap: absent means no cap, the rate in force R.
  if (g.has_attribute("shear_max_inertial"))
    lab.shear_max_inertial = g.get_double("shear_max_inertial");
  lab.axial_rate = g.has_attribute("axial_rate") ? g.get_double("axial_rate") : lab.shear_rate;
  lab.sigma3 = g.get_double("sigma3");
  lab.height0 = g.get_double("height0");
  lab.width0 = g.get_double("width0");
  lab.area0 = g.get_double("area0");
  lab.lateral_stress0 = g.get_double("lateral_stress0");
  if (g.has_attribute("servo_integral")) lab.servo_integral = g.get_double("servo_integral");
  // Added with `shear resume strain S`: absent means no ended shear to continue.
  if (g.has_attribute("shear_end_height")) lab.shear_end_height = g.get_double("shear_end_height");
  if (g.has_attribute("shear_end_width")) lab.shear_end_width = g.get_double("shear_end_width");
  if (g.has_attribute("shear_end_velocity")) {
    const std::vector<double> v = g.get_doubles("shear_end_velocity", kWallCount);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k]))
        g.fail("shear_end_velocity", "must be finite (got " + value_text(v[k]) + ")");
      lab.shear_end_velocity[k] = v[k];
    }
  }
  // Added with the cylinder method: absent means the defaults and closed walls.
  if (g.has_attribute("cylinder")) lab.cylinder = read_cylinder(g);
  // Added with cavitation: absent means none.
  if (g.has_attribute("cylinder_cavitation")) {
    lab.cylinder.vapour_pressure = g.get_double("cylinder_cavitation");
    const std::string problem = cavitation_problem(lab.cylinder);
    if (!problem.empty())
      g.fail("cylinder_cavitation",
             problem + " (got " + value_text(lab.cylinder.vapour_pressure) + ")");
  }
  if (g.has_attribute("cylinder_pipes")) lab.cylinder.pipes = read_pipe_model(g, "cylinder_pipes");
  if (g.has_attribute("drains")) lab.drains = read_drains(g);
  check_laboratory(g, lab);
  return [lab](Simulation& sim) { sim.lab() = lab; };
}

}  // namespace

RestartSection laboratory_restart_section() {
  return {"laboratory", false, write_laboratory, read_laboratory,
          [](Simulation& sim) { sim.lab() = Laboratory{}; }};
}

}  // namespace polydem
