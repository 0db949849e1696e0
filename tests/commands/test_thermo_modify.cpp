// thermo_modify: the thermo table (the file tools/ and numpy read), flushing, number formats.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixture.hpp"
#include "io/thermo_writer.hpp"

namespace {

// Six squares in a box: a consolidation and a shear of a few thousand steps.
const char* const kSample =
    "units si\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n";

std::vector<std::vector<std::string>> table_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    rows.push_back(row);
  }
  return rows;
}

std::size_t lines_in(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// A writer that, after each step, counts the lines that have reached the files on disk.
class DiskProbe : public polydem::Writer {
public:
  DiskProbe(std::string table, std::string log) : Writer("probe"), table_(table), log_(log) {}
  void after_step(const polydem::Simulation& sim, bool) override {
    if (sim.step() == at_step) {
      table_lines = lines_in(table_);
      log_lines = lines_in(log_);
    }
  }
  long at_step = 10;
  std::size_t table_lines = 0, log_lines = 0;

private:
  std::string table_, log_;
};

}  // namespace

TEST_F(DeckTest, ThermoModifyTableWritesHeaderAndRows) {
  const std::string path = write_file("placeholder", "") + ".table";
  run("thermo 5\n"
      "thermo_style custom step time\n"
      "thermo_modify table " +
      path +
      "\n"
      "run 10\n");
  const auto table = table_of(path);
  ASSERT_EQ(table.size(), 4u);  // header, steps 0, 5, 10
  EXPECT_EQ(table[0], (std::vector<std::string>{"step", "time", "stage"}));
  EXPECT_EQ(table[3][0], "10");
  expect_error("thermo_modify colour red\n",
               R"(unknown keyword 'colour' \(available: table, append, flush, format\))");
  expect_error("thermo_modify tabel x\n", "did you mean 'table'");
}

TEST_F(DeckTest, ThermoTableSaysWhichStageWroteEachRowAndHasEachStepOnce) {
  const std::string path = write_file("placeholder", "") + ".table";
  run(std::string(kSample) + "thermo 500\nthermo_style custom step ea p\nthermo_modify table " +
      path + "\nconsolidate 100e3\nshear axial rate 5.0 strain 0.002\nrun 7\nrun 0\n");
  const auto table = table_of(path);
  ASSERT_GT(table.size(), 4u);
  EXPECT_EQ(table[0], (std::vector<std::string>{"step", "ea", "p", "stage"}));
  std::vector<std::string> stages;
  long previous = -1;
  for (std::size_t k = 1; k < table.size(); ++k) {
    ASSERT_EQ(table[k].size(), 4u) << "row " << k;
    const long step = std::stol(table[k][0]);
    EXPECT_GT(step, previous) << "a step is one row, in order";
    previous = step;
    if (stages.empty() || stages.back() != table[k][3]) stages.push_back(table[k][3]);
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"consolidate", "shear", "run"}));
  EXPECT_EQ(previous, sim().step());  // the last step of the last run (run 0 adds none)
}

TEST_F(DeckTest, ThermoTableKeepsItsColumnsWhenThermoStyleChanges) {
  const std::string path = write_file("placeholder", "") + ".table";
  run(std::string(kSample) + "thermo 5\nthermo_style custom step ke\nthermo_modify table " + path +
      "\nrun 10\nthermo_style custom step time ke ncontacts\nrun 10\n");
  const auto table = table_of(path);
  ASSERT_EQ(table.size(), 1u + 5u);                         // steps 0, 5, 10, 15, 20
  for (const auto& row : table) EXPECT_EQ(row.size(), 3u);  // step ke stage: never ragged
  // Named by the deck line of the second thermo_style.
  const std::string deck = std::string(kSample) + "thermo 5\n";
  const long line = std::count(deck.begin(), deck.end(), '\n') + 4;
  EXPECT_NE(output().find("WARNING: test.in:" + std::to_string(line) +
                          ": thermo_style: the thermo table " + path + " keeps its columns"),
            std::string::npos)
      << output();
  EXPECT_NE(output().find("ncontacts"), std::string::npos);  // the screen has the new columns
}

TEST_F(DeckTest, ThermoRowsReachTheLogAndTheTableAsTheyAreWritten) {
  const std::string table = write_file("placeholder", "") + ".table";
  const std::string logfile = write_file("run.log", "");
  log().open_file(logfile);
  run(std::string(kSample) + "thermo 5\nthermo_style custom step ke\nthermo_modify table " + table +
      "\n");
  auto* probe = new DiskProbe(table, logfile);
  sim().add_writer(std::unique_ptr<polydem::Writer>(probe));
  run("run 20\n");
  EXPECT_EQ(probe->table_lines, 1u + 3u);  // header, steps 0, 5, 10
  EXPECT_GE(probe->log_lines, 4u);         // ... and in the log: header, rows 0, 5, 10
  const std::size_t log_before = lines_in(logfile);
  probe->at_step = 30;
  run("thermo_modify flush no\nrun 20\n");
  EXPECT_EQ(probe->log_lines, log_before) << "flush no leaves the rows in the buffer";
  expect_error("thermo_modify flush sometimes\n", "expected yes or no for 'flush'");
}

TEST_F(DeckTest, ThermoModifyFormatChangesTheScreenColumnsAsInLammps) {
  run(std::string(kSample) +
      "thermo_style custom step time ke\n"
      "thermo_modify format float %10.3e format 1 %6d\nrun 0\n");
  EXPECT_NE(output().find("     0  0.000e+00  0.000e+00"), std::string::npos) << output();
  clear_output();
  run("thermo_modify format line \"%d %.2f %g\" format ke %8.1f\nrun 0\n");
  EXPECT_NE(output().find("     0 0.00      0.0"), std::string::npos) << output();
  clear_output();
  run("thermo_modify format none\nrun 0\n");
  EXPECT_NE(output().find("         0              0              0"), std::string::npos)
      << output();
  expect_error("thermo_modify format float %s\n", "conversion '%s' is not one of");
  expect_error("thermo_modify format float %n\n", "conversion '%n' is not one of");
  expect_error("thermo_modify format float \"%g%g\"\n", "exactly one conversion");
  expect_error("thermo_modify format int %g\n", "must be an integer format");
  expect_error("thermo_modify format 9 %g\n", "thermo_style has 3 columns");
  expect_error("thermo_modify format kee %g\n", "did you mean 'ke'");
  expect_error("thermo_modify format float %999g\n", "width or precision above 64");
}

// A format that does not fit its column is an error when the run starts, not a rounded value.
TEST_F(DeckTest, ThermoModifyRefusesAnIntegerFormatForARealColumn) {
  run(std::string(kSample) + "thermo_style custom step p ke e\n");
  expect_error("thermo_modify format line \"%g %d %d %d\"\nrun 0\n",
               "run: thermo column 2 \\(p\\) holds real numbers: its format '%d' is an integer "
               "format, which would round them");
  run("thermo_modify format none\n");
  expect_error("thermo_modify format ke %5d\nrun 0\n", "thermo column 3 \\(ke\\)");
  run("thermo_modify format none\n");
  expect_error("thermo_modify format 4 %i\nrun 0\n", "thermo column 4 \\(e\\)");
  run("thermo_modify format none\n");
  expect_error("thermo_modify format line \"%d %g %g %g %g\"\nrun 0\n",
               "format line has 5 formats for the 4 columns");
  run("thermo_modify format none format line \"%8d %.3f %.3e %.2f\"\nrun 0\n");  // fits
}

TEST_F(DeckTest, ThermoPrintsZeroStressesAsZeroNotMinusZero) {
  // Particles apart from each other and from the walls: every stress is a sum of nothing,
  // multiplied by -1/(A t): -0 in floating point.
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
      "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
      "walls box 0 0.02 0 0.02\n"
      "create_particles single sq 0.01 0.01\n"
      "thermo_style custom step sxx syy sxy p q\nrun 0\n");
  std::istringstream lines(output());
  int rows = 0;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    if (row.size() != 6 || row[0] != "0") continue;
    ++rows;
    for (const std::string& w : row) EXPECT_EQ(w, "0") << line;
  }
  EXPECT_EQ(rows, 1) << output();
}

TEST_F(DeckTest, ThermoTableRefusesTheDeckBeingReadAndTheLogFile) {
  const std::string deck = write_file("d.in", "");
  std::ofstream(deck) << "thermo_modify table " << deck << "\n";
  try {
    interpreter().run_file(deck);
    ADD_FAILURE() << "expected an error";
  } catch (const polydem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("the thermo table '" + deck + "' is the deck being read"),
              std::string::npos)
        << e.what();
  }
  std::ifstream in(deck);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "thermo_modify table " + deck) << "the deck is intact";
  const std::string logfile = write_file("x.log", "");
  log().open_file(logfile);
  expect_error("thermo_modify table " + logfile + "\n", "is the log file");
}
