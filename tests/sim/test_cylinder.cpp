// The cylinder method in the step loop (sim/pore_pressure.hpp, the cylinder branch of
// ShearStage): a sealed sample conserves its water through a shear with remeshes; the lateral
// walls hold the total lateral stress (contacts plus the mean pore pressure) at its start value;
// the water pushes the grains (their net force is contacts plus G^T u); with stiff water the
// effective stresses approach the constant-volume method's, and a softer water lets the
// volume change and the pore pressure build more slowly; one and two threads give the same bits.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "analysis/soil.hpp"
#include "boundary/servo.hpp"
#include "sim/pore_pressure.hpp"
#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

constexpr double kPressure = 200e3;
constexpr double kU0 = 10e3;

// One dense 300-grain sample (above the threads' threshold) consolidated at 200 kPa.
const Simulation& consolidated_sample() {
  static LabSample* lab = [] {
    auto* made = new LabSample;
    make_study_sample(made->sim, 300, 5);
    if (!consolidate(made->sim, kPressure, 0.0)) throw Error("the test sample did not consolidate");
    return made;
  }();
  return lab->sim;
}

// A dense sample of 40 grains, where most grains touch a wall.
const Simulation& small_sample() {
  static LabSample* lab = [] {
    auto* made = new LabSample;
    make_study_sample(made->sim, 40, 11);
    if (!consolidate(made->sim, kPressure, 0.0))
      throw Error("the small sample did not consolidate");
    return made;
  }();
  return lab->sim;
}

// A loose 300-grain sample at 100 kPa, which liquefies within 0.5% of undrained shear.
const Simulation& liquefying_sample() {
  static LabSample* lab = [] {
    auto* made = new LabSample;
    make_study_sample(made->sim, 300, 21);
    if (!consolidate_loose(made->sim, 100e3))
      throw Error("the liquefying test sample did not consolidate");
    return made;
  }();
  return lab->sim;
}

// One loose 300-grain sample (consolidated with friction 1, then settled with the material's).
const Simulation& loose_sample() {
  static LabSample* lab = [] {
    auto* made = new LabSample;
    make_study_sample(made->sim, 300, 5);
    if (!consolidate_loose(made->sim, kPressure))
      throw Error("the loose test sample did not consolidate");
    return made;
  }();
  return lab->sim;
}

struct Row {
  double ea, ev, u, wxx, water, total_lateral;
  long remeshes;
};

// Shears a copy of the sample undrained to `strain` at 1/s (the decks' rate) with the given
// drainage (Kw for the cylinder method), recording a row every `every` steps and at the end.
// The recording writer reads the network after every step, so the step loop completes each
// pore step before it (sim/pore_pressure.hpp); with watch false nothing reads it between steps.
// What a test changes from the defaults: the sample (default the dense one), the remesh interval
// and the pipes' diameter (each when > 0), and the back pressure u0.
struct Variation {
  const Simulation* sample = nullptr;
  long remesh_every = 0;
  double diameter = 0.0;
  double u0 = kU0;
};

std::vector<Row> undrained_shear(LabSample& lab, Drainage drainage, double kw, double strain,
                                 long every, bool watch = true, const Variation& change = {}) {
  Simulation& sim = lab.sim;
  copy_state(change.sample != nullptr ? *change.sample : consolidated_sample(), sim);
  if (change.diameter > 0.0) sim.lab().cylinder.diameter = change.diameter;
  sim.lab().cylinder.kw = kw;
  if (change.remesh_every > 0) sim.lab().cylinder.remesh_every = change.remesh_every;
  sim.lab().cylinder.u0 = change.u0;
  ShearOptions options;
  options.rate = 1.0;
  options.strain = strain;
  options.drainage = drainage;
  prepare_shear(sim, options);
  auto row = [](const Simulation& s) {
    Row r{};
    r.ea = lab_strains(s).axial;
    r.ev = lab_strains(s).volumetric;
    r.u = excess_pore_pressure(s);
    r.wxx = pair_stress(s.walls(), kPairX, s.thickness());
    if (s.find_force<PorePressure>()) {
      r.water = s.find_force<PorePressure>()->network().water();
      r.total_lateral = r.wxx + s.find_force<PorePressure>()->network().mean_pressure();
      r.remeshes = s.find_force<PorePressure>()->remeshes();
    }
    return r;
  };
  std::vector<Row> rows{row(sim)};
  long steps = 0;
  if (watch)
    sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
      if (++steps % every == 0) rows.push_back(row(s));
    }));
  shear(sim, options);
  rows.push_back(row(sim));
  return rows;
}

}  // namespace

TEST(Cylinder, SealedSampleConservesItsWaterAndHoldsTheTotalLateralStress) {
  LabSample lab;
  // A remesh every 200 steps (the default is 1000), so that the water goes through many remaps.
  Variation remesh_often;
  remesh_often.remesh_every = 200;
  const auto rows = undrained_shear(lab, Drainage::Cylinder, 2.2e9, 0.01, 500, true, remesh_often);
  ASSERT_GT(rows.size(), 10u);
  const Row& start = rows.front();
  const Row& end = rows.back();
  EXPECT_NEAR(end.ea, 0.01, 2e-4);
  EXPECT_GE(end.remeshes, 50) << "the shear remeshes every 200 steps or sooner";
  EXPECT_NEAR(start.total_lateral, kPressure + kU0, 0.02 * kPressure)
      << "consolidated at 200 kPa with the water at u0";
  double largest_u = 0.0, largest_water = 0.0, largest_lateral = 0.0;
  for (const Row& r : rows) {
    EXPECT_NEAR(r.water, start.water, 1e-12 * start.water) << "at ea " << r.ea;
    EXPECT_NEAR(r.total_lateral, start.total_lateral, 0.01 * start.total_lateral)
        << "at ea " << r.ea;
    largest_u = std::max(largest_u, std::fabs(r.u));
    largest_water = std::max(largest_water, std::fabs(r.water / start.water - 1.0));
    largest_lateral =
        std::max(largest_lateral, std::fabs(r.total_lateral / start.total_lateral - 1.0));
  }
  std::printf(
      "water drift %.2e, total lateral stress within %.2e, |u| up to %.0f Pa, ev %.2e, "
      "%ld remeshes\n",
      largest_water, largest_lateral, largest_u, end.ev, end.remeshes);
  EXPECT_GT(largest_u, 20e3) << "shearing a sealed dense sample moves its pore pressure";
  // The water is nearly incompressible next to the skeleton: the area changes by the water's own
  // compressibility, |u| / Kw of the void, and by what the grains' overlaps take.
  EXPECT_LT(std::fabs(end.ev), 5e-4);
}

// Terzaghi: the back pressure u0 only shifts the pressures. A uniform pressure pushes no grain,
// those the walls cut included, and pushes each wall with u0 t L, which the servo of the total
// lateral stress holds; so the excess pore pressure, p' and q of a shear do not depend on u0.
// Until the wall-cut grains' wetted outlines were closed (2026-12-25), u0 pushed those grains
// into the walls and the walls' contacts booked it as effective stress: on 40 grains at 0.3% u
// was +54.4, +52.0, -3.9 and -154.7 kPa for u0 = 0, 10 kPa, 300 kPa and 1 MPa; now it is 56.4
// kPa for all four, to the printed digit.
TEST(Cylinder, TheBackPressureOnlyShiftsThePressures) {
  const double back[] = {0.0, 10e3, 300e3, 1e6};
  for (const Simulation* sample : {&small_sample(), &consolidated_sample()}) {
    double u[4], p[4], q[4], total[4];
    for (int k = 0; k < 4; ++k) {
      LabSample lab;
      const Variation change{sample, 0, 1800e-6, back[k]};
      undrained_shear(lab, Drainage::Cylinder, 2.2e9, 0.004, 1000000, false, change);
      u[k] = excess_pore_pressure(lab.sim);
      p[k] = particle_mean_stress(lab.sim);
      q[k] = deviator_stress(love_weber_stress(lab.sim));
      total[k] = total_mean_stress(lab.sim);
    }
    std::printf(
        "%zu grains, u0 0 / 10 kPa / 300 kPa / 1 MPa: u %.6g %.6g %.6g %.6g Pa, p' %.6g "
        "%.6g %.6g %.6g Pa\n",
        sample->particles().size(), u[0], u[1], u[2], u[3], p[0], p[1], p[2], p[3]);
    EXPECT_GT(std::fabs(u[0]), 0.05 * kPressure) << "the shear moves the pore pressure";
    for (int k = 1; k < 4; ++k) {
      EXPECT_NEAR(u[k], u[0], 0.005 * kPressure) << "u0 " << back[k];
      EXPECT_NEAR(p[k], p[0], 0.005 * kPressure) << "u0 " << back[k];
      EXPECT_NEAR(q[k], q[0], 0.005 * kPressure) << "u0 " << back[k];
      // The total stress on the walls is the effective one plus the absolute pressure.
      EXPECT_NEAR(total[k] - back[k], total[0] - back[0], 0.005 * kPressure) << "u0 " << back[k];
    }
  }
}

TEST(Cylinder, StiffWaterApproachesTheConstantVolumeMethodAndSoftWaterLetsTheVolumeChange) {
  LabSample cv_lab, stiff_lab, soft_lab, even_stiff_lab, even_soft_lab;
  const double strain = 0.01;
  const auto cv = undrained_shear(cv_lab, Drainage::ConstantVolume, 0.0, strain, 1000000);
  const auto stiff = undrained_shear(stiff_lab, Drainage::Cylinder, 2.2e9, strain, 1000000);
  const auto soft = undrained_shear(soft_lab, Drainage::Cylinder, 2.2e7, strain, 1000000);
  // Pipes of 1800 um (256 times the conductance) keep the pores' pressures even.
  const Variation even{nullptr, 0, 1800e-6};
  const auto even_stiff =
      undrained_shear(even_stiff_lab, Drainage::Cylinder, 2.2e9, strain, 1000000, true, even);
  const auto even_soft =
      undrained_shear(even_soft_lab, Drainage::Cylinder, 2.2e7, strain, 1000000, true, even);
  const double u_cv = cv.back().u, u_stiff = stiff.back().u, u_soft = soft.back().u;
  ASSERT_GT(std::fabs(u_cv), 20e3);
  // Measured (300 grains, 1% strain; kPa): u 47.2 constant volume; with the study's 450 um pipes
  // 50.1 at Kw 2.2e9 and 45.8 at 2.2e7, with pipes of 1800 um 46.7 and 42.6. Until the wall-cut
  // grains' wetted outlines were closed (2026-12-25) the cylinder gave 38.4 and 36.1 with the
  // study's pipes: the uniform pressure pushed those grains into the walls, which the servo counted
  // as effective stress (2.3% of p' apart then, 0.8% now). What is left with the study's pipes is a
  // rate effect of their finite conductance: at 1/s neighbouring pores differ by tens of kPa, and
  // there the softer water happens to be closer; with pressures kept even by larger pipes the
  // stiffer water is the closer, as the reference study found. So u is compared on the scale of the
  // effective stress.
  const double p_cv = mean_stress(love_weber_stress(cv_lab.sim));
  const double p_stiff = mean_stress(love_weber_stress(stiff_lab.sim));
  EXPECT_NEAR(u_stiff, u_cv, 0.01 * p_cv);
  EXPECT_NEAR(u_soft, u_cv, 0.01 * p_cv);
  EXPECT_LT(std::fabs(even_stiff.back().u - u_cv), std::fabs(even_soft.back().u - u_cv));
  EXPECT_GT(std::fabs(soft.back().ev), std::fabs(stiff.back().ev));
  const double q_cv = deviator_stress(love_weber_stress(cv_lab.sim));
  const double q_stiff = deviator_stress(love_weber_stress(stiff_lab.sim));
  EXPECT_NEAR(q_stiff, q_cv, 0.05 * q_cv);
  EXPECT_NEAR(p_stiff, p_cv, 0.03 * p_cv);
  std::printf(
      "u: constant volume %.0f, Kw 2.2e9 %.0f, Kw 2.2e7 %.0f Pa (1800 um: %.0f, %.0f); ev %.2e / "
      "%.2e; q %.0f / %.0f Pa; p %.0f / %.0f Pa\n",
      u_cv, u_stiff, u_soft, even_stiff.back().u, even_soft.back().u, stiff.back().ev,
      soft.back().ev, q_cv, q_stiff, p_cv, p_stiff);
}

// The same comparison on a loose sample, which contracts: the pore pressure rises towards the
// confining pressure. With the study's pipes (450 um) at 1/s the pores are far from
// equilibrium with each other (at 1%: 9 to 172 kPa absolute, the mean excess 94 kPa), and the
// local excess pressures hold the grains apart: q 17% above the constant volume's. With pipes that
// keep the pressures even, the two methods agree, and the stiffer water is the closer.
// Measured at 1% strain (300 grains; kPa): constant volume p' 110.6, q 50.5; D 1800 um (256x
// the conductance): Kw 2.2e9 p' 108.8, q 50.2 (pores 124.8 to 128.6 absolute), Kw 2.2e7 p' 137.6,
// q 58.9 (2026-12-25; with the open wetted outlines of before, Kw 2.2e9 gave p' 106.8, q 48.2).
TEST(Cylinder, OnALooseSampleEvenPressuresApproachTheConstantVolumeMethod) {
  const double strain = 0.01;
  Variation loose, wide_pipes;
  loose.sample = wide_pipes.sample = &loose_sample();
  wide_pipes.diameter = 1800e-6;
  LabSample cv_lab, stiff_lab, soft_lab;
  undrained_shear(cv_lab, Drainage::ConstantVolume, 0.0, strain, 1000000, false, loose);
  undrained_shear(stiff_lab, Drainage::Cylinder, 2.2e9, strain, 1000000, false, wide_pipes);
  undrained_shear(soft_lab, Drainage::Cylinder, 2.2e7, strain, 1000000, false, wide_pipes);
  const auto cv = love_weber_stress(cv_lab.sim);
  const auto stiff = love_weber_stress(stiff_lab.sim);
  const auto soft = love_weber_stress(soft_lab.sim);
  const double p_cv = mean_stress(cv), q_cv = deviator_stress(cv);
  const double p_stiff = mean_stress(stiff), q_stiff = deviator_stress(stiff);
  const double p_soft = mean_stress(soft), q_soft = deviator_stress(soft);
  const PoreNetwork& net = stiff_lab.sim.find_force<PorePressure>()->network();
  std::printf(
      "loose, 1%%: constant volume p' %.0f q %.0f; Kw 2.2e9 p' %.0f q %.0f (pores %.0f "
      "to %.0f); Kw 2.2e7 p' %.0f q %.0f Pa\n",
      p_cv, q_cv, p_stiff, q_stiff, net.min_pressure(), net.max_pressure(), p_soft, q_soft);
  ASSERT_LT(p_cv, 0.7 * kPressure) << "the loose sample contracts: its p' falls";
  EXPECT_LT(net.max_pressure() - net.min_pressure(), 0.05 * p_cv) << "pressures even";
  EXPECT_NEAR(p_stiff, p_cv, 0.05 * p_cv);
  EXPECT_NEAR(q_stiff, q_cv, 0.06 * q_cv);
  EXPECT_LT(std::fabs(p_stiff - p_cv), std::fabs(p_soft - p_cv)) << "stiffer water is closer";
  EXPECT_LT(std::fabs(q_stiff - q_cv), std::fabs(q_soft - q_cv)) << "stiffer water is closer";
}

// Through liquefaction: with pipes that keep the pores even, the cylinder method reads the same
// excess pore pressure as the constant-volume method, u / s3'(start) near 1, and on every row the
// walls' total stress is the grains' own effective stress plus the water's stress plus the
// dynamic stress (total = Love-Weber + water + dynamic: by constant volume the water's is 0 and
// the total is the contacts'). Until the wall-cut grains' wetted outlines were closed
// (2026-12-25) a liquefied cylinder sample kept its lateral walls' contact stress at 14-19 kPa
// against the grains' 1-2 kPa (the water's push on the grains along the walls) and read u/s3'
// 0.84 against 1.0 (500 grains at 100 kPa); now wxx and sxx agree to tens of Pa after
// liquefaction.
TEST(Cylinder, ALiquefiedSampleReadsTheSamePorePressureByBothMethods) {
  const double confining = 100e3;
  double ratio[2], worst_identity[2] = {0.0, 0.0}, lowest_p[2];
  double largest_water_moment[2] = {0.0, 0.0};
  const Drainage modes[2] = {Drainage::ConstantVolume, Drainage::Cylinder};
  for (int m = 0; m < 2; ++m) {
    LabSample lab;
    Simulation& sim = lab.sim;
    copy_state(liquefying_sample(), sim);
    sim.lab().cylinder.kw = 2.2e9;
    sim.lab().cylinder.diameter = 1800e-6;
    sim.lab().cylinder.u0 = kU0;
    ShearOptions options;
    options.rate = 1.0;
    options.strain = 0.02;
    options.drainage = modes[m];
    prepare_shear(sim, options);
    lowest_p[m] = confining;
    long steps = 0;
    sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
      if (++steps % 500) return;
      const Stress2 total = total_boundary_stress(s), inside = love_weber_stress(s);
      const Stress2 dynamic = dynamic_stress(s), water = force_term_stress(s);
      worst_identity[m] =
          std::max({worst_identity[m], std::fabs(total.xx - inside.xx - water.xx - dynamic.xx),
                    std::fabs(total.yy - inside.yy - water.yy - dynamic.yy)});
      largest_water_moment[m] = std::max(largest_water_moment[m],
                                         std::fabs(water.xx - (total.xx - boundary_stress(s).xx)));
      lowest_p[m] = std::min(lowest_p[m], mean_stress(inside));
    }));
    shear(sim, options);
    ratio[m] = excess_pore_pressure(sim) / sim.lab().lateral_stress0;
  }
  std::printf(
      "liquefied at 2%%: u / s3'(start) %.4f constant volume, %.4f cylinder; lowest p' "
      "%.3g / %.3g Pa; total - (Love-Weber + water + dynamic) at most %.3g / %.3g Pa; the "
      "water's moment on the grains up to %.3g Pa\n",
      ratio[0], ratio[1], lowest_p[0], lowest_p[1], worst_identity[0], worst_identity[1],
      largest_water_moment[1]);
  for (int m = 0; m < 2; ++m) {
    EXPECT_GT(ratio[m], 0.95) << "liquefied, method " << m;
    EXPECT_LT(lowest_p[m], 0.05 * confining) << "method " << m;
    EXPECT_LT(worst_identity[m], 0.005 * confining) << "method " << m;
  }
  EXPECT_NEAR(ratio[1], ratio[0], 0.05 * ratio[0]);
}

// Cavitation, by both methods, on the dense sample (which dilates: its pore pressure falls)
// with a back pressure of 50 kPa and water that cavitates at 2.3 kPa: no pore's pressure falls
// below PV, the water holds vapour instead (conserved: W constant to 1e-12 in the cylinder
// method), and by constant volume the lateral walls' effective stress stops at
// s3'(start) + u0 - PV (to the servo's accuracy, 1 kPa here). Measured at 2.2% (2026-12-25):
// cylinder, 35% of the pores holding 4.6e-6 m^3 of vapour, p' 588 kPa; constant volume u down to
// -48.7 kPa (PV - u0 = -47.7), 4.9e-6 m^3 beyond the constant volume, p' 583 kPa; at 2% water
// that takes tension gives p' 625 and 630 kPa.
TEST(Cylinder, WaterCavitatesAtItsVapourPressureByBothMethods) {
  const double u0 = 50e3, pv = 2.3e3;
  const Drainage modes[2] = {Drainage::ConstantVolume, Drainage::Cylinder};
  for (const Drainage mode : modes) {
    LabSample lab;
    Simulation& sim = lab.sim;
    copy_state(consolidated_sample(), sim);
    sim.lab().cylinder.u0 = u0;
    sim.lab().cylinder.vapour_pressure = pv;
    ShearOptions options;
    options.rate = 1.0;
    options.strain = 0.022;
    options.drainage = mode;
    prepare_shear(sim, options);
    double water0 = 0.0, worst_water = 0.0, lowest_u = 0.0, largest_lateral = 0.0;
    if (mode == Drainage::Cylinder) water0 = sim.find_force<PorePressure>()->network().water();
    long steps = 0;
    sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
      if (++steps % 200) return;
      if (const PorePressure* water = s.find_force<PorePressure>()) {
        const PoreNetwork& net = water->network();
        worst_water = std::max(worst_water, std::fabs(net.water() / water0 - 1.0));
        lowest_u = std::min(lowest_u, net.min_pressure() - u0);
      } else {
        lowest_u = std::min(lowest_u, excess_pore_pressure(s));
        largest_lateral =
            std::max(largest_lateral, pair_stress(s.boundary(), kPairX, s.thickness()));
      }
    }));
    shear(sim, options);
    const PoreWaterReading water = pore_water(sim);
    std::printf("%s: lowest u %.6g Pa, vapour %.3g m^3 (%.3g of the pores), p' %.6g Pa\n",
                drainage_name(mode), lowest_u, water.vapour, water.cavitated_fraction,
                particle_mean_stress(sim));
    EXPECT_GT(water.vapour, 0.0) << drainage_name(mode);
    if (mode == Drainage::Cylinder) {
      EXPECT_GE(lowest_u, pv - u0 - 1e-6) << "no pore below PV";
      EXPECT_EQ(lowest_u, pv - u0) << "pores held at PV";
      EXPECT_LT(worst_water, 1e-12);
      EXPECT_GT(water.cavitated_fraction, 0.05);
    } else {
      // The cap, to the servo's overshoot (its integral removes it within a thousand steps).
      const double cap = sim.lab().lateral_stress0 + u0 - pv;
      EXPECT_LT(largest_lateral, cap + 0.01 * cap);
      EXPECT_GT(lowest_u, pv - u0 - 0.01 * cap);
    }
  }
}

// With two threads the first one completes the pore step of the last drift while the other
// evaluates contacts; a writer reading the network after every step makes the loop complete it
// at once instead. Neither the thread count nor when the step is completed changes a bit.
TEST(Cylinder, OneAndTwoThreadsAndTheMomentOfThePoreStepGiveBitIdenticalStates) {
  std::vector<double> states[4];
  for (int run = 0; run < 4; ++run) {
    const int threads = 1 + run % 2;
    const bool watch = run >= 2;
    LabSample lab;
    ThreadCount count(threads);
    undrained_shear(lab, Drainage::Cylinder, 2.2e9, 0.002, 1000000, watch);
    const Simulation& s = lab.sim;
    auto& out = states[run];
    for (std::size_t i = 0; i < s.particles().size(); ++i) {
      out.push_back(s.particles().position[i].x);
      out.push_back(s.particles().position[i].y);
      out.push_back(s.particles().angle[i]);
    }
    for (double w : s.walls().position) out.push_back(w);
    ASSERT_TRUE(s.find_force<PorePressure>());
    for (double u : s.find_force<PorePressure>()->network().pressure()) out.push_back(u);
  }
  EXPECT_EQ(states[0], states[1]) << "1 and 2 threads, nothing read between steps";
  EXPECT_EQ(states[0], states[2]) << "completed in the pair phase or after every step";
  EXPECT_EQ(states[0], states[3]) << "2 threads, completed after every step";
}

// The water's forces reach the grains: every particle's net force is its contact force plus the
// pore network's G^T u (the kick of the next step uses it), and the water does push: after a
// short sealed shear the pressures are not uniform, so the grains feel forces that are not small
// next to their contact forces.
TEST(Cylinder, TheWaterPushesTheGrains) {
  LabSample lab;
  undrained_shear(lab, Drainage::Cylinder, 2.2e9, 0.003, 1000000);
  Simulation& sim = lab.sim;
  const PorePressure* pores = sim.find_force<PorePressure>();
  ASSERT_TRUE(pores);
  sim.set_timestep(sim.timestep());  // the same step (the contacts' damping) without the network
  sim.setup_forces();
  const std::vector<Vec2> with_water = sim.particles().force;
  const std::vector<double> torque_with_water = sim.particles().torque;
  const long n = static_cast<long>(sim.particles().size());
  std::vector<Vec2> water_force(n);
  std::vector<double> water_torque(n);
  pores->add_particle_forces(sim, 0, n, water_force.data(), water_torque.data());
  sim.remove_force(PorePressure::kKind);
  sim.setup_forces();
  const std::vector<Vec2> contacts_only = sim.particles().force;
  const std::vector<double> torque_contacts_only = sim.particles().torque;
  const ExternalForces water{water_force.data(), water_torque.data()};
  double largest_water = 0.0, largest_contact = 0.0;
  for (std::size_t i = 0; i < with_water.size(); ++i) {
    const double scale = 1e-9 * (norm(contacts_only[i]) + norm(water.force[i])) + 1e-12;
    EXPECT_NEAR(with_water[i].x - contacts_only[i].x, water.force[i].x, scale) << i;
    EXPECT_NEAR(with_water[i].y - contacts_only[i].y, water.force[i].y, scale) << i;
    EXPECT_NEAR(torque_with_water[i] - torque_contacts_only[i], water.torque[i],
                1e-9 * (std::fabs(torque_contacts_only[i]) + std::fabs(water.torque[i])) + 1e-15)
        << i;
    largest_water = std::max(largest_water, norm(water.force[i]));
    largest_contact = std::max(largest_contact, norm(contacts_only[i]));
  }
  std::printf("largest water force %.3g N, largest unbalanced contact force %.3g N\n",
              largest_water, largest_contact);
  EXPECT_GT(largest_water, 0.01 * largest_contact);
}

// The pending step (sim/pore_pressure.hpp): nothing reads a network whose step is pending, a
// completed step is not run twice, and walls that moved in between are refused.
TEST(Cylinder, APendingPoreStepIsNeitherReadNorRunTwice) {
  LabSample lab;
  Simulation& sim = lab.sim;
  copy_state(consolidated_sample(), sim);
  PorePressure pores(PoreNetworkSettings{}, 200);
  pores.start(sim.particles(), sim.shapes(), sim.walls(), {});
  const double water = pores.network().water();
  const double dt = 1e-7;
  pores.after_drift(sim, dt);
  EXPECT_TRUE(pores.pending());
  EXPECT_THROW(pores.network(), Error);
  EXPECT_THROW(pores.permute(std::vector<int>(sim.particles().size(), 0)), Error);
  EXPECT_THROW(pores.after_drift(sim, dt), Error);
  EXPECT_THROW(pores.set_drain(kLeft, Drain{true, 1e4}), Error);
  EXPECT_FALSE(pores.pair_phase(sim));  // no remesh after one step
  EXPECT_FALSE(pores.pending());
  EXPECT_EQ(pores.steps(), 1);
  EXPECT_FALSE(pores.pair_phase(sim));
  EXPECT_EQ(pores.steps(), 1) << "a completed step is not run again";
  EXPECT_NEAR(pores.network().water(), water, 1e-14 * water);
  pores.after_drift(sim, dt);
  sim.modify_walls([&](Walls& w) { w.position[kRight] += 1e-9; });
  EXPECT_THROW(pores.pair_phase(sim), Error);
}

// The same water on 40 grains, most of them along a wall: the pore pressures do not move with the
// step either. With the open wetted outlines of before 2026-12-25 they did on tens of grains
// (80 grains at Kw 2.2e11, 0.1% at 10/s: u 84.1 kPa at the automatic step against 37.0 at a
// tenth; 12 squares at 2.2e10: 7.3 MPa against 55 kPa): the wall-cut grains pumped water as they
// moved into the walls. Now 30 and 80 grains at 2.2e11 agree within 0.3% of p' (27.2 / 26.7 and
// 39.4 / 39.5 kPa), 12 squares within 0.1 kPa.
TEST(Cylinder, StiffWaterOnASmallSampleGivesPressuresThatDoNotMoveWithTheStep) {
  double u[2], p[2];
  for (int k = 0; k < 2; ++k) {
    LabSample lab;
    Simulation& sim = lab.sim;
    copy_state(small_sample(), sim);
    sim.lab().cylinder.kw = 2.2e11;
    sim.lab().cylinder.u0 = kU0;
    ShearOptions options;
    options.rate = 1.0;
    options.strain = 0.003;
    options.drainage = Drainage::Cylinder;
    prepare_shear(sim, options);
    if (k == 1) sim.set_timestep(0.2 * sim.timestep());
    shear(sim, options);
    u[k] = excess_pore_pressure(sim);
    p[k] = particle_mean_stress(sim);
  }
  std::printf("40 grains, Kw 2.2e11: u %.5g / %.5g Pa, p' %.6g / %.6g Pa\n", u[0], u[1], p[0],
              p[1]);
  EXPECT_GT(std::fabs(u[1]), 0.05 * p[1]);
  EXPECT_NEAR(u[0], u[1], 0.005 * p[1]);
  EXPECT_NEAR(p[0], p[1], 0.005 * p[1]);
}

// Water 100 times stiffer than real water (the largest Kw `undrained` takes) on the dense
// sample: the automatic step follows the fastest collective motion of grains and water
// (Simulation::water_step_bound), and the shear neither blows up nor rings. Bounded by each
// grain's own water stiffness, the step was barely shortened (4.9e-7 s on the study's dense
// 200 kPa sample), and single pores reached 118 MPa there. Against a step five times shorter
// the pore pressures agree.
TEST(Cylinder, StiffWaterRunsAtAStepThatResolvesItsFastestMotion) {
  double step[2], u[2], largest[2], p[2];
  for (int k = 0; k < 2; ++k) {
    LabSample lab;
    Simulation& sim = lab.sim;
    copy_state(consolidated_sample(), sim);
    sim.lab().cylinder.kw = 2.2e11;
    sim.lab().cylinder.u0 = kU0;
    ShearOptions options;
    options.rate = 1.0;
    options.strain = 0.003;
    options.drainage = Drainage::Cylinder;
    prepare_shear(sim, options);
    if (k == 1) sim.set_timestep(0.2 * sim.timestep());
    step[k] = sim.timestep();
    largest[k] = 0.0;
    sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
      const PoreNetwork& net = s.find_force<PorePressure>()->network();
      largest[k] = std::max(
          {largest[k], std::fabs(net.min_pressure() - kU0), std::fabs(net.max_pressure() - kU0)});
    }));
    shear(sim, options);
    u[k] = excess_pore_pressure(sim);
    p[k] = particle_mean_stress(sim);
    std::printf("step %.4g s: u %.5g Pa, p' %.6g Pa, largest |pore excess| %.5g Pa\n", step[k],
                u[k], p[k], largest[k]);
  }
  EXPECT_LT(step[0], 0.7 * consolidated_sample().timestep()) << "the water shortens the step";
  EXPECT_LT(largest[0], 2.0 * largest[1]);
  EXPECT_NEAR(u[0], u[1], 0.02 * p[1]);
  EXPECT_NEAR(p[0], p[1], 0.005 * p[1]);
}
