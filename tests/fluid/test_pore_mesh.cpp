// The pore mesh: its triangles tile the inside of the walls, one pipe per interior edge, wall
// faces along the four walls, and it survives degenerate particle positions.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fluid/packing.hpp"
#include "fluid/pore_mesh.hpp"
#include "util/error.hpp"

using namespace polydem;
using polydem::test::Scene;

namespace {

double total_area(const PoreMesh& mesh, const std::vector<Vec2>& x) {
  double a = 0.0;
  for (const auto& t : mesh.triangles) a += 0.5 * twice_signed_area(t, x);
  return a;
}

void expect_tiles_box(const PoreMesh& mesh, const std::vector<Vec2>& x, const Walls& walls) {
  EXPECT_NEAR(total_area(mesh, x), walls.area(), 1e-12 * walls.area());
  EXPECT_FALSE(has_inverted_pore(mesh, x));
  // Euler: 3 T = 2 E_interior + E_hull, every hull edge a wall face (corner faces once per wall).
  EXPECT_EQ(3 * mesh.triangles.size(), 2 * mesh.pipes.size() + mesh.wall_faces.size());
  double length[kWallCount] = {0, 0, 0, 0};
  for (const WallFace& f : mesh.wall_faces) length[f.side] += norm(x[f.vertex[1]] - x[f.vertex[0]]);
  for (int s = 0; s < kWallCount; ++s) EXPECT_NEAR(length[s], walls.length(s), 1e-12) << s;
}

}  // namespace

TEST(PoreMesh, DensePackingTilesTheBoxWithWallPointsAboutOneGrainApart) {
  Scene s = test::dense_packing();
  const double spacing = mean_particle_size(s.particles, s.shapes);
  EXPECT_GT(spacing, 1.5e-3);
  EXPECT_LT(spacing, 2.5e-3);
  const PoreMesh mesh = build_pore_mesh(s.particles, s.walls, spacing);
  std::vector<Vec2> x;
  vertex_positions(mesh, s.particles, s.walls, x);
  expect_tiles_box(mesh, x, s.walls);
  EXPECT_EQ(mesh.wall_segments[kBottom], std::lround(s.walls.width() / spacing));
  EXPECT_EQ(mesh.wall_segments[kLeft], std::lround(s.walls.height() / spacing));
  // Every particle of a consolidated sample is a vertex: wall points plus N centroids.
  const std::size_t wall_points =
      2 * (mesh.wall_segments[kBottom] + 1) + 2 * (mesh.wall_segments[kLeft] - 1);
  EXPECT_EQ(mesh.vertices.size(), wall_points + s.particles.size());
  // Triangle count of a point set with h points on the hull: 2 n - 2 - h.
  EXPECT_EQ(mesh.triangles.size(), 2 * mesh.vertices.size() - 2 - wall_points);
}

TEST(PoreMesh, VerticesFollowParticlesAndWallsAndInversionIsDetected) {
  Scene s = test::random_fill(60, 0.02, 0.02, 5);
  PoreMesh mesh = build_pore_mesh(s.particles, s.walls, 2e-3);
  std::vector<Vec2> x;
  vertex_positions(mesh, s.particles, s.walls, x);
  // Stretch the box: wall points keep their fractions, the mesh still tiles it.
  s.walls.position[kRight] += 1e-3;
  s.walls.position[kTop] -= 0.5e-3;
  vertex_positions(mesh, s.particles, s.walls, x);
  expect_tiles_box(mesh, x, s.walls);
  // Move one particle across its neighbours: some pore turns over.
  const int p = mesh.vertices.back().particle;
  s.particles.position[p] += Vec2{8e-3, 8e-3};
  vertex_positions(mesh, s.particles, s.walls, x);
  EXPECT_TRUE(has_inverted_pore(mesh, x));
}

TEST(PoreMesh, RemeshKeepsTheTrianglesWhileTheyAreStillDelaunay) {
  Scene s = test::dense_packing();
  const double spacing = mean_particle_size(s.particles, s.shapes);
  const PoreMesh a = build_pore_mesh(s.particles, s.walls, spacing);
  EXPECT_FALSE(a.kept_triangles);
  const PoreMesh b = build_pore_mesh(s.particles, s.walls, spacing, &a);
  EXPECT_TRUE(b.kept_triangles);
  EXPECT_EQ(b.triangles, a.triangles);
  // Grains moved by a third of their size: some edges flip; the result is the fresh one.
  Random rng(3);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    s.move(i, {rng.uniform(-0.3, 0.3) * spacing, rng.uniform(-0.3, 0.3) * spacing}, 0.0);
  const PoreMesh c = build_pore_mesh(s.particles, s.walls, spacing, &a);
  const PoreMesh fresh = build_pore_mesh(s.particles, s.walls, spacing);
  EXPECT_FALSE(c.kept_triangles);
  EXPECT_EQ(c.triangles, fresh.triangles);
  EXPECT_NE(c.triangles, a.triangles);
}

TEST(PoreMesh, SameParticlesInAnotherStorageOrderGiveTheSameMesh) {
  Scene s = test::random_fill(80, 0.02, 0.02, 8);
  const PoreMesh before = build_pore_mesh(s.particles, s.walls, 2e-3);
  std::vector<int> order(s.particles.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(order.size() - 1 - k);
  s.particles.permute(order);
  PoreMesh relabelled = before;
  relabel_particles(relabelled, order);
  const PoreMesh after = build_pore_mesh(s.particles, s.walls, 2e-3);
  ASSERT_EQ(after.triangles, before.triangles);
  for (std::size_t k = 0; k < after.vertices.size(); ++k) {
    EXPECT_EQ(after.vertices[k].key, before.vertices[k].key);
    EXPECT_EQ(after.vertices[k].particle, relabelled.vertices[k].particle);
  }
}

TEST(PoreMesh, CoincidentCentroidsAndParticlesOutsideTheWallsAreLeftOutOfTheMesh) {
  Scene s;
  s.shapes = test::study_shapes();
  s.set_box(0.0, 0.01, 0.0, 0.01);
  s.add(0, {0.003, 0.003}, 0.0);
  s.add(3, {0.003, 0.003}, 1.0);    // the same centroid
  s.add(6, {0.0102, 0.005}, 0.0);   // centroid outside the right wall
  s.add(6, {0.00005, 0.007}, 0.0);  // centroid within the margin of the left wall
  s.add(1, {0.007, 0.007}, 0.5);
  const PoreMesh mesh = build_pore_mesh(s.particles, s.walls, 2e-3);
  std::vector<Vec2> x;
  vertex_positions(mesh, s.particles, s.walls, x);
  expect_tiles_box(mesh, x, s.walls);
  int particles = 0;
  for (const MeshVertex& v : mesh.vertices) particles += v.particle >= 0;
  EXPECT_EQ(particles, 2);
}

TEST(PoreMesh, EmptyBoxIsTwoPoresAndBadWallsAreAnError) {
  Scene s;
  s.shapes = test::study_shapes();
  s.set_box(0.0, 1.0, 0.0, 1.0);
  const PoreMesh mesh = build_pore_mesh(s.particles, s.walls, 2.0);
  EXPECT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.pipes.size(), 1u);
  EXPECT_EQ(mesh.wall_faces.size(), 4u);
  s.walls.active = false;
  EXPECT_THROW(build_pore_mesh(s.particles, s.walls, 2.0), Error);
  s.set_box(0.0, 0.0, 0.0, 1.0);
  EXPECT_THROW(build_pore_mesh(s.particles, s.walls, 2.0), Error);
}

// Walls far longer than the grains can fill (a fuzzed deck had an 800 km by 1 cm box of 15
// grains: 5e8 wall points) are refused with an error before any point is made, whatever the
// count: also beyond what an int or a wall point's key could hold.
TEST(PoreMesh, WallsFarLongerThanTheSampleAreAnError) {
  Scene s;
  s.shapes = test::study_shapes();
  s.set_box(0.0, kMinWallSegmentLimit * 1.0, 0.0, 1.0);  // exactly at the limit: allowed
  EXPECT_EQ(build_pore_mesh(s.particles, s.walls, 1.0).wall_segments[kBottom],
            kMinWallSegmentLimit);
  for (double width : {kMinWallSegmentLimit * 1.5, 8e5, 1e30}) {
    s.set_box(0.0, width, 0.0, 1.0);
    try {
      build_pore_mesh(s.particles, s.walls, 1.0);
      ADD_FAILURE() << "no error for a wall of " << width << " spacings";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("points along a wall"), std::string::npos) << e.what();
    }
  }
  // With grains, kWallSegmentsPerParticle per grain: a single file of 40 grains one spacing
  // apart fills 40 of the 80 allowed; walls of 120 spacings are an almost empty box.
  for (int k = 0; k < 40; ++k) s.add(k % 9, {0.5 + k, 0.5}, 0.0);
  const int limit = kWallSegmentsPerParticle * 40;
  ASSERT_GT(limit, kMinWallSegmentLimit);
  s.set_box(0.0, limit * 1.0, 0.0, 1.0);
  EXPECT_EQ(build_pore_mesh(s.particles, s.walls, 1.0).wall_segments[kBottom], limit);
  s.set_box(0.0, limit * 1.5, 0.0, 1.0);
  EXPECT_THROW(build_pore_mesh(s.particles, s.walls, 1.0), Error);
}

// The turnover guard (pore_mesh.hpp) lets the step skip the exact test for turned-over pores.
// It must never clear a mesh in which a pore has turned over, whatever the motion (random
// moves of every grain and of the walls, from far below to far above the grains' spacing), and
// must clear the small motions of a few hundred steps, or it saves nothing.
TEST(PoreMesh, TheTurnoverGuardNeverClearsAMeshWithATurnedOverPore) {
  Scene s = test::dense_packing();
  const double spacing = mean_particle_size(s.particles, s.shapes);
  const PoreMesh mesh = build_pore_mesh(s.particles, s.walls, spacing);
  std::vector<Vec2> x0;
  vertex_positions(mesh, s.particles, s.walls, x0);
  const TurnoverGuard guard = turnover_guard(mesh, x0);
  EXPECT_FALSE(may_have_turned_over(guard, mesh, s.particles, s.walls));
  const std::vector<Vec2> start = s.particles.position;
  const std::array<double, kWallCount> walls0 = s.walls.position;
  Random rng(11);
  int cleared = 0, turned_over = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double scale = spacing * std::pow(10.0, rng.uniform(-5.0, 0.0));
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      s.particles.position[i] =
          start[i] + Vec2{rng.uniform(-1.0, 1.0) * scale, rng.uniform(-1.0, 1.0) * scale};
    for (int w = 0; w < kWallCount; ++w)
      s.walls.position[w] = walls0[w] + rng.uniform(-0.2, 0.2) * scale;
    std::vector<Vec2> x;
    vertex_positions(mesh, s.particles, s.walls, x);
    const bool inverted = has_inverted_pore(mesh, x);
    const bool maybe = may_have_turned_over(guard, mesh, s.particles, s.walls);
    if (inverted) {
      ++turned_over;
      EXPECT_TRUE(maybe) << "trial " << trial << ", moves up to " << scale << " m";
    }
    cleared += !maybe;
    if (scale < 1e-4 * spacing) EXPECT_FALSE(maybe) << "moves up to " << scale << " m";
  }
  EXPECT_GT(turned_over, 20);  // the trials reach motions that turn pores over
  EXPECT_GT(cleared, 100);     // and many that the guard clears
  // A storage sort relabels the guard with the mesh: the same answers.
  s.particles.position = start;
  s.walls.position = walls0;
  std::vector<int> order(s.particles.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(order.size() - 1 - k);
  s.particles.permute(order);
  PoreMesh relabelled = mesh;
  relabel_particles(relabelled, order);
  TurnoverGuard moved = guard;
  relabel_particles(moved, order);
  EXPECT_FALSE(may_have_turned_over(moved, relabelled, s.particles, s.walls));
  s.particles.position[static_cast<std::size_t>(moved.particle[0])] += Vec2{spacing, spacing};
  EXPECT_TRUE(may_have_turned_over(moved, relabelled, s.particles, s.walls));
}

// A sliver is too thin to give its vertices an allowance: it is checked exactly at every step,
// and its turning over is found however small the motion that does it.
TEST(PoreMesh, TheTurnoverGuardChecksSliversExactly) {
  Scene s;
  s.shapes = test::study_shapes();
  s.set_box(-0.01, 0.01, -0.01, 0.01);
  for (Vec2 x : {Vec2{0.0, 0.0}, Vec2{1e-3, 0.0}, Vec2{0.5e-3, 1e-9}, Vec2{0.5e-3, -1e-3}})
    s.add(0, x, 0.0);
  PoreMesh mesh;
  mesh.spacing = 1e-3;
  for (int p = 0; p < 4; ++p) {
    MeshVertex v;
    v.particle = p;
    v.key = p + 1;
    mesh.vertices.push_back(v);
  }
  mesh.triangles = {{0, 1, 2}, {0, 3, 1}};  // a sliver 1 nm high on a regular triangle
  std::vector<Vec2> x;
  vertex_positions(mesh, s.particles, s.walls, x);
  const TurnoverGuard guard = turnover_guard(mesh, x);
  ASSERT_EQ(guard.watched, std::vector<int>{0});
  EXPECT_EQ(guard.particle.size(), 3u);  // vertex 2 lies in the sliver only
  EXPECT_FALSE(may_have_turned_over(guard, mesh, s.particles, s.walls));
  s.particles.position[2].y -= 2e-9;  // the sliver turns over
  vertex_positions(mesh, s.particles, s.walls, x);
  ASSERT_TRUE(has_inverted_pore(mesh, x));
  EXPECT_TRUE(may_have_turned_over(guard, mesh, s.particles, s.walls));
}
