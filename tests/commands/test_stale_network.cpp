// State that follows its cause: the pore network of a cylinder shear is made for the grains, the
// box and the water it started with, so every command that changes one of them outside the step
// (walls, create_particles, set of a position or angle, drained and undrained with other water)
// discards it, and the laboratory's record says what exists; the next step, write_dump pores and
// write_restart never see a stale network. And the water's own limits, checked before a cylinder
// shear starts: water of a positive amount (1 + u/Kw > 0) in a void that can hold it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "sim/pore_pressure.hpp"

namespace {

const char* const kSample =
    "units si\n"
    "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
    "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
    "walls box 0 0.01 0 0.01\n"
    "create_particles random 12 shapes sq material sand seed 3\n"
    "contact linear damping local 0.7\n"
    "consolidate 100e3\n";
const char* const kWater = "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n";
const char* const kShear = "shear axial rate 10 strain 0.0001\n";

// Every command that changes what the network was made for. Moves and turns are small, so that
// the steps after them are those of the grains alone; a new particle may overlap, so no steps
// follow it.
struct Cause {
  const char* what;
  std::string deck;
  bool steps_follow;
};

// Distance from x to the outline of particle i (0 inside it).
double distance_to(const polydem::Particles& p, std::size_t i, polydem::Vec2 x) {
  const std::size_t n = static_cast<std::size_t>(p.vertex_count(i));
  const polydem::Vec2* v = p.outline(i);
  double nearest = 1e300;
  bool inside = true;
  for (std::size_t k = 0; k < n; ++k) {
    const polydem::Vec2 a = v[k], b = v[(k + 1) % n];
    const polydem::Vec2 ab = b - a, ax = x - a;
    const double t = std::clamp(dot(ax, ab) / dot(ab, ab), 0.0, 1.0);
    nearest = std::min(nearest, norm(ax - t * ab));
    if (cross(ab, ax) < 0.0) inside = false;  // counter-clockwise outline
  }
  return inside ? 0.0 : nearest;
}

// A small grain in the widest void of the sample (points on a grid inside the walls), a third of
// the void's half-width in radius.
std::string void_grain(const polydem::Simulation& sim) {
  const auto& w = sim.walls().position;
  polydem::Vec2 best{};
  double room = 0.0;
  for (int a = 1; a < 60; ++a) {
    for (int b = 1; b < 60; ++b) {
      const polydem::Vec2 x{w[0] + (w[1] - w[0]) * a / 60.0, w[2] + (w[3] - w[2]) * b / 60.0};
      double free = std::min({x.x - w[0], w[1] - x.x, x.y - w[2], w[3] - x.y});
      for (std::size_t i = 0; i < sim.particles().size(); ++i)
        free = std::min(free, distance_to(sim.particles(), i, x));
      if (free > room) {
        room = free;
        best = x;
      }
    }
  }
  return "shape dot regular 8 radius " + std::to_string(room / 3.0) +
         "\ncreate_particles single dot " + std::to_string(best.x) + " " + std::to_string(best.y) +
         "\n";
}

std::vector<Cause> causes(const polydem::Simulation& sim) {
  const std::size_t i = static_cast<std::size_t>(sim.particles().index_of_id()[2]);
  const polydem::Vec2 x = sim.particles().position[i];
  const double degrees = sim.particles().angle[i] * 180.0 / M_PI;
  return {
      {"new walls", "walls box -0.001 0.011 -0.001 0.011\n", true},
      {"a new particle", void_grain(sim), false},
      {"a moved particle", "set particle 3 x " + std::to_string(x.x + 1e-7) + "\n", true},
      {"a turned particle", "set particle 3 angle " + std::to_string(degrees + 0.01) + "\n", true},
      {"other water", "undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3\n", true},
      {"a drained next shear", "drained\n", true},
      {"a constant-volume next shear", "undrained constant_volume\n", true},
  };
}

}  // namespace

TEST_F(DeckTest, EveryRedefinitionAfterACylinderShearLeavesNoStaleNetwork) {
  const std::string restart = write_file("sample.h5", "");
  const std::string after = write_file("after.h5", "");
  const std::string pores = write_file("pores.vtp", "");
  run(std::string(kSample) + "write_restart " + restart + "\n");
  for (std::size_t k = 0; k < 7; ++k) {
    run("clear\nread_restart " + restart + "\n" + kWater + "drain xlo pressure 10e3\n" + kShear);
    ASSERT_NE(sim().find_force<polydem::PorePressure>(), nullptr);
    const Cause cause = causes(sim())[k];
    SCOPED_TRACE(cause.what);
    clear_output();
    run(cause.deck);
    EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
    EXPECT_NE(output().find("is discarded"), std::string::npos) << output();
    EXPECT_FALSE(sim().lab().shearing);
    // No network is written, and a restart of this state reads back without one.
    run("write_dump pores " + pores + "\nwrite_restart " + after + "\nclear\nread_restart " +
        after + "\n");
    EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
    if (!cause.steps_follow) continue;
    // The next steps see the grains alone (the stale network gave u = -1.9e9 Pa, then an error
    // blaming the time step): they stay slow.
    run("run 10\n");
    for (const polydem::Vec2& v : sim().particles().velocity) EXPECT_LT(std::hypot(v.x, v.y), 1.0);
  }
  // The laboratory's drains are those of what exists: new walls close them with the network.
  run("clear\nread_restart " + restart + "\n" + kWater + "drain xlo pressure 10e3\n" + kShear +
      "walls box 0 0.011 0 0.011\n");
  for (const polydem::Drain& d : sim().lab().drains) EXPECT_FALSE(d.open);
}

TEST_F(DeckTest, WhatDoesNotChangeTheGeometryKeepsTheNetwork) {
  run(std::string(kSample) + kWater + kShear);
  const polydem::PorePressure* made = sim().find_force<polydem::PorePressure>();
  ASSERT_NE(made, nullptr);
  // A resume deck repeats its water; velocities, a drain and plain steps change no geometry.
  run(std::string(kWater) + "set particle 3 vx 0 vy 0\ndrain xhi pressure 10e3\nrun 5\n");
  EXPECT_EQ(sim().find_force<polydem::PorePressure>(), made);
}

TEST_F(DeckTest, ResumeOfACylinderShearWhoseNetworkWasDiscardedSaysWhy) {
  const std::string ck = write_file("ck.h5", "");
  run(std::string(kSample) + kWater + "restart 10 " + ck +
      "\nshear axial rate 10 strain 0.001\nclear\nread_restart " + ck + "\n");
  ASSERT_TRUE(sim().lab().shearing);
  run(void_grain(sim()));
  EXPECT_FALSE(sim().lab().shearing);
  expect_error("shear resume\n", "no shear to resume");
}

TEST_F(DeckTest, WaterOfNoAmountIsRefused) {
  // W = V (1 + u0/Kw): Kw 1e3 Pa and u0 -5e3 Pa would be -4 V.
  expect_error("undrained cylinder kw 1e3 viscosity 1e-3 diameter 450e-6 u0 -5e3\n",
               R"(test\.in:1: undrained: the water would have no amount: .*u0 -5000 Pa with kw )"
               R"(1000 Pa gives 1 \+ u0/Kw = -4)");
  expect_error("undrained cylinder kw 1e3 viscosity 1e-3 diameter 450e-6 u0 -1e3\n",
               "1 \\+ u0/Kw = 0");
  // The settings are one record, which restarts check: constant volume's u0 against its kw.
  expect_error(
      "undrained cylinder kw 1e3 viscosity 1e-3 diameter 450e-6 u0 0\n"
      "undrained constant_volume u0 -5e3 cavitation -6e3\n",
      R"(test\.in:2: undrained: the water would have no amount: .*\(the kw of the last )"
      R"(undrained cylinder\))");
  // A reservoir's water is checked when the shear starts (the water's Kw is known then), or at
  // once in a running network; neither leaves a network behind.
  expect_error(std::string(kSample) +
                   "undrained cylinder kw 1e3 viscosity 1e-3 diameter 450e-6 u0 0\n"
                   "drain ylo pressure -2e3\n" +
                   kShear,
               R"(test\.in:10: shear: undrained cylinder: the water would have no amount: .*)"
               R"(the reservoir pressure -2000 Pa)");
  EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
  run("drain ylo none\nundrained cylinder kw 1e3 viscosity 1e-3 diameter 450e-6 u0 0\n" +
      std::string(kShear));
  ASSERT_NE(sim().find_force<polydem::PorePressure>(), nullptr);
  expect_error("drain xhi pressure -1e3\n", R"(test\.in:1: drain: the water would have no amount)");
  EXPECT_FALSE(sim().lab().drains[polydem::kRight].open);
}

TEST_F(DeckTest, CylinderShearOfASampleWithoutVoidIsRefused) {
  // Sixteen squares on a touching grid fill their box: the pores are slivers of 1e-16 m^3 that
  // ran a million steps at a water step of 2e-9 s with u swinging by 1e8 Pa.
  std::string deck =
      "units si\n"
      "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
      "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
      "walls box 0 0.004 0 0.004\n";
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      deck += "create_particles single sq " + std::to_string(0.0005 + 0.001 * i) + " " +
              std::to_string(0.0005 + 0.001 * j) + "\n";
  expect_error(deck + kWater + kShear,
               R"(test\.in:22: shear: undrained cylinder: the sample has no void to hold water: )"
               R"(its pores hold .* m\^3, .* of the box \(at least 0\.001 is needed\))");
  EXPECT_EQ(sim().find_force<polydem::PorePressure>(), nullptr);
  EXPECT_FALSE(sim().lab().shearing);
}
