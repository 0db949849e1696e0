// Outputs that continue across a restart, as LAMMPS-style restarts continue a log: a dump or a
// thermo table named again in a resume deck (after read_restart) keeps its earlier snapshots and
// rows up to the restart's step, drops later ones, and goes on, so that an interrupted and
// resumed run leaves the files of the uninterrupted one, byte for byte; read_restart of an
// earlier state in the same deck cuts a dump's series back, so its times never go back; and
// `append no` starts new files as before.
#include <gtest/gtest.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLUtilities.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "fixture.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

const char* const kSample =
    "shape sq vertices 0 0 1 0 1 1 0 1 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "walls box 0 0.006 0 0.006 kn 1e8\n"
    "create_particles random 12 shapes sq material m seed 9\n"
    "gravity 0 -9.81\n";

// The steps of a collection's snapshots, in the file's order.
std::vector<long> snapshot_steps(const std::string& pvd) {
  std::vector<long> steps;
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(pvd.c_str());
  if (!root) return steps;
  vtkXMLDataElement* collection = root->GetNestedElement(0);
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    const std::string file = collection->GetNestedElement(k)->GetAttribute("file");
    steps.push_back(std::stol(file.substr(file.rfind('_') + 1)));
  }
  root->Delete();
  return steps;
}

std::size_t polydem_test_rows(const std::string& text) {
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

std::vector<long> every_five(long last) {
  std::vector<long> steps;
  for (long s = 0; s <= last; s += 5) steps.push_back(s);
  return steps;
}

class ContinuedOutputs : public DeckTest {
protected:
  std::string dir() {
    if (dir_.empty()) dir_ = fs::path(write_file("x", "")).parent_path().string();
    return dir_;
  }
  std::string f(const std::string& name) { return dir() + "/" + name; }
  std::string dir_;
};

}  // namespace

TEST_F(ContinuedOutputs, AResumedDumpAndThermoTableAreTheFilesOfTheUninterruptedRun) {
  // Uninterrupted: 70 steps.
  run(std::string(kSample) + "dump d walls 5 " + f("whole/d") +
      "\nthermo 10\nthermo_modify table " + f("whole/t.txt") + "\nrun 70\n");
  // Interrupted after 50 steps (checkpoints at 20 and 40), resumed from step 40 by a deck that
  // declares the same outputs.
  run(std::string("clear\n") + kSample + "dump d walls 5 " + f("cut/d") +
      "\nthermo 10\nthermo_modify table " + f("cut/t.txt") + "\nrestart 20 " + f("ck.h5") +
      "\nrun 50\n");
  EXPECT_EQ(snapshot_steps(f("cut/d.pvd")), every_five(50));
  run("clear\nread_restart " + f("ck.h5") + "\ndump d walls 5 " + f("cut/d") +
      "\nthermo 10\nthermo_modify table " + f("cut/t.txt") + "\nrun 30\n");
  EXPECT_EQ(snapshot_steps(f("cut/d.pvd")), every_five(70));
  // The collections differ in nothing but the size of the spaces kept for later snapshots
  // (io/pvd.hpp): the same snapshot names and times, byte for byte.
  const auto without_reserve = [](const std::string& text) {
    return std::regex_replace(text, std::regex(" {5,}"), "");
  };
  EXPECT_EQ(without_reserve(read_text(f("cut/d.pvd"))),
            without_reserve(read_text(f("whole/d.pvd"))));
  EXPECT_EQ(read_text(f("cut/t.txt")), read_text(f("whole/t.txt")));
  EXPECT_EQ(read_text(f("cut/d_0000000070.vtp")), read_text(f("whole/d_0000000070.vtp")));
}

TEST_F(ContinuedOutputs, ReadRestartOfAnEarlierStateCutsTheSeriesBackSoItsTimesNeverGoBack) {
  run(std::string(kSample) + "restart 20 " + f("ck.*.h5") + "\ndump d walls 5 " + f("d") +
      "\nrun 50\nrestart 0\nread_restart " + f("ck.20.h5") + "\nrun 10\n");
  EXPECT_EQ(snapshot_steps(f("d.pvd")), every_five(30));
  vtkXMLDataElement* root = vtkXMLUtilities::ReadElementFromFile(f("d.pvd").c_str());
  ASSERT_NE(root, nullptr);
  double previous = -1.0;
  for (int k = 0; k < root->GetNestedElement(0)->GetNumberOfNestedElements(); ++k) {
    const double time =
        std::stod(root->GetNestedElement(0)->GetNestedElement(k)->GetAttribute("timestep"));
    EXPECT_GT(time, previous) << k;
    previous = time;
  }
  root->Delete();
}

TEST_F(ContinuedOutputs, AppendNoStartsNewFilesAndAppendYesContinuesWithoutARestart) {
  run(std::string(kSample) + "dump d walls 5 " + f("d") + "\nthermo 10\nthermo_modify table " +
      f("t.txt") + "\nrestart 20 " + f("ck.h5") + "\nrun 40\n");
  run("clear\nread_restart " + f("ck.h5") + "\ndump d walls 5 " + f("d") +
      " append no\nthermo 10\nthermo_modify table " + f("t.txt") + " append no\nrun 10\n");
  EXPECT_EQ(snapshot_steps(f("d.pvd")), (std::vector<long>{40, 45, 50}));
  EXPECT_EQ(polydem_test_rows(read_text(f("t.txt"))), 3u);  // header, 40, 50
  // Without read_restart the default is a new series; `append yes` continues it.
  run("clear\n" + std::string(kSample) + "run 45\ndump d walls 5 " + f("d") +
      " append yes\nrun 5\n");
  EXPECT_EQ(snapshot_steps(f("d.pvd")), (std::vector<long>{40, 45, 50}));
}

TEST_F(ContinuedOutputs, ATableThatCannotBeContinuedIsANewOneByDefaultAndAnErrorIfAsked) {
  run(std::string(kSample) + "thermo 10\nthermo_style custom time ke\nthermo_modify table " +
      f("t.txt") + "\nrestart 20 " + f("ck.h5") + "\nrun 20\n");
  // No step column: the rows after the restart's step cannot be told.
  run("clear\nread_restart " + f("ck.h5") + "\nthermo_modify table " + f("t.txt") + "\n");
  EXPECT_NE(output().find("WARNING: test.in:3: thermo_modify: cannot continue thermo table"),
            std::string::npos)
      << output();
  EXPECT_NE(output().find("it has no step column"), std::string::npos) << output();
  // The new table was never written to (no run): it continues as an empty table.
  run("thermo_modify table " + f("t.txt") + " append yes\n");
  const std::string notes = write_file("notes.txt", "my notes\n");
  expect_error("thermo_modify table " + notes + " append yes\n",
               "cannot continue thermo table '.*notes\\.txt': its first line is not a header");
  EXPECT_EQ(read_text(notes), "my notes\n");  // refused, not emptied
  expect_error("thermo_modify append yes\n", "append needs table FILE in the same command");
}
