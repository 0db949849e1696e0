// Micro-benchmark of the narrow phase: polygon_overlap and halfplane_overlap on the study's
// shapes (A, B, C at scales 1.0, 0.8, 0.6 mm), randomly oriented.
//
// Pairs are those the broad phase hands over (bounding circles overlap):
//   overlapping  depth 1e-3 .. 1e-2 of the mean diameter, as in a dense sample;
//   near miss    gap between the outlines, bounding circles still overlapping.
// Each benchmark cycles through a pool of pairs so that the branch predictor cannot learn one.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/overlap.hpp"
#include "core/shape.hpp"

namespace polydem {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Shape> study_shapes() {
  const std::vector<Vec2> a = {{0, 0}, {2.4, -0.3}, {3.2, 1.2}, {1.8, 2.6}, {-0.2, 1.6}};
  const std::vector<Vec2> b = {{0, 0}, {2.0, -0.4}, {3.4, 0.4}, {3.6, 1.6}, {1.6, 2.2}, {0.2, 1.4}};
  const std::vector<Vec2> c = {{0, 0}, {2.6, 0.2}, {2.2, 2.4}, {-0.2, 1.8}};
  std::vector<Shape> shapes;
  for (double scale : {1.0e-3, 0.8e-3, 0.6e-3}) {
    shapes.push_back(make_shape("A", a, scale));
    shapes.push_back(make_shape("B", b, scale));
    shapes.push_back(make_shape("C", c, scale));
  }
  return shapes;
}

// Stored inline and contiguously, as the engine stores outlines, so that the benchmark times
// the geometry and not pointer chasing.
struct Pair {
  Vec2 a[kMaxVertices];
  Vec2 b[kMaxVertices];
  int na = 0, nb = 0;
};

Pair stored_pair(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Pair p;
  p.na = int(a.size());
  p.nb = int(b.size());
  std::copy(a.begin(), a.end(), p.a);
  std::copy(b.begin(), b.end(), p.b);
  return p;
}

// Pool size: 512 pairs (270 kB) stay in L2 and are too many for the branch predictor to learn.
constexpr int kPoolSize = 512;

std::vector<Vec2> place(const Shape& shape, Vec2 position, double angle) {
  std::vector<Vec2> world;
  for (const Vec2& v : shape.vertices) world.push_back(position + rotate(v, angle));
  return world;
}

bool overlapping(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  Overlap o;
  return polygon_overlap(a.data(), int(a.size()), b.data(), int(b.size()), o);
}

// Pairs at a distance along a random direction: `overlap` true for depths of 1e-3..1e-2 of the
// mean diameter, false for gaps that keep the bounding circles overlapping.
std::vector<Pair> make_pairs(bool overlap, int count) {
  const std::vector<Shape> shapes = study_shapes();
  std::mt19937_64 rng(overlap ? 1 : 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Pair> pairs;
  while (int(pairs.size()) < count) {
    const Shape& sa = shapes[size_t(unit(rng) * shapes.size()) % shapes.size()];
    const Shape& sb = shapes[size_t(unit(rng) * shapes.size()) % shapes.size()];
    const double angle_a = 2 * kPi * unit(rng), angle_b = 2 * kPi * unit(rng);
    const Vec2 direction = rotate({1.0, 0.0}, 2 * kPi * unit(rng));
    const std::vector<Vec2> a = place(sa, {0.0, 0.0}, angle_a);
    // Contact distance by bisection between 0 (overlapping) and the bounding-circle sum.
    double inside = 0.0, outside = sa.radius + sb.radius;
    for (int step = 0; step < 60; ++step) {
      const double middle = 0.5 * (inside + outside);
      (overlapping(a, place(sb, direction * middle, angle_b)) ? inside : outside) = middle;
    }
    const double diameter = sa.radius + sb.radius;
    const double distance = overlap ? inside - diameter * std::pow(10.0, -3.0 + unit(rng))
                                    : inside + (sa.radius + sb.radius - inside) * unit(rng);
    const std::vector<Vec2> b = place(sb, direction * distance, angle_b);
    if (overlapping(a, b) != overlap) continue;
    pairs.push_back(stored_pair(a, b));
  }
  return pairs;
}

void run_pairs(benchmark::State& state, const std::vector<Pair>& pairs) {
  size_t i = 0;
  Overlap o;
  for (auto _ : state) {
    const Pair& p = pairs[i];
    const bool hit = polygon_overlap(p.a, p.na, p.b, p.nb, o);
    benchmark::DoNotOptimize(hit);
    benchmark::DoNotOptimize(o);
    i = i + 1 == pairs.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_PolygonOverlapOverlapping(benchmark::State& state) {
  static const std::vector<Pair> pairs = make_pairs(true, kPoolSize);
  run_pairs(state, pairs);
}
BENCHMARK(BM_PolygonOverlapOverlapping);

void BM_PolygonOverlapNearMiss(benchmark::State& state) {
  static const std::vector<Pair> pairs = make_pairs(false, kPoolSize);
  run_pairs(state, pairs);
}
BENCHMARK(BM_PolygonOverlapNearMiss);

// Half overlapping, half near misses, interleaved at random: what the broad phase delivers.
void BM_PolygonOverlapMixed(benchmark::State& state) {
  static const std::vector<Pair> pairs = [] {
    std::vector<Pair> hits = make_pairs(true, kPoolSize / 2),
                      misses = make_pairs(false, kPoolSize / 2), all;
    std::mt19937_64 rng(3);
    size_t h = 0, m = 0;
    while (h < hits.size() || m < misses.size()) {
      const bool take_hit = m == misses.size() || (h < hits.size() && (rng() & 1));
      all.push_back(take_hit ? hits[h++] : misses[m++]);
    }
    return all;
  }();
  run_pairs(state, pairs);
}
BENCHMARK(BM_PolygonOverlapMixed);

void BM_HalfplaneOverlap(benchmark::State& state) {
  const std::vector<Shape> shapes = study_shapes();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Pair> polygons;  // only a is used
  for (int k = 0; k < kPoolSize; ++k) {
    const Shape& s = shapes[k % shapes.size()];
    // Floor y = 0; the lowest vertex 0 .. 1e-2 diameters below it.
    std::vector<Vec2> p = place(s, {0.0, 0.0}, 2 * kPi * unit(rng));
    double lowest = 0.0;
    for (const Vec2& v : p) lowest = std::fmin(lowest, v.y);
    for (Vec2& v : p) v.y += -lowest - 2 * s.radius * 1e-2 * unit(rng);
    polygons.push_back(stored_pair(p, p));
  }
  size_t i = 0;
  Overlap o;
  for (auto _ : state) {
    const Pair& p = polygons[i];
    const bool hit = halfplane_overlap(p.a, p.na, {0.0, 0.0}, {0.0, 1.0}, o);
    benchmark::DoNotOptimize(hit);
    benchmark::DoNotOptimize(o);
    i = i + 1 == polygons.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HalfplaneOverlap);

}  // namespace
}  // namespace polydem

BENCHMARK_MAIN();
