// The network's Darcy permeability (fluid/permeability.hpp) and the throat model of its pipes
// (fluid/pore_throats.hpp): the closed form of a bundle of parallel capillaries, the permeameter
// against the steady solve, the d^4 law, what k does not depend on (slab thickness, viscosity,
// pressure difference), the throats' apertures against a sampled edge, and the permeability
// against the void ratio.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fluid/drainage.hpp"
#include "fluid/packing.hpp"
#include "fluid/permeability.hpp"
#include "fluid/pore_network.hpp"
#include "fluid/pore_throats.hpp"
#include "fluid/study_water.hpp"

using namespace polydem;
using polydem::test::Scene;
using polydem::test::study_water;

namespace {

constexpr double kPi = 3.14159265358979323846;

PoreNetwork started(const Scene& s, const PoreNetworkSettings& settings) {
  PoreNetwork net(settings);
  net.start(s.particles, s.shapes, s.walls);
  return net;
}

PoreNetworkSettings throat_water() {
  PoreNetworkSettings c = study_water();
  c.pipes = PipeModel::kThroat;
  return c;
}

// nx by ny pores on a square lattice of spacing h, pipes of conductance c, the left and right
// columns' pores with a face pipe of conductance c_face to their wall (and the bottom and top
// rows to theirs).
FlowLinks lattice(int nx, int ny, double c, double c_face) {
  FlowLinks links;
  links.pores = static_cast<std::size_t>(nx * ny);
  const auto index = [nx](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) links.pipe_pores.push_back({index(i, j), index(i + 1, j)});
      if (j + 1 < ny) links.pipe_pores.push_back({index(i, j), index(i, j + 1)});
      const auto face = [&](int side) {
        links.drain_pore.push_back(index(i, j));
        links.drain_side.push_back(side);
        links.drain_conductance.push_back(c_face);
      };
      if (i == 0) face(kLeft);
      if (i == nx - 1) face(kRight);
      if (j == 0) face(kBottom);
      if (j == ny - 1) face(kTop);
    }
  links.pipe_conductance.assign(links.pipe_pores.size(), c);
  return links;
}

// The scene scaled by s about the origin: positions, walls; the grains keep their size, so the
// void grows.
Scene dilated(const Scene& base, double s) {
  Scene out = base;
  for (std::size_t i = 0; i < out.particles.size(); ++i) out.particles.position[i] *= s;
  for (double& w : out.walls.position) w *= s;
  out.refresh_outlines();
  return out;
}

double void_ratio(const Scene& s) {
  const double solid = s.solid_area();
  return (s.walls.width() * s.walls.height() - solid) / solid;
}

}  // namespace

// A square lattice of pipes of diameter d, spacing h, one per metre of slab, is a bundle of
// parallel capillaries: n = 1 / (h 1 m) of them per unit area of the section, so
// k = n pi d^4 / 128 = pi d^4 / (128 h 1 m), whatever the slab's thickness and the viscosity
// (the face pipes are half a lattice step long: twice the conductance). The flow that enters
// leaves, and the pressures fall linearly across the lattice.
TEST(Permeability, SquareLatticeOfPipesIsTheBundleOfCapillariesClosedForm) {
  const double d = 450e-6, h = 2e-3;
  for (double t : {1.0, 0.1})
    for (double mu : {1e-3, 0.3}) {
      const double c = pipe_conductance(d, mu, h, t), c_face = pipe_conductance(d, mu, h / 2, t);
      const int nx = 7, ny = 11;
      const FlowLinks links = lattice(nx, ny, c, c_face);
      const double dp = 3e4;
      for (int axis = 0; axis < 2; ++axis) {
        const DarcyFlow flow = axis == 0 ? steady_flow(links, kLeft, kRight, dp)
                                         : steady_flow(links, kBottom, kTop, dp);
        EXPECT_NEAR(flow.outflow, flow.inflow, 1e-12 * flow.inflow);
        const double length = (axis == 0 ? nx : ny) * h, section = (axis == 0 ? ny : nx) * h;
        const double k = darcy_permeability(flow.inflow, mu, dp, length, section, t);
        const double exact = kPi * d * d * d * d / (128.0 * h * kPipeSpacingAlongThickness);
        EXPECT_NEAR(k, exact, 1e-12 * exact) << "t " << t << " mu " << mu << " axis " << axis;
        // Pore (i, j) at (i + 1/2) h: u = dp (1 - (i + 1/2) / nx) along x.
        const int n_along = axis == 0 ? nx : ny;
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const int along = axis == 0 ? i : j;
            EXPECT_NEAR(flow.pressure[j * nx + i], dp * (1.0 - (along + 0.5) / n_along), 1e-9 * dp);
          }
      }
    }
}

// The permeameter: the reservoirs of two opposite walls at pressures that differ by dP, the
// other walls closed, the grains frozen, the pressure solver stepped (implicit, its own drains'
// flow) until the flow is steady. Its flow gives the permeability of the steady solve, in x and
// in y, for uniform pipes and the throat model; what enters leaves, and every section between
// the walls carries the same flow.
TEST(Permeability, PermeameterRunGivesTheSteadySolvesPermeability) {
  const Scene s = test::dense_packing();
  for (const PoreNetworkSettings& settings : {study_water(), throat_water()})
    for (int axis = 0; axis < 2; ++axis) {
      PoreNetwork net = started(s, settings);
      const DarcyFlow steady = steady_darcy_flow(net, s.walls, axis);
      EXPECT_NEAR(steady.outflow, steady.inflow, 1e-9 * steady.inflow);
      EXPECT_GT(steady.permeability, 0.0);
      // Every section between the walls: the pipes between the pores whose centres lie before it
      // and those beyond (the pores of the inflow wall all before, of the outflow wall beyond).
      const std::vector<Vec2> x = net.vertex_positions(s.particles, s.walls);
      const double lo = s.walls.position[axis == 0 ? kLeft : kBottom];
      for (double fraction : {0.3, 0.5, 0.7}) {
        const double cut = lo + fraction * steady.length;
        double across = 0.0;
        for (std::size_t k = 0; k < net.mesh().pipes.size(); ++k) {
          const int a = net.mesh().pipes[k].pore[0], b = net.mesh().pipes[k].pore[1];
          const Vec2 ca = pore_centre(net.mesh(), x, a), cb = pore_centre(net.mesh(), x, b);
          const bool before_a = (axis == 0 ? ca.x : ca.y) < cut;
          const bool before_b = (axis == 0 ? cb.x : cb.y) < cut;
          if (before_a == before_b) continue;
          const double q = net.pipe_conductances()[k] * (steady.pressure[a] - steady.pressure[b]);
          across += before_a ? q : -q;
        }
        EXPECT_NEAR(across, steady.inflow, 1e-9 * steady.inflow) << fraction;
      }

      const double dp = 5e4;
      const int in = axis == 0 ? kLeft : kBottom, out = axis == 0 ? kRight : kTop;
      net.set_drain(in, {true, settings.u0 + dp});
      net.set_drain(out, {true, settings.u0});
      // Steps of the network's own equalisation time: every pattern decays by at least half a
      // step (backward Euler), 80 steps leave 1e-24 of the start.
      const double dt = slowest_equalisation(net, s.particles, s.walls).time();
      ASSERT_TRUE(std::isfinite(dt));
      for (int step = 0; step < 80; ++step) net.advance(s.particles, s.walls, dt);
      const std::array<double, kWallCount> q = net.drain_flow();  // pores -> reservoir
      EXPECT_NEAR(q[out], -q[in], 1e-9 * q[out]);
      const double k = darcy_permeability(q[out], settings.viscosity, dp, steady.length,
                                          steady.section, settings.thickness);
      EXPECT_NEAR(k, steady.permeability, 0.01 * steady.permeability)
          << pipe_model_name(settings.pipes) << " axis " << axis;
      EXPECT_NEAR(k, steady.permeability, 1e-9 * steady.permeability);  // what it measures
    }
}

// Every pipe's conductance goes as d^4, in both models: pipes twice as wide, 16 times the
// permeability exactly (a factor 2^4); k is the geometry's alone (the same for another viscosity,
// slab thickness and pressure difference); diameter_for_permeability inverts the d^4 law.
TEST(Permeability, ScalesAsDiameterToTheFourthAndDependsOnTheGeometryAlone) {
  const Scene s = test::dense_packing();
  for (PoreNetworkSettings c : {study_water(), throat_water()}) {
    const Permeability k1 = network_permeability(started(s, c), s.walls);
    c.diameter *= 2.0;
    const Permeability k2 = network_permeability(started(s, c), s.walls);
    EXPECT_NEAR(k2.kx / k1.kx, 16.0, 1e-12 * 16.0);
    EXPECT_NEAR(k2.ky / k1.ky, 16.0, 1e-12 * 16.0);
    EXPECT_NEAR(diameter_for_permeability(c.diameter, k2.mean(), k1.mean()), c.diameter / 2.0,
                1e-12 * c.diameter);
    PoreNetworkSettings other = c;
    other.viscosity = 0.3;
    other.thickness = 0.1;
    const PoreNetwork net = started(s, other);
    const Permeability k3 = network_permeability(net, s.walls);
    // The same to the round-off of the solve (conductances of 1e-3 and 0.3 Pa s and two
    // thicknesses differ in their last bits).
    EXPECT_NEAR(k3.kx, k2.kx, 1e-9 * k2.kx);
    EXPECT_NEAR(k3.ky, k2.ky, 1e-9 * k2.ky);
    EXPECT_NEAR(steady_darcy_flow(net, s.walls, 0, 7e5).permeability, k3.kx, 1e-9 * k3.kx);
  }
}

// The aperture of a throat is the part of its pore edge outside every grain: against the edge
// sampled at 4,000 points with an exact point-in-polygon test (to the sampling's 2.5e-4 of the
// edge), on the dense sample (contacts close throats) and a random loose fill (none touching).
TEST(PoreThroats, ApertureIsTheEdgesVoidLength) {
  for (const Scene& s : {test::dense_packing(), test::random_fill(60, 0.03, 0.03, 11)}) {
    const PoreMesh mesh = build_pore_mesh(s.particles, s.walls, 1e-3);
    std::vector<Vec2> x;
    vertex_positions(mesh, s.particles, s.walls, x);
    const std::vector<double> aperture = throat_apertures(mesh, x, s.particles, s.walls);
    ASSERT_EQ(aperture.size(), mesh.pipes.size());
    int closed = 0;
    for (std::size_t k = 0; k < mesh.pipes.size(); ++k) {
      const Vec2 a = x[mesh.pipes[k].vertex[0]], b = x[mesh.pipes[k].vertex[1]];
      const double length = norm(b - a);
      // The grains whose bounding circle reaches the edge.
      std::vector<std::size_t> near;
      for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const Vec2 c = s.particles.position[i];
        const double f = std::clamp(dot(c - a, b - a) / (length * length), 0.0, 1.0);
        if (norm(c - (a + f * (b - a))) <= s.particles.radius[i] * (1.0 + 1e-9)) near.push_back(i);
      }
      const int samples = 4000;
      int in_void = 0;
      for (int m = 0; m < samples; ++m) {
        const Vec2 p = a + ((m + 0.5) / samples) * (b - a);
        bool solid = false;
        for (std::size_t i : near) {
          const Vec2* poly = s.particles.outline(i);
          const int n = s.particles.vertex_count(i);
          bool inside = true;
          for (int v = 0; v < n && inside; ++v)
            inside = cross(poly[(v + 1) % n] - poly[v], p - poly[v]) >= 0.0;
          if ((solid = inside)) break;
        }
        if (!solid) ++in_void;
      }
      EXPECT_NEAR(aperture[k], length * in_void / samples, 5e-4 * length) << k;
      if (aperture[k] == 0.0) ++closed;
    }
    if (s.particles.size() == 250) EXPECT_GT(closed, 0);  // grains in contact close throats
  }
}

// Affine dilation by s (positions and walls; the grains keep their size) of a uniform network
// scales every pipe's length by s: its permeability falls exactly as 1 / s however much void
// opens. The throat model's pipes widen with their throats, and its permeability rises with
// the void ratio; a loose fill (no contacts) is far more permeable than the dense sample.
TEST(Permeability, ThroatModelRisesWithTheVoidRatioWhereUniformPipesDoNot) {
  const Scene dense = test::dense_packing();
  const double spacing = mean_particle_size(dense.particles, dense.shapes);
  double last_throat = 0.0, last_e = 0.0;
  Permeability uniform0;
  for (double s : {1.0, 1.02, 1.05, 1.1}) {
    const Scene scene = dilated(dense, s);
    PoreNetworkSettings uniform = study_water(), throat = throat_water();
    uniform.spacing = throat.spacing = s * spacing;  // the same mesh, scaled
    const Permeability ku = network_permeability(started(scene, uniform), scene.walls);
    const Permeability kt = network_permeability(started(scene, throat), scene.walls);
    if (s == 1.0) uniform0 = ku;
    EXPECT_NEAR(ku.kx, uniform0.kx / s, 1e-9 * uniform0.kx) << s;
    EXPECT_NEAR(ku.ky, uniform0.ky / s, 1e-9 * uniform0.ky) << s;
    const double e = void_ratio(scene);
    EXPECT_GT(e, last_e);
    EXPECT_GT(kt.mean(), 1.2 * last_throat) << "s " << s << " e " << e;
    last_throat = kt.mean();
    last_e = e;
  }
  // A loose fill of the same grains in a box of twice the area (none touching).
  const Scene loose =
      test::random_fill(250, dense.walls.width() * 1.4, dense.walls.height() * 1.4, 5);
  ASSERT_EQ(loose.particles.size(), 250u);
  ASSERT_GT(void_ratio(loose), void_ratio(dense));
  const Permeability dense_k = network_permeability(started(dense, throat_water()), dense.walls);
  const Permeability loose_k = network_permeability(started(loose, throat_water()), loose.walls);
  EXPECT_GT(loose_k.mean(), 2.0 * dense_k.mean());
}
