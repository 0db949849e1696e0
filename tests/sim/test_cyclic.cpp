// Cyclic loading to liquefaction (sim/cyclic_stage.cpp) on a small loose sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "test_laboratory_scene.hpp"
#include "util/error.hpp"

using namespace polydem;
using namespace polydem::test;

// A loose 100-grain sample at 200 kPa (consolidate_loose) loaded undrained by constant volume at
// CSR 0.15 (q = 60 kPa amplitude about 0) reaches u / s3'0 = 0.95 within its 20 cycles: the
// excess pressure builds cycle by cycle until the effective lateral stress is 5% of the start's.
TEST(CyclicLoading, LooseSampleAtCsr015ByConstantVolumeLiquefies) {
  LabSample lab;
  Simulation& sim = lab.sim;
  make_study_sample(sim, 100, 7);
  ASSERT_TRUE(consolidate_loose(sim, 200e3));
  sim.modify_contact([](ContactSettings& c) {
    c.damping = Damping::Viscous;
    c.viscous_zeta = 0.3;
  });
  CyclicOptions options;
  options.csr = 0.15;
  options.period = 0.02;
  options.cycles = 20;
  options.drainage = Drainage::ConstantVolume;
  options.max_inertial = 1e-3;
  CyclicStage stage(options, particle_mean_stress);
  const double s3 = pair_stress(sim.boundary(), kPairX, sim.thickness());
  double u_max = 0.0;
  sim.add_writer(std::make_unique<StepWatcher>([&](const Simulation& s) {
    u_max = std::max(u_max, s3 - pair_stress(s.boundary(), kPairX, s.thickness()));
  }));
  const long max_steps = static_cast<long>(options.cycles * options.period / sim.timestep()) + 10;
  sim.run(max_steps, &stage);
  const CyclicRecord& c = sim.lab().cyclic;
  EXPECT_EQ(c.criterion, 1) << stage.report(sim);
  EXPECT_GT(c.cycles_to_criterion, 0.0);
  EXPECT_LT(c.cycles_to_criterion, 20.0);
  EXPECT_GE(u_max, 0.95 * s3);
  std::printf("loose 100 grains, CSR 0.15, constant volume: %s\n", stage.report(sim).c_str());
}
