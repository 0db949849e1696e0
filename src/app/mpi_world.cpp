#include "app/mpi_world.hpp"

#include <unistd.h>

#include <vector>

#include "util/error.hpp"

#if POLYDEM_HAVE_MPI
#include <mpi.h>
#endif

namespace polydem::app::mpi {

#if POLYDEM_HAVE_MPI

World start() {
  MPI_Init(nullptr, nullptr);
  World world;
  MPI_Comm_size(MPI_COMM_WORLD, &world.processes);
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  return world;
}

std::string broadcast_from_rank0(const std::string& text) {
  constexpr int kLength = 128;
  std::vector<char> buffer(kLength, '\0');
  text.copy(buffer.data(), kLength - 1);
  MPI_Bcast(buffer.data(), kLength, MPI_CHAR, 0, MPI_COMM_WORLD);
  return std::string(buffer.data());
}

void finish() {
  MPI_Request request;
  MPI_Ibarrier(MPI_COMM_WORLD, &request);
  int done = 0;
  while (MPI_Test(&request, &done, MPI_STATUS_IGNORE) == MPI_SUCCESS && done == 0) {
    ::usleep(100000);
  }
  MPI_Finalize();
}

#else

World start() {
  throw Error(
      "-partition needs MPI, which is not built in: install libopenmpi-dev and openmpi-bin"
      " (scripts/setup.sh does) and configure polydem again");
}

std::string broadcast_from_rank0(const std::string& text) { return text; }

void finish() {}

#endif

}  // namespace polydem::app::mpi
