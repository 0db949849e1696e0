// The values of a restart file are checked for range and consistency like the deck commands
// check theirs (the systematic NaN/inf/0/-1/shape sweep is test_restart_mutation.cpp): each
// case here is a file edited into a state that no deck could make, and each is refused with the
// file and the dataset named, leaving the simulation as it was.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "io/restart.hpp"
#include "io_scene.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

class RestartValuesTest : public ::testing::Test {
protected:
  RestartValuesTest() : sim_(log_) {
    log_.set_screen(false);
    jostled_pack(sim_, 5, 4);
    file_ = folder_ / "state.h5";
    write_restart(sim_, file_);
  }

  // Replaces the values of dataset `path` (same size), or of attribute `name` of group `path`.
  void write_dataset(const std::string& path, const std::vector<double>& values) {
    const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    ASSERT_GE(d, 0) << path;
    ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
    H5Dclose(d);
    H5Fclose(f);
  }
  std::vector<double> read_dataset(const std::string& path) {
    const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Sclose(space);
    H5Dclose(d);
    H5Fclose(f);
    return values;
  }
  void write_attribute(const std::string& group, const std::string& name, double value) {
    // (H5Aopen_by_name gives an attribute that HDF5 1.10 cannot write: open the group.)
    const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, group.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(g, name.c_str(), H5P_DEFAULT);
    const herr_t written = H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(a);
    H5Gclose(g);
    H5Fclose(f);
    ASSERT_GE(written, 0) << group << " " << name;
  }
  // Replaces the values of an array attribute (same count).
  void write_attribute_values(const std::string& group, const std::string& name,
                              const std::vector<double>& values) {
    const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, group.c_str(), H5P_DEFAULT);
    const hid_t a = H5Aopen(g, name.c_str(), H5P_DEFAULT);
    const herr_t written = H5Awrite(a, H5T_NATIVE_DOUBLE, values.data());
    H5Aclose(a);
    H5Gclose(g);
    H5Fclose(f);
    ASSERT_GE(written, 0) << group << " " << name;
  }
  // Replaces the string dataset `path` by `names` (fixed width, as polydem writes them).
  void write_names(const std::string& path, const std::vector<std::string>& names) {
    const hid_t f = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
    const hid_t type = H5Dget_type(d);
    const std::size_t width = H5Tget_size(type);
    std::vector<char> packed(names.size() * width, '\0');
    for (std::size_t k = 0; k < names.size(); ++k)
      names[k].copy(packed.data() + k * width, width - 1);
    ASSERT_GE(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, packed.data()), 0);
    H5Tclose(type);
    H5Dclose(d);
    H5Fclose(f);
  }

  void expect_refused(const std::string& pattern) {
    Simulation target(log_);
    try {
      read_restart(target, file_);
      ADD_FAILURE() << "expected the file to be refused with: " << pattern;
    } catch (const Error& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern)))
          << "message: " << e.what() << "\ndoes not match: " << pattern;
      EXPECT_NE(std::string(e.what()).find(file_), std::string::npos) << e.what();
    }
    EXPECT_TRUE(target.particles().empty());
    EXPECT_TRUE(target.shapes().empty());
  }

  Log log_;
  ScratchFolder folder_;
  Simulation sim_;
  std::string file_;
};

}  // namespace

TEST_F(RestartValuesTest, InfiniteVelocityIsRefused) {
  // Before: read, then `ke inf` and `p -nan`.
  std::vector<double> v = read_dataset("/particles/velocity");
  v[7] = std::numeric_limits<double>::infinity();
  write_dataset("/particles/velocity", v);
  expect_refused(
      R"(/particles/velocity: particle \d+: the velocity must be finite .*\(got .*inf\))");
}

// Finite but beyond any grain: the kinetic energy overflowed (`ke inf`), and the sine of an
// angle of 1e300 rad means nothing (value_checks.hpp).
TEST_F(RestartValuesTest, SpeedsSpinsAndAnglesBeyondAnyGrainAreRefused) {
  // One value of a dataset changed, refused, then restored.
  const auto refused_with = [&](const std::string& dataset, std::size_t k, double value,
                                const std::string& error) {
    std::vector<double> v = read_dataset(dataset);
    const double kept = v[k];
    v[k] = value;
    write_dataset(dataset, v);
    expect_refused(error);
    v[k] = kept;
    write_dataset(dataset, v);
  };
  refused_with("/particles/velocity", 6, 1e200,
               R"(/particles/velocity: particle \d+: the velocity must be finite and each )"
               R"(component at most 3e\+08 m/s in magnitude \(got 1e\+200, )");
  refused_with("/particles/omega", 2, -1e13,
               R"(/particles/omega: particle \d+: the spin must be finite and at most 1e\+12 )"
               R"(rad/s in magnitude \(got -1e\+13\))");
  refused_with("/particles/angle", 4, 1e300,
               R"(/particles/angle: particle \d+: the angle must be finite and at most 1e\+09 )"
               R"(rad in magnitude \(got 1e\+300\))");
}

// Flags and fractions the writer only ever writes as 0/1 or 0.5: a crafted 2 read as `auto`, a
// depth ratio of 1e9 turned the guard on deep overlaps off.
TEST_F(RestartValuesTest, FlagsAndGuardsOutOfTheirRangeAreRefused) {
  write_attribute("/clock", "timestep_is_auto", 2.0);
  expect_refused(R"(/clock/timestep_is_auto: must be 0 or 1 \(got 2\))");
  write_attribute("/clock", "timestep_is_auto", 1.0);
  write_attribute("/model", "max_depth_ratio_allowed", 1e9);
  expect_refused(R"(/model/max_depth_ratio_allowed: must be in \(0, 1\] \(got 1e\+09\))");
}

TEST_F(RestartValuesTest, NanWallPositionIsRefused) {
  // Before: ran with p = 0 and exit 0.
  std::vector<double> x = read_dataset("/walls/position");
  x[kTop] = std::numeric_limits<double>::quiet_NaN();
  write_dataset("/walls/position", x);
  expect_refused(R"(/walls/position: value 4 is not a finite number \(nan\))");
}

TEST_F(RestartValuesTest, InvertedWallsAreRefused) {
  std::vector<double> x = read_dataset("/walls/position");
  std::swap(x[kLeft], x[kRight]);
  write_dataset("/walls/position", x);
  expect_refused(R"(/walls/position: the box needs X0 < X1 and Y0 < Y1)");
}

TEST_F(RestartValuesTest, ZeroStiffnessAndNegativeDensityAreRefused) {
  write_dataset("/materials/kn", {0.0});
  expect_refused(R"(/materials/kn: kn of material 'sand' must be positive and finite \(got 0\))");
  write_dataset("/materials/kn", {sim_.materials()[0].kn});
  write_dataset("/materials/density", {-2650.0});
  expect_refused(R"(/materials/density: density of material 'sand' must be positive)");
}

TEST_F(RestartValuesTest, WallStiffnessZeroIsRefused) {
  write_attribute("/walls", "kn", 0.0);
  expect_refused(R"(/walls/kn: kn of the walls must be positive and finite \(got 0\))");
}

TEST_F(RestartValuesTest, ZeroRadiusIsRefused) {
  std::vector<double> r = read_dataset("/particles/radius");
  r[3] = 0.0;
  write_dataset("/particles/radius", r);
  expect_refused(R"(/particles/radius: particle \d+: radius 0 is not that of its shape)");
}

TEST_F(RestartValuesTest, TimestepSafetyAboveOneIsRefused) {
  write_attribute("/clock", "timestep_safety", 5.0);
  expect_refused(R"(/clock/timestep_safety: auto time step safety must be in \(0, 1\] \(got 5\))");
}

TEST_F(RestartValuesTest, VerticesThatDisagreeWithTheStoredShapeAreRefused) {
  // Twice as large: still a convex polygon, but not the one whose area, mass and inertia are
  // stored (the contacts would see one shape and the dynamics another).
  std::vector<double> v = read_dataset("/shapes/vertices");
  for (double& c : v) c *= 2.0;
  write_dataset("/shapes/vertices", v);
  expect_refused(R"(/shapes/area: shape 'square': area .* disagrees with the shape's vertices)");
}

TEST_F(RestartValuesTest, ClockwiseVerticesAreRefused) {
  std::vector<double> v = read_dataset("/shapes/vertices");
  for (std::size_t k = 0; k < v.size(); k += 2) v[k] = -v[k];  // a mirror image: clockwise
  write_dataset("/shapes/vertices", v);
  expect_refused(R"(/shapes/vertices: shape 'square': the vertices are not counter-clockwise)");
}

TEST_F(RestartValuesTest, DuplicateShapeNamesAreRefused) {
  write_names("/shapes/name", {"square", "square"});
  expect_refused(R"(/shapes/name: two shapes are named 'square')");
}

TEST_F(RestartValuesTest, ParticleOutsideTheWallsIsRefused) {
  std::vector<double> x = read_dataset("/particles/position");
  x[0] = -1.0;
  write_dataset("/particles/position", x);
  expect_refused(R"(/particles/position: particle \d+ at \(-1, .*\) lies outside the walls)");
}

TEST_F(RestartValuesTest, SkinThatMakesEveryPairACandidateIsRefused) {
  write_attribute("/model", "neighbor_skin", 1.0);
  expect_refused(R"(/model/neighbor_skin: the skin 1 m is more than twice the largest bounding )"
                 R"(radius)");
}

TEST_F(RestartValuesTest, CylinderSettingsOutOfRangeAreRefused) {
  // kw, viscosity, diameter, u0, remesh: the remesh interval is checked before it becomes an
  // integer (a NaN or 1e300 converted to long is undefined).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  write_attribute_values("/laboratory", "cylinder", {2.2e9, 1e-3, 450e-6, 10e3, nan});
  expect_refused(R"(/laboratory/cylinder: remesh must be a whole number of steps from 1 to 1e15 )"
                 R"(\(got nan\))");
  write_attribute_values("/laboratory", "cylinder", {2.2e9, 1e-3, 450e-6, 10e3, 1e300});
  expect_refused(R"(/laboratory/cylinder: remesh must be a whole number .*\(got 1e\+300\))");
  write_attribute_values("/laboratory", "cylinder", {2.2e9, 1e-3, 450e-6, 10e3, 2.5});
  expect_refused(R"(/laboratory/cylinder: remesh must be a whole number .*\(got 2.5\))");
  // kw, viscosity, diameter and u0 in the ranges `undrained cylinder` takes (one rule,
  // fluid/pore_network.hpp): a pipe of 10 m or water of 1 Pa passed the restart's older "positive"
  // rule.
  write_attribute_values("/laboratory", "cylinder", {2.2e9, 1e-3, inf, 10e3, 200});
  expect_refused(R"(/laboratory/cylinder: diameter \(of the pipes, m\) must be in \[1e-09, 1\] )"
                 R"(\(got inf\))");
  write_attribute_values("/laboratory", "cylinder", {2.2e9, 1e-3, 10.0, 10e3, 200});
  expect_refused(R"(/laboratory/cylinder: diameter .* must be in \[1e-09, 1\] \(got 10\))");
  write_attribute_values("/laboratory", "cylinder", {2.2e9, 1e-3, 450e-6, -inf, 200});
  expect_refused(R"(/laboratory/cylinder: u0 \(Pa\) must be in \[-1e\+09, 1e\+09\] \(got -inf\))");
  write_attribute_values("/laboratory", "cylinder", {1.0, 1e-3, 450e-6, 10e3, 200});
  expect_refused(R"(/laboratory/cylinder: kw .* must be in \[1000, 2.2e\+11\] \(got 1\))");
  // Stiffer water than `undrained cylinder` takes (a restart of a version that took it).
  write_attribute_values("/laboratory", "cylinder", {1e13, 1e-3, 450e-6, 10e3, 200});
  expect_refused(R"(/laboratory/cylinder: kw .* must be in \[1000, 2.2e\+11\] \(got 1e\+13\))");
}

TEST_F(RestartValuesTest, DrainsOutOfRangeAreRefused) {
  // Per wall (left, right, bottom, top): open flag, reservoir pressure.
  std::vector<double> drains(8, 0.0);
  drains[4] = 0.5;
  write_attribute_values("/laboratory", "drains", drains);
  expect_refused(R"(/laboratory/drains: the bottom wall's open flag must be 0 or 1 \(got 0.5\))");
  drains[4] = 1.0;
  drains[7] = std::numeric_limits<double>::quiet_NaN();
  write_attribute_values("/laboratory", "drains", drains);
  expect_refused(R"(/laboratory/drains: the top wall's reservoir pressure must be in )"
                 R"(\[-1e\+09, 1e\+09\] Pa, as u0 \(got nan\))");
  drains[7] = 5e9;  // finite, and beyond what `drain` takes
  write_attribute_values("/laboratory", "drains", drains);
  expect_refused(
      R"(/laboratory/drains: the top wall's reservoir pressure must be in .*\(got 5e\+09\))");
}

TEST_F(RestartValuesTest, ServoIntegralMustBeFinite) {
  write_attribute("/laboratory", "servo_integral", std::numeric_limits<double>::infinity());
  expect_refused(R"(/laboratory/servo_integral: must be finite \(got inf\))");
}

TEST_F(RestartValuesTest, AnUneditedFileStillReads) {
  Simulation back(log_);
  ASSERT_NO_THROW(read_restart(back, file_));
  EXPECT_EQ(back.particles().position, sim_.particles().position);
}
