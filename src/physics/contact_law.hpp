#pragma once
// The contact force law of the overlap-area penalty model (manual/physics.md, Contact law): a
// linear normal spring on the mean penetration depth (or on the overlap area), an incremental
// Cundall-Strack tangential spring capped by Coulomb friction, optional viscous damping.
// Under viscous damping a tangential dashpot acts beside the tangential spring: the stored
// (spring) force is capped at mu Fn and, while it slides, the dashpot is off (no viscous
// shear force in slip); otherwise spring plus dashpot are capped at mu Fn. Pure function of the
// overlap geometry, the relative motion and the stored tangential force.
#include <string>

#include "core/overlap.hpp"
#include "core/vec2.hpp"
#include "physics/damping.hpp"
#include "physics/material.hpp"

namespace polydem {

enum class NormalLaw { Depth, Area };
enum class Damping { None, Local, Viscous };

struct ContactSettings {
  NormalLaw normal = NormalLaw::Depth;
  Damping damping = Damping::None;
  double local_alpha = 0.0;   // Cundall local damping coefficient (PFC default 0.7)
  double viscous_zeta = 0.0;  // critical damping ratio of the normal dashpot
  // Critical damping ratio of the tangential dashpot (on ks) under viscous damping, which
  // damps the sliding and rolling motion the normal dashpot leaves free; kSameAsNormal: the
  // normal dashpot's ratio (the default).
  static constexpr double kSameAsNormal = -1.0;
  double tangential_zeta = kSameAsNormal;
  // What local damping and the dashpot measure velocities against (physics/damping.hpp).
  DampingFrame frame = DampingFrame::Relative;
  // Friction override for every contact while >= 0 (consolidation `friction MU`).
  double friction_override = -1.0;

  // The tangential dashpot's ratio in effect.
  double tangential_ratio() const {
    return tangential_zeta == kSameAsNormal ? viscous_zeta : tangential_zeta;
  }
};

// The names of the settings' choices, one table each, as decks (`contact`) and restarts write
// them: "depth" / "area", "none" / "local" / "viscous", "relative" / "absolute". The _from_name
// functions return false for a name that is none of them.
const char* normal_law_name(NormalLaw law);
const char* damping_name(Damping damping);
const char* damping_frame_name(DampingFrame frame);
bool normal_law_from_name(const std::string& name, NormalLaw& law);
bool damping_from_name(const std::string& name, Damping& damping);
bool damping_frame_from_name(const std::string& name, DampingFrame& frame);

// Motion of one side of the contact, evaluated at its centroid.
struct BodyMotion {
  Vec2 centroid;
  Vec2 velocity;
  double omega = 0.0;
};

struct ContactResult {
  Vec2 force_on_a;                // force on body a (the force on b is its opposite), N
  double normal_force = 0;        // normal force, N (compressive > 0; the dashpot may pull)
  double dashpot_force = 0;       // the dashpot's part of normal_force, N (0 without one)
  double tangential_force = 0;    // new stored (spring) tangential force along perp(normal), on a
  double tangential_dashpot = 0;  // the tangential dashpot's force along perp(normal), on a
  bool sliding = false;
};

// a, b: the two bodies (normal from a to b). ft: the stored tangential force of the contact
// (force on a along t = perp(normal)) from the previous step; m_eff: effective mass for the
// viscous damping; dt: time step. field_relative: the velocity of a relative to b that the
// imposed deformation accounts for (VelocityField::difference of the centroids; zero in the
// absolute frame): the dashpots act on the rest of the relative velocity, the tangential spring
// on all of it.
ContactResult contact_force(const Overlap& ov, const BodyMotion& a, const BodyMotion& b,
                            const PairProperties& props, const ContactSettings& settings,
                            double m_eff, double ft, double dt, Vec2 field_relative = Vec2{});

// The dashpot coefficient c = 2 zeta sqrt(m_eff k) of a contact of normal stiffness k (N/m)
// under viscous damping (0 otherwise), in N s/m.
double dashpot_coefficient(const ContactSettings& settings, double m_eff, double k);
// The same for the tangential dashpot, of ratio tangential_ratio() on the shear stiffness ks.
double tangential_dashpot_coefficient(const ContactSettings& settings, double m_eff, double ks);

// Normal stiffness of a contact seen by the time-step estimate (N/m): kn for the depth law,
// kn times a characteristic chord for the area law.
double effective_normal_stiffness(const ContactSettings& settings, double kn, double chord);

}  // namespace polydem
