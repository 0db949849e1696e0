// Values set by commands are checked for finiteness and range where every path goes through
// (sim/value_checks.hpp): what `walls`, `set`, `create_particles`, `consolidate`, `shear` and
// `shape` accept, and what their errors say. The run-time guards are in test_motion_guards.cpp.
#include <cmath>

#include "fixture.hpp"

namespace {

const char* const kModel =
    "shape sq vertices -0.0005 -0.0005 0.0005 -0.0005 0.0005 0.0005 -0.0005 0.0005\n"
    "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n";

std::string with_box(const std::string& more) {
  return std::string(kModel) + "walls box 0 0.01 0 0.01\n" + more;
}

}  // namespace

TEST_F(DeckTest, WallsWithZeroOrNegativeStiffnessAreRefused) {
  expect_error("walls box 0 1 0 1 kn 0\n", R"(walls: kn must be positive \(got 0\))");
  expect_error("walls box 0 1 0 1 kn -5\n", R"(walls: kn must be positive \(got -5\))");
  expect_error("walls box 0 1 0 1 ks -1\n", "walls: ks must be non-negative");
  expect_error("walls box 0 1 0 1 friction -0.1\n", "walls: friction must be non-negative");
  EXPECT_FALSE(sim().walls().active) << "a refused box changes nothing";
}

TEST_F(DeckTest, WallsWhoseWidthOverflowsAreRefused) {
  expect_error("walls box -1e308 1e308 0 1\n", "walls: the box's width or height overflows");
  expect_error("walls box 0 1 1 1\n", R"(X0 < X1 and Y0 < Y1 \(got x 0 to 1, y 1 to 1\))");
}

TEST_F(DeckTest, ParticleCreatedOutsideTheWallsIsRefused) {
  expect_error(with_box("create_particles single sq 0.5 0.005\n"),
               R"(create_particles: particle 1 at \(0\.5, 0\.005\) lies outside the walls)");
  EXPECT_TRUE(sim().particles().empty());
}

TEST_F(DeckTest, RandomSampleWhoseRegionReachesOutsideTheWallsIsRefusedBeforePlacingAny) {
  expect_error(with_box("create_particles random 5 shapes sq material sand seed 1 region 0 0.02 "
                        "0 0.01\n"),
               "create_particles: the region reaches outside the walls");
  EXPECT_TRUE(sim().particles().empty());
}

TEST_F(DeckTest, SetRefusesAPositionOutsideTheWallsAndChangesNothing) {
  run(
      with_box("create_particles single sq 0.003 0.005\n"
               "create_particles single sq 0.007 0.005\n"));
  expect_error("set particle all x 0.02\n",
               R"(set: particle 1 at \(0\.02, 0\.005\) lies outside the walls)");
  EXPECT_DOUBLE_EQ(sim().particles().position[0].x, 0.003);
  EXPECT_DOUBLE_EQ(sim().particles().position[1].x, 0.007);
  // Inside is fine.
  run("set particle 2 x 0.008 vx 1.5\n");
  EXPECT_DOUBLE_EQ(sim().particles().position[1].x, 0.008);
  EXPECT_DOUBLE_EQ(sim().particles().velocity[1].x, 1.5);
}

TEST_F(DeckTest, RandomSampleThatCannotFitSaysSoUpFront) {
  // 1,000 squares of 1 mm^2 in a 1 cm^2 box: ten times its area.
  expect_error(with_box("create_particles random 1000 shapes sq material sand seed 1\n"),
               "create_particles: 1000 particles cannot fit: their area 0.001 m\\^2 is more than "
               "the region's 0.0001 m\\^2");
  EXPECT_TRUE(sim().particles().empty());
}

TEST_F(DeckTest, RandomSampleThatCannotBeAllocatedSaysSoUpFront) {
  expect_error(with_box("create_particles random 1000000000000 shapes sq material sand seed 1\n"),
               "create_particles: 1000000000000 particles: polydem holds at most");
}

TEST_F(DeckTest, RandomSampleLargerThanTheMemorySaysSoUpFront) {
  expect_error(std::string(kModel) +
                   "create_particles random 100000000 shapes sq material sand "
                   "seed 1 region 0 1e6 0 1e6\n",
               "create_particles: 100000000 particles need about .* GB of memory, more than "
               "this machine has");
}

TEST_F(DeckTest, RandomSampleInAHugeRegionNeedsNoHugeGrid) {
  // 1 mm squares in a 1,000 km box: the placement grid is sized by the particle count.
  run(std::string(kModel) +
      "create_particles random 20 shapes sq material sand seed 1 region 0 1e6 0 1e6\n");
  EXPECT_EQ(sim().particles().size(), 20u);
}

TEST_F(DeckTest, ConsolidateRefusesAnUnbalancedForceLimitAndATolerance) {
  const std::string deck = with_box("create_particles random 5 shapes sq material sand seed 1\n");
  run(deck);
  expect_error("consolidate 1e5 ufr 0\n", R"(consolidate: ufr must be positive \(got 0\))");
  expect_error("consolidate 1e5 ufr -0.1\n", "consolidate: ufr must be positive");
  expect_error("consolidate 1e5 tol 1\n", R"(consolidate: tol must be in \(0, 1\) \(got 1\))");
  expect_error("consolidate 1e5 tol 0\n", "consolidate: tol must be in");
  EXPECT_EQ(sim().step(), 0) << "refused before any step";
}

TEST_F(DeckTest, ShearSaysThatANegativeSigma3IsNotPositive) {
  run(with_box("create_particles random 5 shapes sq material sand seed 1\n"));
  expect_error("shear axial rate 1 strain 0.1 sigma3 -1\n",
               R"(shear: sigma3 must be positive \(got -1\))");
  expect_error("shear axial rate 1 strain 0.1\n", "a drained shear needs sigma3");
}

TEST_F(DeckTest, ShapeScaledOutOfTheComputableRangeSaysSo) {
  expect_error("shape a vertices 0 0 1 0 0 1 scale 1e300\n",
               "shape: shape a: the vertices reach 1e\\+300 m from the origin \\(after "
               "scaling\\); polydem computes with shapes of 1e-30 m to 1e\\+30 m");
  expect_error("shape a vertices 0 0 1 0 0 1 scale 1e-200\n",
               "shape a: the vertices reach 1e-200 m from the origin");
  expect_error("shape a regular 4 radius 1e40\n", "shape a: the vertices reach 1e\\+40 m");
  run("shape a vertices 0 0 1 0 0 1 scale 1e-9\n");  // a nanometre grain is fine
  EXPECT_NEAR(sim().shapes()[0].area, 0.5e-18, 1e-30);
}

TEST_F(DeckTest, WarningsOfCommandsNameTheFileAndLine) {
  run("print hello\nshape a vertices 0 0 0 1 1 0\n");
  EXPECT_NE(output().find("WARNING: test.in:2: shape: shape a: vertices were clockwise; "
                          "reordered counter-clockwise"),
            std::string::npos)
      << output();
  run(with_box("create_particles single sq 0.005 0.005\ntimestep 1e-3\n"));
  EXPECT_NE(output().find("WARNING: test.in:5: timestep: time step 0.001 s is more than 0.2 of "
                          "the critical step"),
            std::string::npos)
      << output();
}

TEST_F(DeckTest, WaterThatShortensTheTimeStepIsAWarningNamingTheShear) {
  // Water on a sample of 12 grains with a long automatic step (0.3 of the contacts' critical
  // one, the largest `timestep auto` takes) shortens the step of a cylinder shear. (A cylinder
  // shear needs a consolidated sample.)
  run(
      with_box("create_particles random 12 shapes sq material sand seed 3\n"
               "contact linear damping local 0.7\ntimestep auto 0.1\nconsolidate 100e3\n"
               "timestep auto 0.3\n"
               "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 u0 10e3\n"
               "shear axial rate 10 strain 0.0005\n"));
  EXPECT_NE(output().find("WARNING: test.in:10: shear: the pore water's stiffness shortens the "
                          "time step from "),
            std::string::npos)
      << output();
}

TEST_F(DeckTest, RestartFileNameWithTwoStarsIsRefused) {
  run(std::string(kModel) + "create_particles single sq 0 0\n");
  expect_error("write_restart a*b*.h5\n",
               "write_restart: restart file name 'a\\*b\\*\\.h5' has more than one '\\*'");
  expect_error("restart 10 a*b*.h5\n", "restart: restart file name 'a\\*b\\*\\.h5'");
  expect_error("read_restart a*b*.h5\n", "read_restart: restart file name 'a\\*b\\*\\.h5'");
}

TEST_F(DeckTest, ReadRestartOfADirectorySaysItIsADirectory) {
  const std::string file = write_file("x.txt", "");
  const std::string folder = std::filesystem::path(file).parent_path().string();
  expect_error("read_restart " + folder + "\n", "read_restart: restart file '.*' is a directory");
}

TEST_F(DeckTest, ParticleWhoseMassOverflowsIsRefused) {
  run("shape big vertices 0 0 1 0 0 1 scale 1e20\n"
      "material dense density 1e300 kn 1e8 ks 1e8 friction 0.5\n");
  expect_error("create_particles single big 0 0\n",
               "create_particles: particle 1: its mass inf kg or moment of inertia inf kg m\\^2");
  EXPECT_TRUE(sim().particles().empty());
}
