#pragma once
// The partitions of one polydem run, as the deck sees them (LAMMPS calls them the worlds of the
// universe). `mpirun -np 4 polydem -partition 4x1 -in deck` runs four processes, partitions 0 to
// 3, each its own simulation of the same deck on its own threads; they share no particles. The
// deck tells them apart with world variables (one value per partition) and shares work between
// them with universe and uloop variables (script/sweep_variables.hpp).
//
// A sweep is the values of the universe/uloop variables defined together: partition K starts
// with value K, and each `next` gives the partition that asks the lowest value nobody has taken
// yet, so a partition that finishes early takes the next member. The handout is a small text
// file in the working directory (tmp.polydem.variable, as LAMMPS's tmp.lammps.variable) changed
// under an exclusive lock (util/locked_file.hpp); it works under mpirun on one machine and under
// srun on the nodes of a cluster that share the directory. Its text, one line per run and sweep:
//   polydem handout of universe/uloop values (safe to delete when no run uses it)
//   run RUN_ID sweep 1 next 5 values 8 key 3f1c0a9e5b7d2468 partition 0
// (the sweep's values as the first partition to define it gave them: their count and a key of
// them, which every other partition's definition must match; a line of an older polydem has
// none)
// RUN_ID is the same in all partitions of one run and new in every run, so a file left by an
// interrupted run does not count for the next. Two runs in the same directory at once (two
// mpirun of different decks) each keep their own lines and leave the other's alone; the lines of
// the last kHandoutRunsKept runs are kept. (A file of the older form, a line `run RUN_ID` and
// then `sweep S next I` lines, is read too.) Sweeps are counted in each partition (every
// partition runs the same deck, so the k-th sweep is the same variables everywhere).
//
// Without -partition there is one partition and no file: uloop counts 1..N like loop, universe
// steps through its words like index, as LAMMPS does with one partition.
#include <functional>
#include <string>
#include <vector>

namespace polydem::script {

// The processes per partition of the words after -partition, as LAMMPS reads them: "MxN" is M
// partitions of N processes each, "N" one partition of N; "-partition 2x1 1" is three
// partitions. Throws polydem::Error for anything else (M or N below 1, a missing number).
std::vector<int> parse_partition_sizes(const std::vector<std::string>& words);

// The handout file name, in the working directory of every partition.
constexpr const char* kHandoutFile = "tmp.polydem.variable";
constexpr std::size_t kHandoutRunsKept = 32;

// The values of a sweep as its first variable defines them, for the check that every partition
// defines it alike: their count, a key of the values themselves (sweep_key), and what defines
// them, for messages ("uloop variable 'm'").
struct SweepValues {
  long count = 0;
  std::string key;
  std::string what;
};

// A 16-hex-digit key of `values` (FNV-1a, 64 bits): equal lists give equal keys.
std::string sweep_key(const std::vector<std::string>& values);

class Universe {
public:
  // A line for the universe screen and log (main() decides where they are).
  using Reporter = std::function<void(const std::string&)>;

  // One partition, without -partition.
  Universe() = default;
  // Partition `partition` (0-based) of `partitions`, handing out values through the file
  // `handout_path`. `run_id` names this run (the same in every partition, new in every run).
  Universe(int partitions, int partition, std::string handout_path, std::string run_id,
           Reporter reporter);

  int partitions() const { return partitions_; }
  int partition() const { return partition_; }
  // True with -partition (even -partition 1): values go through the handout file.
  bool partitioned() const { return !handout_path_.empty(); }

  // A new sweep of `values` begins; returns this partition's first value index (its partition
  // index). With -partition the values are recorded in the handout, under the lock, by the first
  // partition to define the sweep; the others must define it with the same values: throws
  // polydem::Error naming both partitions when the count or the values differ (a `variable m
  // uloop 4` in one partition and `uloop 6` in another would lose members 5 and 6, or run
  // them twice).
  long start_sweep(const SweepValues& values);
  // The index of the next value of the current sweep for this partition (0-based; each index
  // is given to one partition only). Past the last value the sweep is exhausted: the index is
  // then at least the number of values. `describe(index)` returns the line written to the
  // universe log about it; it runs under the handout's lock, so the log lists the handout in
  // the order it happened.
  long take_next(const std::function<std::string(long)>& describe);
  // A line for the universe screen and log, under the handout's lock (nothing without
  // -partition).
  void report(const std::string& line);

private:
  int partitions_ = 1;
  int partition_ = 0;
  std::string handout_path_;  // empty without -partition
  std::string run_id_;
  Reporter reporter_;
  long sweep_ = 0;       // sweeps begun in this partition
  long local_next_ = 1;  // without -partition: the next value index of the sweep
};

// The next free value index of `sweep` in a handout file's `text` for run `run_id`, and the
// text with that index taken. A text of another run (or none) starts afresh: the first free
// index is `partitions`. Throws polydem::Error for a damaged text of this run.
struct HandoutStep {
  long index = 0;
  std::string text;
};
HandoutStep take_from_handout(const std::string& text, const std::string& run_id, long sweep,
                              long partitions);

// The handout's `text` with the values of `sweep` of run `run_id` recorded as `partition`
// defines them; throws polydem::Error when another partition recorded other values (see
// Universe::start_sweep), or for a damaged text of this run.
std::string record_sweep_in_handout(const std::string& text, const std::string& run_id, long sweep,
                                    long partitions, const SweepValues& values, long partition);

}  // namespace polydem::script
