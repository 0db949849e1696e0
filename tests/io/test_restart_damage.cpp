// Restart files that are missing, truncated, damaged or of another version give a clear
// polydem::Error naming the file, never a crash; a checkpoint is replaced atomically, so a
// writer killed at any moment leaves the previous checkpoint readable.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "io/restart.hpp"
#include "io_scene.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

using namespace polydem;
using namespace polydem::test;

namespace {

std::vector<char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
}

class RestartDamageTest : public ::testing::Test {
protected:
  RestartDamageTest() : sim_(log_) {
    // Identifiers other libraries hold (the HDF5 C++ library, when it is loaded, copies its
    // 125 predefined types at start-up): what polydem leaves open is counted above these.
    open_before_ = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
    log_.set_screen(false);
    jostled_pack(sim_, 6, 5);
    file_ = folder_ / "state.h5";
    write_restart(sim_, file_);
  }

  // read_restart into a fresh simulation must throw an Error matching `pattern`, and leave
  // that simulation untouched.
  void expect_read_error(const std::string& path, const std::string& pattern) {
    Simulation target(log_);
    target.restore_clock(123, target.time());
    try {
      read_restart(target, path);
      ADD_FAILURE() << "expected an error reading " << path;
    } catch (const Error& e) {
      EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern)))
          << "message: " << e.what() << "\ndoes not match: " << pattern;
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos)
          << "the message names the file: " << e.what();
    }
    EXPECT_EQ(target.step(), 123);
    EXPECT_TRUE(target.particles().empty());
  }

  ssize_t open_before_ = 0;
  Log log_;
  ScratchFolder folder_;
  Simulation sim_;
  std::string file_;
};

}  // namespace

TEST_F(RestartDamageTest, MissingFileIsNamed) {
  expect_read_error(folder_ / "nope.h5", "does not exist");
}

TEST_F(RestartDamageTest, TextFileIsNotHdf5) {
  const std::string text = folder_ / "deck.in";
  std::ofstream(text) << "run 100\n";
  expect_read_error(text, "not an HDF5 file");
}

TEST_F(RestartDamageTest, TruncatedFileIsReported) {
  std::vector<char> bytes = read_bytes(file_);
  ASSERT_GT(bytes.size(), 2000u);
  bytes.resize(bytes.size() / 2);
  const std::string cut = folder_ / "cut.h5";
  write_bytes(cut, bytes);
  expect_read_error(cut, "truncated");
}

TEST_F(RestartDamageTest, DamagedParticleDataFailTheChecksum) {
  // Flip one byte inside the stored positions: the Fletcher-32 checksum of the chunk catches it.
  std::vector<char> bytes = read_bytes(file_);
  const Vec2 first = sim_.particles().position[0];
  const double pair[2] = {first.x, first.y};
  const char* pattern = reinterpret_cast<const char*>(pair);
  auto at = std::search(bytes.begin(), bytes.end(), pattern, pattern + sizeof pair);
  ASSERT_NE(at, bytes.end()) << "positions not found in the file";
  at[3] ^= 0x10;
  const std::string damaged = folder_ / "damaged.h5";
  write_bytes(damaged, bytes);
  expect_read_error(damaged, "/particles/position: cannot read the dataset \\(damaged file\\?\\)");
}

// Whatever byte of a restart file is damaged, reading it either fails with an Error or gives
// back the state that was written (seen by writing it again: the same state makes the same
// file, byte for byte). Every 5th byte is tried (a few seconds; every byte passed once, taking
// a minute). Before the file format of HDF5 1.10 the chunks
// of each dataset were indexed by version-1 B-trees, which carry no checksum: a damaged byte
// there made a dataset read back as its fill value (a friction of 0, a shape name ''),
// unnoticed.
TEST_F(RestartDamageTest, EveryDamagedByteIsRefusedOrChangesNothing) {
  const std::vector<char> original = read_bytes(file_);
  ASSERT_GT(original.size(), 1000u);
  const std::string damaged = folder_ / "damaged.h5", again = folder_ / "again.h5";
  {  // An undamaged file written again is the same file.
    Simulation back(log_);
    read_restart(back, file_);
    write_restart(back, again);
    ASSERT_TRUE(read_bytes(again) == original) << "a restart written again differs";
  }
  long refused = 0, unchanged = 0;
  constexpr std::size_t kStride = 5;
  for (std::size_t k = 0; k < original.size(); k += kStride) {
    std::vector<char> bytes = original;
    bytes[k] = static_cast<char>(bytes[k] ^ 0x55);
    write_bytes(damaged, bytes);
    Simulation back(log_);
    try {
      read_restart(back, damaged);
    } catch (const Error&) {
      ++refused;
      continue;
    }
    write_restart(back, again);
    if (read_bytes(again) == original)
      ++unchanged;
    else
      ADD_FAILURE() << "byte " << k << " of " << original.size()
                    << " damaged: the file was read as another state";
  }
  EXPECT_EQ(refused + unchanged, static_cast<long>((original.size() + kStride - 1) / kStride));
  EXPECT_GT(refused, 0);
}

TEST_F(RestartDamageTest, DamagedHeaderIsReported) {
  std::vector<char> bytes = read_bytes(file_);
  for (std::size_t k = 0; k < 8; ++k) bytes[k] = 'x';  // the HDF5 signature
  const std::string damaged = folder_ / "header.h5";
  write_bytes(damaged, bytes);
  expect_read_error(damaged, "not an HDF5 file");
}

TEST_F(RestartDamageTest, OtherFormatVersionIsRefused) {
  const hid_t file = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t attribute = H5Aopen_by_name(file, "/", "format_version", H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(attribute, 0);
  const long long version = 2;
  ASSERT_GE(H5Awrite(attribute, H5T_NATIVE_LLONG, &version), 0);
  H5Aclose(attribute);
  H5Fclose(file);
  expect_read_error(file_, "has format version 2; this polydem reads version 1");
}

TEST_F(RestartDamageTest, Hdf5FileOfAnotherProgramIsRefused) {
  const std::string other = folder_ / "other.h5";
  const hid_t file = H5Fcreate(other.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  H5Fclose(file);
  expect_read_error(other, "is not a polydem restart file");
}

TEST_F(RestartDamageTest, WrongShapeOfADatasetIsNamed) {
  // A file edited by hand with h5py, say: /particles/velocity with one column.
  const hid_t file = H5Fopen(file_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Ldelete(file, "/particles/velocity", H5P_DEFAULT), 0);
  const hsize_t rows = sim_.particles().size();
  const hid_t space = H5Screate_simple(1, &rows, nullptr);
  const hid_t dataset = H5Dcreate2(file, "/particles/velocity", H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(dataset, 0);
  H5Dclose(dataset);
  H5Sclose(space);
  H5Fclose(file);
  expect_read_error(file_, "/particles/velocity: expected 2 columns, found 1");
}

TEST_F(RestartDamageTest, CrashedWriteLeavesThePreviousCheckpoint) {
  // A writer killed half-way leaves a partial temporary; FILE is still the complete old one.
  std::vector<char> partial = read_bytes(file_);
  partial.resize(partial.size() / 3);
  const std::string stale = file_ + ".tmp.1.0badf00d";
  write_bytes(stale, partial);
  Simulation back(log_);
  read_restart(back, file_);
  EXPECT_EQ(back.particles().position, sim_.particles().position);
  // The next checkpoint goes through a temporary of its own and then replaces the file; the
  // stale temporary (perhaps another writer's) is left alone.
  sim_.run(5);
  write_restart(sim_, file_);
  EXPECT_EQ(read_bytes(stale), partial);
  read_restart(back, file_);
  EXPECT_EQ(back.step(), 5);
  EXPECT_EQ(back.particles().position, sim_.particles().position);
}

TEST_F(RestartDamageTest, WriterKilledAtAnyMomentLeavesAReadableCheckpoint) {
  // A child process rewrites the checkpoint in a loop, alternating two states; it is killed
  // (SIGKILL: no clean-up of any kind) after a different delay each round. The file must then
  // hold one of the two complete states.
  Simulation later(log_);
  jostled_pack(later, 6, 5);
  later.run(3);
  for (int round = 0; round < 6; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        for (long k = 0;; ++k) write_restart(k % 2 ? later : sim_, file_);
      } catch (...) {
      }
      _exit(1);  // only reached when a write failed
    }
    usleep(20000 + 13000 * round);
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the writer must have been killed, not have failed";
    Simulation back(log_);
    ASSERT_NO_THROW(read_restart(back, file_)) << "round " << round;
    EXPECT_TRUE(back.step() == 0 || back.step() == 3) << back.step();
    const Simulation& expected = back.step() == 0 ? sim_ : later;
    EXPECT_EQ(back.particles().position, expected.particles().position);
  }
}

TEST_F(RestartDamageTest, NoHdf5ObjectStaysOpenAfterReadsWritesAndErrors) {
  // Every identifier is closed, also on the error paths: a long run with checkpoints does not
  // leak, and the file is complete on disk when it is renamed.
  Simulation back(log_);
  read_restart(back, file_);
  write_restart(back, folder_ / "again.h5");
  std::vector<char> bytes = read_bytes(file_);
  bytes.resize(bytes.size() / 2);
  write_bytes(folder_ / "cut.h5", bytes);
  EXPECT_THROW(read_restart(back, folder_ / "cut.h5"), Error);
  // A write that fails on disk (here: the temporary's name is too long for the file system).
  EXPECT_THROW(write_restart(back, folder_ / std::string(250, 'x')), Error);
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), open_before_);
}

namespace {
// Replaces /particles/id by `ids` (64-bit integers, one column), or deletes it when empty.
void rewrite_ids(const std::string& path, const std::vector<long long>& ids) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Ldelete(file, "/particles/id", H5P_DEFAULT), 0);
  if (!ids.empty()) {
    const hsize_t rows = ids.size();
    const hid_t space = H5Screate_simple(1, &rows, nullptr);
    const hid_t dataset = H5Dcreate2(file, "/particles/id", H5T_STD_I64LE, space, H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(dataset, 0);
    ASSERT_GE(H5Dwrite(dataset, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, ids.data()), 0);
    H5Dclose(dataset);
    H5Sclose(space);
  }
  H5Fclose(file);
}
}  // namespace

TEST_F(RestartDamageTest, IdsThatAreNotAPermutationAreRefused) {
  std::vector<long long> ids(sim_.particles().size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<long long>(i) + 1;
  ids[7] = ids[3];  // rows 4 and 8 with one id
  rewrite_ids(file_, ids);
  expect_read_error(file_, "/particles/id: row 8: the ids are not a permutation of 1 to 30");
}

TEST_F(RestartDamageTest, FileWithoutIdsNumbersTheRowsInOrder) {
  // Files written before the storage sort have no ids: row i is particle i + 1.
  rewrite_ids(file_, {});
  Simulation back(log_);
  read_restart(back, file_);
  ASSERT_EQ(back.particles().size(), sim_.particles().size());
  for (std::size_t i = 0; i < back.particles().size(); ++i)
    EXPECT_EQ(back.particles().id[i], static_cast<int>(i) + 1);
}
