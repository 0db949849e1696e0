#include "sim/sample.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/overlap.hpp"
#include "sim/simulation.hpp"
#include "util/constants.hpp"
#include "util/error.hpp"
#include "util/random.hpp"

namespace polydem {

namespace {

// Uniform grid over the region holding the indices of placed particles, for overlap checks.
// Cells are at least `reach` wide (the 3x3 block around a cell holds every particle that can
// touch one in it), and wide enough that there are at most about 4 per particle to place
// along each side and in all: the memory is bounded by the particle count, whatever the
// region's size (a 1 km box of 1 mm grains needs no 10^12 cells).
class PlacementGrid {
public:
  PlacementGrid(double x0, double y0, double x1, double y1, double reach, long particles)
      : x0_(x0), y0_(y0), cell_(cell_size(x1 - x0, y1 - y0, reach, particles)) {
    nx_ = static_cast<int>((x1 - x0) / cell_) + 1;
    ny_ = static_cast<int>((y1 - y0) / cell_) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
  }

  void insert(int index, Vec2 x) { cells_[cell_of(x)].push_back(index); }

  template <class F>
  bool any_near(Vec2 x, F&& hit) const {
    const int cx = clamp_x(x.x);
    const int cy = clamp_y(x.y);
    for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
      for (int xx = std::max(0, cx - 1); xx <= std::min(nx_ - 1, cx + 1); ++xx)
        for (int j : cells_[y * nx_ + xx])
          if (hit(j)) return true;
    return false;
  }

private:
  int clamp_x(double x) const {
    return std::clamp(static_cast<int>((x - x0_) / cell_), 0, nx_ - 1);
  }
  int clamp_y(double y) const {
    return std::clamp(static_cast<int>((y - y0_) / cell_), 0, ny_ - 1);
  }
  std::size_t cell_of(Vec2 x) const { return clamp_y(x.y) * nx_ + clamp_x(x.x); }
  static double cell_size(double width, double height, double reach, long particles) {
    const double budget = 4.0 * static_cast<double>(particles) + 64.0;  // cells per side, in all
    return std::max({reach, std::sqrt(width * height / budget), width / budget, height / budget});
  }
  double x0_, y0_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

// Bytes of memory per particle of a run (peak resident size of large runs, about 900 to 1,400,
// with margin), for the check that a sample can be allocated at all.
constexpr double kBytesPerParticle = 2000.0;
// Particle, vertex and pair indices are 32-bit integers.
constexpr long kMaxParticles = std::numeric_limits<int>::max() / kMaxVertices;

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page_size > 0 ? static_cast<double>(pages) * page_size : 0.0;
}

// Up front, before anything is placed: the region is a finite box inside the walls, the
// particles can be counted and allocated, and their area is less than the region's.
void check_sample_fits(const Simulation& sim, const RandomSampleSpec& spec,
                       const std::vector<double>& cumulative) {
  const double width = spec.x1 - spec.x0, height = spec.y1 - spec.y0;
  if (!std::isfinite(width * height)) throw Error("the region's area is not a finite number");
  const std::array<double, kWallCount> box = sim.boundary().bounds();
  if (sim.boundary().present() && (spec.x0 < box[kLeft] || spec.x1 > box[kRight] ||
                                   spec.y0 < box[kBottom] || spec.y1 > box[kTop]))
    throw Error("the region reaches outside the walls: particles must be created inside them");
  const double count =
      static_cast<double>(spec.count) + static_cast<double>(sim.particles().size());
  std::ostringstream os;
  if (count > kMaxParticles) {
    os << spec.count << " particles: polydem holds at most " << kMaxParticles << " particles";
    throw Error(os.str());
  }
  const double memory = physical_memory_bytes();
  if (memory > 0.0 && count * kBytesPerParticle > memory) {
    os << spec.count << " particles need about " << count * kBytesPerParticle / 1e9
       << " GB of memory, more than this machine has (" << memory / 1e9 << " GB)";
    throw Error(os.str());
  }
  // Expected area of the sample: the shapes' areas weighted by their fractions.
  double mean_area = 0.0;
  for (std::size_t k = 0; k < spec.shapes.size(); ++k) {
    const double f = cumulative[k] - (k > 0 ? cumulative[k - 1] : 0.0);
    mean_area += f * sim.shapes()[spec.shapes[k]].area;
  }
  mean_area /= cumulative.back();
  const double solid = static_cast<double>(spec.count) * mean_area;
  if (solid > width * height) {
    os << spec.count << " particles cannot fit: their area " << solid << " m^2 is more than the "
       << "region's " << width * height << " m^2 (solid fraction " << solid / (width * height)
       << "); enlarge the region or the walls, or create fewer or smaller particles";
    throw Error(os.str());
  }
}

}  // namespace

long create_random_sample(Simulation& sim, const RandomSampleSpec& spec) {
  if (spec.count <= 0) throw Error("number of particles must be positive");
  if (spec.shapes.empty()) throw Error("no shapes given");
  if (!(spec.x1 > spec.x0) || !(spec.y1 > spec.y0)) throw Error("empty region");
  std::vector<double> cumulative;
  double total = 0.0;
  for (double f : spec.fractions) {
    if (!(f >= 0.0) || !std::isfinite(f)) throw Error("fractions must be non-negative");
    total += f;
    cumulative.push_back(total);
  }
  if (!(total > 0.0) || !std::isfinite(total)) throw Error("fractions sum to zero");
  check_sample_fits(sim, spec, cumulative);

  Random rng(spec.seed);
  std::vector<int> drawn(static_cast<std::size_t>(spec.count));
  for (int& s : drawn) {
    const double u = rng.uniform() * total;
    std::size_t k = 0;
    while (k + 1 < cumulative.size() && u >= cumulative[k]) ++k;
    s = spec.shapes[k];
  }
  // Largest first; ties keep the drawing order (stable), so the result depends on the seed only.
  std::stable_sort(drawn.begin(), drawn.end(),
                   [&](int a, int b) { return sim.shapes()[a].area > sim.shapes()[b].area; });

  // Particles already there are obstacles too.
  double rmax = 0.0;
  for (int s : spec.shapes) rmax = std::max(rmax, sim.shapes()[s].radius);
  for (double r : sim.particles().radius) rmax = std::max(rmax, r);
  PlacementGrid grid(spec.x0, spec.y0, spec.x1, spec.y1, 2.0 * rmax,
                     spec.count + static_cast<long>(sim.particles().size()));
  for (std::size_t j = 0; j < sim.particles().size(); ++j)
    grid.insert(static_cast<int>(j), sim.particles().position[j]);

  std::vector<Vec2> outline;
  long placed = 0;
  for (int s : drawn) {
    const Shape& shape = sim.shapes()[s];
    const double r = shape.radius;
    bool ok = false;
    for (long attempt = 0; attempt < spec.attempts_per_particle && !ok; ++attempt) {
      const double angle = rng.uniform(0.0, 2.0 * kPi);
      const Vec2 x{rng.uniform(spec.x0, spec.x1), rng.uniform(spec.y0, spec.y1)};
      const double c = std::cos(angle);
      const double sn = std::sin(angle);
      outline.clear();
      bool inside = true;
      for (const Vec2& v : shape.vertices) {
        const Vec2 w = x + rotate(v, c, sn);
        inside = inside && w.x > spec.x0 && w.x < spec.x1 && w.y > spec.y0 && w.y < spec.y1;
        outline.push_back(w);
      }
      if (!inside) continue;
      const Particles& p = sim.particles();
      const bool blocked = grid.any_near(x, [&](int j) {
        const double reach = r + p.radius[j];
        if (norm2(p.position[j] - x) >= reach * reach) return false;
        Overlap ov;
        return polygon_overlap(outline.data(), static_cast<int>(outline.size()), p.outline(j),
                               p.vertex_count(j), ov);
      });
      if (blocked) continue;
      const std::size_t i = sim.add_particle(s, spec.material, x, angle);
      grid.insert(static_cast<int>(i), x);
      ok = true;
    }
    if (!ok) {
      std::ostringstream os;
      os << "placed only " << placed << " of " << spec.count << " particles (solid fraction of the "
         << "region reached by then too high for random placement): enlarge the region or the "
         << "walls, or create fewer or smaller particles";
      throw Error(os.str());
    }
    ++placed;
  }
  return placed;
}

}  // namespace polydem
