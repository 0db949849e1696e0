#pragma once
// Every MPI call of polydem, so that nothing else includes mpi.h: the start, the number of
// processes and this one's rank, one broadcast of a text at the start, and the end. A polydem
// built without MPI compiles the same callers; start() then says that MPI is not built in.
#include <string>

namespace polydem::app::mpi {

struct World {
  int processes = 1;
  int rank = 0;
};

// Starts MPI. Throws polydem::Error when MPI is not built in.
World start();

// Rank 0's `text`, on every process (at most 127 characters).
std::string broadcast_from_rank0(const std::string& text);

// Waits until every process has come here, then ends MPI. A process that is done (or stopped by
// an error) must not exit before the others: mpirun ends the whole job when one process exits
// with an error. MPI_Finalize would wait too, but OpenMPI polls at full speed meanwhile; this
// wait checks ten times a second and leaves the cores to the processes still running.
void finish();

}  // namespace polydem::app::mpi
