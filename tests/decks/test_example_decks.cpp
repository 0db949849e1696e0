// The example decks, run unchanged by the built executable from a copy of examples/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "run_polydem.hpp"

using polydem_test::lines_of;
using polydem_test::read_text;
using polydem_test::run_polydem;
using polydem_test::scratch_directory;

namespace {

namespace fs = std::filesystem;

// Copies examples/<folder> into dir/<folder> (decks refer to ../biaxial/shapes.in etc.).
void copy_example(const std::string& folder, const fs::path& dir) {
  fs::copy(fs::path(POLYDEM_SOURCE_DIR) / "examples" / folder, dir / folder,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

// Rows of the thermo output: lines that are only numbers, with `columns` of them.
std::vector<std::vector<double>> thermo_rows(const std::string& screen, std::size_t columns) {
  std::vector<std::vector<double>> rows;
  for (const std::string& line : lines_of(screen)) {
    std::istringstream words(line);
    std::vector<double> values;
    double v;
    while (words >> v) values.push_back(v);
    if (words.eof() && values.size() == columns) rows.push_back(values);
  }
  return rows;
}

void expect_clean_exit(const polydem_test::ProcessResult& r) {
  EXPECT_FALSE(r.signaled) << "killed by signal " << r.signal;
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_EQ(r.err, "");
}

}  // namespace

TEST(ExampleDecks, CollisionConservesKineticEnergyAndMomentum) {
  const fs::path dir = scratch_directory();
  copy_example("collision", dir);
  const auto r = run_polydem({"-in", "in.collision", "-log", "none"}, dir / "collision");
  expect_clean_exit(r);
  // step time ke px py ncontacts
  const auto rows = thermo_rows(r.out, 6);
  ASSERT_GT(rows.size(), 50u);
  const double ke0 = rows.front()[2];
  EXPECT_NEAR(ke0, 2 * 0.5 * 7800 * 4e-6 * 1.0, 1e-9);  // two 2 mm squares at 1 m/s
  EXPECT_NEAR(rows.back()[2] / ke0, 1.0, 0.01);
  EXPECT_EQ(rows.back()[5], 0.0) << "the squares must have separated";
  for (const auto& row : rows) {
    EXPECT_LT(std::fabs(row[3]), 1e-12);
    EXPECT_LT(std::fabs(row[4]), 1e-12);
  }
  // The deck's rows (every 200 steps) are too far apart to catch the 40-step contact: the same
  // deck with a row every 5 steps must show the squares touching, with kinetic energy stored
  // in the springs during the contact.
  std::string deck = read_text(dir / "collision" / "in.collision");
  const auto at = deck.find("thermo       200");
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, 16, "thermo 5");
  std::ofstream(dir / "collision" / "in.fine") << deck;
  const auto fine = run_polydem({"-in", "in.fine", "-log", "none"}, dir / "collision");
  expect_clean_exit(fine);
  double ke_min = ke0;
  bool touched = false;
  for (const auto& row : thermo_rows(fine.out, 6)) {
    touched = touched || row[5] > 0;
    ke_min = std::min(ke_min, row[2]);
  }
  EXPECT_TRUE(touched) << "the squares must have met";
  EXPECT_LT(ke_min, 0.5 * ke0);
}

TEST(ExampleDecks, BadKeywordStopsWithFileLineCommandAndWord) {
  const fs::path dir = scratch_directory();
  copy_example("errors", dir);
  const auto r = run_polydem({"-in", "in.bad_keyword", "-log", "none"}, dir / "errors");
  EXPECT_FALSE(r.signaled);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("ERROR: in.bad_keyword:6: shear: unknown keyword 'strian'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("never reached"), std::string::npos);
}

TEST(ExampleDecks, QuickstartRunsABiaxialTestAndWritesItsFiles) {
  const fs::path dir = scratch_directory();
  copy_example("quickstart", dir);
  copy_example("biaxial", dir);
  const fs::path run_dir = dir / "quickstart";
  const auto r = run_polydem({"-in", "in.quickstart"}, run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find("end of the test: q/p = "), std::string::npos);
  EXPECT_TRUE(fs::exists(run_dir / "out/dense.h5"));
  EXPECT_TRUE(fs::exists(run_dir / "out/quickstart.pvd"));
  EXPECT_TRUE(fs::exists(run_dir / "out/quickstart_0000000000.vtp"));
  const auto table = lines_of(read_text(run_dir / "out/quickstart_thermo.txt"));
  ASSERT_GT(table.size(), 3u);
  EXPECT_NE(table.front().find("ea"), std::string::npos);
  // step time ea ev e p q s1 s3 cn ufr: at the end of the shear ea = 0.10, q > 0, s3 = pc.
  const auto rows = thermo_rows(r.out, 11);
  ASSERT_FALSE(rows.empty());
  const auto& last = rows.back();
  EXPECT_NEAR(last[2], 0.10, 1e-3);
  EXPECT_GT(last[6], 0.0);
}

TEST(ExampleDecks, CylinderDeckDoesNotRunYetStopsCleanlyAndIsNotListedAsRunning) {
  const std::string readme = read_text(fs::path(POLYDEM_SOURCE_DIR) / "README.md");
  EXPECT_NE(readme.find("`biaxial/in.cylinder` does not run yet"), std::string::npos);
  const fs::path dir = scratch_directory();
  copy_example("biaxial", dir);
  // The restart it reads: a few grains, enough to reach the deck's own lines.
  std::ofstream(dir / "biaxial" / "in.small")
      << "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
         "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
         "walls box 0 0.008 0 0.008\n"
         "create_particles random 6 shapes sq material m seed 3\n"
         "write_restart out/dense_200e3.h5\n";
  expect_clean_exit(run_polydem({"-in", "in.small", "-log", "none"}, dir / "biaxial"));
  const auto r = run_polydem({"-in", "in.cylinder", "-log", "none"}, dir / "biaxial");
  EXPECT_FALSE(r.signaled);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("ERROR: in.cylinder:7: thermo_style: unknown thermo keyword 'npores'"),
            std::string::npos)
      << r.err;
}
