// HDF5 restarts: a continued run is bit-identical to an uninterrupted one, every part of the
// model and state survives the round trip, and new sections extend the file without breaking
// the reading of the others.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <map>
#include <regex>
#include <utility>

#include "io/restart.hpp"
#include "io/restart_writer.hpp"
#include "io_scene.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

// Tangential history of the pairs that carry one, keyed by (i, j) (storage indices: the
// storage order is compared too): the candidate lists of two runs differ (they are rebuilt at
// different steps, and a pair without history is the same whether listed or not), the
// histories must not.
std::map<std::pair<int, int>, double> histories(const Simulation& sim) {
  std::map<std::pair<int, int>, double> out;
  const ContactList& c = sim.contacts();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.tangential[k] != 0.0) out[{c.pairs[k].i, c.pairs[k].j}] = c.tangential[k];
  return out;
}

void expect_identical_state(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.particles().size(), b.particles().size());
  EXPECT_EQ(a.particles().id, b.particles().id);
  EXPECT_EQ(a.step(), b.step());
  EXPECT_EQ(a.time(), b.time());
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles().position[i], b.particles().position[i]) << "particle " << i + 1;
    EXPECT_EQ(a.particles().velocity[i], b.particles().velocity[i]) << "particle " << i + 1;
    EXPECT_EQ(a.particles().angle[i], b.particles().angle[i]) << "particle " << i + 1;
    EXPECT_EQ(a.particles().omega[i], b.particles().omega[i]) << "particle " << i + 1;
  }
  EXPECT_EQ(histories(a), histories(b));
  EXPECT_EQ(a.walls().tangential, b.walls().tangential);
  EXPECT_EQ(a.walls().position, b.walls().position);
  EXPECT_EQ(a.rng().state(), b.rng().state());
}

class RestartTest : public ::testing::Test {
protected:
  RestartTest() { log_.set_screen(false); }
  Log log_;
  ScratchFolder folder_;
};

}  // namespace

TEST_F(RestartTest, ContinuationFromRestartIsBitIdentical) {
  // Storage sorts at steps 0, 150, 300 | 450, 600, 750: the restart carries a sorted storage
  // order and the sort interval (`continued` does not set it).
  constexpr long kHalf = 400;
  Simulation whole(log_);
  jostled_pack(whole);
  whole.set_sort(150, whole.sort_bin());
  whole.run(2 * kHalf);

  Simulation first(log_);
  jostled_pack(first);
  first.set_sort(150, first.sort_bin());
  first.run(kHalf);
  // The test means something only if the restart carries contact and wall histories.
  ASSERT_GT(first.contacts().touching_count(), 10u);
  ASSERT_GT(histories(first).size(), 10u);
  std::size_t wall_histories = 0;
  for (double t : first.walls().tangential) wall_histories += t != 0.0;
  ASSERT_GT(wall_histories, 0u);
  first.rng().next();  // the generator state must travel too
  const std::string file = folder_ / "half.h5";
  write_restart(first, file);

  Simulation continued(log_);
  read_restart(continued, file);
  continued.run(kHalf);
  first.run(kHalf);
  whole.rng().next();
  expect_identical_state(whole, continued);
  expect_identical_state(first, continued);
}

TEST_F(RestartTest, RoundTripRestoresModelAndStateExactly) {
  Simulation sim(log_);
  sim.set_thickness(0.5);  // before the particles, whose masses it sets (as `thickness` requires)
  jostled_pack(sim, 6, 5);
  sim.modify_contact([&](ContactSettings& c) {
    c.normal = NormalLaw::Area;
    c.damping = Damping::Viscous;
    c.viscous_zeta = 0.3;
    c.tangential_zeta = 0.15;
    c.friction_override = 0.1;
    c.frame = DampingFrame::Absolute;
  });
  sim.modify_walls([&](Walls& w) {
    w.kn = 3e8;
    w.friction = 0.25;
  });
  sim.set_timestep(1.25e-7);
  Material stiff = sim.materials()[0];
  stiff.kn = 1e11;  // area law: N/m^2
  sim.add_material(stiff);
  sim.set_sort(7, sim.sort_bin());
  sim.set_sort(sim.sort_every(), 2.5e-3);
  sim.run(50);
  sim.rng().seed_with(99);
  sim.lab().drainage = Drainage::ConstantVolume;
  sim.lab().consolidation_pressure = 2e5;
  sim.lab().sheared = true;
  sim.lab().height0 = 0.14;
  sim.lab().width0 = 0.07;  // a shear that has started has its whole reference state
  sim.lab().area0 = 0.0098;
  sim.lab().lateral_stress0 = 1.99e5;
  sim.lab().servo_integral = -123.5;
  sim.lab().shear_rate = 2.0;
  sim.lab().shear_max_inertial = 5e-4;
  sim.lab().axial_rate = 0.625;
  sim.lab().cylinder = {2.2e8, 2e-3, 300e-6, -5e3, 150};
  sim.lab().drains[kTop] = {true, 12.5e3};
  const std::string file = folder_ / "sub/state.h5";  // the folder is created
  write_restart(sim, file);

  Simulation back(log_);
  EXPECT_TRUE(read_restart(back, file).empty());
  EXPECT_EQ(back.thickness(), 0.5);
  EXPECT_EQ(back.gravity(), sim.gravity());
  EXPECT_EQ(back.contact().normal, NormalLaw::Area);
  EXPECT_EQ(back.contact().damping, Damping::Viscous);
  EXPECT_EQ(back.contact().viscous_zeta, 0.3);
  EXPECT_EQ(back.contact().tangential_ratio(), 0.15);
  EXPECT_EQ(back.contact().friction_override, 0.1);
  EXPECT_EQ(back.contact().frame, DampingFrame::Absolute);
  EXPECT_EQ(back.grid().skin(), sim.grid().skin());
  EXPECT_EQ(back.sort_every(), 7);
  EXPECT_EQ(back.sort_bin(), 2.5e-3);
  ASSERT_EQ(back.shapes().size(), sim.shapes().size());
  for (std::size_t k = 0; k < sim.shapes().size(); ++k) {
    EXPECT_EQ(back.shapes()[k].name, sim.shapes()[k].name);
    EXPECT_EQ(back.shapes()[k].vertices, sim.shapes()[k].vertices);
    EXPECT_EQ(back.shapes()[k].area, sim.shapes()[k].area);
    EXPECT_EQ(back.shapes()[k].polar_moment, sim.shapes()[k].polar_moment);
    EXPECT_EQ(back.shapes()[k].radius, sim.shapes()[k].radius);
    EXPECT_EQ(back.shapes()[k].min_width, sim.shapes()[k].min_width);
  }
  ASSERT_EQ(back.materials().size(), 1u);
  EXPECT_EQ(back.materials()[0].name, "sand");
  EXPECT_EQ(back.materials()[0].kn, 1e11);
  EXPECT_EQ(back.materials()[0].friction, sim.materials()[0].friction);
  EXPECT_EQ(back.particles().mass, sim.particles().mass);
  EXPECT_EQ(back.particles().inertia, sim.particles().inertia);
  EXPECT_EQ(back.particles().shape, sim.particles().shape);
  EXPECT_EQ(back.particles().world_vertices, sim.particles().world_vertices);
  EXPECT_TRUE(back.walls().active);
  EXPECT_EQ(back.walls().kn, 3e8);
  EXPECT_EQ(back.walls().ks, -1.0);
  EXPECT_EQ(back.walls().friction, 0.25);
  EXPECT_EQ(back.walls().velocity, sim.walls().velocity);
  EXPECT_EQ(back.lab().drainage, Drainage::ConstantVolume);
  EXPECT_EQ(back.lab().shear_drainage, Drainage::Drained);
  EXPECT_EQ(back.lab().consolidation_pressure, 2e5);
  EXPECT_TRUE(back.lab().sheared);
  EXPECT_FALSE(back.lab().shearing);
  EXPECT_EQ(back.lab().height0, 0.14);
  EXPECT_EQ(back.lab().lateral_stress0, 1.99e5);
  EXPECT_EQ(back.lab().servo_integral, -123.5);
  EXPECT_EQ(back.lab().shear_rate, 2.0);
  EXPECT_EQ(back.lab().shear_max_inertial, 5e-4);
  EXPECT_EQ(back.lab().axial_rate, 0.625);
  EXPECT_EQ(back.lab().cylinder.kw, 2.2e8);
  EXPECT_EQ(back.lab().cylinder.viscosity, 2e-3);
  EXPECT_EQ(back.lab().cylinder.diameter, 300e-6);
  EXPECT_EQ(back.lab().cylinder.u0, -5e3);
  EXPECT_EQ(back.lab().cylinder.remesh_every, 150);
  for (int s = 0; s < kWallCount; ++s) {
    EXPECT_EQ(back.lab().drains[s].open, s == kTop) << wall_name(s);
    EXPECT_EQ(back.lab().drains[s].pressure, s == kTop ? 12.5e3 : 0.0) << wall_name(s);
  }
  EXPECT_FALSE(back.timestep_is_auto());
  EXPECT_EQ(back.timestep(), 1.25e-7);
  expect_identical_state(sim, back);
}

TEST_F(RestartTest, EmptySimulationRoundTrips) {
  Simulation sim(log_);
  sim.restore_clock(7, sim.time());
  const std::string file = folder_ / "empty.h5";
  write_restart(sim, file);
  Simulation back(log_);
  back.restore_clock(3, back.time());
  read_restart(back, file);
  EXPECT_EQ(back.step(), 7);
  EXPECT_TRUE(back.particles().empty());
  EXPECT_FALSE(back.walls().active);
}

TEST_F(RestartTest, UnknownGroupOfANewerFileIsIgnored) {
  Simulation sim(log_);
  jostled_pack(sim, 5, 4);
  std::vector<RestartSection> newer = restart_sections();
  newer.push_back({"pores", false,
                   [](const Simulation&, const RestartGroup& g) {
                     g.write_doubles("pressure", {1.0, 2.0, 3.0}, 1, "Pa");
                   },
                   nullptr, nullptr});
  const std::string file = folder_ / "newer.h5";
  write_restart(sim, file, newer);
  Simulation back(log_);
  EXPECT_EQ(read_restart(back, file), std::vector<std::string>{"pores"});
  EXPECT_EQ(back.particles().position, sim.particles().position);
}

TEST_F(RestartTest, NewSectionRoundTripsAndAbsentOptionalSectionIsReset) {
  // A part added later (such as the pore network) as the extension API sees it: here its state
  // is the simulation's progress_interval, for want of a real one.
  RestartSection extension;
  extension.name = "extension";
  extension.required = false;
  extension.write = [](const Simulation& s, const RestartGroup& g) {
    g.set_double("progress_interval", s.progress_interval());
  };
  extension.read = [](const RestartGroup& g) -> RestartInstall {
    const double interval = g.get_double("progress_interval");
    return [interval](Simulation& s) { s.set_progress_interval(interval); };
  };
  extension.absent = [](Simulation& s) { s.set_progress_interval(-1.0); };
  std::vector<RestartSection> with_extension = restart_sections();
  with_extension.push_back(extension);

  Simulation sim(log_);
  sim.set_progress_interval(42.0);
  const std::string new_file = folder_ / "with_extension.h5";
  const std::string old_file = folder_ / "version1.h5";
  write_restart(sim, new_file, with_extension);
  write_restart(sim, old_file);  // a file of before the extension

  Simulation back(log_);
  read_restart(back, new_file, with_extension);
  EXPECT_EQ(back.progress_interval(), 42.0);
  read_restart(back, old_file, with_extension);
  EXPECT_EQ(back.progress_interval(), -1.0);
}

TEST_F(RestartTest, MissingRequiredGroupIsAnErrorAndChangesNothing) {
  Simulation sim(log_);
  jostled_pack(sim, 5, 4);
  std::vector<RestartSection> without_walls;
  for (RestartSection& s : restart_sections())
    if (s.name != "walls") without_walls.push_back(std::move(s));
  const std::string file = folder_ / "no_walls.h5";
  write_restart(sim, file, without_walls, /*read_back=*/false);  // a file the reader refuses

  Simulation back(log_);
  back.restore_clock(5, back.time());
  try {
    read_restart(back, file);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_walls.h5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/walls: missing group"), std::string::npos) << e.what();
  }
  EXPECT_EQ(back.step(), 5);
  EXPECT_TRUE(back.particles().empty());
}

TEST_F(RestartTest, RestartFileNameReplacesStarByStep) {
  EXPECT_EQ(restart_file_name("out/ck.*.h5", 2000), "out/ck.2000.h5");
  EXPECT_EQ(restart_file_name("out/ck.h5", 2000), "out/ck.h5");
}

TEST_F(RestartTest, CheckpointsEveryNStepsButNotAtRunStart) {
  Simulation sim(log_);
  jostled_pack(sim, 5, 4);
  sim.add_writer(std::make_unique<RestartWriter>(10, folder_ / "ck/step.*.h5"));
  sim.run(25);
  sim.run(0);  // neither the start of a run nor run 0 writes the step again
  namespace fs = std::filesystem;
  EXPECT_FALSE(fs::exists(folder_ / "ck/step.0.h5"));
  EXPECT_TRUE(fs::exists(folder_ / "ck/step.10.h5"));
  EXPECT_TRUE(fs::exists(folder_ / "ck/step.20.h5"));
  EXPECT_FALSE(fs::exists(folder_ / "ck/step.25.h5"));
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(folder_.path() / "ck")) {
    EXPECT_EQ(entry.path().extension(), ".h5") << "left over: " << entry.path();
    ++files;
  }
  EXPECT_EQ(files, 2u);
  Simulation back(log_);
  read_restart(back, folder_ / "ck/step.20.h5");
  EXPECT_EQ(back.step(), 20);
}

TEST_F(RestartTest, RestartWriterRejectsBadInterval) {
  EXPECT_THROW(RestartWriter(0, "x.h5"), Error);
  EXPECT_THROW(RestartWriter(10, ""), Error);
}

// Files written before the damping frame, the servo's integral and the inertial cap existed
// damped absolute velocities, had a proportional servo and sheared at R: they read back that
// way.
TEST_F(RestartTest, FileWithoutDampingFrameReadsAsAbsoluteDamping) {
  Simulation sim(log_);
  jostled_pack(sim, 4, 3);
  sim.lab().servo_integral = 10.0;
  sim.lab().shear_rate = 1.5;
  sim.lab().shear_max_inertial = 1e-3;
  sim.lab().axial_rate = 0.5;
  const std::string file = folder_ / "old.h5";
  write_restart(sim, file);
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  ASSERT_GE(H5Adelete_by_name(h, "/model", "damping_frame", H5P_DEFAULT), 0);
  ASSERT_GE(H5Adelete_by_name(h, "/laboratory", "servo_integral", H5P_DEFAULT), 0);
  ASSERT_GE(H5Adelete_by_name(h, "/laboratory", "shear_max_inertial", H5P_DEFAULT), 0);
  ASSERT_GE(H5Adelete_by_name(h, "/laboratory", "axial_rate", H5P_DEFAULT), 0);
  H5Fclose(h);
  Simulation back(log_);
  read_restart(back, file);
  EXPECT_EQ(back.contact().frame, DampingFrame::Absolute);
  EXPECT_EQ(back.lab().servo_integral, 0.0);
  EXPECT_EQ(back.lab().shear_max_inertial, 0.0);
  EXPECT_EQ(back.lab().axial_rate, 1.5);
  EXPECT_EQ(sim.contact().frame, DampingFrame::Relative);  // the default
}

namespace {

// The message of the polydem::Error that reading `file` into a fresh simulation throws.
std::string read_error(Log& log, const std::string& file) {
  Simulation sim(log);
  try {
    read_restart(sim, file);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Replaces the string attribute /model@NAME of a restart file by `value`.
void rewrite_model_string(const std::string& file, const char* name, const std::string& value) {
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  ASSERT_GE(H5Adelete_by_name(h, "/model", name, H5P_DEFAULT), 0);
  const hid_t group = H5Gopen2(h, "/model", H5P_DEFAULT);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  H5Tset_strpad(type, H5T_STR_NULLTERM);
  H5Tset_cset(type, H5T_CSET_UTF8);  // as the writer (io/hdf5_handle.hpp)
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Awrite(attribute, type, value.c_str()), 0);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
  H5Gclose(group);
  H5Fclose(h);
}

}  // namespace

// The energy law, the contact-stiffness dashpot and the elastic Coulomb cap are carried by the
// restart; a file written before they existed has the nominal dashpot and the total cap; a
// name that is none of the choices is refused, naming the file and the attribute.
TEST_F(RestartTest, ContactChoicesRoundTripAndOldOrUnknownNamesAreHandled) {
  Simulation sim(log_);
  jostled_pack(sim, 4, 3);
  sim.modify_contact([&](ContactSettings& c) {
    c.normal = NormalLaw::Energy;
    c.damping = Damping::Viscous;
    c.viscous_zeta = 0.3;
    c.dashpot = DashpotStiffness::Contact;
    c.coulomb = CoulombCap::Elastic;
  });
  const std::string file = folder_ / "choices.h5";
  write_restart(sim, file);
  {
    Simulation back(log_);
    read_restart(back, file);
    EXPECT_EQ(back.contact().normal, NormalLaw::Energy);
    EXPECT_EQ(back.contact().dashpot, DashpotStiffness::Contact);
    EXPECT_EQ(back.contact().coulomb, CoulombCap::Elastic);
  }
  const hid_t h = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(h, 0);
  ASSERT_GE(H5Adelete_by_name(h, "/model", "dashpot_stiffness", H5P_DEFAULT), 0);
  ASSERT_GE(H5Adelete_by_name(h, "/model", "coulomb_cap", H5P_DEFAULT), 0);
  H5Fclose(h);
  {
    Simulation back(log_);
    read_restart(back, file);
    EXPECT_EQ(back.contact().normal, NormalLaw::Energy);
    EXPECT_EQ(back.contact().dashpot, DashpotStiffness::Nominal);
    EXPECT_EQ(back.contact().coulomb, CoulombCap::Total);
  }
  write_restart(sim, file);
  rewrite_model_string(file, "dashpot_stiffness", "own");
  EXPECT_TRUE(std::regex_search(read_error(log_, file),
                                std::regex("choices\\.h5.*/model/dashpot_stiffness.*'own'")))
      << read_error(log_, file);
  write_restart(sim, file);
  rewrite_model_string(file, "coulomb_cap", "spring");
  EXPECT_TRUE(std::regex_search(read_error(log_, file),
                                std::regex("choices\\.h5.*/model/coulomb_cap.*'spring'")))
      << read_error(log_, file);
  write_restart(sim, file);
  rewrite_model_string(file, "normal_law", "hertz");
  EXPECT_TRUE(std::regex_search(read_error(log_, file),
                                std::regex("choices\\.h5.*/model/normal_law.*'hertz'")))
      << read_error(log_, file);
}
