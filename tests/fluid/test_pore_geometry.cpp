// Network geometry: exact void volumes, their gradient against finite differences, and the
// pressure forces built on it (uniform pressure, buoyancy, power balance, walls).
#include <gtest/gtest.h>

#include <cmath>

#include "core/clip.hpp"
#include "core/overlap.hpp"
#include "fluid/packing.hpp"
#include "fluid/pore_forces.hpp"
#include "fluid/pore_geometry.hpp"

using namespace polydem;
using polydem::test::Scene;

namespace {

struct Network {
  PoreMesh mesh;
  std::vector<Vec2> x;
  PoreGeometry geometry;
};

Network network_of(const Scene& s, double spacing) {
  Network n;
  n.mesh = build_pore_mesh(s.particles, s.walls, spacing);
  vertex_positions(n.mesh, s.particles, s.walls, n.x);
  n.geometry = compute_pore_geometry(n.mesh, n.x, s.particles, s.walls, s.thickness);
  return n;
}

// Volumes of the same mesh at the scene's current positions.
std::vector<double> volumes_now(const PoreMesh& mesh, const Scene& s) {
  std::vector<Vec2> x;
  vertex_positions(mesh, s.particles, s.walls, x);
  return compute_pore_geometry(mesh, x, s.particles, s.walls, s.thickness).void_volume;
}

std::vector<Vec2> box_polygon(const Walls& w) {
  return {{w.position[kLeft], w.position[kBottom]},
          {w.position[kRight], w.position[kBottom]},
          {w.position[kRight], w.position[kTop]},
          {w.position[kLeft], w.position[kTop]}};
}

double solid_area(const Scene& s) {
  double solid = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    solid += s.shapes[static_cast<std::size_t>(s.particles.shape[i])].area;
  return solid;
}

double solid_inside_box(const Scene& s) {
  const std::vector<Vec2> box = box_polygon(s.walls);
  double solid = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    solid += convex_intersection_area(s.particles.outline(i), s.particles.vertex_count(i),
                                      box.data(), 4);
  return solid;
}

// Dense row i of G for particle p: (dV/dx, dV/dy, dV/dtheta).
std::array<double, 3> entry(const VolumeGradient& g, std::size_t pore, int p) {
  for (int k = g.row_begin[pore]; k < g.row_begin[pore + 1]; ++k)
    if (g.particle[k] == p) return {g.d_position[k].x, g.d_position[k].y, g.d_angle[k]};
  return {0.0, 0.0, 0.0};
}

double wall_entry(const VolumeGradient& g, std::size_t pore, int side) {
  for (int k = g.wall_begin[pore]; k < g.wall_begin[pore + 1]; ++k)
    if (g.wall_side[k] == side) return g.d_wall[k];
  return 0.0;
}

bool inside_walls(const Scene& s, std::size_t i) {
  const Vec2* v = s.particles.outline(i);
  for (int k = 0; k < s.particles.vertex_count(i); ++k)
    if (v[k].x <= s.walls.position[kLeft] || v[k].x >= s.walls.position[kRight] ||
        v[k].y <= s.walls.position[kBottom] || v[k].y >= s.walls.position[kTop])
      return false;
  return true;
}

}  // namespace

// Every grain's whole area is solid of the pores, its part beyond a wall in the wall pores
// (fluid/pore_geometry.hpp): the void is the box minus the grains, as the void ratio counts it,
// and it differs from the box minus the grains' parts inside the walls.
TEST(PoreGeometry, VoidVolumesOfADensePackingSumToTheBoxMinusTheGrains) {
  const Scene s = test::dense_packing();
  const Network n = network_of(s, mean_particle_size(s.particles, s.shapes));
  double sum = 0.0;
  for (double v : n.geometry.void_volume) sum += v;
  const double expected = s.thickness * (s.walls.area() - solid_area(s));
  EXPECT_NEAR(sum, expected, 1e-12 * s.walls.area() * s.thickness);
  const double inside_only = s.thickness * (s.walls.area() - solid_inside_box(s));
  EXPECT_GT(std::fabs(sum - inside_only), 1e-9 * s.walls.area() * s.thickness)
      << "the packing's grains press into the walls";
  // A consolidated sample: porosity in the range of dense 2D polygon packings.
  const double porosity = sum / (s.thickness * s.walls.area());
  EXPECT_GT(porosity, 0.08);
  EXPECT_LT(porosity, 0.25);
}

TEST(PoreGeometry, AParticleHalfOutsideTheWallsCountsWholeInTheWallPores) {
  Scene s = test::random_fill(40, 0.015, 0.015, 3);
  s.add(0, {0.0151, 0.007}, 0.3);   // centroid beyond the right wall: no vertex, half its area in
  s.add(4, {-0.0002, 0.011}, 1.3);  // poking through the left wall
  s.add(2, {0.0151, 0.0151}, 0.6);  // beyond both walls at a corner
  const Network n = network_of(s, 2e-3);
  double sum = 0.0;
  for (double v : n.geometry.void_volume) {
    EXPECT_TRUE(std::isfinite(v));
    sum += v;
  }
  EXPECT_NEAR(sum, s.thickness * (s.walls.area() - solid_area(s)), 1e-12 * s.walls.area());
}

TEST(PoreGeometry, GradientMatchesFiniteDifferencesOfExactClippedVolumes) {
  Scene s = test::random_fill(50, 0.016, 0.016, 11);
  // Two overlapping grains (a contact of the penalty model) and one off the mesh near a wall.
  s.add(2, s.particles.position[3] + Vec2{1.2e-3, 0.2e-3}, 0.4);
  s.add(7, {0.01602, 0.008}, 0.9);
  const Network n = network_of(s, 2e-3);
  const VolumeGradient& g = n.geometry.gradient;
  double scale = 0.0;
  for (Vec2 d : g.d_position) scale = std::max(scale, norm(d));
  const double h = 1e-8, angle_h = 1e-6;
  const std::size_t last = s.particles.size() - 1;
  for (std::size_t p : {std::size_t{0}, std::size_t{3}, std::size_t{17}, last - 1, last}) {
    for (int dof = 0; dof < 3; ++dof) {
      const double step = dof == 2 ? angle_h : h;
      const Vec2 dx = dof == 0 ? Vec2{step, 0} : dof == 1 ? Vec2{0, step} : Vec2{};
      const double dtheta = dof == 2 ? step : 0.0;
      Scene plus = s, minus = s;
      plus.move(p, dx, dtheta);
      minus.move(p, -1.0 * dx, -dtheta);
      const std::vector<double> vp = volumes_now(n.mesh, plus), vm = volumes_now(n.mesh, minus);
      for (std::size_t i = 0; i < n.mesh.pore_count(); ++i) {
        const double fd = (vp[i] - vm[i]) / (2 * step);
        const double analytic = entry(g, i, static_cast<int>(p))[dof];
        const double tolerance = 1e-6 * scale * (dof == 2 ? 2e-3 : 1.0);
        EXPECT_NEAR(analytic, fd, tolerance) << "particle " << p << " dof " << dof << " pore " << i;
      }
    }
  }
  for (int side = 0; side < kWallCount; ++side) {
    Scene plus = s, minus = s;
    plus.walls.position[side] += h;
    minus.walls.position[side] -= h;
    const std::vector<double> vp = volumes_now(n.mesh, plus), vm = volumes_now(n.mesh, minus);
    for (std::size_t i = 0; i < n.mesh.pore_count(); ++i)
      EXPECT_NEAR(wall_entry(g, i, side), (vp[i] - vm[i]) / (2 * h), 1e-6 * scale) << side;
  }
}

// Terzaghi: a uniform pressure pushes no grain, the ones the walls cut included (their wetted
// outline closes along the wall, fluid/pore_geometry.hpp), and it pushes each wall with u t
// times its whole length; so the walls' contacts carry the effective stress alone.
TEST(PoreGeometry, UniformPressureGivesNoForceOrTorqueOnAnyParticle) {
  const Scene s = test::dense_packing();
  const Network n = network_of(s, mean_particle_size(s.particles, s.shapes));
  const double u = 1.0e5;
  const std::vector<double> pressure(n.mesh.pore_count(), u);
  std::vector<Vec2> force(s.particles.size());
  std::vector<double> torque(s.particles.size(), 0.0);
  add_pressure_forces(n.geometry.gradient, pressure, force.data(), torque.data());
  int surrounded = 0, cut = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    ++(inside_walls(s, i) ? surrounded : cut);
    const double size = 2.0 * s.particles.radius[i];
    // Scale: the force of u on one side of the grain.
    EXPECT_LT(norm(force[i]), 1e-11 * u * s.thickness * size) << i;
    EXPECT_LT(std::fabs(torque[i]), 1e-11 * u * s.thickness * size * size) << i;
  }
  EXPECT_GT(surrounded, 150);
  EXPECT_GT(cut, 20) << "grains the walls cut";
  // The walls: u times the whole wall length times t, outwards.
  const std::array<double, kWallCount> walls = wall_pressure_forces(n.geometry.gradient, pressure);
  for (int side = 0; side < kWallCount; ++side) {
    const double outward = -(side == kLeft || side == kBottom ? 1.0 : -1.0);
    const double expected = outward * u * s.thickness * s.walls.length(side);
    EXPECT_NEAR(walls[side], expected, 1e-10 * u * s.walls.length(side)) << side;
  }
}

TEST(PoreGeometry, LinearPressureOnTheBoundaryPiecesGivesBuoyancy) {
  // The boundary pieces of each particle, over all the pores it reaches into, tile its outline:
  // a pressure u(x) = u0 + g . x integrated over them exactly (linear on each segment) gives
  // F = -g A t and no torque about the centroid (Archimedes).
  const Scene s = test::dense_packing();
  const PoreMesh mesh =
      build_pore_mesh(s.particles, s.walls, mean_particle_size(s.particles, s.shapes));
  std::vector<Vec2> x;
  vertex_positions(mesh, s.particles, s.walls, x);
  const Vec2 grad{3.0e6, -7.0e6};  // Pa/m
  const double u0 = 2.0e5;
  std::vector<Vec2> force(s.particles.size());
  std::vector<double> torque(s.particles.size(), 0.0);
  for (const auto& t : mesh.triangles) {
    const Vec2 tri[3] = {x[t[0]], x[t[1]], x[t[2]]};
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      TriangleClip clip;
      if (!clip_polygon_to_triangle(s.particles.outline(i), s.particles.vertex_count(i), tri, clip))
        continue;
      const Vec2 c = s.particles.position[i];
      for (int k = 0; k < clip.boundary_count; ++k) {
        const Vec2 a = clip.boundary_from[k], b = clip.boundary_to[k];
        const Vec2 normal_integral{b.y - a.y, -(b.x - a.x)};
        const double u_mid = u0 + dot(grad, 0.5 * (a + b));
        force[i] += -s.thickness * u_mid * normal_integral;
        // Torque -t int u (r x n) ds, u linear along the segment: Simpson's rule is exact.
        auto r_cross_n = [&](Vec2 p) { return cross(p - c, normal_integral); };
        auto u_at = [&](Vec2 p) { return u0 + dot(grad, p); };
        const Vec2 m = 0.5 * (a + b);
        torque[i] +=
            -s.thickness *
            (u_at(a) * r_cross_n(a) + 4 * u_at(m) * r_cross_n(m) + u_at(b) * r_cross_n(b)) / 6.0;
      }
    }
  }
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    if (!inside_walls(s, i)) continue;
    const double area = s.shapes[s.particles.shape[i]].area;
    const Vec2 expected = -area * s.thickness * grad;
    EXPECT_NEAR(force[i].x, expected.x, 1e-9 * norm(expected)) << i;
    EXPECT_NEAR(force[i].y, expected.y, 1e-9 * norm(expected)) << i;
    EXPECT_NEAR(torque[i], 0.0, 1e-9 * norm(expected) * s.particles.radius[i]) << i;
  }
}

TEST(PoreGeometry, WaterPowerEqualsWorkRateOfThePressureForces) {
  Scene s = test::dense_packing();
  const Network n = network_of(s, mean_particle_size(s.particles, s.shapes));
  Random rng(4);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    s.particles.velocity[i] = {rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)};
    s.particles.omega[i] = rng.uniform(-5, 5);
  }
  s.walls.velocity = {0.004, -0.003, 0.02, -0.02};
  std::vector<double> pressure(n.mesh.pore_count());
  for (double& u : pressure) u = rng.uniform(1e4, 3e5);
  std::vector<double> rate;
  volume_rates(n.geometry.gradient, s.particles, s.walls, rate);
  // The step loop's form, V' = V + dt dV/dt in one pass, gives the same bits.
  const double dt = 1e-6;
  std::vector<double> next;
  advance_volumes(n.geometry.gradient, s.particles, s.walls.velocity, dt, n.geometry.void_volume,
                  next);
  for (std::size_t i = 0; i < rate.size(); ++i)
    EXPECT_EQ(next[i], n.geometry.void_volume[i] + dt * rate[i]) << i;
  double water_power = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    water_power += pressure[i] * rate[i];
    scale += std::fabs(pressure[i] * rate[i]);
  }
  std::vector<Vec2> force(s.particles.size());
  std::vector<double> torque(s.particles.size(), 0.0);
  add_pressure_forces(n.geometry.gradient, pressure, force.data(), torque.data());
  double work_rate = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    work_rate += dot(force[i], s.particles.velocity[i]) + torque[i] * s.particles.omega[i];
  const auto wall = wall_pressure_forces(n.geometry.gradient, pressure);
  for (int side = 0; side < kWallCount; ++side) work_rate += wall[side] * s.walls.velocity[side];
  EXPECT_NEAR(work_rate, water_power, 1e-13 * scale);
  // The step's one-pass form gives the same bits as the separate functions.
  std::vector<Vec2> force1(s.particles.size());
  std::vector<double> torque1(s.particles.size(), 0.0);
  const std::vector<double>& storage = n.geometry.void_volume;
  const PressureLoads loads =
      add_pressure_loads(n.geometry.gradient, pressure, storage, force1.data(), torque1.data());
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(force1[i].x, force[i].x) << i;
    EXPECT_EQ(force1[i].y, force[i].y) << i;
    EXPECT_EQ(torque1[i], torque[i]) << i;
  }
  for (int side = 0; side < kWallCount; ++side) EXPECT_EQ(loads.wall[side], wall[side]) << side;
  double storage_pressure = 0.0, storage_sum = 0.0;
  for (std::size_t i = 0; i < storage.size(); ++i) {
    storage_pressure += storage[i] * pressure[i];
    storage_sum += storage[i];
  }
  EXPECT_EQ(loads.storage_pressure, storage_pressure);
  EXPECT_EQ(loads.storage, storage_sum);

  // And the rate form is the derivative of the exact volumes along this motion.
  const double h = 1e-9;
  Scene plus = s, minus = s;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    plus.move(i, h * s.particles.velocity[i], h * s.particles.omega[i]);
    minus.move(i, -h * s.particles.velocity[i], -h * s.particles.omega[i]);
  }
  for (int side = 0; side < kWallCount; ++side) {
    plus.walls.position[side] += h * s.walls.velocity[side];
    minus.walls.position[side] -= h * s.walls.velocity[side];
  }
  const std::vector<double> vp = volumes_now(n.mesh, plus), vm = volumes_now(n.mesh, minus);
  double largest = 0.0;
  for (double r : rate) largest = std::max(largest, std::fabs(r));
  for (std::size_t i = 0; i < rate.size(); ++i)
    EXPECT_NEAR(rate[i], (vp[i] - vm[i]) / (2 * h), 1e-6 * largest) << i;
}

TEST(PoreGeometry, PermutedParticlesGiveBitIdenticalForces) {
  Scene s = test::dense_packing();
  const Network n = network_of(s, mean_particle_size(s.particles, s.shapes));
  std::vector<double> pressure(n.mesh.pore_count());
  Random rng(2);
  for (double& u : pressure) u = rng.uniform(1e4, 3e5);
  std::vector<Vec2> force(s.particles.size());
  std::vector<double> torque(s.particles.size(), 0.0);
  add_pressure_forces(n.geometry.gradient, pressure, force.data(), torque.data());

  std::vector<int> order(s.particles.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<int>((k * 97) % order.size());
  s.particles.permute(order);
  VolumeGradient g = n.geometry.gradient;
  relabel_particles(g, order);
  std::vector<Vec2> permuted_force(s.particles.size());
  std::vector<double> permuted_torque(s.particles.size(), 0.0);
  add_pressure_forces(g, pressure, permuted_force.data(), permuted_torque.data());
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_EQ(permuted_force[k], force[order[k]]);
    EXPECT_EQ(permuted_torque[k], torque[order[k]]);
  }
  // A geometry computed afresh in the new storage order is the same too.
  const Network fresh = network_of(s, mean_particle_size(s.particles, s.shapes));
  EXPECT_EQ(fresh.geometry.void_volume, n.geometry.void_volume);
  EXPECT_EQ(fresh.geometry.gradient.d_position, g.d_position);
  EXPECT_EQ(fresh.geometry.gradient.particle, g.particle);
}
