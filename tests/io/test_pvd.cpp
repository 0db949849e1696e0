// The ParaView collection (io/pvd.hpp): the file reads back, as VTK and ParaView read it, as its
// entries, whatever the file names hold; a snapshot costs the same at the end of a long
// series as at its start (it is written in place, not the whole file again); a writer killed at
// any moment leaves a complete collection; and a collection continues from a time, its later
// entries dropped.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <cstdlib>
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

// The entries of the file as VTK's XML reader reads it (ParaView's reader), with a check that
// nothing but whitespace sits between them; an empty list with a failure for a file it refuses.
std::vector<PvdCollection::Entry> parsed(const std::string& file) {
  std::vector<PvdCollection::Entry> out;
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(file.c_str());
  EXPECT_NE(root, nullptr) << file;
  if (!root) return out;
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  EXPECT_NE(collection, nullptr);
  for (int k = 0; collection && k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* d = collection->GetNestedElement(k);
    EXPECT_STREQ(d->GetName(), "DataSet");
    EXPECT_STREQ(d->GetAttribute("part"), "0");
    out.push_back({std::strtod(d->GetAttribute("timestep"), nullptr), d->GetAttribute("file")});
  }
  root->Delete();
  return out;
}

bool same(const std::vector<PvdCollection::Entry>& a, const std::vector<PvdCollection::Entry>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].time != b[k].time || a[k].file != b[k].file) return false;
  return true;
}

// Bytes written to add `count` snapshots to a new collection.
long bytes_for(const std::string& file, int count) {
  fs::remove(file);
  PvdCollection pvd(file);
  for (int k = 0; k < count; ++k) pvd.add(1e-6 * k, "d_" + std::to_string(k) + ".vtp");
  return pvd.bytes_written();
}

}  // namespace

// After every snapshot the file reads back, as ParaView reads it, as the entries so far: times to
// the last bit, names with XML's special characters, through several reserves (the file
// written whole again) and across page boundaries with entities in the names.
TEST_F(PvdTest, TheFileReadsBackAsItsEntriesAfterEverySnapshot) {
  PvdCollection pvd(path("d.pvd"));
  const std::vector<std::string> names = {"d_0.vtp", "a&b<c'd\"e_5.vtp", "sub/d_7.vtp"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    pvd.add(0.1 * static_cast<double>(k) + 1e-17, path(names[k]));
    EXPECT_TRUE(same(parsed(path("d.pvd")), pvd.entries())) << k;
  }
  EXPECT_EQ(pvd.entries()[1].file, "a&b<c'd\"e_5.vtp");
  EXPECT_EQ(pvd.entries()[2].file, "sub/d_7.vtp");
  for (int k = 3; k < 1500; ++k) {
    pvd.add(1.0 / 3.0 * k, path("x&y&z_" + std::to_string(k) + ".vtp"));
    if (k % 37 == 0 || k == 1499) ASSERT_TRUE(same(parsed(path("d.pvd")), pvd.entries())) << k;
  }
  EXPECT_GT(std::filesystem::file_size(path("d.pvd")), 16 * 4096u);  // several reserves
}

TEST_F(PvdTest, ASnapshotCostsTheSameAtTheEndOfALongSeriesAsAtItsStart) {
  // Linear: the bytes written for 10,000 snapshots within 3 times 10 x those of 1,000 (a whole
  // rewrite each time was quadratic: 100 times). Counted, not timed: a clock on a loaded machine
  // failed the timed version of this test.
  const long one = bytes_for(path("one.pvd"), 1000);
  const long ten = bytes_for(path("ten.pvd"), 10000);
  EXPECT_GT(one, 1000 * 60);  // every line written
  EXPECT_LT(ten, 30 * one) << "1,000: " << one << " bytes, 10,000: " << ten << " bytes";
  EXPECT_LT(ten, 4 * fs::file_size(path("ten.pvd")));  // the doubling reserve: at most a few times
}

TEST_F(PvdTest, AWriterKilledAtAnyMomentLeavesACompleteCollection) {
  // 24 rounds: before the reserve (the element and the tail written over the old tail in one
  // write) about one kill in 70 tore the file where the write crossed a page.
  for (int round = 0; round < 24; ++round) {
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
    ::usleep(3000 + 2500 * round);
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
  EXPECT_TRUE(same(parsed(path("c.pvd")), resumed.entries()));
  resumed.drop_after(1.5);  // read_restart of an earlier state
  EXPECT_EQ(resumed.entries().size(), 2u);
  EXPECT_TRUE(same(parsed(path("c.pvd")), resumed.entries()));
  std::ofstream(path("bad.pvd")) << "<not a collection/>";
  PvdCollection bad(path("bad.pvd"));
  EXPECT_THROW(bad.continue_file(1.0), polydem::Error);
}
