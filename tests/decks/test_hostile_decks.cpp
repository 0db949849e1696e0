// Decks that used to crash, hang or run on with nonsense, run as a user runs them: each ends
// in a clean "ERROR: FILE:LINE: ..." with exit 1, or, where the deck is legitimate (particles
// far apart), runs to the end; never a signal.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <regex>

#include "run_polydem.hpp"

using polydem_test::ProcessResult;
using polydem_test::run_polydem;
using polydem_test::ScratchDirectory;

namespace {

ProcessResult run_deck_text(const std::string& deck) {
  ScratchDirectory dir;
  std::ofstream(dir / "in.deck", std::ios::binary) << deck;
  return run_polydem({"-in", "in.deck", "-log", "none"}, dir);
}

void expect_error(const ProcessResult& result, const std::string& message_regex) {
  EXPECT_FALSE(result.signaled) << "killed by signal " << result.signal;
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_TRUE(std::regex_match(result.err, std::regex("ERROR: " + message_regex + "\n")))
      << "stderr: " << result.err;
}

void expect_success(const ProcessResult& result) {
  EXPECT_FALSE(result.signaled) << "killed by signal " << result.signal;
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

std::string squares(double side) {
  const std::string h = std::to_string(0.5 * side);
  return "shape sq vertices -" + h + " -" + h + " " + h + " -" + h + " " + h + " " + h + " -" + h +
         " " + h + "\nmaterial sand density 2650 kn 2e8 ks 1e8 friction 0.5\n";
}

}  // namespace

TEST(HostileDecks, ParticlesFarApartRelativeToTheirSizeRun) {
  // Before: segmentation faults in the neighbour grid (a cell index beyond int).
  expect_success(run_deck_text(squares(1e-3) + "create_particles single sq 0 0\n"
                                               "create_particles single sq 5e6 0\n"
                                               "run 10\n"));
  expect_success(
      run_deck_text("shape sq vertices -5e-10 -5e-10 5e-10 -5e-10 5e-10 5e-10 -5e-10 "
                    "5e-10\nmaterial sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
                    "create_particles single sq 0 0\n"
                    "create_particles single sq 10 0\n"
                    "run 10\n"));
}

TEST(HostileDecks, MicrometreSquaresFarApartRunFast) {
  // Before: 4 GB and 17 s for 5 cm along both axes (a dense grid of 2^30 cells), and
  // std::bad_alloc for 10 cm.
  const auto start = std::chrono::steady_clock::now();
  expect_success(
      run_deck_text("shape sq vertices -5e-7 -5e-7 5e-7 -5e-7 5e-7 5e-7 -5e-7 5e-7\n"
                    "material sand density 2650 kn 2e8 ks 1e8 friction 0.5\n"
                    "create_particles single sq 0 0\n"
                    "create_particles single sq 0.05 0.05\n"
                    "run 10\n"));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(HostileDecks, ShearThatWouldCrossTheWallsInOneStepIsRefused) {
  expect_error(
      run_deck_text(squares(1e-3) + "walls box 0 0.01 0 0.01\n"
                                    "create_particles random 20 shapes sq material sand seed 1\n"
                                    "shear axial rate 1e9 strain 0.5 sigma3 1e5\n"),
      R"(in\.deck:5: shear: the rate 1e\+09 /s moves a wall .*)");
}

TEST(HostileDecks, CylinderShearInAnAlmostEmptyBoxIsRefused) {
  // Before: a fuzzed deck (tests/fuzz/corpus_run/long_walls.in) ran out of time making 5e8
  // wall points for the pore network of a box 800 km by 1 cm with 15 grains.
  const auto start = std::chrono::steady_clock::now();
  expect_error(
      run_deck_text(squares(1e-3) + "walls box 0 0.008e8 0 0.01\n"
                                    "create_particles random 15 shapes sq material sand seed 1\n"
                                    "undrained cylinder kw 2.2e9 viscosity 1e-3 diameter 450e-6 "
                                    "u0 10e3\n"
                                    "shear axial rate 10 strain 0.01\n"),
      R"(in\.deck:6: shear: the pore network would need 7.09e\+08 points along a wall .*)");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(HostileDecks, HugeTimeStepIsNamedInTheBlowUpMessage) {
  expect_error(
      run_deck_text(squares(1e-3) + "walls box 0 0.01 0 0.01\n"
                                    "create_particles random 20 shapes sq material sand seed 1\n"
                                    "timestep 1e300\n"
                                    "run 1\n"),
      R"(in\.deck:6: run: step 1: particle \d+ moved too far in one step \(.*\): the run )"
      R"(is unstable: the time step 1e\+300 s is .* times the critical estimate .* s; )"
      R"(reduce the time step)");
}

TEST(HostileDecks, IncludeOfDevZeroStopsAtOnce) {
  // Before: the include grew to 3 GB (the line limit applied only after reading); then it
  // stopped at the first NUL byte; now a device is refused before it is opened.
  expect_error(run_deck_text("print start\ninclude /dev/zero\n"),
               R"(in\.deck:2: include: include file '/dev/zero' is a character device: polydem )"
               R"(reads decks from regular files only .*)");
}

TEST(HostileDecks, LineOverTheLimitStopsWhileReading) {
  expect_error(run_deck_text("print start\nprint " + std::string(2 << 20, 'x') + "\n"),
               R"(in\.deck:2: line longer than 1048576 characters)");
}

TEST(HostileDecks, NulByteIsReportedInFull) {
  // Before: "unknown command 'foo" -- the message was cut at the NUL.
  expect_error(run_deck_text(std::string("print hi\nfoo\0bar\n", 17)),
               R"(in\.deck:2: a NUL byte at column 4: a deck is text \(binary file\?\))");
}

TEST(HostileDecks, ByteOrderMarkIsDropped) {
  const ProcessResult result = run_deck_text("\xEF\xBB\xBFprint hello\n");
  expect_success(result);
  EXPECT_NE(result.out.find("hello\n"), std::string::npos) << result.out;
}

TEST(HostileDecks, DamagedRestartGivesOneErrorLineAndNoHdf5Noise) {
  // Before: after the error, HDF5's shutdown at exit printed "HDF5: infinite loop closing
  // library" and a line of interface codes. Here the root group's object header is damaged.
  ScratchDirectory dir;
  std::ofstream(dir / "in.write") << squares(1e-3)
                                  << "create_particles single sq 0 0\nwrite_restart state.h5\n";
  expect_success(run_polydem({"-in", "in.write", "-log", "none"}, dir));
  std::string bytes;
  {
    std::ifstream in(dir / "state.h5", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t header = bytes.find("OHDR");
  ASSERT_NE(header, std::string::npos);
  bytes[header + 8] = static_cast<char>(bytes[header + 8] ^ 0x55);
  std::ofstream(dir / "state.h5", std::ios::binary | std::ios::trunc) << bytes;
  std::ofstream(dir / "in.read") << "read_restart state.h5\n";
  expect_error(run_polydem({"-in", "in.read", "-log", "none"}, dir),
               R"(in\.read:1: read_restart: restart file 'state\.h5'.*)");
}
