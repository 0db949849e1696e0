#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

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
      R"(test\.in:1: dump: unknown dump kind 'grains' \(available: particles, contacts, walls\))");
  expect_error("dump d walls 0 out/d\n", "dump interval N must be a positive integer");
  expect_error("dump d walls ten out/d\n", "expected an integer for 'N', got 'ten'");
  expect_error("dump d walls 10\n",
               R"(expected 4 arguments: dump ID particles\|contacts\|walls N FILE)");
  expect_error("dump d walls 10 out/d extra\n", "unexpected argument 'extra'");
  expect_error("dump d-1 walls 10 out/d\n", "letters, digits and underscores");
  expect_error("dump d walls 10 out/d\ndump d particles 10 out/e\n",
               R"(test\.in:2: dump: dump ID 'd' is already in use \(undump it first\))");
}
