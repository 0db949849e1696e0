#pragma once
// The contact force law of the overlap-area penalty model (manual/physics.md, Contact law): a
// linear normal spring on the mean penetration depth (or on the overlap area), or the force of
// the energy W(A) = kn A^2 / (2 L^2) of the overlap area A; an incremental Cundall-Strack
// tangential spring capped by Coulomb friction; optional viscous damping.
// Under viscous damping a tangential dashpot acts beside the tangential spring. With the cap on
// the total (the default): the stored (spring) force is capped at mu Fn (Fn with the normal
// dashpot) and, while it slides, the dashpot is off; otherwise spring plus dashpot are capped at
// mu Fn. With the cap on the elastic part: the spring is capped at mu times the normal spring's
// force, and the dashpot is added after the cap while it sticks (off while it slides). Pure
// function of the overlap geometry, the relative motion and the stored tangential force.
#include <string>

#include "core/overlap.hpp"
#include "core/vec2.hpp"
#include "physics/damping.hpp"
#include "physics/material.hpp"

namespace polydem {

enum class NormalLaw { Depth, Area, Energy };
enum class Damping { None, Local, Viscous };
// The stiffness a dashpot's c = 2 zeta sqrt(m_eff k) takes: the law's nominal one (kn, kn chord
// or kn chord^2 / L^2: the normal force's rate with the chord held) or the contact's own secant
// stiffness Fn / (overlap extent along the normal), kn / 2 for a vertex in an edge under the
// depth law.
enum class DashpotStiffness { Nominal, Contact };
// What the Coulomb cap bounds: spring plus tangential dashpot at mu Fn (Fn with the normal
// dashpot), or the spring alone at mu Fn_spring, the dashpot added after.
enum class CoulombCap { Total, Elastic };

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
  DashpotStiffness dashpot = DashpotStiffness::Nominal;
  CoulombCap coulomb = CoulombCap::Total;
  // Friction override for every contact while >= 0 (consolidation `friction MU`).
  double friction_override = -1.0;

  // The tangential dashpot's ratio in effect.
  double tangential_ratio() const {
    return tangential_zeta == kSameAsNormal ? viscous_zeta : tangential_zeta;
  }
};

// The names of the settings' choices, one table each, as decks (`contact`) and restarts write
// them: "depth" / "area" / "energy", "none" / "local" / "viscous", "relative" / "absolute",
// "nominal" / "contact", "total" / "elastic". The _from_name functions return false for a name
// that is none of them.
const char* normal_law_name(NormalLaw law);
const char* damping_name(Damping damping);
const char* damping_frame_name(DampingFrame frame);
const char* dashpot_stiffness_name(DashpotStiffness stiffness);
const char* coulomb_cap_name(CoulombCap cap);
bool normal_law_from_name(const std::string& name, NormalLaw& law);
bool damping_from_name(const std::string& name, Damping& damping);
bool damping_frame_from_name(const std::string& name, DampingFrame& frame);
bool dashpot_stiffness_from_name(const std::string& name, DashpotStiffness& stiffness);
bool coulomb_cap_from_name(const std::string& name, CoulombCap& cap);

// The energy law's reference length L of a contact (m): the smaller of the two outlines' mean
// edge lengths (perimeter / vertex count; a wall contact: the particle's own). A face contact of
// width L has the depth law's force kn delta; one of width w has kn delta (w / L)^2.
double mean_edge_length(const Vec2* outline, int count);

// Motion of one side of the contact, evaluated at its centroid.
struct BodyMotion {
  Vec2 centroid;
  Vec2 velocity;
  double omega = 0.0;
};

struct ContactResult {
  Vec2 force_on_a;                // force on body a (the force on b is its opposite), N
  Vec2 point;                     // where it acts: the overlap centroid, the chord midpoint
                                  // under the energy law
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
// on all of it. Under the energy law props.reference_length is the contact's L (a chord of the
// contact when it is not positive).
ContactResult contact_force(const Overlap& ov, const BodyMotion& a, const BodyMotion& b,
                            const PairProperties& props, const ContactSettings& settings,
                            double m_eff, double ft, double dt, Vec2 field_relative = Vec2{});

// The dashpot coefficient c = 2 zeta sqrt(m_eff k) of a contact of normal stiffness k (N/m)
// under viscous damping (0 otherwise), in N s/m.
double dashpot_coefficient(const ContactSettings& settings, double m_eff, double k);
// The same for the tangential dashpot, of ratio tangential_ratio() on the shear stiffness ks.
double tangential_dashpot_coefficient(const ContactSettings& settings, double m_eff, double ks);

// Normal stiffness of a contact seen by the time-step estimate (N/m): kn for the depth law,
// kn times a characteristic chord for the area law, kn for the energy law (the stiffness of a
// face contact as wide as its reference length).
double effective_normal_stiffness(const ContactSettings& settings, double kn, double chord);

}  // namespace polydem
