#include "physics/contact_law.hpp"

#include <cmath>
#include <utility>

namespace polydem {

namespace {

template <class Choice, std::size_t N>
bool from_name(const std::string& name, const std::pair<Choice, const char*> (&table)[N],
               Choice& choice) {
  for (const auto& [value, text] : table)
    if (name == text) {
      choice = value;
      return true;
    }
  return false;
}

template <class Choice, std::size_t N>
const char* to_name(Choice choice, const std::pair<Choice, const char*> (&table)[N]) {
  for (const auto& [value, text] : table)
    if (value == choice) return text;
  return "?";
}

const std::pair<NormalLaw, const char*> kNormalLaws[] = {
    {NormalLaw::Depth, "depth"}, {NormalLaw::Area, "area"}, {NormalLaw::Energy, "energy"}};
const std::pair<Damping, const char*> kDampings[] = {
    {Damping::None, "none"}, {Damping::Local, "local"}, {Damping::Viscous, "viscous"}};
const std::pair<DampingFrame, const char*> kFrames[] = {{DampingFrame::Relative, "relative"},
                                                        {DampingFrame::Absolute, "absolute"}};
const std::pair<DashpotStiffness, const char*> kDashpotStiffnesses[] = {
    {DashpotStiffness::Nominal, "nominal"}, {DashpotStiffness::Contact, "contact"}};
const std::pair<CoulombCap, const char*> kCoulombCaps[] = {{CoulombCap::Total, "total"},
                                                           {CoulombCap::Elastic, "elastic"}};

}  // namespace

const char* normal_law_name(NormalLaw law) { return to_name(law, kNormalLaws); }
const char* damping_name(Damping damping) { return to_name(damping, kDampings); }
const char* damping_frame_name(DampingFrame frame) { return to_name(frame, kFrames); }
const char* dashpot_stiffness_name(DashpotStiffness stiffness) {
  return to_name(stiffness, kDashpotStiffnesses);
}
const char* coulomb_cap_name(CoulombCap cap) { return to_name(cap, kCoulombCaps); }
bool dashpot_stiffness_from_name(const std::string& name, DashpotStiffness& stiffness) {
  return from_name(name, kDashpotStiffnesses, stiffness);
}
bool coulomb_cap_from_name(const std::string& name, CoulombCap& cap) {
  return from_name(name, kCoulombCaps, cap);
}
bool normal_law_from_name(const std::string& name, NormalLaw& law) {
  return from_name(name, kNormalLaws, law);
}
bool damping_from_name(const std::string& name, Damping& damping) {
  return from_name(name, kDampings, damping);
}
bool damping_frame_from_name(const std::string& name, DampingFrame& frame) {
  return from_name(name, kFrames, frame);
}

double mean_edge_length(const Vec2* outline, int count) {
  double perimeter = 0.0;
  for (int k = 0; k < count; ++k) {
    const Vec2 edge = outline[k + 1 == count ? 0 : k + 1] - outline[k];
    perimeter += std::hypot(edge.x, edge.y);
  }
  return count > 0 ? perimeter / count : 0.0;
}

double effective_normal_stiffness(const ContactSettings& settings, double kn, double chord) {
  return settings.normal == NormalLaw::Area ? kn * chord : kn;
}

double dashpot_coefficient(const ContactSettings& settings, double m_eff, double k) {
  if (settings.damping != Damping::Viscous || !(m_eff > 0.0) || !(k > 0.0)) return 0.0;
  return 2.0 * settings.viscous_zeta * std::sqrt(m_eff * k);
}

double tangential_dashpot_coefficient(const ContactSettings& settings, double m_eff, double ks) {
  if (settings.damping != Damping::Viscous || !(m_eff > 0.0) || !(ks > 0.0)) return 0.0;
  return 2.0 * settings.tangential_ratio() * std::sqrt(m_eff * ks);
}

namespace {

// The normal spring's force and its nominal stiffness (the force's rate with the chord held).
struct NormalSpring {
  double force = 0.0;
  double stiffness = 0.0;
};

NormalSpring normal_spring(const Overlap& ov, const PairProperties& props, NormalLaw law) {
  switch (law) {
    case NormalLaw::Depth:  // Fn = kn delta, delta = A / chord
      return {props.kn * (ov.chord > 0.0 ? ov.area / ov.chord : 0.0), props.kn};
    case NormalLaw::Area:  // Fn = kn A
      return {props.kn * ov.area, props.kn * ov.chord};
    case NormalLaw::Energy: {
      // W = kn A^2 / (2 L^2): the force W'(A) chord acts along the normal through the chord's
      // midpoint (dA/dx_a = chord n; manual/physics.md, Contact law).
      const double length = props.reference_length > 0.0 ? props.reference_length : ov.chord;
      const double ratio = length > 0.0 ? ov.chord / length : 0.0;
      return {length > 0.0 ? props.kn * ov.area * ov.chord / (length * length) : 0.0,
              props.kn * ratio * ratio};
    }
  }
  return {};
}

}  // namespace

ContactResult contact_force(const Overlap& ov, const BodyMotion& a, const BodyMotion& b,
                            const PairProperties& props, const ContactSettings& settings,
                            double m_eff, double ft, double dt, Vec2 field_relative) {
  const Vec2 n = ov.normal;
  const Vec2 t = perp(n);
  const Vec2 point = settings.normal == NormalLaw::Energy ? ov.chord_midpoint : ov.centroid;
  // Velocity of a relative to b at the force point; positive normal part = approaching.
  const Vec2 va = a.velocity + cross(a.omega, point - a.centroid);
  const Vec2 vb = b.velocity + cross(b.omega, point - b.centroid);
  const Vec2 v_rel = va - vb;
  const double vn = dot(v_rel, n);
  const double vt = dot(v_rel, t);

  const NormalSpring spring = normal_spring(ov, props, settings.normal);
  double fn = spring.force;
  double dashpot = 0.0;
  double tangential_dashpot = 0.0;
  if (settings.damping == Damping::Viscous && m_eff > 0.0) {
    // Linear dashpot c = 2 zeta sqrt(m_eff k), not clipped while the polygons overlap, so that
    // the restitution is exactly e = exp(-pi zeta / sqrt(1 - zeta^2)) for a linear spring of
    // stiffness k. It resists the normal relative velocity beyond what the imposed deformation
    // accounts for.
    const double k = settings.dashpot == DashpotStiffness::Contact && ov.normal_extent > 0.0
                         ? spring.force / ov.normal_extent
                         : spring.stiffness;
    dashpot = dashpot_coefficient(settings, m_eff, k) * (vn - dot(field_relative, n));
    fn += dashpot;
    // The tangential dashpot, on the tangential relative velocity beyond the field's.
    tangential_dashpot =
        -tangential_dashpot_coefficient(settings, m_eff, props.ks) * (vt - dot(field_relative, t));
  }

  // Tangential: incremental spring dFt = -ks vt dt, stored along the current tangent (so it
  // turns with the contact plane), capped at mu Fn.
  const double mu = settings.friction_override >= 0.0 ? settings.friction_override : props.friction;
  double ft_new = ft - props.ks * vt * dt;
  bool sliding = false;
  if (settings.coulomb == CoulombCap::Elastic) {
    // The spring alone against mu times the normal spring's force (>= 0: a pulling dashpot
    // neither lowers the cap nor clears the stored force); the dashpot after the cap, while the
    // spring sticks (in slip it would add c_t times the slip speed to the friction).
    const double cap = mu * spring.force;
    if (std::fabs(ft_new) > cap) {
      ft_new = std::copysign(cap, ft_new);
      tangential_dashpot = 0.0;
      sliding = true;
    }
  } else {
    const double cap = fn > 0.0 ? mu * fn : 0.0;
    if (std::fabs(ft_new) > cap) {
      ft_new = std::copysign(cap, ft_new);
      tangential_dashpot = 0.0;  // sliding: friction alone, no viscous shear force
      sliding = true;
    } else if (std::fabs(ft_new + tangential_dashpot) > cap) {
      tangential_dashpot = std::copysign(cap, ft_new + tangential_dashpot) - ft_new;
    }
  }

  ContactResult r;
  r.force_on_a = t * (ft_new + tangential_dashpot) - n * fn;
  r.point = point;
  r.normal_force = fn;
  r.dashpot_force = dashpot;
  r.tangential_force = ft_new;
  r.tangential_dashpot = tangential_dashpot;
  r.sliding = sliding;
  return r;
}

}  // namespace polydem
