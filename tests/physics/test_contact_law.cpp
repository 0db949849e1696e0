// Unit tests of the contact force law alone: normal spring, dashpot, tangential spring and
// Coulomb cap, for a prescribed overlap geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/contact_law.hpp"

using namespace polydem;

namespace {

Overlap face_overlap(double width, double depth) {
  Overlap ov;
  ov.area = width * depth;
  ov.chord = width;
  ov.centroid = {0.0, 0.0};
  ov.normal = {1.0, 0.0};
  return ov;
}

PairProperties props(double kn, double ks, double mu) { return {kn, ks, mu}; }

ContactSettings viscous(double zeta) {
  ContactSettings s;
  s.damping = Damping::Viscous;
  s.viscous_zeta = zeta;
  return s;
}

}  // namespace

TEST(ContactLaw, DepthLawForceIsStiffnessTimesMeanPenetration) {
  const Overlap ov = face_overlap(2e-3, 1e-6);
  const BodyMotion a{{-1e-3, 0}, {}, 0};
  const BodyMotion b{{1e-3, 0}, {}, 0};
  const ContactResult r = contact_force(ov, a, b, props(1e8, 5e7, 0.5), {}, 1.0, 0.0, 1e-7);
  EXPECT_DOUBLE_EQ(r.normal_force, 1e8 * 1e-6);
  // The force on a pushes it away from b: along -normal.
  EXPECT_DOUBLE_EQ(r.force_on_a.x, -100.0);
  EXPECT_DOUBLE_EQ(r.force_on_a.y, 0.0);
  EXPECT_FALSE(r.sliding);
}

TEST(ContactLaw, AreaLawForceIsStiffnessTimesOverlapArea) {
  const Overlap ov = face_overlap(2e-3, 1e-6);
  ContactSettings s;
  s.normal = NormalLaw::Area;
  const ContactResult r = contact_force(ov, {}, {{1, 0}, {}, 0}, props(1e11, 0, 0), s, 1, 0, 1e-7);
  EXPECT_DOUBLE_EQ(r.normal_force, 1e11 * 2e-9);
}

TEST(ContactLaw, TangentialSpringOpposesSlipAndIsCappedByCoulomb) {
  const Overlap ov = face_overlap(2e-3, 1e-6);  // Fn = 100 N
  // a moves up (+y = +t for normal +x) relative to b.
  const BodyMotion a{{-1e-3, 0}, {0.0, 1.0}, 0};
  const BodyMotion b{{1e-3, 0}, {}, 0};
  const double dt = 1e-7;
  ContactResult r = contact_force(ov, a, b, props(1e8, 5e7, 0.5), {}, 1, 0.0, dt);
  EXPECT_DOUBLE_EQ(r.tangential_force, -5e7 * 1.0 * dt);
  EXPECT_LT(r.force_on_a.y, 0.0);
  EXPECT_FALSE(r.sliding);
  // A large stored force is capped at mu Fn and flagged as sliding.
  r = contact_force(ov, a, b, props(1e8, 5e7, 0.5), {}, 1, -80.0, dt);
  EXPECT_DOUBLE_EQ(r.tangential_force, -50.0);
  EXPECT_TRUE(r.sliding);
}

TEST(ContactLaw, FrictionOverrideReplacesMaterialFriction) {
  const Overlap ov = face_overlap(2e-3, 1e-6);
  ContactSettings s;
  s.friction_override = 0.0;
  const ContactResult r =
      contact_force(ov, {{0, 0}, {0, 1}, 0}, {}, props(1e8, 5e7, 0.5), s, 1, -10.0, 1e-7);
  EXPECT_DOUBLE_EQ(r.tangential_force, 0.0);
  EXPECT_TRUE(r.sliding);
}

TEST(ContactLaw, SpinAtTheForcePointContributesToRelativeVelocity) {
  // a spins about its centroid 1 mm to the left of the force point: v = omega x r = (0, w r).
  const Overlap ov = face_overlap(2e-3, 1e-6);
  const BodyMotion a{{-1e-3, 0}, {}, 1000.0};
  const ContactResult spin = contact_force(ov, a, {}, props(1e8, 5e7, 0.5), {}, 1, 0, 1e-7);
  const BodyMotion a_slide{{-1e-3, 0}, {0.0, 1.0}, 0.0};
  const ContactResult slide = contact_force(ov, a_slide, {}, props(1e8, 5e7, 0.5), {}, 1, 0, 1e-7);
  EXPECT_DOUBLE_EQ(spin.tangential_force, slide.tangential_force);
}

TEST(ContactLaw, DashpotAddsTwoZetaSqrtMkTimesApproachSpeed) {
  const Overlap ov = face_overlap(2e-3, 1e-6);
  ContactSettings s = viscous(0.3);
  const BodyMotion a{{-1e-3, 0}, {2.0, 0.0}, 0};
  const double m_eff = 0.01;
  const ContactResult r = contact_force(ov, a, {}, props(1e8, 0, 0), s, m_eff, 0, 1e-7);
  EXPECT_NEAR(r.normal_force, 100.0 + 2 * 0.3 * std::sqrt(m_eff * 1e8) * 2.0, 1e-9);
  // The dashpot's part is reported apart (the servo's springs' stress leaves it out).
  EXPECT_DOUBLE_EQ(r.dashpot_force, dashpot_coefficient(s, m_eff, 1e8) * 2.0);
  EXPECT_DOUBLE_EQ(r.normal_force - r.dashpot_force, 100.0);
  s.damping = Damping::Local;
  EXPECT_DOUBLE_EQ(contact_force(ov, a, {}, props(1e8, 0, 0), s, m_eff, 0, 1e-7).dashpot_force,
                   0.0);
}

// The tangential dashpot: -2 zeta_t sqrt(m_eff ks) vt beside the spring while it sticks; off
// while the spring slides; spring plus dashpot capped at mu Fn; by default of the normal ratio.
TEST(ContactLaw, TangentialDashpotOpposesSlipUntilTheCoulombCap) {
  const Overlap ov = face_overlap(2e-3, 1e-6);  // Fn = 100 N without the normal dashpot
  ContactSettings s = viscous(0.3);
  const double m_eff = 0.01, ks = 5e7, dt = 1e-7;
  EXPECT_DOUBLE_EQ(s.tangential_ratio(), 0.3);
  const double ct = 2.0 * 0.3 * std::sqrt(m_eff * ks);
  EXPECT_DOUBLE_EQ(tangential_dashpot_coefficient(s, m_eff, ks), ct);
  // a slides up (+t) at 1 mm/s relative to b, no normal motion: ct vt = 0.42 N.
  const BodyMotion a{{-1e-3, 0}, {0.0, 1e-3}, 0};
  ContactResult r = contact_force(ov, a, {}, props(1e8, ks, 0.5), s, m_eff, 10.0, dt);
  EXPECT_DOUBLE_EQ(r.tangential_force, 10.0 - ks * 1e-3 * dt);  // the spring alone is stored
  EXPECT_DOUBLE_EQ(r.tangential_dashpot, -ct * 1e-3);
  EXPECT_NEAR(r.force_on_a.y, r.tangential_force - ct * 1e-3, 1e-12);
  EXPECT_FALSE(r.sliding);
  // Sliding down at 1 mm/s, a spring of 49.8 N and the dashpot's +0.42 N pass the cap of 50 N:
  // the total is capped, the spring kept.
  const BodyMotion down{{-1e-3, 0}, {0.0, -1e-3}, 0};
  r = contact_force(ov, down, {}, props(1e8, ks, 0.5), s, m_eff, 49.8, dt);
  EXPECT_NEAR(r.tangential_force + r.tangential_dashpot, 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangential_force, 49.8 + ks * 1e-3 * dt);
  EXPECT_FALSE(r.sliding);
  // The spring beyond the cap slides: friction alone, no dashpot.
  r = contact_force(ov, a, {}, props(1e8, ks, 0.5), s, m_eff, -80.0, dt);
  EXPECT_DOUBLE_EQ(r.tangential_force, -50.0);
  EXPECT_DOUBLE_EQ(r.tangential_dashpot, 0.0);
  EXPECT_DOUBLE_EQ(r.force_on_a.y, -50.0);
  EXPECT_TRUE(r.sliding);
  // Its own ratio, and none at 0; none under local damping.
  s.tangential_zeta = 0.1;
  EXPECT_DOUBLE_EQ(tangential_dashpot_coefficient(s, m_eff, ks), ct / 3.0);
  s.tangential_zeta = 0.0;
  EXPECT_DOUBLE_EQ(contact_force(ov, a, {}, props(1e8, ks, 0.5), s, m_eff, 10.0, dt).force_on_a.y,
                   10.0 - ks * 1e-3 * dt);
  s.damping = Damping::Local;
  s.tangential_zeta = ContactSettings::kSameAsNormal;
  EXPECT_DOUBLE_EQ(tangential_dashpot_coefficient(s, m_eff, ks), 0.0);
}

// In the relative frame the tangential dashpot too sees only the motion beyond the field's.
TEST(ContactLaw, TangentialDashpotIgnoresTheSlipTheImposedFieldAccountsFor) {
  const Overlap ov = face_overlap(2e-3, 1e-6);
  ContactSettings s = viscous(0.3);
  VelocityField field;
  field.rate_y = -10.0;  // a, 2 mm above b, moves down relative to it at 20 mm/s (along -t)
  const BodyMotion a{{-1e-3, 1e-3}, field.at({-1e-3, 1e-3}), 0};
  const BodyMotion b{{1e-3, -1e-3}, field.at({1e-3, -1e-3}), 0};
  const Vec2 follows = field.difference(a.centroid, b.centroid);
  const ContactResult r = contact_force(ov, a, b, props(1e8, 5e7, 0.5), s, 0.5, 0.0, 1e-7, follows);
  EXPECT_DOUBLE_EQ(r.tangential_dashpot, 0.0);
  EXPECT_NE(contact_force(ov, a, b, props(1e8, 5e7, 0.5), s, 0.5, 0.0, 1e-7).tangential_dashpot,
            0.0);
}

TEST(MaterialMixing, SameMaterialKeepsItsValuesAndFrictionIsTheSmaller) {
  const Material a{"a", 2650, 2e8, 1e8, 0.5};
  const Material b{"b", 2650, 1e8, 1e8, 0.3};
  EXPECT_DOUBLE_EQ(pair_properties(a, a).kn, 2e8);
  EXPECT_DOUBLE_EQ(pair_properties(a, b).friction, 0.3);
  EXPECT_NEAR(pair_properties(a, b).kn, 2 * 2e8 * 1e8 / 3e8, 1e-6);
}

// In the relative frame the dashpot resists only the normal approach beyond what the imposed
// deformation accounts for: two bodies closing exactly at the field's rate feel the spring alone.
TEST(ContactLaw, DashpotIgnoresTheApproachTheImposedFieldAccountsFor) {
  const Overlap ov = face_overlap(2e-3, 1e-6);
  ContactSettings s = viscous(0.3);
  // Field: uniaxial compression along x at 10 /s about the origin; a at x = -1 mm, b at +1 mm
  // close at 20 mm/s, exactly the field's difference.
  VelocityField field;
  field.rate_x = -10.0;
  const BodyMotion a{{-1e-3, 0}, field.at({-1e-3, 0}), 0};
  const BodyMotion b{{1e-3, 0}, field.at({1e-3, 0}), 0};
  const Vec2 follows = field.difference(a.centroid, b.centroid);
  EXPECT_DOUBLE_EQ(follows.x, 0.02);
  const ContactResult relative =
      contact_force(ov, a, b, props(1e8, 5e7, 0.5), s, 0.5, 0.0, 1e-7, follows);
  EXPECT_DOUBLE_EQ(relative.normal_force, 1e8 * 1e-6);
  // Measured against rest, the same approach is damped: c * 0.02 m/s on top of the spring.
  const ContactResult absolute = contact_force(ov, a, b, props(1e8, 5e7, 0.5), s, 0.5, 0.0, 1e-7);
  EXPECT_DOUBLE_EQ(absolute.normal_force, 1e8 * 1e-6 + dashpot_coefficient(s, 0.5, 1e8) * 0.02);
  EXPECT_DOUBLE_EQ(dashpot_coefficient(s, 0.5, 1e8), 2.0 * 0.3 * std::sqrt(0.5 * 1e8));
}

// The field the walls impose: the centre moves with the mean of the walls, every point with
// the homogeneous strain rate about it; the walls themselves move with the field.
TEST(VelocityField, WallsMoveWithTheFieldTheyImpose) {
  VelocityField f;
  f.centre = {0.5, 1.0};
  f.centre_velocity = {0.1, -0.2};
  f.rate_x = 2.0;
  f.rate_y = -4.0;
  EXPECT_DOUBLE_EQ(f.at({0.5, 1.0}).x, 0.1);
  EXPECT_DOUBLE_EQ(f.at({1.0, 1.0}).x, 0.1 + 2.0 * 0.5);
  EXPECT_DOUBLE_EQ(f.at({0.5, 0.0}).y, -0.2 + 4.0);
  EXPECT_DOUBLE_EQ(f.difference({1.0, 2.0}, {0.5, 1.0}).y, -4.0);
  EXPECT_FALSE(f.at_rest());
  EXPECT_TRUE(VelocityField{}.at_rest());
}

// Cundall's local damping takes alpha |F| against the sign of the velocity it is given, per
// degree of freedom; a degree of freedom at rest is not damped.
TEST(LocalDamping, OpposesTheVelocityItSeesByAlphaTimesTheForce) {
  Vec2 f{10.0, -4.0};
  double torque = 2.0;
  add_local_damping(0.7, {1.0, 1.0}, -3.0, f, torque);
  EXPECT_DOUBLE_EQ(f.x, 10.0 - 7.0);
  EXPECT_DOUBLE_EQ(f.y, -4.0 - 2.8);
  EXPECT_DOUBLE_EQ(torque, 2.0 + 1.4);
  Vec2 g{10.0, -4.0};
  double t0 = 2.0;
  add_local_damping(0.7, {0.0, 0.0}, 0.0, g, t0);
  EXPECT_DOUBLE_EQ(g.x, 10.0);
  EXPECT_DOUBLE_EQ(g.y, -4.0);
  EXPECT_DOUBLE_EQ(t0, 2.0);
}
