#pragma once
// The partitions of a run, for main() (its MPI calls are in mpi_world.hpp). With -partition M x 1
// under mpirun or srun, each of the M processes is one partition: it runs the whole deck as its
// own simulation, on OMP_NUM_THREADS threads (1 when it is not set), and shares nothing with the
// others but the handout of sweep values (script/universe.hpp). MPI is used only to check the
// process count and to give every partition the same run id at the start; after that the
// partitions never wait for one another.
//
// Files, as LAMMPS writes them (K = 0, 1, ... the partition):
//   log.polydem.K, screen.K   each partition's log and screen (-log FILE: FILE.K; -screen FILE:
//                             FILE.K; -plog and -pscreen FILE: FILE.K; none: not written)
//   log.polydem, the terminal the universe log and screen: the start, which partition takes which
//                             value of a sweep, each partition's end (-log FILE, -screen FILE:
//                             those files; none: not written)
// Without -partition there is one partition, no MPI, and the log and screen of the command line.
#include <memory>
#include <string>
#include <vector>

#include "script/command_line.hpp"
#include "script/output_files.hpp"
#include "script/universe.hpp"
#include "util/log.hpp"

namespace polydem::app {

class Partitions {
public:
  Partitions() = default;
  ~Partitions();
  Partitions(const Partitions&) = delete;
  Partitions& operator=(const Partitions&) = delete;

  // Before any file work: with -partition starts MPI and checks the process count against it
  // (a count of 999999 on 2 processes is reported at once, not after the files of 999999
  // partitions were listed). Throws polydem::Error when MPI is not built in, when the count does
  // not match -partition, or when polydem runs as several MPI processes without -partition.
  void launch(const script::CommandLine& options);
  // After launch and the check of the command line's outputs (script/command_line.hpp): opens
  // the log and the screen of this process (with -partition those of the universe and of this
  // partition).
  void start(const script::CommandLine& options, Log& log);
  // After the banner: "Partition K of M, T threads" in the partition's log (nothing without
  // -partition).
  void describe(Log& log) const;
  // What the interpreter hands sweep values out with.
  std::shared_ptr<script::Universe> universe() const { return universe_; }
  // " on partition K" with -partition, for "ERROR on partition K: ...".
  std::string where() const;
  // The end of this partition: a line in the universe log (the error if there was one), then
  // the end of MPI. Returns `status`.
  int finish(int status, const std::string& error);

private:
  void start_mpi(int partitions);
  std::string start_universe(const script::CommandLine& options);  // returns the run id
  void open_universe_output(const script::CommandLine& options);
  void open_partition_output(const script::CommandLine& options, Log& log);
  void write_universe_line(const std::string& line);

  std::shared_ptr<script::Universe> universe_ = std::make_shared<script::Universe>();
  bool mpi_started_ = false;
  bool partitioned_ = false;
  int partitions_ = 1;
  int partition_ = 0;
  int universe_screen_fd_ = -1;  // the terminal, kept when this process's stdout is screen.K
  std::string universe_screen_file_;
  std::string universe_log_file_;
};

}  // namespace polydem::app
