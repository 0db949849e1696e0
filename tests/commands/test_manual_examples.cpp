// Every Examples block of every manual page runs through the interpreter, the way LAMMPS keeps
// its examples honest: an example with a typo, a keyword the command does not take, a variable
// it does not define or a file it cannot find fails here, naming the page and the line. Each
// block runs as a deck of its own, in a fresh engine and a scratch directory, after a small
// set-up (a six-grain sample in a box, the variables and files the examples refer to); a page
// whose examples need more (a restart to read, a dump to stop) has its own set-up below.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "script/interpreter.hpp"
#include "script/manual.hpp"
#include "script/registry.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace {

namespace fs = std::filesystem;

// What every block finds: variables of the examples, the study's shapes, a square, materials,
// walls and six grains in them. The grains are 2 cm squares, so that the time step is large
// (about 2e-5 s) and the examples' 40% shears take some 20,000 steps of six grains.
const char* const kSetUp =
    "variable pc   index 200e3\n"
    "variable seed index 7\n"
    "variable a    equal 2.5\n"
    "variable b    equal v_a*4\n"
    "variable p    index 100e3 200e3\n"
    "variable r    index 1 2\n"
    "variable c    loop 2\n"
    "variable q    equal q\n"
    "units si\n"
    "include shapes.in\n"
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-2\n"
    "material grain density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "material steel density 7800 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.08 0 0.08\n"
    "create_particles random 6 shapes sq material grain seed 3\n"
    "timestep auto 0.1\n"
    "thermo 0\n";

// Pages whose examples need another set-up than kSetUp, or more.
const std::map<std::string, std::string>& page_set_ups() {
  static const std::map<std::string, std::string> set_ups = {
      // Particles are created by the examples themselves, in a box that holds 1000.
      {"create_particles",
       "include shapes.in\nshape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
       "material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n"
       "material steel density 7800 kn 1e8 ks 5e7 friction 0.5\n"
       "walls box -0.1 0.1 -0.1 0.1\n"},
      // The thickness is set before any particle exists.
      {"thickness", "units si\n"},
      // The variables that the examples step.
      {"next",
       "variable p index 1 2\nvariable r index a b\nvariable c index 1 2\n"
       "variable m uloop 4\nvariable pc universe 200e3 400e3 800e3 1600e3\n"},
      // The examples' boxes, whatever particles the default set-up would have put outside them.
      {"walls", "units si\n"},
      {"read_restart", std::string(kSetUp) +
                           "write_restart out/dense_200e3.h5\nwrite_restart out/checkpoint.*.h5\n"},
      // A checkpoint written during a shear, for `shear resume`, and the state after it ended,
      // for `shear resume strain S`.
      {"shear", std::string(kSetUp) + "consolidate 200e3\nrestart 50 out/ck_*.h5\n" +
                    "shear axial rate 1.0 strain 0.004\nrestart 0\n" +
                    "write_restart out/dense_sheared.h5\n"},
      {"undump", std::string(kSetUp) + "dump snap particles 1000 out/snap\n"},
      // The checkpoint a resume deck reads.
      {"dump", std::string(kSetUp) + "write_restart out/ck.h5\n"},
      {"write_dump", std::string(kSetUp) + "dump snap particles 1000 out/snap\n"},
  };
  return set_ups;
}

// The lines inside the code fences of the page's "## Examples" section.
std::string examples_of(const std::string& page) {
  std::istringstream lines(page);
  std::string block;
  bool in_section = false, in_fence = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("## ", 0) == 0) {
      in_section = line == "## Examples";
      continue;
    }
    if (!in_section) continue;
    if (line.rfind("```", 0) == 0) {
      in_fence = !in_fence;
      continue;
    }
    if (in_fence) block += line + "\n";
  }
  return block;
}

// The working directory of one page: the files the examples include or jump to.
class PageDirectory {
public:
  explicit PageDirectory(const std::string& page)
      : path_(fs::temp_directory_path() /
              ("polydem_manual_" + page + "_" + std::to_string(::getpid()))),
        previous_(fs::current_path()) {
    fs::remove_all(path_);
    fs::create_directories(path_ / "out");
    const fs::path source = POLYDEM_SOURCE_DIR;
    fs::copy_file(source / "examples/biaxial/shapes.in", path_ / "shapes.in");
    fs::copy_file(source / "examples/language/language_included.in",
                  path_ / "language_included.in");
    std::ofstream(path_ / "setup.in") << "units si\n";
    std::ofstream(path_ / "in.next_stage") << "label start\nprint \"the next stage\"\n";
    fs::current_path(path_);
  }
  ~PageDirectory() {
    std::error_code ignored;
    fs::current_path(previous_, ignored);
    fs::remove_all(path_, ignored);
  }
  PageDirectory(const PageDirectory&) = delete;
  PageDirectory& operator=(const PageDirectory&) = delete;

private:
  fs::path path_;
  fs::path previous_;
};

class ManualExamples : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(ManualExamples, RunAsWritten) {
  const std::string page = GetParam();
  const std::optional<std::string> text = polydem::script::manual_page(page);
  ASSERT_TRUE(text.has_value());
  const std::string examples = examples_of(*text);
  ASSERT_FALSE(examples.empty()) << page << ".md has no Examples block";

  PageDirectory directory(page);
  polydem::Log log;
  log.set_screen(false);
  polydem::script::Registry registry;
  polydem::script::register_all_commands(registry);
  polydem::Simulation sim(log);
  polydem::script::Interpreter interpreter(registry, sim, log);
  const auto custom = page_set_ups().find(page);
  const std::string set_up = custom != page_set_ups().end() ? custom->second : kSetUp;
  try {
    interpreter.run_text(set_up, "set-up");
  } catch (const polydem::Error& error) {
    FAIL() << "the set-up of " << page << ".md failed: " << error.what();
  }
  try {
    interpreter.run_text(examples, page + ".md Examples");
  } catch (const polydem::Error& error) {
    ADD_FAILURE() << error.what() << "\n(line numbers count the lines inside the code fences)";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryPage, ManualExamples,
                         ::testing::ValuesIn(polydem::script::manual_page_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// ---------------------------------------------------------------- what the pages say

namespace {

std::string read_source(const fs::path& relative) {
  std::ifstream file(fs::path(POLYDEM_SOURCE_DIR) / relative);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

std::vector<fs::path> manual_files() {
  std::vector<fs::path> files;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(POLYDEM_SOURCE_DIR) / "manual"))
    if (entry.path().extension() == ".md") files.push_back(entry.path());
  return files;
}

}  // namespace

TEST(ManualText, EveryLinkAndEveryPageNamedExists) {
  // Markdown links [text](target) and words such as PHYSICS.md: a page may only send the
  // reader to a file that is in the repository.
  const std::regex link(R"(\]\(([^)#\s]+)[^)]*\))");
  const std::regex page_name(R"(([A-Za-z0-9_./-]+\.md)\b)");
  for (const fs::path& file : manual_files()) {
    const std::string text = read_source(fs::relative(file, POLYDEM_SOURCE_DIR));
    for (auto m = std::sregex_iterator(text.begin(), text.end(), link); m != std::sregex_iterator();
         ++m) {
      const std::string target = (*m)[1];
      if (target.rfind("http", 0) == 0) continue;
      EXPECT_TRUE(fs::exists(file.parent_path() / target)) << file << " links to " << target;
    }
    for (auto m = std::sregex_iterator(text.begin(), text.end(), page_name);
         m != std::sregex_iterator(); ++m) {
      const std::string name = (*m)[1];
      // A study's report (tools/report.py) is a page a run writes, not one of the repository.
      if (fs::path(name).filename() == "report.md") continue;
      const fs::path source = POLYDEM_SOURCE_DIR;
      EXPECT_TRUE(fs::exists(file.parent_path() / name) || fs::exists(source / name) ||
                  fs::exists(source / "manual" / name) ||
                  fs::exists(source / "manual" / "commands" / name))
          << file << " names " << name << ", which is not in the repository";
    }
  }
}

TEST(ManualText, TheAreaLawStiffnessHasOneUnitEverywhere) {
  // Fn = kn * A with A the overlap area (m^2): kn is in N/m^2 (src/physics/contact_law.cpp).
  const std::regex area_unit(R"(N/m\^(\d) (for|with) (the )?(`normal area`|area law))");
  int found = 0;
  for (const fs::path& file : manual_files()) {
    const std::string text = read_source(fs::relative(file, POLYDEM_SOURCE_DIR));
    for (auto m = std::sregex_iterator(text.begin(), text.end(), area_unit);
         m != std::sregex_iterator(); ++m, ++found)
      EXPECT_EQ((*m)[1], "2") << file << ": " << m->str();
  }
  EXPECT_GE(found, 2);  // material.md, walls.md (and formats.md)
}

TEST(ManualText, FormatsDefinesTheShapeSizesOfTheRestart) {
  const std::string formats = read_source("manual/formats.md");
  EXPECT_NE(formats.find("`radius` (S; m: the bounding radius"), std::string::npos);
  EXPECT_NE(formats.find("`min_width` (S; m: the smallest width"), std::string::npos);
}

TEST(ManualText, RunSaysTheWallsStayWhereTheyAreAndTheyDo) {
  const std::optional<std::string> page = polydem::script::manual_page("run");
  ASSERT_TRUE(page.has_value());
  EXPECT_NE(page->find("The walls stay where they are"), std::string::npos);
  polydem::Log log;
  log.set_screen(false);
  polydem::script::Registry registry;
  polydem::script::register_all_commands(registry);
  polydem::Simulation sim(log);
  polydem::script::Interpreter interpreter(registry, sim, log);
  PageDirectory directory("run_walls");
  interpreter.run_text(std::string(kSetUp) + "consolidate 100e3\n", "set-up");
  const auto walls = sim.walls().position;
  interpreter.run_text("run 500\n", "run");
  EXPECT_EQ(sim.walls().position, walls);
}
