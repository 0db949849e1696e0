// A force term written outside the engine (here, in the test tree alone): linear springs that tie
// some particles, by id, each to its own anchor point. It goes through the same hooks as gravity
// and the pore water (sim/force_term.hpp), and a restart section of its own (io/restart.hpp);
// nothing in src/ knows it. The tests check that it acts (the closed-form oscillation of a
// grain on a spring, and its energy), that it bounds the automatic time step, that it follows
// the storage sort and a restart bit for bit, and that the stresses add up with its forces
// (boundary stress of the contacts = Love-Weber + the terms' moment + dynamic, exactly, with the
// springs pulling grains into a wall).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "analysis/soil.hpp"
#include "io/restart.hpp"
#include "io/restart_group.hpp"
#include "io_scene.hpp"
#include "sim/force_term.hpp"
#include "sim/simulation.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

class AnchorSprings : public ForceTerm {
public:
  static constexpr const char* kKind = "anchor_springs";
  explicit AnchorSprings(double stiffness) : ForceTerm(kKind), k_(stiffness) {}

  // Ties particle `id` to `anchor` (the storage index is looked up now and then follows the sort).
  void attach(const Simulation& sim, int id, Vec2 anchor) {
    const std::size_t n = sim.particles().size();
    attached_.resize(n, 0);
    anchor_.resize(n);
    const auto i = static_cast<std::size_t>(sim.particles().index_of_id()[id - 1]);
    attached_[i] = 1;
    anchor_[i] = anchor;
  }
  // The springs' energy, sum k |x - a|^2 / 2 (J).
  double energy(const Simulation& sim) const {
    double e = 0.0;
    for (std::size_t i = 0; i < attached_.size(); ++i)
      if (attached_[i]) e += 0.5 * k_ * norm2(sim.particles().position[i] - anchor_[i]);
    return e;
  }
  // (id, anchor) of every spring, by id: the term's state as a restart keeps it.
  std::map<int, Vec2> springs(const Simulation& sim) const {
    std::map<int, Vec2> out;
    for (std::size_t i = 0; i < attached_.size(); ++i)
      if (attached_[i]) out[sim.particles().id[i]] = anchor_[i];
    return out;
  }
  double stiffness() const { return k_; }

  void prepare_step(const Simulation& sim) const override {
    if (attached_.size() != sim.particles().size())
      throw Error("anchor springs made for other particles");
  }
  void add_particle_forces(const Simulation& sim, long first, long last, Vec2* force,
                           double* /*torque*/) const override {
    for (long i = first; i < last; ++i)
      if (attached_[i]) force[i] += (anchor_[i] - sim.particles().position[i]) * k_;
  }
  // A fifth of the explicit limit of the lightest grain on its spring, 2 sqrt(m / k).
  double timestep_bound() const override { return bound_; }
  void set_bound(const Simulation& sim) {
    double m = INFINITY;
    for (std::size_t i = 0; i < attached_.size(); ++i)
      if (attached_[i]) m = std::min(m, sim.particles().mass[i]);
    bound_ = 0.2 * 2.0 * std::sqrt(m / k_);
  }
  void permute(const std::vector<int>& order) override {
    std::vector<std::uint8_t> attached(order.size());
    std::vector<Vec2> anchor(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      attached[k] = attached_[order[k]];
      anchor[k] = anchor_[order[k]];
    }
    attached_.swap(attached);
    anchor_.swap(anchor);
  }

private:
  double k_;
  double bound_ = INFINITY;
  std::vector<std::uint8_t> attached_;
  std::vector<Vec2> anchor_;
};

// The term's restart section: its stiffness, and the springs by particle id.
RestartSection anchor_springs_section() {
  RestartSection section;
  section.name = "anchor_springs";
  section.required = false;
  section.write = [](const Simulation& sim, const RestartGroup& g) {
    const auto* springs = sim.find_force<AnchorSprings>();
    g.set_integer("present", springs ? 1 : 0);
    if (!springs) return;
    g.set_double("stiffness", springs->stiffness());
    std::vector<std::int64_t> ids;
    std::vector<double> anchors;
    for (const auto& [id, a] : springs->springs(sim)) {
      ids.push_back(id);
      anchors.push_back(a.x);
      anchors.push_back(a.y);
    }
    g.write_integers("id", ids);
    g.write_doubles("anchor", anchors, 2, "m");
  };
  section.read = [](const RestartGroup& g) -> RestartInstall {
    if (g.get_integer("present") == 0)
      return [](Simulation& sim) { sim.remove_force(AnchorSprings::kKind); };
    const double k = g.get_double("stiffness");
    const std::vector<std::int64_t> ids = g.read_integers("id");
    const std::vector<double> anchors = g.read_doubles("anchor", 2, ids.size());
    return [=](Simulation& sim) {
      auto springs = std::make_unique<AnchorSprings>(k);
      for (std::size_t s = 0; s < ids.size(); ++s)
        springs->attach(sim, static_cast<int>(ids[s]), {anchors[2 * s], anchors[2 * s + 1]});
      springs->set_bound(sim);
      sim.add_force(std::move(springs));
    };
  };
  section.absent = [](Simulation& sim) { sim.remove_force(AnchorSprings::kKind); };
  return section;
}

std::vector<RestartSection> sections_with_springs() {
  std::vector<RestartSection> sections = restart_sections();
  sections.push_back(anchor_springs_section());
  return sections;
}

// Ties every third particle of the jostled pack to a point 0.2 mm to the right of where it is.
AnchorSprings& tie_every_third(Simulation& sim, double k) {
  auto springs = std::make_unique<AnchorSprings>(k);
  for (std::size_t i = 0; i < sim.particles().size(); i += 3)
    springs->attach(sim, sim.particles().id[i], sim.particles().position[i] + Vec2{2e-4, 0.0});
  springs->set_bound(sim);
  AnchorSprings& made = *springs;
  sim.add_force(std::move(springs));
  return made;
}

class ForceTermTest : public ::testing::Test {
protected:
  ForceTermTest() { log_.set_screen(false); }
  Log log_;
  ScratchFolder folder_;
};

}  // namespace

// A square on a spring, alone and undamped: x(t) = A cos(w t), w = sqrt(k / m), and the kinetic
// plus the spring's energy stays constant. Central differences keep the velocity at half steps:
// started with the exact v(-dt/2) = A w sin(w dt / 2), they follow A cos(w' t) with
// w' = (2 / dt) asin(w dt / 2), a phase error of (w dt)^2 / 24 per radian.
TEST_F(ForceTermTest, AGrainOnASpringOscillatesAtItsNaturalFrequency) {
  Simulation sim(log_);
  sim.add_shape(square_shape("sq", 2e-3));
  sim.add_material({"steel", 7800, 1e8, 5e7, 0.0});
  sim.modify_contact([](ContactSettings& c) { c.damping = Damping::None; });
  const double amplitude = 1e-4;
  sim.add_particle(0, 0, {amplitude, 0.0}, 0.0);
  auto made = std::make_unique<AnchorSprings>(50.0);
  made->attach(sim, 1, {0.0, 0.0});
  made->set_bound(sim);
  const AnchorSprings& springs = *made;
  sim.add_force(std::move(made));
  sim.set_timestep_auto(1.0);
  const double m = sim.particles().mass[0];
  const double w = std::sqrt(springs.stiffness() / m);
  // With no contact the contacts' estimate is of the material: the spring's bound is the step.
  EXPECT_LE(sim.timestep(), springs.timestep_bound());
  sim.set_timestep(0.01 / w);
  sim.set_particle_motion(0, {amplitude * w * std::sin(0.5 * w * sim.timestep()), 0.0}, 0.0);
  const double e0 = springs.energy(sim);
  const long steps = std::lround(2.0 * kPi / w / sim.timestep());
  double largest_drift = 0.0;
  for (long s = 0; s < steps; s += 50) {
    sim.run(50);
    const double v = norm(sim.particles().velocity[0]);
    const double e = springs.energy(sim) + 0.5 * m * v * v;
    largest_drift = std::max(largest_drift, std::fabs(e / e0 - 1.0));
  }
  const double t = sim.time();
  EXPECT_NEAR(sim.particles().position[0].x, amplitude * std::cos(w * t), 1e-4 * amplitude);
  EXPECT_NEAR(sim.particles().position[0].y, 0.0, 1e-15);
  // The kinetic energy is of the half-step velocity: the sum swings by about w dt / 2.
  EXPECT_LT(largest_drift, 0.01);
}

// The springs are kept by storage index and follow the sort: 60 grains far apart (no contact, so
// nothing but the springs moves them) end where they end without any sort, bit for bit.
TEST_F(ForceTermTest, AForceTermFollowsTheStorageSort) {
  std::map<int, Vec2> ends[2];
  for (int sorted = 0; sorted < 2; ++sorted) {
    Simulation sim(log_);
    sim.add_shape(square_shape("sq", 1e-3));
    sim.add_material({"steel", 7800, 1e8, 5e7, 0.0});
    sim.modify_contact([](ContactSettings& c) { c.damping = Damping::None; });
    Random rng(5);
    auto springs = std::make_unique<AnchorSprings>(10.0);
    for (int k = 0; k < 60; ++k) {
      const Vec2 x{rng.uniform(0.0, 0.2), rng.uniform(0.0, 0.2)};
      sim.add_particle(0, 0, x, 0.0);
    }
    for (int id = 1; id <= 60; id += 2)
      springs->attach(sim, id,
                      sim.particles().position[id - 1] + Vec2{rng.uniform(-1e-3, 1e-3), 0});
    springs->set_bound(sim);
    sim.add_force(std::move(springs));
    sim.set_sort(sorted ? 7 : 0, 0.01);
    sim.set_timestep_auto(1.0);
    sim.run(300);
    if (sorted) EXPECT_FALSE(in_creation_order(sim.particles())) << "the sort reordered nothing";
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      ends[sorted][sim.particles().id[i]] = sim.particles().position[i];
  }
  EXPECT_EQ(ends[0], ends[1]);
  int moved = 0;
  for (const auto& [id, x] : ends[1]) moved += id % 2 == 1;
  EXPECT_EQ(moved, 30);
}

// Written and read by its own restart section, the term continues as if uninterrupted, in a
// pack with contacts, wall contacts, gravity and sorts.
TEST_F(ForceTermTest, AForceTermFollowsARestartBitForBit) {
  constexpr long kHalf = 300;
  Simulation whole(log_);
  jostled_pack(whole);
  whole.set_sort(100, whole.sort_bin());
  tie_every_third(whole, 20.0);
  whole.run(2 * kHalf);

  Simulation first(log_);
  jostled_pack(first);
  first.set_sort(100, first.sort_bin());
  tie_every_third(first, 20.0);
  first.run(kHalf);
  const std::string file = folder_ / "springs.h5";
  write_restart(first, file, sections_with_springs());

  Simulation continued(log_);
  read_restart(continued, file, sections_with_springs());
  ASSERT_NE(continued.find_force<AnchorSprings>(), nullptr);
  EXPECT_EQ(continued.find_force<AnchorSprings>()->springs(continued),
            first.find_force<AnchorSprings>()->springs(first));
  continued.run(kHalf);
  ASSERT_EQ(whole.particles().size(), continued.particles().size());
  EXPECT_EQ(whole.particles().id, continued.particles().id);
  for (std::size_t i = 0; i < whole.particles().size(); ++i) {
    EXPECT_EQ(whole.particles().position[i], continued.particles().position[i]) << i;
    EXPECT_EQ(whole.particles().velocity[i], continued.particles().velocity[i]) << i;
    EXPECT_EQ(whole.particles().omega[i], continued.particles().omega[i]) << i;
  }
  // And the springs did act: a pack without them ends elsewhere.
  Simulation without(log_);
  jostled_pack(without);
  without.set_sort(100, without.sort_bin());
  without.run(2 * kHalf);
  EXPECT_NE(without.particles().position, whole.particles().position);
}

// Springs pull a third of a pack towards the right wall, and once the pack has settled they are
// balanced by contacts. The walls' contact stress, the moment of their contact forces about the
// box centre -(1 / (A t)) sum_wall-contacts f (x) (x_c - x_centre), is then Love-Weber + the
// force terms' stress (the springs' moment on the grains; they push no wall) + the dynamic
// stress, to round-off (the pair terms cancel). The dynamic stress is what inertia and damping
// carry: the settled pack's is far below the springs' moment, which it counted until
// 2026-12-25 (it took the terms' forces out of the net forces).
TEST_F(ForceTermTest, TheForceTermsStressIsTheirMomentAndTheDynamicStressTheRest) {
  Simulation sim(log_);
  jostled_pack(sim);
  sim.set_gravity({0.0, 0.0});
  sim.modify_walls([](Walls& w) { w.velocity = {}; });
  const AnchorSprings& springs = tie_every_third(sim, 2e4);
  sim.run(2000);
  const double volume = sim.boundary().area() * sim.thickness();
  const Vec2 centre = sim.boundary().imposed_field().centre;
  double walls[2][2] = {{0, 0}, {0, 0}}, tied[2][2] = {{0, 0}, {0, 0}};
  const auto add = [](double m[2][2], Vec2 f, Vec2 r) {
    m[0][0] -= f.x * r.x;
    m[1][1] -= f.y * r.y;
    m[0][1] -= 0.5 * (f.x * r.y + f.y * r.x);
  };
  for (const WallContact& c : sim.boundary().touching) add(walls, c.force, c.point - centre);
  const Particles& p = sim.particles();
  std::vector<Vec2> force(p.size());
  std::vector<double> torque(p.size());
  springs.add_particle_forces(sim, 0, static_cast<long>(p.size()), force.data(), torque.data());
  for (std::size_t i = 0; i < p.size(); ++i) add(tied, force[i], p.position[i] - centre);
  const Stress2 inside = love_weber_stress(sim);
  const Stress2 dynamic = dynamic_stress(sim);
  const Stress2 terms = force_term_stress(sim);
  const double scale = std::fabs(walls[0][0]) / volume + std::fabs(walls[1][1]) / volume;
  ASSERT_GT(scale, 0.0);
  EXPECT_NEAR(inside.xx + terms.xx + dynamic.xx, walls[0][0] / volume, 1e-12 * scale);
  EXPECT_NEAR(inside.yy + terms.yy + dynamic.yy, walls[1][1] / volume, 1e-12 * scale);
  EXPECT_NEAR(inside.xy + terms.xy + dynamic.xy, walls[0][1] / volume, 1e-12 * scale);
  // The terms' stress is the springs' moment (sign: sum T (x) r / (A t)).
  EXPECT_NEAR(terms.xx, -tied[0][0] / volume, 1e-12 * scale);
  EXPECT_GT(std::fabs(tied[0][0]) / volume, 1e-9 * scale) << "the springs' moment";
  std::printf("springs' moment %.3g Pa, dynamic stress %.3g Pa (walls %.3g Pa)\n",
              tied[0][0] / volume, dynamic.xx, walls[0][0] / volume);
  EXPECT_LT(std::fabs(dynamic.xx), 0.1 * std::fabs(tied[0][0]) / volume) << "settled";
  EXPECT_GT(springs.energy(sim), 0.0);
}
