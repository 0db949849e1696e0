// The ParaView collection (io/pvd.hpp): the file is the bytes VTK's XML classes make of the
// whole collection, whatever the file names hold; a snapshot costs the same at the end of a long
// series as at its start (it is written in place, not the whole file again); a writer killed at
// any moment leaves a complete collection; and a collection continues from a time, its later
// entries dropped.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkIndent.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/pvd.hpp"
#include "util/error.hpp"

namespace fs = std::filesystem;
using polydem::PvdCollection;

namespace {

class PvdTest : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("polydem_pvd_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  fs::path folder_;
};

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// The collection as the whole file was made before: one VTK element tree, flattened.
std::string flattened(const std::vector<PvdCollection::Entry>& entries) {
  vtkNew<vtkXMLDataElement> root;
  root->SetName("VTKFile");
  root->SetAttribute("type", "Collection");
  root->SetAttribute("version", "0.1");
  root->SetAttribute("byte_order", "LittleEndian");
  vtkNew<vtkXMLDataElement> collection;
  collection->SetName("Collection");
  for (const auto& e : entries) {
    vtkNew<vtkXMLDataElement> dataset;
    dataset->SetName("DataSet");
    char time[32];
    std::snprintf(time, sizeof time, "%.17g", e.time);
    dataset->SetAttribute("timestep", time);
    dataset->SetAttribute("part", "0");
    dataset->SetAttribute("file", e.file.c_str());
    collection->AddNestedElement(dataset);
  }
  root->AddNestedElement(collection);
  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n";
  vtkIndent indent;
  vtkXMLUtilities::FlattenElement(root, text, &indent, 0);
  text << '\n';
  return text.str();
}

// Seconds to add `count` snapshots to a new collection.
double seconds_for(const std::string& file, int count) {
  fs::remove(file);
  PvdCollection pvd(file);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < count; ++k) pvd.add(1e-6 * k, "d_" + std::to_string(k) + ".vtp");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_F(PvdTest, TheFileIsTheBytesOfVtksWholeCollection) {
  PvdCollection pvd(path("d.pvd"));
  const std::vector<std::string> names = {"d_0.vtp", "a&b<c'd\"e_5.vtp", "sub/d_7.vtp"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    pvd.add(0.1 * static_cast<double>(k) + 1e-17, path(names[k]));
    EXPECT_EQ(read_text(path("d.pvd")), flattened(pvd.entries())) << k;
  }
  EXPECT_EQ(pvd.entries()[2].file, "sub/d_7.vtp");
}

TEST_F(PvdTest, ASnapshotCostsTheSameAtTheEndOfALongSeriesAsAtItsStart) {
  // Linear: 10,000 snapshots within 3 times 10 x the cost of 1,000 (a whole rewrite each time
  // was quadratic: 100 times). The best of three of each, against the noise of a shared machine.
  double one = 1e30, ten = 1e30;
  for (int round = 0; round < 3; ++round) {
    one = std::min(one, seconds_for(path("one.pvd"), 1000));
    ten = std::min(ten, seconds_for(path("ten.pvd"), 10000));
  }
  EXPECT_LT(ten, 30.0 * one) << "1,000: " << one << " s, 10,000: " << ten << " s";
}

TEST_F(PvdTest, AWriterKilledAtAnyMomentLeavesACompleteCollection) {
  for (int round = 0; round < 6; ++round) {
    fs::remove(path("k.pvd"));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      PvdCollection pvd(path("k.pvd"));
      for (long k = 0;; ++k)
        pvd.add(1e-6 * static_cast<double>(k), "d_" + std::to_string(k) + ".vtp");
    }
    // Wait for the first snapshot's entry (the child may take a while to start on a loaded
    // machine, and its collection exists, empty, before the first add); then the kill comes after
    // a different delay each round.
    for (int wait = 0;
         wait < 1000 && read_text(path("k.pvd")).find("<DataSet") == std::string::npos; ++wait)
      ::usleep(10000);
    ::usleep(5000 + 9000 * round);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(path("k.pvd").c_str());
    ASSERT_NE(root, nullptr) << "round " << round << ": " << read_text(path("k.pvd")).size();
    EXPECT_GT(root->GetNestedElement(0)->GetNumberOfNestedElements(), 0);
    root->Delete();
  }
}

TEST_F(PvdTest, ACollectionContinuesFromATimeWithItsLaterEntriesDropped) {
  {
    PvdCollection first(path("c.pvd"));
    for (int k = 0; k < 6; ++k) first.add(1.0 * k, path("c_" + std::to_string(k) + ".vtp"));
  }
  PvdCollection resumed(path("c.pvd"));
  resumed.continue_file(3.0);
  ASSERT_EQ(resumed.entries().size(), 4u);  // times 0, 1, 2, 3
  EXPECT_EQ(resumed.entries().back().file, "c_3.vtp");
  resumed.add(4.0, path("c_4b.vtp"));
  EXPECT_EQ(read_text(path("c.pvd")), flattened(resumed.entries()));
  resumed.drop_after(1.5);  // read_restart of an earlier state
  EXPECT_EQ(resumed.entries().size(), 2u);
  EXPECT_EQ(read_text(path("c.pvd")), flattened(resumed.entries()));
  std::ofstream(path("bad.pvd")) << "<not a collection/>";
  PvdCollection bad(path("bad.pvd"));
  EXPECT_THROW(bad.continue_file(1.0), polydem::Error);
}
