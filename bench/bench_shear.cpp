// polydem benchmark: a dense packing of the study's nine polygon shapes under slow biaxial
// compression, timed over a measured segment of steps.
//
//   build/bench/polydem_bench [--particles N] [--steps S] [--repeat R] [--threads T] [--tile FILE]
//
// --repeat R splits the S measured steps into R runs, each timed, and prints the best and the
// median of their speeds as well: on a shared machine the median is the honest figure and the
// best the one least disturbed.
// --scaling P then runs P pairs of segments (S/R steps each) alternately on one thread and on
// the T threads of the run (OMP_NUM_THREADS or --threads), and prints the median speed-up and
// the time per section on each: both halves of a pair see the same machine, which a shared
// virtual machine's drift in speed (tens of per cent over seconds) makes the only fair
// comparison.
// --tile FILE keeps the prepared 1000-particle tile in an HDF5 restart: written when FILE does
// not exist, read when it does (the preparation takes minutes; profiling runs reuse it).
// N is rounded to a whole number of 1000-particle tiles. Preparation (not timed): one tile of
// 1000 polygons is placed at random in a 0.07 m x 0.14 m box and compacted by the walls with
// the stiffness divided by 100 (a hundred times longer time step) to a wall stress of 2 kPa;
// the tiles are copied side by side for larger N (seams not re-compacted); then the real
// stiffness is restored, which puts the packing near 200 kPa. Measured: S steps with the top and
// bottom walls closing at an axial strain rate of 0.1/s (slow shearing). Printed: particle-steps/s,
// contacts per particle, neighbour-list builds, peak resident memory per particle.
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/measure.hpp"
#include "core/shape.hpp"
#include "io/restart.hpp"
#include "sim/sample.hpp"
#include "sim/scene.hpp"  // tests/sim: the study's nine shapes
#include "sim/simulation.hpp"
#include "util/log.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace polydem;

namespace {

constexpr double kWidth = 0.07;
constexpr double kHeight = 0.14;

void add_study_shapes(Simulation& sim) {
  for (Shape& s : test::study_shapes()) sim.add_shape(std::move(s));
}

double mean_wall_stress(const Simulation& sim) {
  double s = 0.0;
  for (int side = 0; side < kWallCount; ++side) s += sim.walls().stress(side, sim.thickness());
  return 0.25 * s;
}

double solid_fraction(const Simulation& sim) {
  double solid = 0.0;
  for (int shape : sim.particles().shape) solid += sim.shapes()[shape].area;
  return solid / sim.walls().area();
}

// Walls close fast to a solid fraction of 0.7, then a PFC-style servo on each wall pair,
// v = G (target - s), G = alpha L t / (kn Nc dt), updated every `chunk` steps (alpha / chunk),
// until the mean stress stays within 10% of `target`.
void compact(Simulation& sim, double target, double speed) {
  while (solid_fraction(sim) < 0.7) {
    sim.modify_walls([&](Walls& w) { w.velocity = {speed, -speed, speed, -speed}; });
    sim.run(200);
  }
  const long chunk = 50;
  const double dt = sim.timestep();
  const double kn = sim.materials()[0].kn;
  int settled = 0;
  for (int k = 0; k < 20000 && settled < 10; ++k) {
    for (int pair = 0; pair < 2; ++pair) {
      const int a = 2 * pair;
      const double s = 0.5 * (sim.walls().stress(a, sim.thickness()) +
                              sim.walls().stress(a + 1, sim.thickness()));
      const double nc = std::max(1, sim.walls().contacts[a] + sim.walls().contacts[a + 1]) * 0.5;
      const double gain = 0.5 / chunk * sim.walls().length(a) * sim.thickness() / (kn * nc * dt);
      const double v = std::clamp(gain * (target - s), -speed, speed);
      sim.modify_walls([&](Walls& w) {
        w.velocity[a] = v;
        w.velocity[a + 1] = -v;
      });
    }
    sim.run(chunk);
    settled = std::fabs(mean_wall_stress(sim) - target) < 0.1 * target ? settled + 1 : 0;
    if (std::getenv("POLYDEM_BENCH_VERBOSE") && k % 20 == 0)
      std::fprintf(stderr, "compact: step %ld stress %.4g solid fraction %.4f\n", sim.step(),
                   mean_wall_stress(sim), solid_fraction(sim));
  }
  sim.modify_walls([&](Walls& w) { w.velocity = {0, 0, 0, 0}; });
}

void prepare_tile(Simulation& sim) {
  add_study_shapes(sim);
  sim.add_material({"soft", 2650, 2.0e6, 1.0e6, 0.0});  // frictionless: dense
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Local;
    c.local_alpha = 0.7;
  });
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {0.0, kWidth, 0.0, kHeight};
    w.friction = 0.0;
  });
  RandomSampleSpec spec;
  spec.count = 1000;
  for (int s = 0; s < 9; ++s) spec.shapes.push_back(s);
  spec.fractions.assign(9, 1.0);
  spec.material = 0;
  spec.seed = 7;
  spec.x1 = kWidth;
  spec.y1 = kHeight;
  create_random_sample(sim, spec);
  sim.set_timestep_auto(0.1);
  compact(sim, 2.0e3, 0.5);
}

// Copies the tile nx * ny times into `out`, side by side.
void tile(const Simulation& tile, int nx, int ny, Simulation& out) {
  add_study_shapes(out);
  out.add_material(tile.materials()[0]);
  out.set_contact(tile.contact());
  const double w = tile.walls().width();
  const double h = tile.walls().height();
  const Vec2 origin{tile.walls().position[kLeft], tile.walls().position[kBottom]};
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx)
      for (std::size_t i = 0; i < tile.particles().size(); ++i) {
        const Vec2 x = tile.particles().position[i] - origin + Vec2{tx * w, ty * h};
        out.add_particle(tile.particles().shape[i], 0, x, tile.particles().angle[i]);
      }
  out.modify_walls([&](Walls& walls) {
    walls.active = true;
    walls.position = {0.0, nx * w, 0.0, ny * h};
    walls.friction = 0.0;
  });
  out.set_timestep_auto(0.1);
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  long particles = 1000;
  long steps = 20000;
  int repeat = 1;
  int scaling = 0;
  std::string tile_file;
  for (int k = 1; k + 1 < argc; k += 2) {
    if (!std::strcmp(argv[k], "--particles"))
      particles = std::atol(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--steps"))
      steps = std::atol(argv[k + 1]);
    else if (!std::strcmp(argv[k], "--scaling"))
      scaling = std::max(0, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--repeat"))
      repeat = std::max(1, std::atoi(argv[k + 1]));
    else if (!std::strcmp(argv[k], "--tile"))
      tile_file = argv[k + 1];
#ifdef _OPENMP
    else if (!std::strcmp(argv[k], "--threads"))
      omp_set_num_threads(std::atoi(argv[k + 1]));
#endif
    else {
      std::fprintf(stderr,
                   "usage: polydem_bench [--particles N] [--steps S] [--repeat R] [--scaling P] "
                   "[--threads T] [--tile FILE]\n");
      return 1;
    }
  }
  const long tiles = std::max(1L, (particles + 500) / 1000);
  int nx = static_cast<int>(std::lround(std::sqrt(static_cast<double>(tiles) / 2.0)));
  nx = std::max(1, nx);
  while (tiles % nx) --nx;
  const int ny = static_cast<int>(tiles / nx);

  Log log;
  log.set_screen(false);
  const double rss_start = peak_rss_bytes();
  Simulation one(log);
  if (!tile_file.empty() && std::ifstream(tile_file).good()) {
    read_restart(one, tile_file);
  } else {
    prepare_tile(one);
    if (!tile_file.empty()) write_restart(one, tile_file);
  }
  Simulation sim(log);
  tile(one, nx, ny, sim);
  // The tiles abut along straight seams (the walls of the tile); the seams stay a little
  // looser than the tiles, which the benchmark accepts: a compaction of 100 tiles at the soft
  // stiffness would take far longer than the measurement.
  Material sand = sim.materials()[0];
  sand.kn = 2.0e8;
  sand.ks = 1.0e8;
  sand.friction = 0.5;
  sim.add_material(sand);
  sim.set_timestep_auto(0.1);
  sim.run(1000);

  // Measured segment: slow axial compression, 0.1/s.
  const double rate = 0.1;
  const double v = 0.5 * rate * sim.walls().height();
  sim.modify_walls([&](Walls& w) { w.velocity = {0.0, 0.0, v, -v}; });
  const long builds_before = sim.grid().builds();
  // The measured steps in `repeat` consecutive runs, each timed: the best and the median
  // segment tell the speed of the code from the noise of a shared machine.
  const double n = static_cast<double>(sim.particles().size());
  std::vector<double> rates;
  RunSummary summary;
  double seconds = 0.0;
  const long segment = steps / repeat;
  for (int r = 0; r < repeat; ++r) {
    const long these = r + 1 < repeat ? segment : steps - segment * (repeat - 1);
    const RunSummary part = sim.run(these);
    seconds += part.wall_seconds;
    rates.push_back(n * static_cast<double>(these) / part.wall_seconds);
    for (std::size_t k = 0; k < kSectionCount; ++k)
      summary.section_seconds[k] += part.section_seconds[k];
  }
  std::sort(rates.begin(), rates.end());
  const double median = median_of(rates);
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  // Scaling: segments on one thread and on `threads` threads, alternated, so that both see
  // the same machine (a shared virtual machine's speed drifts by tens of per cent over
  // seconds). The state goes on from segment to segment: results do not depend on threads.
  std::vector<double> ratios, one_rates, many_rates;
  std::array<std::array<double, kSectionCount>, 2> scaling_sections{};
#ifdef _OPENMP
  for (int r = 0; r < scaling && threads > 1; ++r) {
    double pair_rate[2];
    for (int k = 0; k < 2; ++k) {
      omp_set_num_threads(k == 0 ? 1 : threads);
      const RunSummary part = sim.run(segment);
      pair_rate[k] = n * static_cast<double>(segment) / part.wall_seconds;
      for (std::size_t s = 0; s < kSectionCount; ++s)
        scaling_sections[k][s] += part.section_seconds[s];
    }
    one_rates.push_back(pair_rate[0]);
    many_rates.push_back(pair_rate[1]);
    ratios.push_back(pair_rate[1] / pair_rate[0]);
  }
  omp_set_num_threads(threads);
#endif
  std::printf("particles            %ld\n", static_cast<long>(sim.particles().size()));
  std::printf("threads              %d\n", threads);
  std::printf("steps                %ld\n", steps);
  std::printf("time step            %.4g s\n", sim.timestep());
  std::printf("wall stress          %.4g Pa\n", mean_wall_stress(sim));
  std::printf("contacts/particle    %.3f\n", static_cast<double>(contact_count(sim)) / n);
  std::printf("candidate pairs/part %.3f\n", static_cast<double>(sim.contacts().size()) / n);
  std::printf("neighbour builds     %ld\n", sim.grid().builds() - builds_before);
  std::printf("seconds              %.3f\n", seconds);
  std::printf("particle-steps/s     %.4g\n", n * static_cast<double>(steps) / seconds);
  if (repeat > 1) {
    std::printf("segments             %d of %ld steps\n", repeat, segment);
    std::printf("  best segment       %.4g particle-steps/s\n", rates.back());
    std::printf("  median segment     %.4g particle-steps/s\n", median);
  }
  if (!ratios.empty()) {
    std::printf("scaling              %zu pairs of %ld-step segments, 1 and %d threads\n",
                ratios.size(), segment, threads);
    std::printf("  1 thread median    %.4g particle-steps/s\n", median_of(one_rates));
    std::printf("  %d threads median   %.4g particle-steps/s\n", threads, median_of(many_rates));
    std::printf("  speed-up median    %.3f (each pair: %d threads / 1 thread)\n", median_of(ratios),
                threads);
    for (std::size_t s = 0; s < kSectionCount; ++s)
      std::printf(
          "  %-7s            %.3f s on 1 thread, %.3f s on %d (x%.2f)\n", kSectionNames[s],
          scaling_sections[0][s], scaling_sections[1][s], threads,
          scaling_sections[1][s] > 0 ? scaling_sections[0][s] / scaling_sections[1][s] : 0.0);
  }
  std::printf("peak memory/particle %.0f bytes\n", (peak_rss_bytes() - rss_start) / n);
  for (std::size_t k = 0; k < kSectionCount; ++k)
    std::printf("  %-7s            %.3f s\n", kSectionNames[k], summary.section_seconds[k]);
  return 0;
}
