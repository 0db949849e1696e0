#include "app/partitions.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "app/mpi_world.hpp"
#include "util/error.hpp"
#include "util/parallel.hpp"

namespace polydem::app {

namespace {

// How many processes an MPI launcher started this one with, from the environment it sets
// (OpenMPI's mpirun; MPICH's and Slurm's PMI); 0 when none is known.
int launcher_process_count() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* value = std::getenv(name)) return std::atoi(value);
  }
  return 0;
}

void write_text(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    ssize_t count = ::write(fd, text.data() + written, text.size() - written);
    if (count <= 0) return;  // the universe screen is gone (a closed terminal): nothing to do
    written += static_cast<std::size_t>(count);
  }
}

// Creates or empties `path` and writes `text` (partition 0, before any other writes to it).
void create_file(const std::string& path, const std::string& text) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot open the universe file '" + path + "'");
  write_text(fd, text);
  ::close(fd);
}

// Appends a line; every partition does so under the handout's lock, so lines never mix. A
// universe log that cannot be written is no reason to stop a simulation.
void append_line(const std::string& path, const std::string& line) {
  int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return;
  write_text(fd, line + "\n");
  ::close(fd);
}

// This process's standard output goes to `path` from now on (its partition's screen file).
void redirect_standard_output(const std::string& path) {
  std::cout.flush();
  std::fflush(stdout);
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot open the screen file '" + path + "'");
  bool moved = ::dup2(fd, STDOUT_FILENO) == STDOUT_FILENO;
  ::close(fd);
  if (!moved) throw Error("cannot write the screen to '" + path + "'");
}

// Unique to one run: the host, the process and the time of partition 0.
std::string make_run_id() {
  char host[64] = "host";
  ::gethostname(host, sizeof host - 1);
  auto now = std::chrono::system_clock::now().time_since_epoch();
  return std::string(host) + "-" + std::to_string(::getpid()) + "-" +
         std::to_string(std::chrono::duration_cast<std::chrono::nanoseconds>(now).count());
}

}  // namespace

Partitions::~Partitions() {
  if (universe_screen_fd_ >= 0) ::close(universe_screen_fd_);
  if (mpi_started_) mpi::finish();
}

void Partitions::launch(const script::CommandLine& options) {
  if (options.partitions.empty()) {
    int launched = launcher_process_count();
    if (launched > 1) {
      throw Error("polydem was started as " + std::to_string(launched) +
                  " MPI processes without -partition: each would run the whole deck into the"
                  " same files; use -partition " +
                  std::to_string(launched) + "x1");
    }
    return;
  }
  start_mpi(static_cast<int>(options.partitions.size()));
  if (std::getenv("OMP_NUM_THREADS") == nullptr) set_max_threads(1);
}

void Partitions::start(const script::CommandLine& options, Log& log) {
  if (options.partitions.empty()) {
    if (!options.screen_file.empty()) redirect_standard_output(options.screen_file);
    log.set_screen(options.screen);
    log.open_file(options.log_file);  // "none" opens nothing
    return;
  }
  std::string run_id = start_universe(options);
  open_partition_output(options, log);
  universe_ = std::make_shared<script::Universe>(
      partitions_, partition_, script::kHandoutFile, run_id,
      [this](const std::string& line) { write_universe_line(line); });
}

void Partitions::start_mpi(int partitions) {
  mpi::World world = mpi::start();
  mpi_started_ = true;
  partitions_ = partitions;
  partition_ = world.rank;
  if (world.processes != partitions_) {
    throw Error("-partition asks for " + std::to_string(partitions_) + " processes (" +
                std::to_string(partitions_) + " partitions of one), but the launcher started " +
                std::to_string(world.processes) + ": run mpirun -np " +
                std::to_string(partitions_) + " (or srun -n " + std::to_string(partitions_) +
                ") polydem -partition " + std::to_string(partitions_) + "x1 ...");
  }
  partitioned_ = true;
}

std::string Partitions::start_universe(const script::CommandLine& options) {
  // Every partition takes part in the broadcast, even when partition 0 cannot open the universe
  // files (an empty run id then stops them all), so that none waits for another forever. The
  // broadcast is also the moment partition 0 has created the universe files, so that the others
  // only ever append to them.
  std::string failure;
  try {
    open_universe_output(options);
  } catch (const Error& error) {
    failure = error.what();
  }
  std::string run_id =
      mpi::broadcast_from_rank0(partition_ == 0 && failure.empty() ? make_run_id() : "");
  if (!failure.empty()) throw Error(failure);
  if (run_id.empty()) throw Error("partition 0 could not start the run (see its error)");
  return run_id;
}

void Partitions::open_partition_output(const script::CommandLine& options, Log& log) {
  const std::string screen = script::partition_screen_file(options, partition_);
  if (screen == "none") {
    log.set_screen(false);
  } else {
    redirect_standard_output(screen);
  }
  log.open_file(script::partition_log_file(options, partition_));
}

void Partitions::write_universe_line(const std::string& line) {
  if (universe_screen_fd_ >= 0) write_text(universe_screen_fd_, line + "\n");
  if (!universe_screen_file_.empty()) append_line(universe_screen_file_, line);
  if (!universe_log_file_.empty()) append_line(universe_log_file_, line);
}

void Partitions::open_universe_output(const script::CommandLine& options) {
  if (options.screen && options.screen_file.empty()) universe_screen_fd_ = ::dup(STDOUT_FILENO);
  if (options.screen) universe_screen_file_ = options.screen_file;
  if (options.log_file != "none") universe_log_file_ = options.log_file;
  if (partition_ != 0) return;
  std::string header = script::banner() + "\nRunning on " + std::to_string(partitions_) +
                       " partitions (one process each)\n";
  if (universe_screen_fd_ >= 0) write_text(universe_screen_fd_, header);
  if (!universe_screen_file_.empty()) create_file(universe_screen_file_, header);
  if (!universe_log_file_.empty()) create_file(universe_log_file_, header);
}

void Partitions::describe(Log& log) const {
  if (!partitioned_) return;
  int threads = max_threads();
  std::string line = "Partition " + std::to_string(partition_) + " of " +
                     std::to_string(partitions_) + ", " + std::to_string(threads) +
                     (threads == 1 ? " thread" : " threads");
  if (std::getenv("OMP_NUM_THREADS") == nullptr) line += " (OMP_NUM_THREADS is not set)";
  log.line(line);
}

std::string Partitions::where() const {
  return partitioned_ ? " on partition " + std::to_string(partition_) : "";
}

int Partitions::finish(int status, const std::string& error) {
  if (partitioned_) {
    std::string who = "Partition " + std::to_string(partition_);
    std::string line = !error.empty() ? who + " stopped: ERROR: " + error
                       : status == 0  ? who + " finished"
                                     : who + " finished with exit status " + std::to_string(status);
    try {
      universe_->report(line);
    } catch (const std::exception& failure) {
      std::cerr << "WARNING" << where() << ": " << failure.what() << std::endl;
    }
  }
  if (mpi_started_) {
    std::cout.flush();
    mpi::finish();
    mpi_started_ = false;
  }
  return status;
}

}  // namespace polydem::app
