#pragma once
// RunUnits over MPI ranks when kicklab was started by mpirun (docs/parallelism.md).
//
// SPMD: every rank runs the same command line and calls RunUnits with the same arguments; unit u is
// computed by rank u % size, sequentially within the rank, and all results are gathered to every
// rank, so every rank continues the same deterministic computation (e.g. the next Q-learning round)
// and gets output byte-identical to a single-process run. Only the output rank writes files and prints.
//
// Without KICKLAB_WITH_MPI (or without mpirun) these are cheap no-ops: rank 0 of a world of size 1,
// and RunUnits keeps its local process pool.
//
// Its own target, kicklab_mpi, not part of kicklab_core: linking core (the Python module does) must
// not pull in MPI.
namespace core {

// Initialises MPI only when launched by mpirun (OMPI_COMM_WORLD_SIZE or PMIX_RANK set), installs
// the MPI unit runner and returns true; a plain run returns false and never touches MPI.
// Built without MPI but launched by mpirun with more than one rank: throws std::runtime_error,
// since every rank would otherwise run the whole job and write the same files.
bool InitMpiIfLaunched(int* argc, char*** argv);

bool MpiActive();  // InitMpiIfLaunched returned true and FinalizeMpi has not run
int MpiRank();     // 0 when MPI is not active
int MpiSize();     // 1 when MPI is not active
bool IsOutputRank();  // rank 0: the one that writes files and prints

// Restores the local pool and calls MPI_Finalize; every rank must call it (normal end).
void FinalizeMpi();

// Ends every rank of the job with `status` (an error that maybe only this rank saw, so the others
// would wait forever in the next collective). Returns normally only when MPI is not active.
void AbortMpi(int status);

}  // namespace core
