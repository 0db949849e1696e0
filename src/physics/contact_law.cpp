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

const std::pair<NormalLaw, const char*> kNormalLaws[] = {{NormalLaw::Depth, "depth"},
                                                         {NormalLaw::Area, "area"}};
const std::pair<Damping, const char*> kDampings[] = {
    {Damping::None, "none"}, {Damping::Local, "local"}, {Damping::Viscous, "viscous"}};
const std::pair<DampingFrame, const char*> kFrames[] = {{DampingFrame::Relative, "relative"},
                                                        {DampingFrame::Absolute, "absolute"}};

}  // namespace

const char* normal_law_name(NormalLaw law) { return to_name(law, kNormalLaws); }
const char* damping_name(Damping damping) { return to_name(damping, kDampings); }
const char* damping_frame_name(DampingFrame frame) { return to_name(frame, kFrames); }
bool normal_law_from_name(const std::string& name, NormalLaw& law) {
  return from_name(name, kNormalLaws, law);
}
bool damping_from_name(const std::string& name, Damping& damping) {
  return from_name(name, kDampings, damping);
}
bool damping_frame_from_name(const std::string& name, DampingFrame& frame) {
  return from_name(name, kFrames, frame);
}

double effective_normal_stiffness(const ContactSettings& settings, double kn, double chord) {
  return settings.normal == NormalLaw::Depth ? kn : kn * chord;
}

double dashpot_coefficient(const ContactSettings& settings, double m_eff, double k) {
  if (settings.damping != Damping::Viscous || !(m_eff > 0.0) || !(k > 0.0)) return 0.0;
  return 2.0 * settings.viscous_zeta * std::sqrt(m_eff * k);
}

double tangential_dashpot_coefficient(const ContactSettings& settings, double m_eff, double ks) {
  if (settings.damping != Damping::Viscous || !(m_eff > 0.0) || !(ks > 0.0)) return 0.0;
  return 2.0 * settings.tangential_ratio() * std::sqrt(m_eff * ks);
}

ContactResult contact_force(const Overlap& ov, const BodyMotion& a, const BodyMotion& b,
                            const PairProperties& props, const ContactSettings& settings,
                            double m_eff, double ft, double dt, Vec2 field_relative) {
  const Vec2 n = ov.normal;
  const Vec2 t = perp(n);
  // Velocity of a relative to b at the force point; positive normal part = approaching.
  const Vec2 va = a.velocity + cross(a.omega, ov.centroid - a.centroid);
  const Vec2 vb = b.velocity + cross(b.omega, ov.centroid - b.centroid);
  const Vec2 v_rel = va - vb;
  const double vn = dot(v_rel, n);
  const double vt = dot(v_rel, t);

  // Normal: Fn = kn * delta, delta = A / chord (depth law), or Fn = kn * A (area law).
  double fn;
  double kn_eff;
  double dashpot = 0.0;
  double tangential_dashpot = 0.0;
  if (settings.normal == NormalLaw::Depth) {
    const double depth = ov.chord > 0.0 ? ov.area / ov.chord : 0.0;
    fn = props.kn * depth;
    kn_eff = props.kn;
  } else {
    fn = props.kn * ov.area;
    kn_eff = props.kn * ov.chord;
  }
  if (settings.damping == Damping::Viscous && m_eff > 0.0) {
    // Linear dashpot c = 2 zeta sqrt(m_eff k), not clipped while the polygons overlap, so that
    // the restitution is exactly e = exp(-pi zeta / sqrt(1 - zeta^2)). It resists the normal
    // relative velocity beyond what the imposed deformation accounts for.
    dashpot = dashpot_coefficient(settings, m_eff, kn_eff) * (vn - dot(field_relative, n));
    fn += dashpot;
    // The tangential dashpot, on the tangential relative velocity beyond the field's.
    tangential_dashpot =
        -tangential_dashpot_coefficient(settings, m_eff, props.ks) * (vt - dot(field_relative, t));
  }

  // Tangential: incremental spring dFt = -ks vt dt, stored along the current tangent (so it
  // turns with the contact plane), capped at mu Fn.
  const double mu = settings.friction_override >= 0.0 ? settings.friction_override : props.friction;
  double ft_new = ft - props.ks * vt * dt;
  const double cap = fn > 0.0 ? mu * fn : 0.0;
  bool sliding = false;
  if (std::fabs(ft_new) > cap) {
    ft_new = std::copysign(cap, ft_new);
    tangential_dashpot = 0.0;  // sliding: friction alone, no viscous shear force
    sliding = true;
  } else if (std::fabs(ft_new + tangential_dashpot) > cap) {
    tangential_dashpot = std::copysign(cap, ft_new + tangential_dashpot) - ft_new;
  }

  ContactResult r;
  r.force_on_a = t * (ft_new + tangential_dashpot) - n * fn;
  r.normal_force = fn;
  r.dashpot_force = dashpot;
  r.tangential_force = ft_new;
  r.tangential_dashpot = tangential_dashpot;
  r.sliding = sliding;
  return r;
}

}  // namespace polydem
