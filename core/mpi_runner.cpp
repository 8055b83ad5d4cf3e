#include "core/mpi_runner.h"

#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef KICKLAB_WITH_MPI
// the C API only: the deprecated C++ bindings header warns under -Wextra
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <climits>
#include <cstdint>
#include <vector>

#include "core/byte_codec.h"
#include "core/unit_status.h"
#include "core/work_pool.h"
#endif

namespace core {
namespace {

// set by mpirun (Open MPI) or any PMIx launcher; a plain run has neither
bool LaunchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

}  // namespace

#ifdef KICKLAB_WITH_MPI
namespace {

bool g_active = false;
int g_rank = 0;
int g_size = 1;

// one record per unit this rank ran: [unit i32][status u8][length u64][bytes]
void AppendRecord(ByteWriter& out, std::int32_t unit, const UnitReply& reply) {
  out.Put(unit);
  out.Put(reply.status);
  out.Put(static_cast<std::uint64_t>(reply.bytes.size()));
  out.PutBytes(reply.bytes);
}

void CheckSame(int value, const char* what) {
  int lo = value, hi = value;
  MPI_Allreduce(&value, &lo, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(&value, &hi, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (lo != hi)
    throw std::runtime_error(std::string("MPI RunUnits: ranks disagree on ") + what + " (" +
                             std::to_string(lo) + " vs " + std::to_string(hi) +
                             "); every rank must run the same command");
}

std::vector<std::string> MpiRunUnits(int num_units, const UnitWork& work,
                                     const PoolOptions& opts) {
  // all ranks must make the same calls, or the collectives below would pair up wrongly
  CheckSame(num_units, "the number of work units");

  // this rank's share: units rank, rank + size, ...; stop at the first failing unit
  ByteWriter mine;
  const int own_total = num_units > g_rank ? (num_units - g_rank + g_size - 1) / g_size : 0;
  int own_done = 0;
  for (int unit = g_rank; unit < num_units; unit += g_size) {
    const UnitReply reply = RunUnitGuarded(work, unit);
    AppendRecord(mine, unit, reply);
    if (reply.status != UnitStatus::kOk) break;
    // under MPI the progress is this rank's share: (its units done, its units)
    if (opts.on_progress) opts.on_progress(++own_done, own_total);
  }

  // gather every rank's records to every rank; MPI counts are int, so refuse more than 2 GiB
  const std::string& my_records = mine.Bytes();
  const int my_size = my_records.size() > static_cast<std::size_t>(INT_MAX)
                          ? -1
                          : static_cast<int>(my_records.size());
  std::vector<int> sizes(g_size);
  MPI_Allgather(&my_size, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(g_size);
  long long total = 0;
  for (int r = 0; r < g_size; ++r) {
    if (sizes[r] < 0 || total + sizes[r] > INT_MAX)
      throw std::runtime_error("MPI RunUnits: results exceed 2 GiB in one call; use smaller units");
    offsets[r] = static_cast<int>(total);
    total += sizes[r];
  }
  std::string all(static_cast<std::size_t>(total), '\0');
  MPI_Allgatherv(my_records.data(), my_size, MPI_BYTE, all.data(), sizes.data(), offsets.data(),
                 MPI_BYTE, MPI_COMM_WORLD);

  // every rank parses the same bytes, so every rank returns or throws alike
  std::vector<std::string> results(num_units);
  std::vector<char> have(num_units, 0);
  int error_unit = -1;
  UnitReply error;
  for (ByteReader in(all, "MPI RunUnits: record"); in.Remaining() > 0;) {
    const auto unit = in.Get<std::int32_t>();
    const auto status = in.Get<UnitStatus>();
    const auto size = in.Get<std::uint64_t>();
    if (unit < 0 || unit >= num_units) throw std::runtime_error("MPI RunUnits: malformed record");
    std::string bytes = in.GetBytes(size);
    if (status == UnitStatus::kOk) {
      results[unit] = std::move(bytes);
      have[unit] = 1;
    } else if (error_unit < 0 || unit < error_unit) {
      // report the lowest failing unit, the same one on every rank
      error_unit = unit;
      error = {status, std::move(bytes)};
    }
  }
  if (error_unit >= 0) ThrowUnitError(error);
  for (int unit = 0; unit < num_units; ++unit)
    if (!have[unit])
      throw std::runtime_error("MPI RunUnits: no result for work unit " + std::to_string(unit));
  if (opts.on_progress && own_total < num_units) opts.on_progress(num_units, num_units);
  return results;
}

}  // namespace

bool InitMpiIfLaunched(int* argc, char*** argv) {
  if (!LaunchedByMpirun()) return false;
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_active = true;
  SetUnitRunner(MpiRunUnits);
  return true;
}

bool MpiActive() { return g_active; }
int MpiRank() { return g_rank; }
int MpiSize() { return g_size; }
bool IsOutputRank() { return g_rank == 0; }

void FinalizeMpi() {
  if (!g_active) return;
  SetUnitRunner({});
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
  g_active = false;
  g_rank = 0;
  g_size = 1;
}

void AbortMpi(int status) {
  if (!g_active) return;
  MPI_Abort(MPI_COMM_WORLD, status);
  std::_Exit(status);  // MPI_Abort does not return; this is belt and braces
}

#else  // no MPI in this build

bool InitMpiIfLaunched(int*, char***) {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (LaunchedByMpirun() && size != nullptr && std::atoi(size) > 1)
    throw std::runtime_error(
        "started by mpirun with " + std::string(size) +
        " ranks, but this kicklab was built without MPI (install libopenmpi-dev and rebuild), "
        "so every rank would run the whole job; run it without mpirun, on one machine's "
        "worker pool");
  return false;
}

bool MpiActive() { return false; }
int MpiRank() { return 0; }
int MpiSize() { return 1; }
bool IsOutputRank() { return true; }
void FinalizeMpi() {}
void AbortMpi(int) {}

#endif

}  // namespace core
