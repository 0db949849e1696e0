// VTK dumps read back with VTK's own reader: the particles, contacts and walls snapshots hold
// what the simulation holds, snapshots are written on the right steps, and the .pvd collection
// lists them with their times.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <cstdlib>
#include <filesystem>

#include "analysis/particle_stress.hpp"
#include "io/dump_kind.hpp"
#include "io/dump_writer.hpp"
#include "io/vtk_polydata.hpp"
#include "io_scene.hpp"
#include "sim/pore_pressure.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

vtkSmartPointer<vtkPolyData> read_vtp(const std::string& path) {
  EXPECT_TRUE(std::filesystem::exists(path)) << path;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  return data;
}

vtkDataArray* cell_array(vtkPolyData* data, const char* name) {
  vtkDataArray* array = data->GetCellData()->GetArray(name);
  EXPECT_NE(array, nullptr) << "no cell array " << name;
  return array;
}

class DumpTest : public ::testing::Test {
protected:
  DumpTest() : sim_(log_) { log_.set_screen(false); }
  DumpWriter& add_dump(const std::string& kind, long every, const std::string& base) {
    sim_.add_writer(std::make_unique<DumpWriter>(kind, make_dump_kind(kind), every, base));
    return *dynamic_cast<DumpWriter*>(sim_.find_writer(DumpWriter::writer_id(kind)));
  }
  Log log_;
  ScratchFolder folder_;
  Simulation sim_;
};

}  // namespace

TEST_F(DumpTest, ParticlesSnapshotHasTheOutlinesAndTheState) {
  jostled_pack(sim_, 6, 5);
  add_dump("particles", 100, folder_ / "out/grains");  // folder "out" is created
  sim_.run(200);
  vtkSmartPointer<vtkPolyData> data = read_vtp(folder_ / "out/grains_0000000200.vtp");
  const Particles& p = sim_.particles();
  ASSERT_EQ(data->GetNumberOfCells(), static_cast<vtkIdType>(p.size()));
  ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(p.world_vertices.size()));
  vtkDataArray* id = cell_array(data, "id");
  vtkDataArray* velocity = cell_array(data, "velocity");
  vtkDataArray* omega = cell_array(data, "angular_velocity");
  vtkDataArray* force = cell_array(data, "force");
  vtkDataArray* coordination = cell_array(data, "coordination");
  vtkDataArray* stress = cell_array(data, "stress");
  ASSERT_EQ(velocity->GetNumberOfComponents(), 3);
  ASSERT_EQ(stress->GetNumberOfComponents(), 9);
  const std::vector<StressTensor> expected_stress = particle_stresses(sim_);
  const std::vector<int> expected_coordination = particle_coordination(sim_);
  int touching_particles = 0;
  // Cells are in id order (cell k is particle k + 1) whatever the storage order; the run has
  // sorted the storage (at step 0), so the two orders differ.
  const std::vector<int> index = p.index_of_id();
  bool reordered = false;
  vtkIdType next_point = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto cell = static_cast<vtkIdType>(k);
    const auto i = static_cast<std::size_t>(index[k]);
    reordered = reordered || i != k;
    EXPECT_EQ(id->GetTuple1(cell), static_cast<double>(k + 1));
    EXPECT_EQ(velocity->GetComponent(cell, 0), p.velocity[i].x);
    EXPECT_EQ(velocity->GetComponent(cell, 1), p.velocity[i].y);
    EXPECT_EQ(omega->GetTuple1(cell), p.omega[i]);
    EXPECT_EQ(force->GetComponent(cell, 1), p.force[i].y);
    EXPECT_EQ(coordination->GetTuple1(cell), expected_coordination[i]);
    EXPECT_EQ(stress->GetComponent(cell, 0), expected_stress[i].xx);
    EXPECT_EQ(stress->GetComponent(cell, 1), expected_stress[i].xy);
    EXPECT_EQ(stress->GetComponent(cell, 4), expected_stress[i].yy);
    touching_particles += expected_coordination[i] > 0;
    // The polygon cell is the true outline, vertex for vertex, its points after those of the
    // cell before (points in id order too).
    vtkNew<vtkIdList> corners;
    data->GetCellPoints(cell, corners);
    ASSERT_EQ(corners->GetNumberOfIds(), p.vertex_count(i));
    for (int v = 0; v < p.vertex_count(i); ++v) {
      EXPECT_EQ(corners->GetId(v), next_point++);
      double x[3];
      data->GetPoint(corners->GetId(v), x);
      EXPECT_EQ(x[0], p.outline(i)[v].x);
      EXPECT_EQ(x[1], p.outline(i)[v].y);
    }
  }
  EXPECT_GT(touching_particles, 0);
  EXPECT_TRUE(reordered);
  EXPECT_EQ(data->GetFieldData()->GetArray("TimeValue")->GetTuple1(0), sim_.time());
}

TEST_F(DumpTest, ContactsSnapshotHasOneLinePerTouchingContact) {
  jostled_pack(sim_);
  add_dump("contacts", 300, folder_ / "chains");
  sim_.run(300);
  vtkSmartPointer<vtkPolyData> data = read_vtp(folder_ / "chains_0000000300.vtp");
  const ContactList& c = sim_.contacts();
  ASSERT_GT(c.touching_count(), 5u);
  ASSERT_EQ(data->GetNumberOfCells(), static_cast<vtkIdType>(c.touching_count()));
  vtkDataArray* pair = cell_array(data, "particles");
  vtkDataArray* normal_force = cell_array(data, "normal_force");
  vtkDataArray* tangential = cell_array(data, "tangential_force");
  vtkDataArray* force = cell_array(data, "force");
  vtkDataArray* area = cell_array(data, "overlap_area");
  vtkIdType cell = 0;
  int flipped = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.touching[k]) continue;
    // From the smaller id to the larger, the force on the first: the storage order (sorted at
    // step 0) has some pairs the other way round.
    const Particles& p = sim_.particles();
    const bool flip = p.id[c.pairs[k].i] > p.id[c.pairs[k].j];
    const std::size_t first = flip ? c.pairs[k].j : c.pairs[k].i;
    const std::size_t second = flip ? c.pairs[k].i : c.pairs[k].j;
    flipped += flip;
    EXPECT_EQ(pair->GetComponent(cell, 0), p.id[first]);
    EXPECT_EQ(pair->GetComponent(cell, 1), p.id[second]);
    EXPECT_LT(pair->GetComponent(cell, 0), pair->GetComponent(cell, 1));
    EXPECT_EQ(normal_force->GetTuple1(cell), c.normal_force[k]);
    EXPECT_NEAR(tangential->GetTuple1(cell), c.tangential[k], 1e-9 * c.normal_force[k] + 1e-300);
    EXPECT_EQ(force->GetComponent(cell, 0), flip ? -c.force[k].x : c.force[k].x);
    EXPECT_EQ(area->GetTuple1(cell), c.overlap_area[k]);
    // The line joins the two centroids.
    vtkNew<vtkIdList> ends;
    data->GetCellPoints(cell, ends);
    double a[3], b[3];
    data->GetPoint(ends->GetId(0), a);
    data->GetPoint(ends->GetId(1), b);
    EXPECT_EQ(a[0], p.position[first].x);
    EXPECT_EQ(b[1], p.position[second].y);
    ++cell;
  }
  EXPECT_GT(flipped, 0);  // the test saw both orders
}

TEST_F(DumpTest, WallsSnapshotHasTheFourWallsWithTheirStress) {
  jostled_pack(sim_);
  add_dump("walls", 300, folder_ / "box");
  sim_.run(300);
  vtkSmartPointer<vtkPolyData> data = read_vtp(folder_ / "box_0000000300.vtp");
  ASSERT_EQ(data->GetNumberOfCells(), kWallCount);
  vtkDataArray* stress = cell_array(data, "stress");
  vtkDataArray* force = cell_array(data, "force");
  bool loaded = false;
  for (int s = 0; s < kWallCount; ++s) {
    EXPECT_EQ(stress->GetTuple1(s), sim_.walls().stress(s, sim_.thickness())) << wall_name(s);
    EXPECT_EQ(force->GetComponent(s, 0), sim_.walls().force[s].x) << wall_name(s);
    loaded = loaded || sim_.walls().stress(s, sim_.thickness()) > 0.0;
  }
  EXPECT_TRUE(loaded) << "no wall carries load: the test checks nothing";
  // The bottom wall spans from the left wall to the right wall at the bottom's height.
  vtkNew<vtkIdList> ends;
  data->GetCellPoints(kBottom, ends);
  double a[3], b[3];
  data->GetPoint(ends->GetId(0), a);
  data->GetPoint(ends->GetId(1), b);
  EXPECT_EQ(a[0], sim_.walls().position[kLeft]);
  EXPECT_EQ(b[0], sim_.walls().position[kRight]);
  EXPECT_EQ(a[1], sim_.walls().position[kBottom]);
}

TEST_F(DumpTest, WallsSnapshotIsEmptyWithoutWalls) {
  add_dump("walls", 1, folder_ / "none");
  sim_.run(0);
  vtkSmartPointer<vtkPolyData> data = read_vtp(folder_ / "none_0000000000.vtp");
  EXPECT_EQ(data->GetNumberOfCells(), 0);
  EXPECT_EQ(data->GetNumberOfPoints(), 0);
}

TEST_F(DumpTest, SnapshotsAtRunStartAndEveryNStepsOnceEach) {
  jostled_pack(sim_, 5, 4);
  const DumpWriter& dump = add_dump("particles", 5, folder_ / "snap.vtp");  // ".vtp" dropped
  sim_.run(0);   // step 0: the current state
  sim_.run(10);  // steps 5, 10 (0 not again)
  sim_.run(0);   // step 10 again: not rewritten
  sim_.run(2);   // step 12: not due, but the last step of a run
  sim_.run(3);   // step 15
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder_.path()))
    files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"snap.pvd", "snap_0000000000.vtp",
                                             "snap_0000000005.vtp", "snap_0000000010.vtp",
                                             "snap_0000000012.vtp", "snap_0000000015.vtp"}));
  ASSERT_EQ(dump.collection().entries().size(), 5u);
  EXPECT_EQ(dump.collection().entries().back().time, sim_.time());
}

TEST_F(DumpTest, CollectionListsEverySnapshotWithItsTime) {
  jostled_pack(sim_, 5, 4);
  add_dump("particles", 4, folder_ / "series/p");
  sim_.run(12);
  vtkXMLDataElement* root =
      vtkXMLUtilities::ReadElementFromFile((folder_ / "series/p.pvd").c_str());
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->GetNestedElement(0);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 4);
  double previous = -1.0;
  for (int k = 0; k < 4; ++k) {
    vtkXMLDataElement* dataset = collection->GetNestedElement(k);
    const std::string file = dataset->GetAttribute("file");
    char expected[32];
    std::snprintf(expected, sizeof expected, "p_%010d.vtp", 4 * k);
    EXPECT_EQ(file, expected);
    // The time in the collection is the snapshot's own time, to the last bit.
    const double time = std::strtod(dataset->GetAttribute("timestep"), nullptr);
    vtkSmartPointer<vtkPolyData> data = read_vtp(folder_ / ("series/" + file));
    EXPECT_EQ(time, data->GetFieldData()->GetArray("TimeValue")->GetTuple1(0));
    EXPECT_GT(time, previous);
    previous = time;
  }
  EXPECT_EQ(previous, sim_.time());
  for (const auto& entry : std::filesystem::directory_iterator(folder_ / "series"))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  root->Delete();
}

TEST_F(DumpTest, UnknownKindListsTheKnownOnes) {
  try {
    make_dump_kind("grains");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "unknown dump kind 'grains' (available: particles, contacts, walls, pores)");
  }
}

TEST_F(DumpTest, BadIntervalOrFileNameIsRefused) {
  EXPECT_THROW(DumpWriter("d", make_dump_kind("walls"), 0, "x"), Error);
  EXPECT_THROW(DumpWriter("d", make_dump_kind("walls"), 10, ""), Error);
}

TEST_F(DumpTest, UnwritableFileIsAnErrorNamingIt) {
  // A folder where the file should be: refused before anything is written, naming the file.
  std::filesystem::create_directories(folder_ / "taken.vtp");
  try {
    write_vtp(empty_polydata(), folder_ / "taken.vtp");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'" + (folder_ / "taken.vtp") + "' is a folder"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(std::filesystem::is_directory(folder_ / "taken.vtp"));
  // A name whose temporary is too long for the file system: no temporary can be made.
  const std::string other = folder_ / std::string(250, 'x');
  try {
    write_vtp(empty_polydata(), other);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create VTK file '" + folder_.path().string()),
              std::string::npos)
        << e.what();
  }
}

TEST_F(DumpTest, PoresSnapshotHasThePipesThenThePoresOfTheNetwork) {
  jostled_pack(sim_);
  ASSERT_TRUE(sim_.walls().active);
  PoreNetworkSettings settings;
  settings.u0 = 10e3;
  sim_.update_outlines();
  auto water = std::make_unique<PorePressure>(settings, 200);
  water->start(sim_.particles(), sim_.shapes(), sim_.walls(), {});
  sim_.add_force(std::move(water));
  add_dump("pores", 1000, folder_ / "pores");
  sim_.run(0);
  vtkSmartPointer<vtkPolyData> data = read_vtp(folder_ / "pores_0000000000.vtp");
  const PoreNetwork& net = sim_.find_force<PorePressure>()->network();
  const std::size_t pipes = net.links().pipe_pores.size(), pores = net.pore_count();
  ASSERT_GT(pipes, 0u);
  ASSERT_EQ(static_cast<std::size_t>(data->GetNumberOfCells()), pipes + pores);
  vtkDataArray* kind = cell_array(data, "kind");
  vtkDataArray* pressure = cell_array(data, "pressure");
  vtkDataArray* excess = cell_array(data, "excess_pressure");
  vtkDataArray* volume = cell_array(data, "void");
  vtkDataArray* flow = cell_array(data, "flow");
  vtkDataArray* conductance = cell_array(data, "conductance");
  double void_sum = 0.0;
  for (std::size_t c = 0; c < pipes + pores; ++c) {
    const auto id = static_cast<vtkIdType>(c);
    const bool pipe = c < pipes;
    EXPECT_EQ(kind->GetTuple1(id), pipe ? 0.0 : 1.0);
    EXPECT_EQ(data->GetCellType(id), pipe ? VTK_LINE : VTK_TRIANGLE);
    EXPECT_EQ(excess->GetTuple1(id), pressure->GetTuple1(id) - 10e3);
    if (pipe) {
      EXPECT_EQ(conductance->GetTuple1(id), net.links().pipe_conductance[c]);
      EXPECT_EQ(flow->GetTuple1(id), 0.0) << "a uniform pressure drives no flow";
    } else {
      EXPECT_EQ(pressure->GetTuple1(id), net.pressure()[c - pipes]);
      void_sum += volume->GetTuple1(id);
    }
  }
  EXPECT_NEAR(void_sum, net.void_volume(), 1e-12 * net.void_volume());
}

TEST_F(DumpTest, PoresSnapshotIsEmptyWithoutANetwork) {
  jostled_pack(sim_);
  add_dump("pores", 1, folder_ / "none");
  sim_.run(0);
  EXPECT_EQ(read_vtp(folder_ / "none_0000000000.vtp")->GetNumberOfCells(), 0);
}
