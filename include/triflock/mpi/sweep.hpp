// `mpirun -np K triflock sweep ...`: the sweep of include/triflock/io/sweep.hpp spread over
// MPI ranks (docs/cluster.md). Rank 0 plans the runs, hands out the next run index to any
// rank that asks (itself included), gathers the rows and writes the same sweep.csv and
// summary.json as a local sweep. Every run is flown exactly as a local sweep flies it, in a
// child process, so a crashing flight is one failed row and never takes its rank down.
// Built only when CMake finds MPI (TRIFLOCK_MPI).
#pragma once

#include "triflock/io/sweep.hpp"

namespace triflock::mpi {

// True when this process is one rank of an MPI launch (mpirun, mpiexec, srun) with more
// than one rank, read from the launcher's environment before MPI is initialised, so that
// a binary started on its own never touches MPI.
bool LaunchedAsRanks();

// Every rank calls it; initialises and finalises MPI. options.jobs is the number of runs a
// rank flies at once (0 counts as 1). Rank 0 returns the sweep's exit status (that of
// io::RunSweep) and throws on bad input as io::RunSweep does; the other ranks return 0 (1 when
// they lose contact with rank 0), so that mpirun's status is rank 0's.
int RunSweep(const io::SweepOptions& options);

}  // namespace triflock::mpi
