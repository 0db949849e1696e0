// Temporary files are new files polydem creates, never a name it is handed: every name an
// earlier version used for a temporary (FILE.tmp of a restart, a checkpoint, a snapshot, a
// collection) made a link to a victim file, the victim is unchanged after a run that writes all
// of them, and the outputs are polydem's own complete files; the handout of sweep values refuses
// a link under its name. (The writers themselves: tests/io/test_files.cpp.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "run_polydem.hpp"

namespace {

namespace fs = std::filesystem;
using polydem_test::ProcessResult;
using polydem_test::read_text;
using polydem_test::run_polydem;
using polydem_test::ScratchDirectory;

const char* const kVictimText = "a file the user cares about\n";

// Twelve squares in a box, a dump of the walls every 5 steps, checkpoints every 10 steps, a
// restart and a snapshot at the end: every kind of file written through a temporary.
const char* const kDeck =
    "shape sq vertices 0 0 1 0 1 1 0 1 scale 1e-3\n"
    "material m density 2650 kn 1e8 ks 5e7 friction 0.5\n"
    "walls box 0 0.006 0 0.006 kn 1e8\n"
    "create_particles random 12 shapes sq material m seed 9\n"
    "dump d walls 5 d\n"
    "restart 10 ck.h5\n"
    "run 20\n"
    "write_restart state.h5\n"
    "write_dump particles single\n";

// The temporaries of the deck above as earlier versions named them.
const std::vector<std::string> kOldTemporaryNames = {"d_0000000000.vtp.tmp",
                                                     "d_0000000005.vtp.tmp",
                                                     "d_0000000010.vtp.tmp",
                                                     "d_0000000015.vtp.tmp",
                                                     "d_0000000020.vtp.tmp",
                                                     "d.pvd.tmp",
                                                     "ck.h5.tmp",
                                                     "state.h5.tmp",
                                                     "single.vtp.tmp"};

void plant_links(const fs::path& dir, const std::vector<std::string>& names) {
  std::ofstream(dir / "victim.txt") << kVictimText;
  for (const std::string& name : names) fs::create_symlink("victim.txt", dir / name);
}

void expect_victim_untouched(const fs::path& dir) {
  EXPECT_EQ(read_text(dir / "victim.txt"), kVictimText);
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "victim.txt")));
}

}  // namespace

TEST(TemporaryFiles, LinksUnderEveryOldTemporaryNameAreNotFollowed) {
  ScratchDirectory dir;
  plant_links(dir, kOldTemporaryNames);
  std::ofstream(dir / "in.write") << kDeck;
  const ProcessResult written = run_polydem({"-in", "in.write", "-log", "none"}, dir);
  ASSERT_EQ(written.exit_code, 0) << written.err;
  expect_victim_untouched(dir);
  // Each output is a file of its own (not a link to the victim) with polydem's content.
  for (const char* name : {"ck.h5", "state.h5", "d.pvd", "d_0000000020.vtp", "single.vtp"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / name))) << name;
    EXPECT_NE(read_text(dir / name), kVictimText) << name;
  }
  EXPECT_NE(read_text(dir / "d.pvd").find("d_0000000020.vtp"), std::string::npos);
  // The planted links are left as they are, and no temporary of polydem's is left.
  for (const std::string& name : kOldTemporaryNames)
    EXPECT_TRUE(fs::is_symlink(dir / name)) << name;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << name;
  }
  // The checkpoint and the restart read back.
  std::ofstream(dir / "in.read") << "read_restart ck.h5\nprint \"ck $(step)\"\n"
                                 << "read_restart state.h5\nprint \"state $(step)\"\n";
  const ProcessResult read = run_polydem({"-in", "in.read", "-log", "none"}, dir);
  ASSERT_EQ(read.exit_code, 0) << read.err;
  EXPECT_NE(read.out.find("ck 20\n"), std::string::npos) << read.out;
  EXPECT_NE(read.out.find("state 20\n"), std::string::npos) << read.out;
}

#if POLYDEM_HAVE_MPI
// The handout is changed in place under a lock, so it cannot be a new file: a link (or a hard
// link) under its name is refused before anything is written to it.
TEST(TemporaryFiles, TheHandoutOfSweepValuesRefusesALinkUnderItsName) {
  ScratchDirectory dir;
  plant_links(dir, {"tmp.polydem.variable"});
  std::ofstream(dir / "in.sweep") << "variable m uloop 3\nprint \"member ${m}\"\nnext m\n";
  const ProcessResult linked =
      polydem_test::run_mpirun(1, {"-partition", "1x1", "-in", "in.sweep"}, dir);
  EXPECT_NE(linked.exit_code, 0);
  EXPECT_NE((linked.out + linked.err)
                .find("'tmp.polydem.variable' is a link: polydem does not "
                      "follow it"),
            std::string::npos)
      << linked.out << linked.err;
  expect_victim_untouched(dir);

  fs::remove(dir / "tmp.polydem.variable");
  fs::create_hard_link(dir / "victim.txt", dir / "tmp.polydem.variable");
  const ProcessResult hard =
      polydem_test::run_mpirun(1, {"-partition", "1x1", "-in", "in.sweep"}, dir);
  EXPECT_NE(hard.exit_code, 0);
  EXPECT_NE((hard.out + hard.err).find("a hard link"), std::string::npos) << hard.out << hard.err;
  expect_victim_untouched(dir);
}
#endif
