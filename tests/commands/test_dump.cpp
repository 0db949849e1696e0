#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "fixture.hpp"
#include "io/dump_writer.hpp"

namespace {

// Two overlapping squares: one contact.
const char* const kPair =
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
    "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.5\n"
    "create_particles single sq 0 0\n"
    "create_particles single sq 0.00199 0\n";

vtkIdType cells_in(const std::string& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput()->GetNumberOfCells();
}

}  // namespace

TEST_F(DeckTest, DumpWritesSnapshotsAtRunStartAndEveryNSteps) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path() / "out";
  run(std::string(kPair) + "dump grains particles 10 " + dir + "/grains\n" +
      "dump chains contacts 10 " + dir + "/chains\n" + "run 0\n" + "run 20\n");
  for (const char* step : {"0000000000", "0000000010", "0000000020"}) {
    EXPECT_EQ(cells_in(dir + "/grains_" + step + ".vtp"), 2) << step;
    EXPECT_TRUE(std::filesystem::exists(dir + "/chains_" + std::string(step) + ".vtp")) << step;
  }
  EXPECT_EQ(cells_in(dir + "/chains_0000000000.vtp"), 1);  // the overlap at the start
  EXPECT_TRUE(std::filesystem::exists(dir + "/grains.pvd"));
  const auto* dump = dynamic_cast<const polydem::DumpWriter*>(
      sim().find_writer(polydem::DumpWriter::writer_id("grains")));
  ASSERT_NE(dump, nullptr);
  EXPECT_EQ(dump->collection().entries().size(), 3u);  // step 0 once, despite two run starts
}

TEST_F(DeckTest, DumpRejectsBadArguments) {
  expect_error(
      "dump d grains 10 out/d\n",
      R"(test\.in:1: dump: unknown dump kind 'grains' \(available: particles, contacts, walls, pores\))");
  expect_error("dump d walls 0 out/d\n", "dump interval N must be a positive integer");
  expect_error("dump d walls ten out/d\n", "expected an integer for 'N', got 'ten'");
  expect_error(
      "dump d walls 10\n",
      R"(expected 4 arguments: dump ID particles\|contacts\|walls\|pores N\|strain DE FILE)");
  expect_error("dump d particle 10 out/d\n", "did you mean 'particles'");
  expect_error("dump d walls strain 0 out/d\n", R"(the strain interval must be in \(0, 1\))");
  expect_error("dump d walls strain 0.01\n", "expected 5 arguments");
  expect_error("dump d walls 10 out/d extra\n", "unexpected argument 'extra'");
  expect_error("dump d-1 walls 10 out/d\n", "letters, digits and underscores");
  expect_error("dump d walls 10 out/d\ndump d particles 10 out/e\n",
               R"(test\.in:2: dump: dump ID 'd' is already in use \(undump it first\))");
}

namespace {

const char* const kLabSample =
    "units si\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n"
    "thermo 0\n";

const polydem::DumpWriter& dump_of(const polydem::Simulation& sim, const std::string& id) {
  const auto* dump =
      dynamic_cast<const polydem::DumpWriter*>(sim.find_writer(polydem::DumpWriter::writer_id(id)));
  if (!dump) throw std::runtime_error("no dump " + id);
  return *dump;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_F(DeckTest, DumpWritesTheLastStepOfEveryRunAndStageWhateverN) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path() / "out";
  run(std::string(kLabSample) + "dump d particles 1000000 " + dir + "/d\n" + "consolidate 100e3\n");
  const long consolidated = sim().step();
  ASSERT_GT(consolidated, 0);
  // The consolidated state is in the series, though no step of it is a multiple of N.
  EXPECT_TRUE(std::filesystem::exists(dump_of(sim(), "d").snapshot_path(consolidated)));
  run("shear axial rate 5.0 strain 0.002\nrun 3\n");
  const auto& entries = dump_of(sim(), "d").collection().entries();
  ASSERT_EQ(entries.size(), 4u);  // step 0, the consolidated state, the sheared state, run 3
  EXPECT_EQ(entries.back().time, sim().time());
  // A step ending one run and starting the next is written once.
  run("run 0\n");
  EXPECT_EQ(dump_of(sim(), "d").collection().entries().size(), 4u);
  for (const std::string& name : files_in(dir))
    EXPECT_EQ(name.find(".tmp"), std::string::npos) << "temporary left: " << name;
}

TEST_F(DeckTest, DumpByStrainWritesTheFirstStepPastEachMultipleDuringAShear) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path() / "out";
  run(std::string(kLabSample) + "consolidate 100e3\n" + "dump d walls strain 0.004 " + dir +
      "/w\n" + "shear axial rate 5.0 strain 0.01\n");
  // The start of the shear, 0.004, 0.008 and the end at 0.01.
  const auto& entries = dump_of(sim(), "d").collection().entries();
  ASSERT_EQ(entries.size(), 4u);
  const double strain_per_step = 5.0 * sim().timestep();
  for (std::size_t k = 1; k <= 2; ++k) {
    const double seconds = entries[k].time - entries[0].time;
    // ea = R t: the snapshot is the first step at or past the multiple.
    EXPECT_GE(5.0 * seconds, 0.004 * static_cast<double>(k) - 1e-9) << k;
    EXPECT_LT(5.0 * seconds, 0.004 * static_cast<double>(k) + 1.5 * strain_per_step) << k;
  }
}

TEST_F(DeckTest, DumpRefusesTheFilesOfAnotherDumpAndTheDeckBeingRead) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  expect_error("dump a particles 10 " + dir + "/snap\ndump b contacts 10 " + dir + "/snap.vtp\n",
               "dump b: the files .*/snap_\\*\\.vtp are those of dump a");
  expect_error("dump c walls 10 " + dir + "/./snap\n", "are those of dump a");
  // A deck whose name is one of the dump's snapshots.
  const std::string deck = write_file("s_0000000010.vtp", "");
  std::ofstream(deck) << "dump e particles 10 " << dir << "/s\n";
  try {
    interpreter().run_file(deck);
    ADD_FAILURE() << "expected an error";
  } catch (const polydem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("is the deck being read"), std::string::npos) << e.what();
  }
}
