// The study's decks (examples/biaxial, copies of the reference decks) run unchanged end to end:
// 1000 polygons, consolidation to 200 kPa and shearing to 40% axial strain. Each takes minutes,
// so the suite carries the ctest label `validation` (ctest -L validation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "run_polydem.hpp"

using polydem_test::lines_of;
using polydem_test::run_polydem;
using polydem_test::scratch_directory;

namespace {

namespace fs = std::filesystem;

struct Column {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return rows[row][static_cast<std::size_t>(it - names.begin())];
  }
};

// The thermo rows of the last run whose header starts with "step time ea".
Column last_shear_thermo(const std::string& screen) {
  Column table;
  for (const std::string& line : lines_of(screen)) {
    std::istringstream words(line);
    std::vector<std::string> tokens;
    for (std::string w; words >> w;) tokens.push_back(w);
    if (tokens.size() > 2 && tokens[0] == "step" && tokens[2] == "ea") {
      table.names = tokens;
      table.rows.clear();
      continue;
    }
    if (table.names.empty() || tokens.size() != table.names.size()) continue;
    std::vector<double> values;
    for (const auto& t : tokens) {
      char* end = nullptr;
      values.push_back(std::strtod(t.c_str(), &end));
      if (*end) values.clear();
      if (values.empty()) break;
    }
    if (values.size() == table.names.size()) table.rows.push_back(values);
  }
  return table;
}

fs::path study_directory() {
  const fs::path dir = scratch_directory();
  fs::copy(fs::path(POLYDEM_SOURCE_DIR) / "examples" / "biaxial", dir,
           fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  return dir;
}

}  // namespace

TEST(StudyDeckValidation, DenseDrainedContractsThenDilatesAndPeaks_ThenConstantVolumeHoldsArea) {
  const fs::path dir = study_directory();
  const auto drained = run_polydem({"-in", "in.drained", "-log", "drained.log"}, dir);
  ASSERT_EQ(drained.exit_code, 0) << drained.err;
  const Column d = last_shear_thermo(drained.out);
  ASSERT_GT(d.rows.size(), 10u);
  const std::size_t last = d.rows.size() - 1;
  EXPECT_NEAR(d.at(last, "ea"), 0.40, 0.01);
  double ev_max = -1.0, q_peak = 0.0;
  for (std::size_t k = 0; k < d.rows.size(); ++k) {
    ev_max = std::max(ev_max, d.at(k, "ev"));
    q_peak = std::max(q_peak, d.at(k, "q"));
    EXPECT_NEAR(d.at(k, "s3"), 200e3, 0.1 * 200e3) << "row " << k;
  }
  EXPECT_GT(ev_max, 0.0) << "initial contraction";
  EXPECT_LT(d.at(last, "ev"), ev_max - 0.01) << "dilation after it";
  EXPECT_GT(q_peak, 1.05 * d.at(last, "q")) << "a peak of q before the critical state";

  ASSERT_TRUE(fs::exists(dir / "out" / "dense_200e3.h5"));
  const auto undrained = run_polydem({"-in", "in.constant_volume", "-log", "cv.log"}, dir);
  ASSERT_EQ(undrained.exit_code, 0) << undrained.err;
  const Column u = last_shear_thermo(undrained.out);
  ASSERT_GT(u.rows.size(), 10u);
  for (std::size_t k = 0; k < u.rows.size(); ++k) EXPECT_LT(std::fabs(u.at(k, "ev")), 1e-6);
  EXPECT_NEAR(u.at(u.rows.size() - 1, "ea"), 0.40, 0.01);
}

TEST(StudyDeckValidation, LooseDrainedContracts) {
  const fs::path dir = study_directory();
  const auto r = run_polydem({"-in", "in.loose_drained", "-log", "loose.log"}, dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Column d = last_shear_thermo(r.out);
  ASSERT_GT(d.rows.size(), 10u);
  EXPECT_GT(d.at(d.rows.size() - 1, "ev"), 0.0) << "a loose sample ends contracted";
}
