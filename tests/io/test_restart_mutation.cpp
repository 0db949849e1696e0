// Every value of a restart file is checked before anything is installed: a valid restart has
// each of its datasets and numeric attributes in turn set to NaN, inf, 0 and -1, and given the
// wrong shape. NaN, inf and a wrong shape are always refused with an error that names the file
// and the dataset; 0 and -1 are refused the same way unless they are legal values of that
// quantity (a velocity of 0, a gravity of -1), and then the state read runs a few steps to a
// finite state or to a clean polydem::Error. The table below lists every quantity of the files
// (a new one fails the test until it is added) with what is legal for it. Two files: a jostled
// pack, and one written during a cylinder shear (its /pore_network: mesh, gradient, pipes, wall
// faces, the corners' bookkeeping).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/restart.hpp"
#include "io_scene.hpp"
#include "sim/laboratory.hpp"
#include "sim/pore_pressure.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

// A dataset ("/particles/velocity") or an attribute of a group ("/walls@kn").
struct Target {
  std::string group;
  std::string name;
  bool attribute = false;
  std::string label() const { return group + (attribute ? "@" : "/") + name; }
  std::string path() const { return group + "/" + name; }  // as error messages name it
};

struct Legal {
  bool zero = false;
  bool negative = false;
  // Other quantities an error may name for this one (a consistency check that sees it first).
  std::vector<std::string> reported_as = {};
};

// Every quantity of a restart file and the values of 0 and -1 it may legally hold.
const std::map<std::string, Legal>& legal_values() {
  static const std::map<std::string, Legal> table = {
      {"/model@thickness", {false, false, {"/particles/mass"}}},
      {"/model@gravity", {true, true}},
      {"/model@local_alpha", {true, false}},
      {"/model@viscous_zeta", {true, false}},
      {"/model@tangential_zeta", {true, true}},  // -1: the normal ratio
      {"/model@friction_override", {true, true}},
      {"/model@neighbor_skin", {true, false}},
      {"/model@max_depth_ratio_allowed", {false, false}},
      {"/shapes/vertex_count", {false, false}},
      {"/shapes/vertices", {false, false}},
      {"/shapes/area", {false, false}},
      {"/shapes/polar_moment", {false, false}},
      {"/shapes/radius", {false, false, {"/model/neighbor_skin"}}},
      {"/shapes/min_width", {false, false}},
      {"/materials/density", {false, false}},
      {"/materials/kn", {false, false}},
      {"/materials/ks", {true, false}},
      {"/materials/friction", {true, false}},
      {"/particles/id", {false, false}},
      {"/particles/shape", {false, false, {"/particles/mass"}}},
      {"/particles/material", {true, false}},  // one material: index 0 is the right one
      {"/particles/mass", {false, false}},
      {"/particles/inertia", {false, false}},
      {"/particles/radius", {false, false}},
      {"/particles/position", {true, false}},  // (0, 0) is the box's corner: inside
      {"/particles/angle", {true, true}},
      {"/particles/velocity", {true, true}},
      {"/particles/omega", {true, true}},
      {"/contacts/i", {false, false, {"/contacts/j"}}},
      {"/contacts/j", {false, false}},
      {"/contacts/tangential", {true, true}},
      {"/walls@active", {true, true}},
      {"/walls@kn", {false, true}},  // negative: the material's
      {"/walls@ks", {true, true}},
      {"/walls@friction", {true, true}},
      {"/walls/position", {false, false, {"/particles/position"}}},
      {"/walls/velocity", {true, true}},
      {"/walls/tangential", {true, true}},
      {"/clock@step", {true, false}},
      {"/clock@time", {true, false}},
      {"/clock@timestep_is_auto", {false, false, {"/clock/timestep_fixed"}}},  // 0 or 1
      {"/clock@timestep_safety", {false, false}},
      {"/clock@timestep_fixed", {true, false}},
      {"/clock@sort_every", {true, false}},
      {"/clock@sort_bin", {true, false}},
      {"/random/state", {false, true}},  // unsigned: -1 is 2^64 - 1
      {"/laboratory@consolidation_pressure", {true, true}},
      {"/laboratory@sheared", {true, false, {"/laboratory/height0", "/laboratory/shearing"}}},
      {"/laboratory@shearing", {true, false, {"/laboratory/shear_rate"}}},
      {"/laboratory@shear_rate", {true, false}},
      {"/laboratory@shear_strain", {true, false}},
      {"/laboratory@shear_max_speed", {true, true}},
      {"/laboratory@shear_max_inertial", {true, false}},  // 0: no cap
      {"/laboratory@axial_rate", {true, false}},
      {"/laboratory@sigma3", {true, false}},
      {"/laboratory@height0", {true, false}},
      {"/laboratory@width0", {true, false}},
      {"/laboratory@area0", {true, false}},
      {"/laboratory@lateral_stress0", {true, true}},
      {"/laboratory@servo_integral", {true, true}},
      {"/laboratory@shear_end_height", {true, false}},  // 0: no ended shear
      {"/laboratory@shear_end_width", {true, false}},
      {"/laboratory@shear_end_velocity", {true, true}},
      {"/laboratory@cylinder", {false, false}},           // kw, viscosity, diameter, u0, remesh
      {"/laboratory@cylinder_cavitation", {true, true}},  // any vapour pressure below u0
      {"/laboratory@drains", {true, false}},  // per wall: open 0 or 1, reservoir pressure
      // The pore network of a cylinder shear (restart_pore_network.cpp). Values that the reader
      // cannot tell from other legal ones without rebuilding the geometry (the gradient, the wall
      // drift's reference) are legal at 0 and -1; counts, indices, ids and positive quantities
      // are not.
      {"/pore_network@present", {true, false}},         // 0: no network
      {"/pore_network@geometry", {false, false}},       // only the current pores' geometry reads
      {"/pore_network@vapour_pressure", {true, true}},  // any vapour pressure below u0
      {"/pore_network/vapour", {true, false}},          // 0: no vapour in the pore
      {"/pore_network/factor_held", {true, false}},     // 0: a pore the factor does not hold
      {"/pore_network@settings", {false, false}},
      {"/pore_network@remesh_every", {false, false}},
      {"/pore_network@step_limit", {true, false}},  // 0: no limit
      {"/pore_network@steps_since_remesh", {true, false}},
      {"/pore_network@spacing", {false, false}},
      {"/pore_network@wall_segments", {false, false}},
      {"/pore_network@drains", {true, false}},
      {"/pore_network@drain_flow", {true, true}},
      {"/pore_network@drained_volume", {true, true}},
      {"/pore_network@drift_walls", {true, true}},
      {"/pore_network@drift_corner_pore", {true, true}},  // -1: no pore at that corner
      {"/pore_network@drift_corner_applied", {true, true}},
      {"/pore_network@factor", {false, false}},
      {"/pore_network/vertex_particle_id", {false, false, {"/pore_network/vertex_walls"}}},
      {"/pore_network/vertex_wx", {true, true}},
      {"/pore_network/vertex_wy", {true, true}},
      {"/pore_network/vertex_walls", {false, false}},
      {"/pore_network/vertex_key", {false, false}},
      {"/pore_network/triangles", {false, false, {"/pore_network/pipe_conductance"}}},
      {"/pore_network/row_begin", {false, false}},
      {"/pore_network/row_particle_id", {false, false}},
      {"/pore_network/d_position", {true, true}},
      {"/pore_network/d_angle", {true, true}},
      {"/pore_network/wall_begin", {false, false}},
      {"/pore_network@d_wall_rows", {false, false, {"/pore_network/wall_begin"}}},
      {"/pore_network/d_wall", {true, true}},
      {"/pore_network/wall_side", {true, false}},
      {"/pore_network/floor", {false, false}},
      {"/pore_network@pipe_conductance_rows", {false, false, {"/pore_network/pipe_conductance"}}},
      {"/pore_network/pipe_conductance", {false, false}},
      {"/pore_network@face_conductance_rows", {false, false, {"/pore_network/face_conductance"}}},
      {"/pore_network/face_conductance", {false, false}},
      {"/pore_network/volume", {true, true}},
      {"/pore_network/pressure", {true, true}},
      {"/pore_network@factor_volumes_rows", {true, false}},  // 0: the factor is renewed
      {"/pore_network/factor_volumes", {false, false}},
      {"/pore_network@solver_increment_rows", {true, false}},  // 0: no first guess
      {"/pore_network/solver_increment", {true, true}},
  };
  return table;
}

std::vector<std::string> child_names(hid_t group) {
  H5G_info_t info;
  H5Gget_info(group, &info);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[256];
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
    names.emplace_back(name);
  }
  return names;
}

herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}

bool is_numeric(hid_t type) {
  const H5T_class_t c = H5Tget_class(type);
  return c == H5T_FLOAT || c == H5T_INTEGER;
}

// The numeric datasets of the sections and the numeric attributes of their groups.
std::vector<Target> numeric_targets(const std::string& file) {
  std::vector<Target> targets;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);
  for (const std::string& section : child_names(root)) {
    const std::string group_path = "/" + section;
    const hid_t group = H5Gopen2(f, group_path.c_str(), H5P_DEFAULT);
    std::vector<std::string> attributes;
    H5Aiterate2(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_attribute, &attributes);
    for (const std::string& a : attributes) {
      const hid_t attribute = H5Aopen(group, a.c_str(), H5P_DEFAULT);
      const hid_t type = H5Aget_type(attribute);
      if (is_numeric(type)) targets.push_back({group_path, a, true});
      H5Tclose(type);
      H5Aclose(attribute);
    }
    for (const std::string& d : child_names(group)) {
      const hid_t dataset = H5Dopen2(group, d.c_str(), H5P_DEFAULT);
      const hid_t type = H5Dget_type(dataset);
      if (is_numeric(type)) targets.push_back({group_path, d, false});
      H5Tclose(type);
      H5Dclose(dataset);
    }
    H5Gclose(group);
  }
  H5Gclose(root);
  H5Fclose(f);
  return targets;
}

enum class Mutation { NaN, Inf, Zero, MinusOne, WrongShape };
const char* mutation_name(Mutation m) {
  static const char* names[] = {"NaN", "inf", "0", "-1", "wrong shape"};
  return names[static_cast<int>(m)];
}

// Number of values, and whether the type is floating point, of the target opened as `object`.
struct Extent {
  hssize_t values = 0;
  int rank = 0;
  hsize_t dims[2] = {0, 1};
  bool floating = false;
};

Extent extent_of(hid_t space, hid_t type) {
  Extent e;
  e.values = H5Sget_simple_extent_npoints(space);
  e.rank = H5Sget_simple_extent_ndims(space);
  if (e.rank > 0) H5Sget_simple_extent_dims(space, e.dims, nullptr);
  e.floating = H5Tget_class(type) == H5T_FLOAT;
  return e;
}

// Writes `mutation` into the target of `file`; false when it does not apply (NaN into integers).
bool mutate(const std::string& file, const Target& t, Mutation mutation) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t group = H5Gopen2(f, t.group.c_str(), H5P_DEFAULT);
  const hid_t object = t.attribute ? H5Aopen(group, t.name.c_str(), H5P_DEFAULT)
                                   : H5Dopen2(group, t.name.c_str(), H5P_DEFAULT);
  const hid_t type = t.attribute ? H5Aget_type(object) : H5Dget_type(object);
  const hid_t space = t.attribute ? H5Aget_space(object) : H5Dget_space(object);
  const Extent e = extent_of(space, type);
  bool applied = true;
  if (mutation == Mutation::WrongShape) {
    // One more column (a 1-D array becomes rows x 2, a scalar two values).
    const hsize_t dims[2] = {e.rank == 0 ? 2 : e.dims[0], e.rank == 2 ? e.dims[1] + 1 : 2};
    const int rank = e.rank == 0 ? 1 : 2;
    const hid_t wrong = H5Screate_simple(rank, dims, nullptr);
    const hid_t file_type = H5Tcopy(type);
    if (t.attribute) {
      H5Aclose(object);
      H5Adelete(group, t.name.c_str());
      const hid_t a = H5Acreate2(group, t.name.c_str(), file_type, wrong, H5P_DEFAULT, H5P_DEFAULT);
      std::vector<double> zeros(dims[0] * (rank == 2 ? dims[1] : 1), 1.0);
      H5Awrite(a, H5T_NATIVE_DOUBLE, zeros.data());
      H5Aclose(a);
    } else {
      H5Dclose(object);
      H5Ldelete(group, t.name.c_str(), H5P_DEFAULT);
      const hid_t d = H5Dcreate2(group, t.name.c_str(), file_type, wrong, H5P_DEFAULT, H5P_DEFAULT,
                                 H5P_DEFAULT);
      std::vector<double> ones(dims[0] * dims[1], 1.0);
      H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, ones.data());
      H5Dclose(d);
    }
    H5Tclose(file_type);
    H5Sclose(wrong);
  } else {
    const double value[] = {std::numeric_limits<double>::quiet_NaN(),
                            std::numeric_limits<double>::infinity(), 0.0, -1.0};
    const double v = value[static_cast<int>(mutation)];
    applied = e.floating || std::isfinite(v);
    if (applied && e.values > 0) {
      const hid_t memory = e.floating ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
      std::vector<double> doubles(static_cast<std::size_t>(e.values), v);
      std::vector<std::int64_t> integers(static_cast<std::size_t>(e.values),
                                         static_cast<std::int64_t>(std::isfinite(v) ? v : 0));
      const void* data = e.floating ? static_cast<const void*>(doubles.data())
                                    : static_cast<const void*>(integers.data());
      if (t.attribute)
        H5Awrite(object, memory, data);
      else
        H5Dwrite(object, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    }
    applied = applied && e.values > 0;
    if (t.attribute)
      H5Aclose(object);
    else
      H5Dclose(object);
  }
  H5Sclose(space);
  H5Tclose(type);
  H5Gclose(group);
  H5Fclose(f);
  return applied;
}

bool legal(const Legal& l, Mutation m) {
  return (m == Mutation::Zero && l.zero) || (m == Mutation::MinusOne && l.negative);
}

bool names_target(const std::string& message, const Target& t, const Legal& l) {
  if (message.find(t.path() + ":") != std::string::npos) return true;
  for (const std::string& other : l.reported_as)
    if (message.find(other + ":") != std::string::npos) return true;
  return false;
}

bool finite_state(const Simulation& sim) {
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (!std::isfinite(sim.particles().position[i].x) ||
        !std::isfinite(sim.particles().position[i].y) ||
        !std::isfinite(sim.particles().velocity[i].x) || !std::isfinite(sim.particles().omega[i]))
      return false;
  for (double x : sim.walls().position)
    if (!std::isfinite(x)) return false;
  // A NaN in any pore makes the storage-weighted mean NaN.
  return !sim.find_force<PorePressure>() ||
         std::isfinite(sim.find_force<PorePressure>()->network().mean_pressure());
}

struct SweepCounts {
  int refused = 0, accepted = 0;
};

std::set<std::string> labels_of(const std::string& file) {
  std::set<std::string> labels;
  for (const Target& t : numeric_targets(file)) labels.insert(t.label());
  return labels;
}

// Each numeric quantity of `valid` in turn set to NaN, inf, 0, -1 and given a wrong shape: a
// refusal names the file and the quantity and installs nothing; an accepted value is a legal one
// and runs a few steps to a finite state or a clean error.
SweepCounts mutate_each_quantity(const std::string& valid, const ScratchFolder& folder, Log& log) {
  SweepCounts counts;
  for (const Target& t : numeric_targets(valid)) {
    const auto row = legal_values().find(t.label());
    EXPECT_NE(row, legal_values().end()) << t.label() << " has no row in legal_values()";
    if (row == legal_values().end()) continue;
    for (Mutation m :
         {Mutation::NaN, Mutation::Inf, Mutation::Zero, Mutation::MinusOne, Mutation::WrongShape}) {
      const std::string file = folder / "mutated.h5";
      std::filesystem::copy_file(valid, file, std::filesystem::copy_options::overwrite_existing);
      if (!mutate(file, t, m)) continue;
      const std::string what = t.label() + " set to " + mutation_name(m);
      Simulation sim(log);
      try {
        read_restart(sim, file);
      } catch (const Error& e) {
        ++counts.refused;
        EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << what << ": " << e.what();
        EXPECT_TRUE(names_target(e.what(), t, row->second)) << what << ": " << e.what();
        EXPECT_TRUE(sim.particles().empty()) << what << ": a refused file installs nothing";
        continue;
      }
      ++counts.accepted;
      EXPECT_TRUE(legal(row->second, m)) << what << " was accepted";
      try {
        sim.run(3);
        EXPECT_TRUE(finite_state(sim)) << what << ": the run went on with non-finite values";
      } catch (const Error&) {
        // A legal but violent state (every particle at the origin) may stop the run cleanly.
      }
    }
  }
  return counts;
}

std::string jostled_restart(const ScratchFolder& folder, Log& log) {
  Simulation sim(log);
  jostled_pack(sim, 5, 4);
  sim.run(20);  // contacts with tangential histories
  const std::string file = folder / "valid.h5";
  write_restart(sim, file);
  return file;
}

// The jostled pack, still, then 20 steps of a cylinder shear with the top wall drained and
// cavitation on: the network has pores along every wall and grains that the walls cut.
std::string cylinder_restart(const ScratchFolder& folder, Log& log) {
  Simulation sim(log);
  jostled_pack(sim, 5, 4);
  sim.boundary().stop();
  sim.run(20);
  ShearOptions options;
  options.rate = 1.0;
  options.strain = 0.1;
  options.drainage = Drainage::Cylinder;
  sim.lab().drainage = Drainage::Cylinder;
  sim.lab().drains[kTop] = {true, 5e3};
  sim.lab().cylinder.vapour_pressure = 2.3e3;  // so that the file has the cavitation's data too
  prepare_shear(sim, options);
  ShearStage stage(options);
  sim.run(20, &stage);
  const std::string file = folder / "cylinder.h5";
  write_restart(sim, file);
  return file;
}

}  // namespace

TEST(RestartMutation, TheTableListsEveryQuantityOfTheFiles) {
  Log log;
  log.set_screen(false);
  ScratchFolder folder;
  std::set<std::string> found = labels_of(jostled_restart(folder, log));
  for (const std::string& label : labels_of(cylinder_restart(folder, log))) found.insert(label);
  std::set<std::string> listed;
  for (const auto& entry : legal_values()) listed.insert(entry.first);
  std::string missing, extra;
  for (const std::string& label : found)
    if (!listed.count(label)) missing += " " + label;
  for (const std::string& label : listed)
    if (!found.count(label)) extra += " " + label;
  EXPECT_EQ(missing, "") << "quantities of the files without a row in legal_values()";
  EXPECT_EQ(extra, "") << "rows of legal_values() that no file has";
}

TEST(RestartMutation, EveryValueOfTheFileIsCheckedBeforeItIsUsed) {
  Log log;
  log.set_screen(false);
  ScratchFolder folder;
  const SweepCounts counts = mutate_each_quantity(jostled_restart(folder, log), folder, log);
  EXPECT_GT(counts.refused, 150);
  EXPECT_GT(counts.accepted, 20);
}

TEST(RestartMutation, EveryValueOfAPoreNetworkIsCheckedBeforeItIsUsed) {
  Log log;
  log.set_screen(false);
  ScratchFolder folder;
  const std::string valid = cylinder_restart(folder, log);
  ASSERT_GT(labels_of(valid).count("/pore_network/pressure"), 0u);
  const SweepCounts counts = mutate_each_quantity(valid, folder, log);
  EXPECT_GT(counts.refused, 300);
  EXPECT_GT(counts.accepted, 20);
}
