// The cylinder method at rest: a sample in equilibrium in water at a uniform pressure. The water
// pushes no grain (every wetted outline is closed, the wall-cut grains' too), and the stresses
// add up: the walls' total stress (contacts and water) is the grains' effective stress
// (Love-Weber) plus the water's stress (its forces' moment on the grains and its force on the
// walls, analysis/soil.hpp force_term_stress; u on the diagonal for a uniform u) plus the
// dynamic stress (the grains' net forces' moment: what inertia and damping carry). dyn, the
// dynamic stress over p', is then the skeleton's own residual whatever the back pressure: below
// 1e-4 on a sample really at rest. The 1.0e-3 it read at u0 = 300 kPa on samples consolidated to
// the decks' limit of the unbalanced force ratio (0.01) was mostly the water's: the dynamic
// stress then took the water's forces out of each grain's net force, which left in it the
// contact forces that balance them, i.e. the water's moment on the grains, where a creeping
// sample's sealed pores hold slightly uneven pressures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/soil.hpp"
#include "boundary/servo.hpp"
#include "sim/pore_pressure.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kPressure = 200e3;

// A dense 150-grain sample consolidated at 200 kPa with the decks' limits (unbalanced force
// ratio 0.01), and the same sample relaxed with its walls held still until that ratio is below
// 1e-5: really at rest.
struct RestSamples {
  LabSample consolidated, relaxed;
  double relaxed_ufr = 0.0;
};

const RestSamples& samples() {
  static RestSamples* made = [] {
    auto* s = new RestSamples;
    make_study_sample(s->consolidated.sim, 150, 3);
    if (!consolidate(s->consolidated.sim, kPressure, 0.0))
      throw Error("the at-rest sample did not consolidate");
    copy_state(s->consolidated.sim, s->relaxed.sim);
    Simulation& sim = s->relaxed.sim;
    for (int round = 0; round < 100; ++round) {
      sim.run(2000);
      s->relaxed_ufr = unbalanced_force_ratio(sim);
      if (s->relaxed_ufr < 1e-5) break;
    }
    if (!(s->relaxed_ufr < 1e-5)) throw Error("the at-rest sample did not come to rest");
    return s;
  }();
  return *made;
}

struct RestReading {
  double dyn = 0.0;
  Stress2 dynamic, inside, walls, water, total;
  // The walls' contact forces' moment about the box centre per volume,
  // -(1 / (A t)) sum f (x) (x_c - x_centre) over the wall contacts: the walls' contact stress
  // with the forces at their points (boundary_stress differs from it by overlap depth / size).
  Stress2 wall_moment;
  double excess = 0.0;  // the network's mean excess pressure (Pa)
};

// `steps` steps at rest (no stage: the walls stay where they are) of a copy of `sample`, drained
// (u0 < 0) or in the cylinder method's water at the back pressure u0.
RestReading at_rest(const Simulation& sample, double u0, long steps) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(sample, sim);
  if (u0 >= 0.0) {
    sim.lab().cylinder.kw = 2.2e9;
    sim.lab().cylinder.u0 = u0;
    ShearOptions options;  // the shear that is not run: its rate only enters the log's figures
    options.rate = 1.0;
    options.strain = 0.01;
    options.drainage = Drainage::Cylinder;
    prepare_shear(sim, options);
  }
  sim.run(steps);
  RestReading r;
  r.dyn = dynamic_stress_ratio(sim);
  r.dynamic = dynamic_stress(sim);
  r.inside = love_weber_stress(sim);
  r.walls = boundary_stress(sim);
  r.water = force_term_stress(sim);
  r.total = total_boundary_stress(sim);
  if (sim.find_force<PorePressure>()) r.excess = excess_pore_pressure(sim);
  const double volume = sim.boundary().area() * sim.thickness();
  const Vec2 centre = sim.boundary().imposed_field().centre;
  for (const WallContact& c : sim.boundary().touching) {
    r.wall_moment.xx -= c.force.x * (c.point - centre).x / volume;
    r.wall_moment.yy -= c.force.y * (c.point - centre).y / volume;
  }
  return r;
}

}  // namespace

// The check: at rest in water at a uniform pressure, dyn < 1e-4, for back pressures of
// 300 kPa and 1 MPa, on the sample really at rest; and on both samples every stress adds up,
// total = Love-Weber + the water's stress + dynamic, to round-off, with the water's stress the
// back pressure plus the excess that the sample's creep builds in its sealed pores. Measured on
// the sample left at the decks' limit (unbalanced force ratio 0.004): dyn 1.7e-3 with the
// water's moment on the grains counted as dynamic (the definition before 2026-12-25, which took
// the water's forces out of the grains' net forces and so left the contacts that balance them),
// 3.0e-4 drained; the same for u0 300 kPa and 1 MPa (not the back pressure: the creep's +29 Pa
// of excess pressure, uneven). With the dynamic stress of the grains' whole net force, what
// inertia and damping carry, both samples read the skeleton's residual.
TEST(CylinderAtRest, TheStressesAddUpAndTheDynamicStressIsTheSkeletonsResidual) {
  const RestSamples& s = samples();
  for (const Simulation* sample : {&s.relaxed.sim, &s.consolidated.sim}) {
    const bool relaxed = sample == &s.relaxed.sim;
    const RestReading drained = at_rest(*sample, -1.0, 200);
    for (const double u0 : {300e3, 1e6}) {
      const RestReading wet = at_rest(*sample, u0, 200);
      const double p = mean_stress(wet.inside);
      // The dynamic stress of before: the water's moment on the grains counted in it.
      const Stress2 moment{wet.water.xx - (wet.total.xx - wet.walls.xx),
                           wet.water.yy - (wet.total.yy - wet.walls.yy), wet.water.xy};
      const double old_dyn =
          std::sqrt(0.5 * ((wet.dynamic.xx + moment.xx) * (wet.dynamic.xx + moment.xx) +
                           (wet.dynamic.yy + moment.yy) * (wet.dynamic.yy + moment.yy) +
                           2.0 * (wet.dynamic.xy + moment.xy) * (wet.dynamic.xy + moment.xy))) /
          p;
      std::printf(
          "%s sample (ufr %.2g): u0 %.0f kPa: dyn %.3g in water (%.3g with the water's moment "
          "on the grains), %.3g drained; the water's stress %.8g / %.8g Pa (excess %.3g Pa)\n",
          relaxed ? "relaxed" : "consolidated",
          relaxed ? s.relaxed_ufr : unbalanced_force_ratio(s.consolidated.sim), u0 / 1e3, wet.dyn,
          old_dyn, drained.dyn, wet.water.xx, wet.water.yy, wet.excess);
      if (relaxed) {
        EXPECT_LT(wet.dyn, 1e-4) << "u0 " << u0;
        EXPECT_LT(drained.dyn, 1e-4);
      }
      // The water changes the skeleton's creep, not what the stresses read.
      EXPECT_NEAR(wet.dyn, drained.dyn, relaxed ? 1e-5 : 1e-3) << "u0 " << u0;
      EXPECT_NEAR(wet.inside.xx, drained.inside.xx, (relaxed ? 1e-5 : 1e-3) * p) << "u0 " << u0;
      // total = effective + water + dynamic: to round-off with the walls' contact forces at
      // their points, to overlap depth / size (2.7e-4 of p' here) with the walls' stresses.
      const double wall_water_xx = wet.total.xx - wet.walls.xx;
      const double wall_water_yy = wet.total.yy - wet.walls.yy;
      EXPECT_NEAR(wet.wall_moment.xx + wall_water_xx, wet.inside.xx + wet.water.xx + wet.dynamic.xx,
                  1e-9 * (p + u0));
      EXPECT_NEAR(wet.wall_moment.yy + wall_water_yy, wet.inside.yy + wet.water.yy + wet.dynamic.yy,
                  1e-9 * (p + u0));
      EXPECT_NEAR(wet.total.xx, wet.inside.xx + wet.water.xx + wet.dynamic.xx, 1e-3 * p);
      EXPECT_NEAR(wet.total.yy, wet.inside.yy + wet.water.yy + wet.dynamic.yy, 1e-3 * p);
      // The water's stress: the back pressure and the creep's excess pressure (tens of Pa).
      EXPECT_NEAR(wet.water.xx, u0 + wet.excess, 1e-3 * p) << "u0 " << u0;
      EXPECT_NEAR(wet.water.yy, u0 + wet.excess, 1e-3 * p) << "u0 " << u0;
    }
  }
}
