// The energy law's force is the gradient of W(A) = kn A^2 / (2 L^2) (manual/physics.md, Contact
// law): against central finite differences of the exact overlap area, for random pairs of study
// polygons, the force on each grain and its torque are -dW/dx and -dW/dtheta. And the two
// contact-stiffness choices of the dashpot and the two Coulomb caps on prescribed overlaps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/overlap.hpp"
#include "core/shape.hpp"
#include "physics/contact_law.hpp"
#include "util/random.hpp"

using namespace polydem;

namespace {

std::vector<Vec2> outline(const Shape& s, Vec2 x, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle);
  std::vector<Vec2> out;
  for (const Vec2& v : s.vertices) out.push_back(x + Vec2{c * v.x - sn * v.y, sn * v.x + c * v.y});
  return out;
}

double overlap_area(const Shape& a, Vec2 xa, double ta, const Shape& b, Vec2 xb, double tb) {
  const std::vector<Vec2> pa = outline(a, xa, ta), pb = outline(b, xb, tb);
  Overlap ov;
  if (!polygon_overlap(pa.data(), static_cast<int>(pa.size()), pb.data(),
                       static_cast<int>(pb.size()), ov))
    return 0.0;
  return ov.area;
}

Shape pentagon() {
  return make_shape("A", {{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}}, 1e-3);
}
Shape hexagon() {
  return make_shape("B", {{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}},
                    0.8e-3);
}

}  // namespace

TEST(EnergyLaw, ForceAndTorqueAreMinusTheGradientOfTheOverlapEnergy) {
  const Shape a = pentagon(), b = hexagon();
  const double kn = 2e8, length = 1.5e-3;
  ContactSettings energy;
  energy.normal = NormalLaw::Energy;
  PairProperties props{kn, 0.0, 0.0, length};
  Random rng(5);
  int tested = 0;
  for (int trial = 0; trial < 200 && tested < 40; ++trial) {
    const Vec2 xa{0.0, 0.0};
    const double ta = rng.uniform(0, 6.283185307179586), tb = rng.uniform(0, 6.283185307179586);
    const double dir = rng.uniform(0, 6.283185307179586);
    const double distance = rng.uniform(1.6e-3, 2.6e-3);
    const Vec2 xb{distance * std::cos(dir), distance * std::sin(dir)};
    const std::vector<Vec2> pa = outline(a, xa, ta), pb = outline(b, xb, tb);
    Overlap ov;
    if (!polygon_overlap(pa.data(), 5, pb.data(), 6, ov) || ov.area < 1e-9) continue;
    ++tested;
    const ContactResult r =
        contact_force(ov, {xa, {}, 0.0}, {xb, {}, 0.0}, props, energy, 1.0, 0.0, 1e-7);
    // W(A) and its derivatives by central differences of A (h: 1e-9 m, 1e-6 rad).
    const auto energy_at = [&](Vec2 dxa, double dta) {
      const double area = overlap_area(a, xa + dxa, ta + dta, b, xb, tb);
      return kn * area * area / (2.0 * length * length);
    };
    const double h = 1e-9, ht = 1e-6;
    const Vec2 gradient{(energy_at({h, 0}, 0) - energy_at({-h, 0}, 0)) / (2 * h),
                        (energy_at({0, h}, 0) - energy_at({0, -h}, 0)) / (2 * h)};
    const double torque_fd = -(energy_at({}, ht) - energy_at({}, -ht)) / (2 * ht);
    const double scale = norm(r.force_on_a);
    EXPECT_NEAR(r.force_on_a.x, -gradient.x, 1e-5 * scale) << trial;
    EXPECT_NEAR(r.force_on_a.y, -gradient.y, 1e-5 * scale) << trial;
    const double torque = cross(r.point - xa, r.force_on_a);
    EXPECT_NEAR(torque, torque_fd, 1e-5 * scale * a.radius) << trial;
    // And b's torque from the opposite force at the same point.
    const auto energy_b = [&](double dtb) {
      const double area = overlap_area(a, xa, ta, b, xb, tb + dtb);
      return kn * area * area / (2.0 * length * length);
    };
    const double torque_b_fd = -(energy_b(ht) - energy_b(-ht)) / (2 * ht);
    EXPECT_NEAR(cross(r.point - xb, -r.force_on_a), torque_b_fd, 1e-5 * scale * b.radius);
  }
  EXPECT_GE(tested, 40);
}

TEST(EnergyLaw, FaceContactAsWideAsTheReferenceLengthKeepsTheDepthLawForce) {
  // Face to face, width w, depth delta: A = w delta, chord w. kn A chord / L^2 = kn delta at
  // w = L and kn delta (w / L)^2 otherwise; the force acts through the chord's midpoint.
  Overlap ov;
  ov.area = 2e-3 * 1e-6;
  ov.chord = 2e-3;
  ov.normal = {1.0, 0.0};
  ov.centroid = {0.0, 0.3e-3};
  ov.chord_midpoint = {0.0, 0.25e-3};
  ContactSettings energy;
  energy.normal = NormalLaw::Energy;
  ContactResult r = contact_force(ov, {}, {{1e-3, 0}, {}, 0}, {1e8, 0, 0, 2e-3}, energy, 1, 0, 1);
  EXPECT_DOUBLE_EQ(r.normal_force, 1e8 * 1e-6);
  EXPECT_EQ(r.point.y, 0.25e-3);
  r = contact_force(ov, {}, {{1e-3, 0}, {}, 0}, {1e8, 0, 0, 1e-3}, energy, 1, 0, 1);
  EXPECT_DOUBLE_EQ(r.normal_force, 4.0 * 1e8 * 1e-6);
}

TEST(ContactDashpot, ContactStiffnessIsTheSpringForceOverTheNormalExtent) {
  // A vertex of half-angle 45 degrees pushed delta into an edge: A = delta^2, chord 2 delta,
  // extent delta; the depth law's force kn delta / 2, its stiffness kn / 2.
  const double delta = 1e-6, kn = 1e8, m = 0.01, zeta = 0.3;
  Overlap ov;
  ov.area = delta * delta;
  ov.chord = 2 * delta;
  ov.normal_extent = delta;
  ov.normal = {1.0, 0.0};
  ContactSettings s;
  s.damping = Damping::Viscous;
  s.viscous_zeta = zeta;
  const BodyMotion approaching{{0, 0}, {1.0, 0.0}, 0.0};
  const ContactResult nominal =
      contact_force(ov, approaching, {{1e-3, 0}, {}, 0}, {kn, 0, 0}, s, m, 0, 1e-8);
  s.dashpot = DashpotStiffness::Contact;
  const ContactResult own =
      contact_force(ov, approaching, {{1e-3, 0}, {}, 0}, {kn, 0, 0}, s, m, 0, 1e-8);
  EXPECT_DOUBLE_EQ(nominal.dashpot_force, 2 * zeta * std::sqrt(m * kn));
  EXPECT_DOUBLE_EQ(own.dashpot_force, 2 * zeta * std::sqrt(m * kn / 2));
}

TEST(ContactCoulomb, ElasticCapIgnoresThePullingDashpotAndAddsTheTangentialDashpotAfter) {
  // Face contact, spring 100 N; separating at 1 m/s, so the normal dashpot pulls.
  Overlap ov;
  ov.area = 2e-3 * 1e-6;
  ov.chord = 2e-3;
  ov.normal_extent = 1e-6;
  ov.normal = {1.0, 0.0};
  ContactSettings s;
  s.damping = Damping::Viscous;
  s.viscous_zeta = 0.9;
  const BodyMotion separating{{0, 0}, {-1.0, 0.0}, 0.0};
  const PairProperties props{1e8, 1e8, 0.5};
  const double m = 0.01;  // c = 1.8 sqrt(1e6) = 1800 N s/m: the dashpot pulls 1800 N
  ContactResult r = contact_force(ov, separating, {{1e-3, 0}, {}, 0}, props, s, m, 30.0, 1e-8);
  EXPECT_EQ(r.tangential_force, 0.0);  // the total cap: Fn < 0 clears the stored force
  s.coulomb = CoulombCap::Elastic;
  r = contact_force(ov, separating, {{1e-3, 0}, {}, 0}, props, s, m, 30.0, 1e-8);
  EXPECT_EQ(r.tangential_force, 30.0);  // below 0.5 * 100 N: kept
  EXPECT_FALSE(r.sliding);
  // Sticking and sliding tangentially (+y) at 1 m/s: the spring at 40 N is below the cap of
  // 50 N, the dashpot -c_t vt = -1800 N is added after it.
  const BodyMotion sliding{{0, 0}, {0.0, 1.0}, 0.0};
  r = contact_force(ov, sliding, {{1e-3, 0}, {}, 0}, props, s, m, -40.0, 1e-8);
  EXPECT_DOUBLE_EQ(r.tangential_force, -40.0 - 1e8 * 1e-8);
  EXPECT_DOUBLE_EQ(r.tangential_dashpot, -1800.0);
  // Beyond the cap the spring slides at mu Fn_spring and the dashpot is off.
  r = contact_force(ov, sliding, {{1e-3, 0}, {}, 0}, props, s, m, -60.0, 1e-8);
  EXPECT_DOUBLE_EQ(r.tangential_force, -50.0);
  EXPECT_EQ(r.tangential_dashpot, 0.0);
  EXPECT_TRUE(r.sliding);
}
