// The laboratory's shared pieces (sim/laboratory.hpp): names, what the stages need to know of
// the sample (its grain size and density, the servo's stiffness) and the refusal of a stage
// without a box. The stages are in consolidation.cpp and shear_stage.cpp, the pore network of
// a cylinder shear in cylinder_shear.cpp.
#include "sim/laboratory.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/simulation.hpp"
#include "util/error.hpp"

namespace polydem {

void require_box(const Simulation& sim, const char* what) {
  if (!sim.boundary().present())
    throw Error(std::string(what) + " needs walls: give `walls box ...` first");
}

void require_sample(const Simulation& sim, const char* what) {
  require_box(sim, what);
  if (sim.particles().empty()) throw Error(std::string(what) + " needs particles");
}

const char* drainage_name(Drainage d) {
  switch (d) {
    case Drainage::Drained:
      return "drained";
    case Drainage::ConstantVolume:
      return "undrained constant_volume";
    case Drainage::Cylinder:
      return "undrained cylinder";
  }
  return "?";
}

const char* shear_path_name(ShearPath path) {
  switch (path) {
    case ShearPath::Compression:
      return "compression";
    case ShearPath::Extension:
      return "extension";
    case ShearPath::ConstantMean:
      return "constant_p";
  }
  return "?";
}

bool shear_path_from_name(const std::string& name, ShearPath& path) {
  for (ShearPath p : {ShearPath::Compression, ShearPath::Extension, ShearPath::ConstantMean})
    if (name == shear_path_name(p)) {
      path = p;
      return true;
    }
  return false;
}

double axial_rate_in_force(const Simulation& sim) {
  const bool stage_shears = dynamic_cast<const ShearStage*>(sim.stage()) != nullptr;
  if (!sim.lab().shearing && !stage_shears) return 0.0;
  // The magnitude is state (the inertial cap's); extension unloads the axis.
  return sim.lab().shear_path == ShearPath::Extension ? -sim.lab().axial_rate
                                                      : sim.lab().axial_rate;
}

double mean_particle_size(const Simulation& sim) {
  return mean_particle_size(sim.particles(), sim.shapes());
}

double solid_area(const Simulation& sim) {
  double a = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    a += sim.shapes()[sim.particles().shape[i]].area;
  return a;
}

double grain_density(const Simulation& sim) {
  double mass = 0.0;
  for (double m : sim.particles().mass) mass += m;
  const double volume = solid_area(sim) * sim.thickness();
  return volume > 0.0 ? mass / volume : 0.0;
}

double servo_stiffness(const Simulation& sim) {
  double kn = sim.boundary().normal_stiffness();
  if (!(kn > 0.0)) {
    kn = 0.0;
    for (const Material& m : sim.materials()) kn = std::max(kn, m.kn);
  }
  return effective_normal_stiffness(sim.contact(), kn, mean_particle_size(sim));
}

double servo_max_speed(const Simulation& sim, double max_speed, double dt) {
  if (max_speed > 0.0) return max_speed;
  return kDefaultServoStepFraction * mean_particle_size(sim) / dt;
}

ServoSettings make_servo(const Simulation& sim, double alpha, double max_speed) {
  ServoSettings s;
  s.alpha = alpha;
  s.dt = sim.timestep();
  s.kn = servo_stiffness(sim);
  s.dashpots = sim.contact().damping == Damping::Viscous;
  s.max_speed = servo_max_speed(sim, max_speed, s.dt);
  s.thickness = sim.thickness();
  return s;
}

}  // namespace polydem
