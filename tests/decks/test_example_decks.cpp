// The example decks, run unchanged by the built executable from a copy of examples/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "run_polydem.hpp"

using polydem_test::lines_of;
using polydem_test::read_text;
using polydem_test::run_polydem;
using polydem_test::ScratchDirectory;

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
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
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
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("errors", dir);
  const auto r = run_polydem({"-in", "in.bad_keyword", "-log", "none"}, dir / "errors");
  EXPECT_FALSE(r.signaled);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("ERROR: in.bad_keyword:6: shear: unknown keyword 'strian'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("never reached"), std::string::npos);
}

// The restart the undrained decks read, out/dense_200e3.h5: a small dense sample (120 grains),
// consolidated as in.drained does.
static void make_small_dense_sample(const fs::path& run_dir) {
  std::ofstream(run_dir / "in.small")
      << "include shapes.in\n"
         "material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n"
         "contact linear damping local 0.7\n"
         "walls box 0 0.025 0 0.05 friction 0.0\n"
         "create_particles random 120 shapes A10 A08 A06 B10 B08 B06 C10 C08 C06 "
         "material sand seed 7\n"
         "timestep auto 0.1\n"
         "consolidate 200e3 friction 0.0 hold 1000\n"
         "write_restart out/dense_200e3.h5\n";
  expect_clean_exit(run_polydem({"-in", "in.small", "-log", "none"}, run_dir));
}

TEST(ExampleDecks, QuickstartRunsABiaxialTestAndWritesItsFiles) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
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

TEST(ExampleDecks, CylinderDeckRunsAsWrittenOnASmallSample) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("biaxial", dir);
  const fs::path run_dir = dir / "biaxial";
  make_small_dense_sample(run_dir);
  // The deck itself, but to 1% axial strain (the deck shears to 40%).
  std::string deck = read_text(run_dir / "in.cylinder");
  const auto at = deck.find("strain 0.40");
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, 11, "strain 0.01");
  const auto thermo_at = deck.find("thermo       2000");
  ASSERT_NE(thermo_at, std::string::npos);
  deck.replace(thermo_at, 17, "thermo 500");
  std::ofstream(run_dir / "in.cylinder_short") << deck;
  const auto r = run_polydem({"-in", "in.cylinder_short", "-log", "none"}, run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find("sheared (undrained cylinder) to axial strain"), std::string::npos);
  // step time ea ev e p q u s1 s3 cn npores water
  const auto rows = thermo_rows(r.out, 13);
  ASSERT_GT(rows.size(), 5u);
  const double water0 = rows.front()[12];
  EXPECT_GT(water0, 0.0);
  bool pressure_moved = false;
  for (const auto& row : rows) {
    EXPECT_GT(row[11], 50.0) << "a pore network of some 200 pores";
    EXPECT_NEAR(row[12], water0, 1e-12 * water0) << "sealed: the water is conserved";
    EXPECT_TRUE(std::isfinite(row[7]));
    pressure_moved = pressure_moved || std::fabs(row[7]) > 1e3;
  }
  EXPECT_TRUE(pressure_moved) << "shearing a sealed sample changes its pore pressure";
  EXPECT_NEAR(rows.back()[2], 0.01, 1e-4);
  // The pores dump: a collection and its first and last snapshots.
  EXPECT_TRUE(fs::exists(run_dir / "out/cylinder_200e3_pores.pvd"));
  std::size_t snapshots = 0;
  for (const auto& entry : fs::directory_iterator(run_dir / "out"))
    if (entry.path().filename().string().rfind("cylinder_200e3_pores_", 0) == 0) ++snapshots;
  EXPECT_GE(snapshots, 2u);
}

// examples/biaxial/in.cavitation as written, but to 0.2% strain, on a small dense sample: both
// methods run in turn (the deck loops over them), each writes its table with the cavitation
// columns, and the back pressure leaves u, the excess pressure, near zero at the start.
TEST(ExampleDecks, CavitationDeckRunsBothMethodsAsWrittenOnASmallSample) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("biaxial", dir);
  const fs::path run_dir = dir / "biaxial";
  make_small_dense_sample(run_dir);
  std::string deck = read_text(run_dir / "in.cavitation");
  const auto at = deck.find("strain 0.10");
  ASSERT_NE(at, std::string::npos);
  deck.replace(at, 11, "strain 0.002");
  std::ofstream(run_dir / "in.cavitation_short") << deck;
  const auto r = run_polydem({"-in", "in.cavitation_short", "-log", "none"}, run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find("sheared (undrained constant_volume) to axial strain"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("sheared (undrained cylinder) to axial strain"), std::string::npos);
  for (const char* method : {"cv", "cyl"}) {
    const auto table =
        lines_of(read_text(run_dir / ("out/cavitation_" + std::string(method) + "_200e3.txt")));
    ASSERT_GT(table.size(), 2u) << method;
    EXPECT_NE(table.front().find("cavfrac"), std::string::npos) << method;
    EXPECT_NE(table.front().find("vapour"), std::string::npos) << method;
  }
}

namespace {
// The columns of a plain thermo table (thermo_modify table): name -> values, for the rows whose
// stage is `stage` (empty: every row).
std::map<std::string, std::vector<double>> table_columns(const fs::path& file,
                                                         const std::string& stage = "") {
  std::map<std::string, std::vector<double>> columns;
  const auto lines = lines_of(read_text(file));
  if (lines.empty()) return columns;
  std::vector<std::string> names;
  {
    std::istringstream header(lines.front());
    std::string name;
    while (header >> name) names.push_back(name);
  }
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::istringstream words(lines[k]);
    std::vector<std::string> row;
    std::string w;
    while (words >> w) row.push_back(w);
    if (row.size() != names.size()) continue;
    bool keep = stage.empty();
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c] == "stage") keep = keep || row[c] == stage;
    if (!keep) continue;
    for (std::size_t c = 0; c < names.size(); ++c)
      if (names[c] != "stage") columns[names[c]].push_back(std::stod(row[c]));
  }
  return columns;
}
}  // namespace

// examples/paths/in.k0 as written on 100 grains: the lateral walls never move (the width column
// is one number), the axial stress ends at P and the deck prints K0 = wxx / wyy below 1.
TEST(ExampleDecks, PathsK0DeckHoldsTheWidthAndPrintsK0) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("biaxial", dir);
  copy_example("paths", dir);
  const fs::path run_dir = dir / "paths";
  const auto r = run_polydem({"-in", "in.k0", "-log", "none", "-var", "n", "100"}, run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find(", s3/s1 K0 "), std::string::npos) << r.out;
  const auto at = r.out.find("K0 = ");
  ASSERT_NE(at, std::string::npos);
  const double k0 = std::stod(r.out.substr(at + 5));
  EXPECT_GT(k0, 0.1);
  EXPECT_LT(k0, 1.0);
  auto k0_rows = table_columns(run_dir / "out/k0_line.txt", "consolidate");
  const auto& width = k0_rows["width"];
  ASSERT_GT(width.size(), 3u);
  const double w_k0 = width.back();
  const auto& wyy = k0_rows["wyy"];
  EXPECT_NEAR(wyy.back() / 400e3, 1.0, 0.01);
  // The rows of the k0 stage: from its first row on, the width is the same number.
  std::size_t same = 0;
  for (std::size_t k = width.size(); k-- > 0 && width[k] == w_k0;) ++same;
  EXPECT_GT(same, 3u);
}

// examples/paths/in.constant_p to 2% on 100 grains: the walls' mean stress pb within 1% of its
// start on every row after 0.1% of strain.
TEST(ExampleDecks, PathsConstantPDeckHoldsTheMeanWallStress) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("biaxial", dir);
  copy_example("paths", dir);
  const fs::path run_dir = dir / "paths";
  const auto r = run_polydem(
      {"-in", "in.constant_p", "-log", "none", "-var", "n", "100", "-var", "strain", "0.02"},
      run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find("sheared (drained, constant_p) to axial strain"), std::string::npos);
  auto rows = table_columns(run_dir / "out/constant_p.txt", "shear");
  const auto& ea = rows["ea"];
  const auto& pb = rows["pb"];
  ASSERT_GT(ea.size(), 5u);
  const double p0 = pb.front();
  for (std::size_t k = 0; k < ea.size(); ++k)
    if (ea[k] > 0.001) EXPECT_NEAR(pb[k] / p0, 1.0, 0.01) << "row " << k << " ea " << ea[k];
  EXPECT_GE(ea.back(), 0.02);
  EXPECT_GT(rows["qb"].back(), 0.3 * p0);
}

// examples/paths/in.extension to 2% on 100 grains: ea falls to -2% with the lateral stress held,
// then the same sample in compression; both print q/p.
TEST(ExampleDecks, PathsExtensionDeckUnloadsTheAxisAndComparesWithCompression) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("biaxial", dir);
  copy_example("paths", dir);
  const fs::path run_dir = dir / "paths";
  const auto r = run_polydem(
      {"-in", "in.extension", "-log", "none", "-var", "n", "100", "-var", "strain", "0.02"},
      run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find("extension: q/p = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("compression: q/p = "), std::string::npos);
  auto ext = table_columns(run_dir / "out/extension.txt", "shear");
  ASSERT_GT(ext["ea"].size(), 3u);
  EXPECT_LE(ext["ea"].back(), -0.02);
  EXPECT_LT(ext["erate"].back(), 0.0);
  for (std::size_t k = 0; k < ext["ea"].size(); ++k)
    if (ext["ea"][k] < -0.001) EXPECT_NEAR(ext["wxx"][k] / 200e3, 1.0, 0.02);
  EXPECT_LT(ext["wyy"].back(), ext["wxx"].back()) << "the axial stress unloaded";
  auto comp = table_columns(run_dir / "out/compression.txt", "shear");
  ASSERT_FALSE(comp["ea"].empty());
  EXPECT_GE(comp["ea"].back(), 0.02);
}

// examples/paths/in.cyclic as written on 100 grains: the loose sample loaded at CSR 0.15 by
// constant volume reaches u / s3'0 = 0.95 and the deck prints the cycle count; the table's cycle
// column grows and u rises to the criterion.
TEST(ExampleDecks, PathsCyclicDeckLiquefiesTheLooseSample) {
  const ScratchDirectory scratch;
  const fs::path& dir = scratch;
  copy_example("biaxial", dir);
  copy_example("paths", dir);
  const fs::path run_dir = dir / "paths";
  const auto r = run_polydem({"-in", "in.cyclic", "-log", "none", "-var", "n", "100"}, run_dir);
  expect_clean_exit(r);
  EXPECT_NE(r.out.find("; liquefied (u / s3'0 >= 0.95) at cycle "), std::string::npos) << r.out;
  const auto at = r.out.find("cycles to liquefaction: ");
  ASSERT_NE(at, std::string::npos);
  const double cycles = std::stod(r.out.substr(at + 24));
  EXPECT_GT(cycles, 0.0);
  EXPECT_LT(cycles, 20.0);
  auto rows = table_columns(run_dir / "out/cyclic.txt", "cyclic");
  ASSERT_GT(rows["cycle"].size(), 5u);
  for (std::size_t k = 1; k < rows["cycle"].size(); ++k)
    EXPECT_GT(rows["cycle"][k], rows["cycle"][k - 1]);
  EXPECT_GE(rows["u"].back(), 0.95 * rows["wxx"].front());
}
