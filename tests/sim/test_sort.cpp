// The storage sort (Simulation::sort_particles): it moves particles in memory and changes
// nothing else. Every particle keeps its state under its id, every contact and wall history
// stays with its pair, forces evaluated after the sort are those before it (to the round-off of
// a different summation order), and the new order follows rows of bins.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "io/io_scene.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

// The jostled pack of the io tests (contacts and wall contacts with histories from the first
// step), 10 x 12 polygons, run without sorting: storage in creation order.
void settled_box(Simulation& sim) {
  jostled_pack(sim, 10, 12);
  sim.set_sort(0, sim.sort_bin());  // these tests sort by hand or say when
  sim.run(300);
}

struct ById {
  std::map<int, std::pair<Vec2, Vec2>> kinematics;       // position, velocity
  std::map<int, std::pair<Vec2, double>> forces;         // force, torque
  std::map<std::pair<int, int>, double> histories;       // pair of ids -> tangential force
  std::map<std::pair<int, int>, double> wall_histories;  // (id, side) -> tangential force
};

ById by_id(const Simulation& sim) {
  ById out;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.kinematics[p.id[i]] = {p.position[i], p.velocity[i]};
    out.forces[p.id[i]] = {p.force[i], p.torque[i]};
    for (int s = 0; s < kWallCount; ++s) {
      const double t = sim.walls().tangential[kWallCount * i + s];
      if (t != 0.0) out.wall_histories[{p.id[i], s}] = t;
    }
  }
  const ContactList& c = sim.contacts();
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.tangential[k] == 0.0) continue;
    int a = p.id[c.pairs[k].i], b = p.id[c.pairs[k].j];
    if (a > b) std::swap(a, b);
    out.histories[{a, b}] = c.tangential[k];
  }
  return out;
}

}  // namespace

TEST(Sort, KeepsEveryParticleAndHistoryUnderItsId) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  settled_box(sim);
  ASSERT_TRUE(in_creation_order(sim.particles()));
  sim.setup_forces();  // forces at the current state, the state left unchanged
  const ById before = by_id(sim);
  ASSERT_GT(before.histories.size(), 50u);
  ASSERT_GT(before.wall_histories.size(), 3u);

  // Pairs whose two particles change order in storage: their ends swap in the contact list,
  // and their history must keep its value (the test means something only if there are some).
  const std::vector<int> id_before = sim.particles().id;
  std::vector<std::pair<int, int>> pairs_by_id;
  for (const PairIndex& pr : sim.contacts().pairs)
    pairs_by_id.push_back({id_before[pr.i], id_before[pr.j]});
  sim.sort_particles();
  ASSERT_FALSE(in_creation_order(sim.particles()));
  const std::vector<int> index = sim.particles().index_of_id();
  int swapped = 0;
  for (const auto& [a, b] : pairs_by_id) swapped += index[a - 1] > index[b - 1];
  EXPECT_GT(swapped, 0);
  const ById sorted = by_id(sim);
  EXPECT_EQ(sorted.kinematics, before.kinematics);
  EXPECT_EQ(sorted.histories, before.histories);
  EXPECT_EQ(sorted.wall_histories, before.wall_histories);
  for (int id = 1; id <= static_cast<int>(sim.particles().size()); ++id) {
    const int i = sim.particles().index_of_id()[id - 1];
    EXPECT_EQ(sim.particles().outline(i)[0],
              sim.particles().position[i] +
                  rotate(sim.shapes()[sim.particles().shape[i]].vertices[0],
                         std::cos(sim.particles().angle[i]), std::sin(sim.particles().angle[i])));
  }

  // The same forces, summed in another order: equal to round-off.
  sim.setup_forces();
  const ById after = by_id(sim);
  double scale = 0.0;
  for (const auto& [id, f] : before.forces) scale = std::max(scale, norm(f.first));
  ASSERT_GT(scale, 0.0);
  for (const auto& [id, f] : before.forces) {
    EXPECT_NEAR(after.forces.at(id).first.x, f.first.x, 1e-12 * scale) << "particle " << id;
    EXPECT_NEAR(after.forces.at(id).first.y, f.first.y, 1e-12 * scale) << "particle " << id;
    EXPECT_NEAR(after.forces.at(id).second, f.second, 1e-12 * scale * 0.01) << "particle " << id;
  }
  EXPECT_EQ(by_id(sim).histories, before.histories);  // evaluating did not advance them
}

TEST(Sort, StorageFollowsRowsOfBinsAcrossTheLongerSideAndASecondSortChangesNothing) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  settled_box(sim);
  sim.set_sort(sim.sort_every(), 3e-3);
  sim.sort_particles();
  const Particles& p = sim.particles();
  // The box is taller than wide: rows of constant y-bin, left to right within a row.
  double ymin = p.position[0].y, xmin = p.position[0].x;
  for (const Vec2& x : p.position) {
    ymin = std::min(ymin, x.y);
    xmin = std::min(xmin, x.x);
  }
  long previous = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const long row = static_cast<long>(std::floor((p.position[i].y - ymin) / 3e-3));
    const long column = static_cast<long>(std::floor((p.position[i].x - xmin) / 3e-3));
    const long key = row * 1000 + column;
    EXPECT_GE(key, previous) << "storage index " << i;
    previous = key;
  }
  const std::vector<int> ids = p.id;
  sim.sort_particles();
  EXPECT_EQ(p.id, ids);
}

TEST(Sort, RunsSortAtMultiplesOfTheInterval) {
  Log log;
  log.set_screen(false);
  Simulation sim(log);
  settled_box(sim);  // 300 steps done, never sorted
  sim.set_sort(500, sim.sort_bin());
  // A step sorts first when the number of steps done before it is a multiple of the interval.
  sim.run(200);  // starts from 300 .. 499 done: none a multiple
  EXPECT_EQ(sim.step(), 500);
  EXPECT_TRUE(in_creation_order(sim.particles()));
  sim.run(0);  // run 0 evaluates forces only
  EXPECT_TRUE(in_creation_order(sim.particles()));
  sim.run(1);  // starts from 500 done: sorts
  EXPECT_FALSE(in_creation_order(sim.particles()));
}
