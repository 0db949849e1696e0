// The executable killed (SIGKILL) in the middle of a run with `restart N FILE` leaves a complete,
// readable checkpoint: the new file is written next to the old one and renamed over it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/restart.hpp"
#include "io_scene.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

// A deck that checkpoints every 5 steps for far longer than the test waits.
std::string endless_deck(const std::string& checkpoint) {
  return "shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
         "material sand density 2650 kn 2.0e8 ks 1.0e8 friction 0.5\n"
         "contact linear damping local 0.7\n"
         "walls box 0 0.03 0 0.03\n"
         "create_particles random 60 shapes sq material sand seed 5\n"
         "gravity 0 -9.81\n"
         "restart 5 " +
         checkpoint +
         "\n"
         "run 100000000\n";
}

pid_t start_polydem(const std::string& deck) {
  const pid_t child = fork();
  if (child == 0) {
    execl(POLYDEM_EXECUTABLE, POLYDEM_EXECUTABLE, "-in", deck.c_str(), "-log", "none", "-screen",
          "none", static_cast<char*>(nullptr));
    _exit(127);
  }
  return child;
}

bool wait_for_file(const std::string& path, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (std::filesystem::exists(path)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace

TEST(RestartKill, KilledRunLeavesTheLastCompleteCheckpoint) {
  ScratchFolder folder;
  const std::string checkpoint = folder / "ck.h5";
  const std::string deck = folder / "in.endless";
  std::ofstream(deck) << endless_deck(checkpoint);
  Log log;
  log.set_screen(false);
  for (int round = 0; round < 4; ++round) {
    std::filesystem::remove(checkpoint);
    const pid_t child = start_polydem(deck);
    ASSERT_GT(child, 0);
    ASSERT_TRUE(wait_for_file(checkpoint, std::chrono::seconds(60)))
        << "no checkpoint written: does the deck run?";
    // Kill at a different moment of the write cycle each round.
    std::this_thread::sleep_for(std::chrono::milliseconds(30 + 17 * round));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "polydem stopped by itself, status " << status;

    Simulation back(log);
    ASSERT_NO_THROW(read_restart(back, checkpoint)) << "round " << round;
    EXPECT_GT(back.step(), 0);
    EXPECT_EQ(back.step() % 5, 0);
    EXPECT_EQ(back.particles().size(), 60u);
  }
}
