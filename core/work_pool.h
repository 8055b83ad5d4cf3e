#pragma once
// Runs numbered work units in worker processes and returns their results in unit order.
//
// ODE as built by Debian is not safe to step from several threads (no ODE_OU), so parallelism is
// by processes: fork() workers that inherit the parent's memory (an already-built world) copy-on-
// write. A unit's result must depend only on its index (and the seed the caller baked into
// `work`), never on which worker ran it; results come back in unit order, so 1, 2 or 64 workers
// give byte-identical output. See docs/parallelism.md.
//
// Call from a single-threaded process: fork() copies only the calling thread.
#include <functional>
#include <string>
#include <vector>

namespace core {

using UnitWork = std::function<std::string(int unit)>;

struct PoolOptions {
  // worker processes, >= 0; 0 = number of online cores; 1 = run in this process, no fork
  int jobs = 0;
  // how many times a unit whose worker crashed is re-run in a fresh worker, >= 0
  int retries = 1;
  // called in the calling process as units finish: (units done, units in total)
  std::function<void(int done, int total)> on_progress;
};

// Runs work(0) .. work(num_units - 1) and returns the results indexed by unit.
// Errors: an exception thrown by work() is rethrown in the caller: core::InputError keeps its
// type and message, anything else becomes std::runtime_error("work unit N threw: <what>"), for every
// job count alike. A worker that dies (signal, exit, EOF mid-message) gets its unit re-run up to
// opts.retries times; after that std::runtime_error names the unit and how the worker died. On any
// error all workers are killed and reaped before the throw. With several failing units and jobs > 1,
// which one is reported first depends on timing.
// A RunUnits call made from inside a unit (or while another RunUnits is running) runs sequentially
// in-process, so a nested call never forks a pool inside a worker nor deadlocks an MPI runner.
std::vector<std::string> RunUnits(int num_units, const UnitWork& work, const PoolOptions& opts = {});

// The same contract, but always the local process pool, ignoring an installed runner.
std::vector<std::string> RunUnitsLocally(int num_units, const UnitWork& work,
                                         const PoolOptions& opts = {});

// Replaces how RunUnits distributes units, e.g. over MPI ranks (core/mpi_runner.h). An empty
// runner restores the local process pool. Not thread-safe; install once at start-up.
using UnitRunner = std::function<std::vector<std::string>(int num_units, const UnitWork& work,
                                                          const PoolOptions& opts)>;
void SetUnitRunner(UnitRunner runner);

// sysconf(_SC_NPROCESSORS_ONLN), at least 1
int OnlineCores();

}  // namespace core
