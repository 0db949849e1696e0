#pragma once
// Small scenes for the engine tests, built through the Simulation API (no deck).
#include <cmath>
#include <vector>

#include "core/shape.hpp"
#include "sim/simulation.hpp"
#include "util/log.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace polydem::test {

// Runs the enclosing scope on `threads` OpenMP threads (ctest sets one per test), restoring the
// count at the end.
class ThreadCount {
public:
  explicit ThreadCount(int threads) {
#ifdef _OPENMP
    saved_ = omp_get_max_threads();
    omp_set_num_threads(threads);
#else
    (void)threads;
#endif
  }
  ~ThreadCount() {
#ifdef _OPENMP
    omp_set_num_threads(saved_);
#endif
  }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;

private:
  int saved_ = 1;
};

// True while the storage order is the order of creation (no sort has moved a particle).
inline bool in_creation_order(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] != static_cast<int>(i) + 1) return false;
  return true;
}

inline Shape square_shape(const char* name, double side) {
  return make_shape(name, {{0, 0}, {side, 0}, {side, side}, {0, side}});
}

// The study's three polygon types at scale s (millimetres * s).
inline std::vector<Shape> study_shapes() {
  std::vector<Shape> out;
  const std::vector<Vec2> a{{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}};
  const std::vector<Vec2> b{{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}};
  const std::vector<Vec2> c{{0, 0}, {2.6, 0.2}, {2.2, 2.4}, {-0.2, 1.8}};
  const char* names[3][3] = {{"A10", "A08", "A06"}, {"B10", "B08", "B06"}, {"C10", "C08", "C06"}};
  const double scales[3] = {1.0e-3, 0.8e-3, 0.6e-3};
  const std::vector<Vec2>* types[3] = {&a, &b, &c};
  for (int t = 0; t < 3; ++t)
    for (int s = 0; s < 3; ++s) out.push_back(make_shape(names[t][s], *types[t], scales[s]));
  return out;
}

inline Material sand(double friction = 0.5) { return {"sand", 2650, 2e8, 1e8, friction}; }

// A cloud of study polygons at random positions with random overlaps (not a physical state):
// for checks of the force computation alone.
inline void overlapping_cloud(Simulation& sim, int n, double size, unsigned seed) {
  for (Shape& s : study_shapes()) sim.add_shape(s);
  sim.add_material(sand());
  Random rng(seed);
  for (int k = 0; k < n; ++k) {
    const int shape = static_cast<int>(rng.uniform() * 9.0);
    const std::size_t i = sim.add_particle(shape, 0, {rng.uniform(0, size), rng.uniform(0, size)},
                                           rng.uniform(0, 6.283185307179586));
    const Vec2 velocity{rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)};
    sim.set_particle_motion(i, velocity, rng.uniform(-1, 1));
  }
}

}  // namespace polydem::test
