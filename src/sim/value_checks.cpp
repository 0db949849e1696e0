#include "sim/value_checks.hpp"

#include <cmath>
#include <sstream>

#include "util/error.hpp"

namespace polydem {

namespace {

ValueCheck problem(const std::string& field, const std::string& message) {
  return ValueProblem{field, message};
}

bool positive(double v) { return v > 0.0 && std::isfinite(v); }
bool non_negative(double v) { return v >= 0.0 && std::isfinite(v); }

std::string got(double v) { return " (got " + value_text(v) + ")"; }

}  // namespace

void throw_if(const ValueCheck& check) {
  if (check) throw Error(check->message);
}

std::string value_text(double value) {
  if (std::isnan(value)) return "nan";  // never "-nan"
  std::ostringstream os;
  os << value;
  return os.str();
}

ValueCheck check_material(const Material& m) {
  const std::string of = " of material '" + m.name + "'";
  if (!positive(m.density))
    return problem("density", "density" + of + " must be positive and finite" + got(m.density));
  if (!positive(m.kn)) return problem("kn", "kn" + of + " must be positive and finite" + got(m.kn));
  if (!non_negative(m.ks))
    return problem("ks", "ks" + of + " must be non-negative and finite" + got(m.ks));
  if (!non_negative(m.friction))
    return problem("friction",
                   "friction" + of + " must be non-negative and finite" + got(m.friction));
  return std::nullopt;
}

ValueCheck check_contact_settings(const ContactSettings& c) {
  if (!(c.local_alpha >= 0.0 && c.local_alpha < 1.0))
    return problem("local_alpha", "local damping must be in [0, 1)" + got(c.local_alpha));
  if (!(c.viscous_zeta >= 0.0 && c.viscous_zeta < 1.0))
    return problem("viscous_zeta", "viscous damping ratio must be in [0, 1)" + got(c.viscous_zeta));
  if (!((c.tangential_zeta >= 0.0 && c.tangential_zeta < 1.0) ||
        c.tangential_zeta == ContactSettings::kSameAsNormal))
    return problem("tangential_zeta",
                   "tangential damping ratio must be in [0, 1)" + got(c.tangential_zeta));
  if (!std::isfinite(c.friction_override))
    return problem("friction_override",
                   "the friction override must be finite" + got(c.friction_override));
  return std::nullopt;
}

ValueCheck check_wall_box(const std::array<double, kWallCount>& x) {
  for (int s = 0; s < kWallCount; ++s)
    if (!std::isfinite(x[s]))
      return problem("position", std::string("the ") + wall_name(s) +
                                     " wall's position must be finite" + got(x[s]));
  if (!(x[kRight] > x[kLeft]) || !(x[kTop] > x[kBottom])) {
    std::ostringstream os;
    os << "the box needs X0 < X1 and Y0 < Y1 (got x " << x[kLeft] << " to " << x[kRight] << ", y "
       << x[kBottom] << " to " << x[kTop] << ")";
    return problem("position", os.str());
  }
  if (!std::isfinite(x[kRight] - x[kLeft]) || !std::isfinite(x[kTop] - x[kBottom]))
    return problem("position", "the box's width or height overflows (is not a finite number)");
  return std::nullopt;
}

ValueCheck check_wall_properties(const Walls& w) {
  // Negative: the particle material's value (the default). Zero kn holds nothing back.
  if (w.kn == 0.0 || !std::isfinite(w.kn))
    return problem("kn", "kn of the walls must be positive and finite" + got(w.kn));
  if (!std::isfinite(w.ks)) return problem("ks", "ks of the walls must be finite" + got(w.ks));
  if (!std::isfinite(w.friction))
    return problem("friction", "friction of the walls must be finite" + got(w.friction));
  return std::nullopt;
}

ValueCheck check_particle_placement(const Boundary& box, Vec2 x, double angle, long id) {
  const std::string who = "particle " + std::to_string(id);
  if (!std::isfinite(x.x) || !std::isfinite(x.y))
    return problem("position", who + ": the position must be finite (got " + value_text(x.x) +
                                   ", " + value_text(x.y) + ")");
  if (!(std::fabs(angle) <= kMaxParticleAngle))
    return problem("angle", who + ": the angle must be finite and at most " +
                                value_text(kMaxParticleAngle) + " rad in magnitude" + got(angle));
  if (box.present() && !box.contains(x)) {
    std::ostringstream os;
    os << who << " at (" << x.x << ", " << x.y << ") lies outside the " << box.kind() << " ("
       << box.describe() << ")";
    return problem("position", os.str());
  }
  return std::nullopt;
}

ValueCheck check_particle_inertia(double mass, double inertia, long id) {
  if (positive(mass) && positive(inertia)) return std::nullopt;
  return problem("mass", "particle " + std::to_string(id) + ": its mass " + value_text(mass) +
                             " kg or moment of inertia " + value_text(inertia) +
                             " kg m^2 (density times area or polar moment times thickness) is "
                             "not a positive, finite number");
}

ValueCheck check_particle_motion(Vec2 velocity, double omega, long id) {
  const std::string who = "particle " + std::to_string(id);
  if (!(std::fabs(velocity.x) <= kMaxParticleSpeed && std::fabs(velocity.y) <= kMaxParticleSpeed))
    return problem("velocity", who + ": the velocity must be finite and each component at most " +
                                   value_text(kMaxParticleSpeed) + " m/s in magnitude (got " +
                                   value_text(velocity.x) + ", " + value_text(velocity.y) + ")");
  if (!(std::fabs(omega) <= kMaxParticleSpin))
    return problem("omega", who + ": the spin must be finite and at most " +
                                value_text(kMaxParticleSpin) + " rad/s in magnitude" + got(omega));
  return std::nullopt;
}

ValueCheck check_thickness(double thickness) {
  if (!positive(thickness))
    return problem("thickness", "thickness must be positive and finite" + got(thickness));
  return std::nullopt;
}

ValueCheck check_gravity(Vec2 g) {
  if (!std::isfinite(g.x) || !std::isfinite(g.y))
    return problem("gravity",
                   "gravity must be finite (got " + value_text(g.x) + ", " + value_text(g.y) + ")");
  return std::nullopt;
}

ValueCheck check_timestep_settings(bool automatic, double safety, double fixed) {
  if (automatic && !(safety > 0.0 && safety <= 1.0))
    return problem("timestep_safety", "auto time step safety must be in (0, 1]" + got(safety));
  if (!automatic && !positive(fixed))
    return problem("timestep_fixed", "time step must be positive and finite" + got(fixed));
  if (automatic && !non_negative(fixed))
    return problem("timestep_fixed", "the fixed time step must be 0 or positive" + got(fixed));
  return std::nullopt;
}

}  // namespace polydem
