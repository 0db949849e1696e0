// The pore network as a whole: undrained compression (manual/physics.md, Closed-form checks: a
// closed network), the permeameter (Darcy), remeshing that conserves water, degenerate inputs,
// restarts and the storage sort.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/clip.hpp"
#include "fluid/packing.hpp"
#include "fluid/pore_network.hpp"
#include "fluid/pore_remap.hpp"
#include "fluid/pore_stiffness.hpp"
#include "fluid/study_water.hpp"

using namespace polydem;
using polydem::test::Scene;
using polydem::test::study_water;

namespace {

double sum_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

// Drift of the central-difference scheme: positions and outlines by dt * velocity, walls too.
void drift(Scene& s, double dt) {
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    s.move(i, dt * s.particles.velocity[i], dt * s.particles.omega[i]);
  s.walls.move(dt);
}

void expect_finite(const PoreNetwork& net) {
  for (double u : net.pressure()) ASSERT_TRUE(std::isfinite(u));
  for (double v : net.storage()) ASSERT_GT(v, 0.0);
  ASSERT_TRUE(std::isfinite(net.water()));
}

}  // namespace

// Closed network, grains frozen, the top wall moving down: the water W = V + S u / Kw is
// conserved, so the storage-weighted mean pressure is (S u0 + Kw (V - V')) / S' exactly (sums
// over pores; S = V but in the pores at their floor), u' - u = -Kw dV / V_void to first order,
// whatever the conductances; the wall sweeps its whole length (the grains it cuts are solid of
// the wall pores on either side of the wall line); once the wall stops, the pipes even the
// pressure out.
TEST(PoreNetwork, ClosedNetworkUnderImposedVolumeChangeRisesByKwDvOverV) {
  std::vector<double> means;
  for (double diameter : {450e-6, 45e-6, 4.5e-6}) {
    Scene s = test::dense_packing();
    PoreNetworkSettings settings = study_water();
    settings.diameter = diameter;
    PoreNetwork net(settings);
    net.start(s.particles, s.shapes, s.walls);
    const double v0 = net.void_volume(), s0 = net.storage_volume(), w0 = net.water();
    const double wet_length = net.wall_forces()[kTop] / (settings.u0 * s.thickness);
    EXPECT_NEAR(wet_length, s.walls.width(), 1e-12 * s.walls.width());
    s.walls.velocity[kTop] = -1e-3;  // m/s
    const double dt = 1e-7;
    for (int step = 0; step < 100; ++step) {
      drift(s, dt);
      ASSERT_FALSE(net.advance(s.particles, s.walls, dt));
    }
    const double v1 = net.void_volume();
    const double dv = v1 - v0;
    // To first order the wall sweeps its length (the box's corners add a second-order term).
    EXPECT_NEAR(dv, -1e-3 * 100 * dt * wet_length * s.thickness, 1e-3 * std::fabs(dv));
    EXPECT_NEAR(net.water(), w0, 1e-14 * w0);
    const double exact = (s0 * settings.u0 + settings.kw * (v0 - v1)) / net.storage_volume();
    EXPECT_NEAR(net.mean_pressure(), exact, 1e-9 * exact);
    const double linear = settings.u0 - settings.kw * dv / v0;
    EXPECT_NEAR(net.mean_pressure(), linear, 1e-3 * (linear - settings.u0));
    means.push_back(net.mean_pressure());
    {  // the step's one-pass reading: the same bits as the separate readers
      std::vector<Vec2> force(s.particles.size()), force1(s.particles.size());
      std::vector<double> torque(s.particles.size(), 0.0), torque1(s.particles.size(), 0.0);
      net.add_particle_forces(force.data(), torque.data());
      const PoreNetwork::Loads loads = net.add_loads(force1.data(), torque1.data());
      EXPECT_EQ(loads.mean_pressure, net.mean_pressure());
      EXPECT_EQ(loads.wall, net.wall_forces());
      EXPECT_EQ(loads.sealed_stiffness, net.sealed_wall_stiffness());
      for (std::size_t i = 0; i < force.size(); ++i)
        ASSERT_TRUE(force1[i] == force[i] && torque1[i] == torque[i]) << i;
    }
    // Wall stopped: long steps (backward Euler: 1 / (1 + dt / tau) per step) even it out.
    s.walls.velocity[kTop] = 0.0;
    const double rise = linear - settings.u0;
    const double spread = net.max_pressure() - net.min_pressure();
    for (int step = 0; step < 3; ++step) net.advance(s.particles, s.walls, 1e9);  // dt >> tau
    std::printf(
        "d = %g m: mean rise %.6g Pa (linear estimate %.6g); spread %.3g Pa after the "
        "wall, %.3g Pa after the rest\n",
        diameter, net.mean_pressure() - settings.u0, rise, spread,
        net.max_pressure() - net.min_pressure());
    EXPECT_LT(net.max_pressure() - net.min_pressure(), 1e-6 * rise);
    EXPECT_NEAR(net.mean_pressure(), means.back(), 1e-9 * rise);
  }
  EXPECT_NEAR(means[1], means[0], 1e-9 * means[0]);
  EXPECT_NEAR(means[2], means[0], 1e-9 * means[0]);
}

// Two pores and one pipe through the whole network (an empty box: two triangles), nothing moving:
// the backward-Euler closed form of manual/physics.md (Closed-form checks: two pores, one pipe; the
// solver's own test covers the time steps from tau/100 to 100 tau).
TEST(PoreNetwork, EmptyBoxIsTwoPoresWhosePressuresEvenOutAsTheClosedForm) {
  Scene s;
  s.shapes = test::study_shapes();
  s.set_box(0.0, 0.01, 0.0, 0.01);
  PoreNetwork net(study_water());
  net.start(s.particles, s.shapes, s.walls);
  ASSERT_EQ(net.pore_count(), 2u);
  net.set_pressure({2e5, 1e4});
  const double v1 = net.storage()[0], v2 = net.storage()[1];
  const double c = net.links().pipe_conductance[0];
  const double tau = 1.0 / (net.settings().kw * c * (1.0 / v1 + 1.0 / v2));
  const double w = net.water();
  for (int n = 1; n <= 20; ++n) {
    net.advance(s.particles, s.walls, 0.5 * tau);
    const double d = net.pressure()[0] - net.pressure()[1];
    EXPECT_NEAR(d / 1.9e5, std::pow(1.5, -n), 1e-9);
  }
  EXPECT_NEAR(net.water(), w, 1e-15 * w);
  EXPECT_NEAR(v1 * net.pressure()[0] + v2 * net.pressure()[1], v1 * 2e5 + v2 * 1e4,
              1e-9 * v1 * 2e5);
}

// Cavitation: a closed network (grains frozen, pipes wide enough for one pressure) whose top
// wall moves out. The pressure falls as -Kw dV / V until it reaches the vapour pressure PV; from
// there it holds PV, no pore goes below it, and the volume the water can no longer fill is
// vapour: sum Phi = sum V + sum S PV / Kw - W0 once the pressures have evened, the water
// conserved to 1e-12 at every step. Moving the wall
// back, the vapour condenses while the pressure stays at PV, and only then does it rise: back at
// the start, the pressure is u0 again and no vapour is left.
TEST(PoreNetwork, WaterCavitatesAtItsVapourPressureAndCondensesBeforeItsPressureRises) {
  Scene s = test::dense_packing();
  PoreNetworkSettings settings = study_water();
  settings.diameter = 4.5e-3;  // 1e4 times the study's conductance: the pores stay even
  settings.u0 = 100e3;
  settings.vapour_pressure = 2.3e3;
  PoreNetwork net(settings);
  net.start(s.particles, s.shapes, s.walls);
  const double w0 = net.water(), v0 = net.void_volume();
  const double pv = settings.vapour_pressure;
  // The volume change that takes the water from u0 to PV, and a wall speed that gets there in
  // 60 steps; then as far again.
  const double dt = 1e-7;
  const double to_pv = (settings.u0 - pv) * net.storage_volume() / settings.kw;
  const double speed = to_pv / (60 * dt * s.walls.width() * s.thickness);
  s.walls.velocity[kTop] = speed;
  bool cavitated = false;
  double first_vapour_strain = -1.0, largest_vapour = 0.0;
  for (int step = 0; step < 120; ++step) {
    drift(s, dt);
    ASSERT_FALSE(net.advance(s.particles, s.walls, dt));
    EXPECT_NEAR(net.water(), w0, 1e-12 * w0) << step;
    EXPECT_GE(net.min_pressure(), pv - 1e-6 * settings.u0) << step;
    if (net.vapour_volume() > 0.0 && !cavitated) {
      cavitated = true;
      first_vapour_strain = step;
    }
    if (cavitated && step >= first_vapour_strain + 20) {
      // Every pore at PV once the pipes have evened the pressures (a few steps): the vapour is
      // the volume beyond what the water fills at PV.
      const double expected = net.void_volume() + net.storage_volume() * pv / settings.kw - w0;
      EXPECT_NEAR(net.vapour_volume(), expected, 1e-3 * to_pv) << step;
      EXPECT_NEAR(net.max_pressure(), pv, 1e-3 * (settings.u0 - pv)) << step;
    }
    largest_vapour = std::max(largest_vapour, net.vapour_volume());
  }
  EXPECT_TRUE(cavitated);
  EXPECT_NEAR(first_vapour_strain, 60, 3) << "cavitation starts where -Kw dV / V reaches PV";
  EXPECT_GT(largest_vapour, 0.9 * to_pv);
  EXPECT_GT(net.cavitated_pores(), 0u);  // a bubble: the other pores are liquid at PV
  {  // A network holding vapour continues from its state (a restart) bit for bit.
    PoreNetwork copy = PoreNetwork::from_state(net.state(s.particles), s.particles, s.walls);
    EXPECT_GT(copy.vapour_volume(), 0.0);
    Scene b = s;
    for (int step = 0; step < 20; ++step) {
      drift(s, dt);
      drift(b, dt);
      ASSERT_FALSE(net.advance(s.particles, s.walls, dt));
      ASSERT_FALSE(copy.advance(b.particles, b.walls, dt));
    }
    EXPECT_EQ(copy.pressure(), net.pressure());
    EXPECT_EQ(copy.vapour(), net.vapour());
  }
  // Back: the vapour condenses first, at PV; then the pressure rises to u0 at the start.
  s.walls.velocity[kTop] = -speed;
  double last_vapour = net.vapour_volume();
  bool pressure_rose = false;
  for (int step = 0; step < 140; ++step) {
    drift(s, dt);
    ASSERT_FALSE(net.advance(s.particles, s.walls, dt));
    EXPECT_NEAR(net.water(), w0, 1e-12 * w0) << step;
    EXPECT_LE(net.vapour_volume(), last_vapour + 1e-9 * to_pv) << step;
    for (std::size_t i = 0; i < net.pore_count(); ++i)
      if (net.vapour()[i] > 0.0) EXPECT_EQ(net.pressure()[i], pv) << "pore " << i;
    if (net.vapour_volume() > 0.0) {
      EXPECT_FALSE(pressure_rose) << "vapour left after the pressure rose, step " << step;
      // The liquid pores push water into the bubble: a little above PV, not more.
      EXPECT_LT(net.mean_pressure(), pv + 5e-3 * (settings.u0 - pv)) << step;
    } else if (net.mean_pressure() > pv + 1e-2 * (settings.u0 - pv)) {
      pressure_rose = true;
    }
    last_vapour = net.vapour_volume();
  }
  EXPECT_TRUE(pressure_rose);
  EXPECT_EQ(net.vapour_volume(), 0.0);
  EXPECT_NEAR(net.void_volume(), v0, 1e-6 * v0);
  EXPECT_NEAR(net.mean_pressure(), settings.u0, 1e-3 * settings.u0);
}

// The rate form's error in the total void is second order and has one sign while walls move
// (fluid/wall_drift.hpp); with WallDrift the void is exact at every step:
// sum_i V_i = t (W H - sum_p area(P)), every grain whole (its part beyond a wall in the wall
// pores), here with all four walls moving, grains pushed through them and spinning.
TEST(PoreNetwork, TotalVoidIsExactAtEveryStepWhileWallsPushGrains) {
  Scene s = test::dense_packing();
  PoreNetwork net(study_water());
  net.start(s.particles, s.shapes, s.walls);
  Random rng(12);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.velocity[i] = {rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)};
    s.particles.omega[i] = rng.uniform(-50, 50);
  }
  s.walls.velocity = {0.02, -0.03, 0.05, -0.04};
  const double dt = 1e-6;
  double worst = 0.0;
  double solid = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    solid += s.shapes[static_cast<std::size_t>(s.particles.shape[i])].area;
  for (int step = 0; step < 100; ++step) {
    drift(s, dt);
    if (net.advance(s.particles, s.walls, dt)) break;
    const double exact = s.thickness * (s.walls.area() - solid);
    worst = std::max(worst, std::fabs(net.void_volume() - exact) / exact);
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_GE(net.steps_since_remesh(), 50);  // it did run
}

// Permeameter: bottom and top drained at different pressures, grains frozen. Steady state
// (reached in one backward-Euler step of a long dt): the flux through the sample is the same
// at both ends, proportional to the pressure difference and to d^4. Reports the network's
// permeability k = Q mu H / (dP W t) against the square-lattice estimate pi d^4 / (128 a t).
TEST(PoreNetwork, PermeameterFluxIsProportionalToPressureDifferenceAndToD4) {
  const Scene s = test::dense_packing();
  double flux[3];
  const double diameters[3] = {450e-6, 450e-6, 225e-6};
  const double differences[3] = {1e4, 2e4, 1e4};
  for (int run = 0; run < 3; ++run) {
    PoreNetworkSettings settings = study_water();
    settings.diameter = diameters[run];
    PoreNetwork net(settings);
    net.start(s.particles, s.shapes, s.walls);
    net.set_drain(kBottom, {true, settings.u0 + differences[run]});
    net.set_drain(kTop, {true, settings.u0});
    for (int step = 0; step < 3; ++step) net.advance(s.particles, s.walls, 10.0);
    const auto q = net.drain_flow();
    EXPECT_NEAR(q[kBottom], -q[kTop], 1e-9 * std::fabs(q[kTop]));  // steady: what enters leaves
    EXPECT_EQ(q[kLeft], 0.0);
    flux[run] = q[kTop];
    if (run == 0) {
      const double k = q[kTop] * settings.viscosity * s.walls.height() /
                       (differences[run] * s.walls.width() * s.thickness);
      const double a = mean_particle_size(s.particles, s.shapes);
      const double d = settings.diameter;
      const double lattice = 3.14159265358979 * d * d * d * d / (128.0 * a * s.thickness);
      std::printf(
          "network permeability %.4g m^2, square-lattice estimate (a = %.3g m) %.4g m^2, "
          "ratio %.3f\n",
          k, a, lattice, k / lattice);
      EXPECT_GT(k / lattice, 0.5);  // a triangulation has more and shorter pipes than a lattice
      EXPECT_LT(k / lattice, 5.0);
    }
  }
  EXPECT_NEAR(flux[1] / flux[0], 2.0, 1e-9);
  EXPECT_NEAR(flux[0] / flux[2], 16.0, 1e-9);
}

// The remap alone, on one configuration meshed two ways (wall points 1 and 1.6 grain sizes
// apart: the pores along the walls change): every old pore handed over whole, unchanged pores
// keep their pressure, a uniform pressure stays uniform, a linear field in place to within the
// size of a pore.
TEST(PoreRemap, WaterIsHandedOverExactlyAndUniformOrLinearFieldsStayInPlace) {
  const Scene s = test::dense_packing();
  const double a = mean_particle_size(s.particles, s.shapes);
  const double kw = 2.2e9, t = s.thickness;
  const PoreMesh old_mesh = build_pore_mesh(s.particles, s.walls, a);
  const PoreMesh new_mesh = build_pore_mesh(s.particles, s.walls, 1.6 * a);
  std::vector<Vec2> xo, xn;
  vertex_positions(old_mesh, s.particles, s.walls, xo);
  vertex_positions(new_mesh, s.particles, s.walls, xn);
  const PoreGeometry go = compute_pore_geometry(old_mesh, xo, s.particles, s.walls, t);
  std::vector<double> so(old_mesh.pore_count());
  for (std::size_t j = 0; j < so.size(); ++j)
    so[j] = std::max(go.void_volume[j], kMinVoidFraction * t * go.triangle_area[j]);
  RemapStats stats;
  const RemapWeights weights =
      remap_weights(old_mesh, xo, new_mesh, xn, s.particles, s.walls, &stats);
  EXPECT_GT(stats.changed_new, 30);
  EXPECT_GT(stats.unchanged, 200);
  // Every old pore handed out whole.
  const std::vector<double> ones = remap_amounts(weights, std::vector<double>(so.size(), 1.0));
  EXPECT_NEAR(sum_of(ones), static_cast<double>(so.size()), 1e-12);
  const std::vector<double> moved = remap_amounts(weights, so);
  EXPECT_NEAR(sum_of(moved), sum_of(so), 1e-14 * sum_of(so));
  const Vec2 grad{2e6, -1e6};
  for (int field = 0; field < 2; ++field) {
    auto u_at = [&](Vec2 x) { return 1e5 + (field == 1 ? dot(grad, x) : 0.0); };
    std::vector<double> uo(so.size());
    for (std::size_t j = 0; j < so.size(); ++j) uo[j] = u_at(pore_centre(old_mesh, xo, j));
    const std::vector<double> un = remap_pressures(weights, so, uo);
    double worst = 0.0;
    for (std::size_t k = 0; k < un.size(); ++k) {
      if (stats.same_as_old[k] >= 0) EXPECT_NEAR(un[k], uo[stats.same_as_old[k]], 1e-10 * un[k]);
      worst = std::max(worst, std::fabs(un[k] - u_at(pore_centre(new_mesh, xn, k))));
    }
    std::printf("remap %s field: worst deviation %.3g Pa\n", field == 0 ? "uniform" : "linear",
                worst);
    if (field == 0) EXPECT_LT(worst, 1e-9 * 1e5);
    if (field == 1) EXPECT_LT(worst, 2.0 * a * norm(grad));  // within about one pore
  }
}

// A remesh after the grains have moved (rate form) and the triangulation has changed: W is
// the same to round-off, and the pores that kept their triangle report how far the rate form
// drifted from the exact volumes (the pressure jump of the remesh is Kw times that).
TEST(PoreNetwork, RemeshAfterMotionConservesWater) {
  Scene s = test::dense_packing();
  PoreNetwork net(study_water());
  net.start(s.particles, s.shapes, s.walls);
  Random rng(6);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.velocity[i] = {rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)};
    s.particles.omega[i] = rng.uniform(-200, 200);
  }
  const double dt = 1e-7;
  bool inverted = false;
  for (int step = 0; step < 200 && !inverted; ++step) {
    drift(s, dt);
    inverted = net.advance(s.particles, s.walls, dt);
  }
  const double w = net.water();
  net.remesh(s.particles, s.walls);
  EXPECT_NEAR(net.water(), w, 1e-13 * w);
  EXPECT_GT(net.last_remesh().remap.changed_new, 0);
  expect_finite(net);
  std::printf(
      "remesh after 200 steps of 0.5 m/s jiggling: %d pores kept, %d old / %d new by "
      "overlap; rate-form volume drift max %.3g rms %.3g\n",
      net.last_remesh().remap.unchanged, net.last_remesh().remap.changed_old,
      net.last_remesh().remap.changed_new, net.last_remesh().max_volume_drift,
      net.last_remesh().rms_volume_drift);
}

TEST(PoreNetwork, DegenerateScenesGiveNoNaN) {
  // Zero void: one square grain larger than the box.
  {
    Scene s;
    s.shapes = {make_shape("big", {{0, 0}, {0.02, 0}, {0.02, 0.02}, {0, 0.02}})};
    s.set_box(0.0, 0.01, 0.0, 0.01);
    s.add(0, {0.005, 0.005}, 0.1);
    PoreNetwork net(study_water());
    net.start(s.particles, s.shapes, s.walls);
    s.particles.omega[0] = 10.0;
    for (int step = 0; step < 10; ++step) {
      drift(s, 1e-6);
      net.advance(s.particles, s.walls, 1e-6);
    }
    expect_finite(net);
    // No void at all: the storage is the floor, and round-off volumes over it move u a little.
    EXPECT_NEAR(net.mean_pressure(), 10e3, 1e2);
  }
  // Coincident centroids, a grain half outside the walls, grains overlapping deeply.
  {
    Scene s = test::random_fill(40, 0.012, 0.012, 2);
    s.add(1, s.particles.position[0], 0.7);
    s.add(5, {0.0121, 0.006}, 0.0);
    s.add(8, s.particles.position[5] + Vec2{1e-4, 1e-4}, 2.0);
    PoreNetwork net(study_water());
    net.start(s.particles, s.shapes, s.walls);
    Random rng(1);
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      s.particles.velocity[i] = {rng.uniform(-1, 1), rng.uniform(-1, 1)};
    for (int step = 0; step < 50; ++step) {
      drift(s, 1e-6);
      if (net.advance(s.particles, s.walls, 1e-6)) net.remesh(s.particles, s.walls);
      expect_finite(net);
    }
  }
}

TEST(PoreNetwork, RestoredStateAndPermutedStorageContinueBitIdentically) {
  Scene s = test::dense_packing();
  PoreNetworkSettings settings = study_water();
  settings.spacing = 0.0;
  // The default solver settings: their refactorisations must repeat after a restore too.
  settings.tolerance = PoreNetworkSettings{}.tolerance;
  settings.refactor_iterations = PoreNetworkSettings{}.refactor_iterations;
  Random rng(9);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.velocity[i] = {rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02)};
    s.particles.omega[i] = rng.uniform(-5, 5);
  }
  // Two networks run the same steps; one of them will see its particles sorted.
  Scene permuted_scene = s;
  PoreNetwork net(settings), permuted(settings);
  net.start(s.particles, s.shapes, s.walls);
  permuted.start(permuted_scene.particles, permuted_scene.shapes, permuted_scene.walls);
  net.set_drain(kLeft, {true, 2e4});
  permuted.set_drain(kLeft, {true, 2e4});
  const double dt = 1e-7;
  for (int step = 0; step < 20; ++step) {
    drift(s, dt);
    drift(permuted_scene, dt);
    net.advance(s.particles, s.walls, dt);
    permuted.advance(permuted_scene.particles, permuted_scene.walls, dt);
  }
  // Copy 1: from the saved state, with the particles in another storage order.
  Scene sorted = s;
  std::vector<int> order(s.particles.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<int>((k * 31) % order.size());
  sorted.particles.permute(order);
  PoreNetwork restored =
      PoreNetwork::from_state(net.state(s.particles), sorted.particles, sorted.walls);
  // Copy 2: the twin network, its particles sorted in place.
  permuted_scene.particles.permute(order);
  permuted.permute_particles(order);
  for (int step = 0; step < 30; ++step) {
    drift(s, dt);
    drift(sorted, dt);
    drift(permuted_scene, dt);
    net.advance(s.particles, s.walls, dt);
    restored.advance(sorted.particles, sorted.walls, dt);
    permuted.advance(permuted_scene.particles, permuted_scene.walls, dt);
    if (step == 15) {
      net.remesh(s.particles, s.walls);
      restored.remesh(sorted.particles, sorted.walls);
      permuted.remesh(permuted_scene.particles, permuted_scene.walls);
    }
  }
  EXPECT_EQ(restored.pressure(), net.pressure());
  EXPECT_EQ(permuted.pressure(), net.pressure());
  EXPECT_EQ(restored.water(), net.water());
  std::vector<Vec2> f(s.particles.size()), fr(s.particles.size());
  std::vector<double> t(s.particles.size(), 0.0), tr(s.particles.size(), 0.0);
  net.add_particle_forces(f.data(), t.data());
  restored.add_particle_forces(fr.data(), tr.data());
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(fr[k], f[order[k]]);
    EXPECT_EQ(tr[k], t[order[k]]);
  }
  EXPECT_EQ(restored.wall_forces(), net.wall_forces());
}

// The water's stiffness on a grain within one step (fluid/pore_stiffness.hpp): the implicit flow
// can only soften it (A^-1 <= (S / Kw)^-1), and at the study's parameters and drained time step
// (5.55e-7 s for these grains at kn = 2e8 N/m) it does so by a large factor; the cheap per-pore
// estimate of PoreNetwork::added_stiffness stays within a factor 2 of the exact value.
TEST(PoreNetwork, ImplicitFlowRelaxesTheWaterStiffnessAndTheEstimateFollowsIt) {
  const Scene s = test::dense_packing();
  PoreNetwork net(study_water());
  net.start(s.particles, s.shapes, s.walls);
  const double dt = 5.55e-7;
  std::vector<double> k_translation, k_rotation;
  net.added_stiffness(dt, k_translation, k_rotation);
  std::vector<int> all(s.particles.size());
  for (std::size_t p = 0; p < all.size(); ++p) all[p] = static_cast<int>(p);
  const auto with_flow = exact_added_stiffness(net, dt, all, true);
  const auto no_flow = exact_added_stiffness(net, dt, all, false);
  double worst_ratio = 0.0, best_ratio = INFINITY;
  std::vector<double> exact(all.size()), alone(all.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    exact[k] = with_flow[k].largest_translation();
    alone[k] = no_flow[k].largest_translation();
    EXPECT_LE(exact[k], alone[k] * (1 + 1e-9));
    worst_ratio = std::max(worst_ratio, exact[k] / k_translation[k]);
    best_ratio = std::min(best_ratio, exact[k] / k_translation[k]);
  }
  std::sort(exact.begin(), exact.end());
  std::sort(alone.begin(), alone.end());
  const double kn = 2e8;
  std::printf(
      "water stiffness / kn at dt = %g s: median %.3g, max %.3g with the flow; median "
      "%.3g, max %.3g without; exact / estimate in [%.3f, %.3f]\n",
      dt, exact[exact.size() / 2] / kn, exact.back() / kn, alone[alone.size() / 2] / kn,
      alone.back() / kn, best_ratio, worst_ratio);
  EXPECT_LT(exact[exact.size() / 2], 0.2 * alone[alone.size() / 2]);
  EXPECT_LT(worst_ratio, 2.0);
  EXPECT_GT(best_ratio, 0.5);
}
