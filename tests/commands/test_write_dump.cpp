// write_dump: one snapshot of the current state, by kind or like an existing dump.
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>

#include "fixture.hpp"

namespace {

// Two overlapping squares: one contact, before any run.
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

TEST_F(DeckTest, WriteDumpWritesOneSnapshotOfTheCurrentStateByKind) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path() / "now";
  run(std::string(kPair) + "write_dump particles " + dir + "/grains\n" + "write_dump contacts " +
      dir + "/chains.vtp\n");
  EXPECT_EQ(cells_in(dir + "/grains.vtp"), 2);
  // The contact of the current positions, though no run has evaluated forces yet.
  EXPECT_EQ(cells_in(dir + "/chains.vtp"), 1);
  EXPECT_FALSE(std::filesystem::exists(dir + "/grains.pvd"));
  EXPECT_NE(output().find("Wrote particles snapshot " + dir + "/grains.vtp at step 0"),
            std::string::npos);
}

TEST_F(DeckTest, WriteDumpOfADumpIdUsesItsKindAndLeavesItsSeriesAlone) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run(std::string(kPair) + "dump chains contacts 100 " + dir + "/series\nrun 0\n" +
      "write_dump chains " + dir + "/extra\n");
  EXPECT_EQ(cells_in(dir + "/extra.vtp"), 1);
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find("extra.vtp.tmp"), std::string::npos) << entry.path();
}

TEST_F(DeckTest, WriteDumpRejectsBadArgumentsAndTheDeckBeingRead) {
  expect_error("write_dump grains out/x\n",
               R"(write_dump: 'grains' is neither a dump ID nor a dump kind \(available: )"
               R"(particles, contacts, walls, pores\))");
  expect_error("dump mine walls 10 out/w\nwrite_dump mne out/x\n", "did you mean 'mine'");
  expect_error("write_dump particles\n", R"(expected 2 arguments: write_dump ID\|KIND FILE)");
  expect_error("write_dump particles a b\n", "unexpected argument 'b'");
  const std::string deck = write_file("d.vtp", "");
  std::ofstream(deck) << "write_dump walls " << deck << "\n";
  try {
    interpreter().run_file(deck);
    ADD_FAILURE() << "expected an error";
  } catch (const polydem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("is the deck being read"), std::string::npos) << e.what();
  }
}
