// Every state a deck can reach is one a restart file holds and gives back: after every command of
// the run fuzzer's corpus (tests/fuzz/corpus_run/*.in, each line run on its own so that a line
// that fails does not end the deck), the state is written, read into a new simulation and
// written again, and the two files are the same bytes (after a command that failed, write_restart
// may refuse a broken state instead). A checkpoint written on the last step of
// a shear (drained, constant volume, cylinder) is the state the run leaves, byte for byte, and a
// deck continues from it as from that state. A restart image that polydem's reader would refuse
// is never written over a good file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fixture.hpp"
#include "io/restart.hpp"
#include "sim/pore_pressure.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

std::vector<fs::path> corpus_decks() {
  std::vector<fs::path> decks;
  for (const auto& entry :
       fs::directory_iterator(fs::path(POLYDEM_SOURCE_DIR) / "tests/fuzz/corpus_run"))
    decks.push_back(entry.path());
  std::sort(decks.begin(), decks.end());
  return decks;
}

// The test's working directory is a scratch folder (the corpus names its files without one).
class RestartRoundTrip : public DeckTest {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("polydem_round_trip_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    previous_ = fs::current_path();
    fs::current_path(folder_);
    log().set_screen(false);
  }
  void TearDown() override {
    fs::current_path(previous_);
    if (!HasFailure()) fs::remove_all(folder_);
  }

  // The state now, written, read back and written again: the same bytes. Returns a message
  // (empty when it held).
  std::string round_trip() {
    try {
      polydem::write_restart(sim(), "round.h5");
      polydem::Simulation back(log());
      polydem::read_restart(back, "round.h5");
      polydem::write_restart(back, "again.h5");
    } catch (const polydem::Error& error) {
      return error.what();
    }
    return read_bytes("round.h5") == read_bytes("again.h5") ? "" : "the files differ";
  }

  fs::path folder_, previous_;
};

}  // namespace

TEST_F(RestartRoundTrip, TheStateAfterEveryCommandOfTheRunCorpusReadsBackAsTheSameFile) {
  const std::vector<fs::path> decks = corpus_decks();
  ASSERT_GE(decks.size(), 10u);
  for (const fs::path& deck : decks) {
    run("clear\n");
    std::istringstream lines(read_bytes(deck));
    int number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++number;
      bool failed = false;
      try {
        run(line + "\n");
      } catch (const polydem::Error&) {
        failed = true;  // the corpus has refused commands and runs that blow up
      }
      const std::string trip = round_trip();
      const std::string where =
          deck.filename().string() + ":" + std::to_string(number) + ": " + line;
      // After a command that failed the state may be broken (a blown-up run leaves non-finite
      // positions): write_restart then refuses it, and never writes a file that is refused.
      if (failed && trip.find("is not written: polydem's reader would refuse") != std::string::npos)
        continue;
      EXPECT_EQ(trip, "") << where;
    }
  }
}

namespace {

const char* const kConsolidated =
    "shape sq vertices 0 0 2 0 2 2 0 2 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "contact linear damping local 0.7\n"
    "walls box 0 0.008 0 0.008\n"
    "create_particles random 6 shapes sq material m seed 3\n"
    "timestep auto 0.1\n";

}  // namespace

// `restart 1` writes a checkpoint on every step, so the last one is that of the step that ends
// the shear; it must be the state write_restart saves after the run, and `shear resume strain`
// from it must give what it gives from that state.
TEST_F(RestartRoundTrip, ACheckpointOnTheLastStepOfAShearIsTheStateTheRunLeavesAndResumes) {
  const struct {
    const char* drainage;
    const char* consolidate;
  } modes[] = {{"drained", "consolidate 100e3\n"},
               {"undrained constant_volume", "consolidate 100e3\n"},
               {"undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50",
                "consolidate 100e3\n"},
               {"undrained cylinder kw 2.2e8 viscosity 1e-3 diameter 450e-6 u0 10e3 remesh 50 "
                "pipes throat",
                "consolidate 100e3\n"}};
  for (const auto& mode : modes) {
    SCOPED_TRACE(mode.drainage);
    run(std::string("clear\n") + kConsolidated + mode.consolidate + mode.drainage + "\n" +
        "restart 1 ck.h5\nshear axial rate 5.0 strain 0.002\nrestart 0\nwrite_restart after.h5\n");
    EXPECT_FALSE(sim().lab().shearing);
    ASSERT_GT(sim().lab().shear_end_height, 0.0);
    EXPECT_EQ(read_bytes("ck.h5"), read_bytes("after.h5"));
    // Continued from the checkpoint and from the state in memory: the same end state.
    run("shear resume strain 0.003\nwrite_restart direct.h5\n");
    run("clear\nread_restart ck.h5\n");
    // The pipe model travels with the laboratory's water and with the network's.
    const bool throat = std::string(mode.drainage).find("throat") != std::string::npos;
    const auto model = throat ? polydem::PipeModel::kThroat : polydem::PipeModel::kUniform;
    EXPECT_EQ(sim().lab().cylinder.pipes, model);
    if (const auto* water = sim().find_force<polydem::PorePressure>())
      EXPECT_EQ(water->network().settings().pipes, model);
    run("shear resume strain 0.003\nwrite_restart resumed.h5\n");
    EXPECT_EQ(read_bytes("resumed.h5"), read_bytes("direct.h5"));
  }
}

TEST_F(RestartRoundTrip, ARestartImageTheReaderRefusesNeverReplacesAGoodFile) {
  run(std::string(kConsolidated) + "run 5\nwrite_restart good.h5\n");
  const std::string good = read_bytes("good.h5");
  // A section whose writer breaks its reader's rule (as the shear's end record did on the
  // shear's last step): the image is read back before it goes to disk.
  std::vector<polydem::RestartSection> sections = polydem::restart_sections();
  polydem::RestartSection broken;
  broken.name = "broken";
  broken.required = false;
  broken.write = [](const polydem::Simulation&, const polydem::RestartGroup& g) {
    g.set_double("count", -1.0);
  };
  broken.read = [](const polydem::RestartGroup& g) -> polydem::RestartInstall {
    if (g.get_double("count") < 0.0) g.fail("count", "must not be negative");
    return {};
  };
  sections.push_back(broken);
  try {
    polydem::write_restart(sim(), "good.h5", sections);
    FAIL() << "expected an error";
  } catch (const polydem::Error& error) {
    EXPECT_NE(std::string(error.what())
                  .find("restart file 'good.h5' is not written: polydem's reader would refuse "
                        "the state it holds"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("/broken/count: must not be negative"),
              std::string::npos)
        << error.what();
  }
  EXPECT_EQ(read_bytes("good.h5"), good);
  for (const auto& entry : fs::directory_iterator("."))
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}
