#pragma once
// Scenes and a scratch folder for the io tests, built through the Simulation API.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/scene.hpp"
#include "sim/simulation.hpp"

namespace polydem::test {

// A fresh folder for one test, removed at the end.
class ScratchFolder {
public:
  ScratchFolder() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("polydem_io_" + std::string(test->test_suite_name()) + "_" + test->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

// A jostled pack: a lattice of squares (side 2 mm) that overlap their neighbours and the walls
// by 10 um, each shifted, turned and set moving at random, with gravity, local damping and
// closing walls. Contacts between particles and with the walls exist from the first step and
// build tangential histories that change every step.
inline void jostled_pack(Simulation& sim, int columns = 8, int rows = 8,
                         unsigned long long seed = 42) {
  const double side = 2e-3, overlap = 1e-5, spacing = side - overlap;
  sim.add_shape(square_shape("square", side));
  sim.add_shape(make_regular_shape("hexagon", 6, 0.55 * side));
  sim.add_material(sand());
  sim.modify_contact([&](ContactSettings& c) {
    c.damping = Damping::Local;
    c.local_alpha = 0.7;
  });
  sim.set_gravity({0.0, -9.81});
  sim.modify_walls([&](Walls& w) {
    w.active = true;
    w.position = {0.0, columns * spacing, 0.0, rows * spacing};
    w.velocity = {0.01, -0.01, 0.0, -0.01};
  });
  Random rng(seed);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      // One in five is a smaller hexagon, so that the pack is not a perfect lattice.
      const int shape = rng.uniform() < 0.2 ? 1 : 0;
      const Vec2 centre{(c + 0.5) * spacing + rng.uniform(-5e-6, 5e-6),
                        (r + 0.5) * spacing + rng.uniform(-5e-6, 5e-6)};
      const std::size_t i = sim.add_particle(shape, 0, centre, rng.uniform(-0.005, 0.005));
      const Vec2 velocity{rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)};
      sim.set_particle_motion(i, velocity, rng.uniform(-20.0, 20.0));
    }
  }
  sim.set_timestep_auto(0.2);
}

}  // namespace polydem::test
