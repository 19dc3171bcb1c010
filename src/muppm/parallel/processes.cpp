#include "muppm/parallel/processes.hpp"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

#ifdef MUPPM_HAVE_MPI
#include <mpi.h>
#endif

namespace muppm::processes {

namespace {

int this_rank = 0;
int process_count = 1;
std::vector<void (*)()> finish_first;  // before_finish's work

#ifdef MUPPM_HAVE_MPI
bool started = false;

// One element of `bytes` bytes as one MPI type, so that the counts stay elements (a bond field of
// 250 M bonds is 2 GB: more bytes than an int counts). Made once per size: the time loop's
// exchanges reuse them; finish() frees them.
std::vector<std::pair<std::size_t, MPI_Datatype>> element_types;
MPI_Datatype element_type(std::size_t bytes) {
  for (const auto& [size, type] : element_types)
    if (size == bytes) return type;
  MPI_Datatype type;
  MPI_Type_contiguous(static_cast<int>(bytes), MPI_BYTE, &type);
  MPI_Type_commit(&type);
  element_types.emplace_back(bytes, type);
  return type;
}

// mpirun (OpenMPI), or a PMI/PMIx launcher (srun, hydra), sets these in every process it starts.
bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(name) != nullptr) return true;
  return false;
}
#endif

}  // namespace

bool compiled_with_mpi() {
#ifdef MUPPM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

void start([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef MUPPM_HAVE_MPI
  if (started || !launched_by_mpirun()) return;
  // The passes run OpenMP threads; only the main thread calls MPI.
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &this_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &process_count);
#endif
}

void before_finish(void (*work)()) { finish_first.push_back(work); }

void finish() {
  for (auto* work : finish_first) work();
  finish_first.clear();
#ifdef MUPPM_HAVE_MPI
  if (!started) return;
  for (auto& [size, type] : element_types) MPI_Type_free(&type);
  element_types.clear();
  MPI_Finalize();
  started = false;
#endif
}

void abort(int status) {
#ifdef MUPPM_HAVE_MPI
  if (started && process_count > 1) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

int rank() { return this_rank; }
int count() { return process_count; }

int largest(int value) {
#ifdef MUPPM_HAVE_MPI
  if (process_count > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
#endif
  return value;
}

void wait_for_all() {
#ifdef MUPPM_HAVE_MPI
  if (process_count > 1) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

void gather_blocks([[maybe_unused]] void* buffer, [[maybe_unused]] std::size_t element_bytes,
                   [[maybe_unused]] const std::vector<int>& counts, [[maybe_unused]] const std::vector<int>& first) {
  if (process_count == 1) return;
#ifdef MUPPM_HAVE_MPI
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, buffer, counts.data(), first.data(), element_type(element_bytes),
                 MPI_COMM_WORLD);
#else
  throw std::logic_error("processes::gather_blocks: several processes without MPI");
#endif
}

void gather_blocks_to_root([[maybe_unused]] const void* send, [[maybe_unused]] int count, [[maybe_unused]] void* receive,
                           [[maybe_unused]] std::size_t element_bytes, [[maybe_unused]] const std::vector<int>& counts,
                           [[maybe_unused]] const std::vector<int>& first) {
  if (process_count == 1) {
    std::memcpy(receive, send, static_cast<std::size_t>(count) * element_bytes);
    return;
  }
#ifdef MUPPM_HAVE_MPI
  const MPI_Datatype type = element_type(element_bytes);
  MPI_Gatherv(send, count, type, receive, counts.data(), first.data(), type, 0, MPI_COMM_WORLD);
#else
  throw std::logic_error("processes::gather_blocks_to_root: several processes without MPI");
#endif
}

long total(long value) {
#ifdef MUPPM_HAVE_MPI
  if (process_count > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
#endif
  return value;
}

void exchange_blocks([[maybe_unused]] const void* send, [[maybe_unused]] const std::vector<int>& send_counts,
                     [[maybe_unused]] const std::vector<int>& send_first, [[maybe_unused]] void* receive,
                     [[maybe_unused]] const std::vector<int>& receive_counts,
                     [[maybe_unused]] const std::vector<int>& receive_first, [[maybe_unused]] std::size_t element_bytes) {
  if (process_count == 1) return;
#ifdef MUPPM_HAVE_MPI
  const MPI_Datatype type = element_type(element_bytes);
  MPI_Alltoallv(send, send_counts.data(), send_first.data(), type, receive, receive_counts.data(), receive_first.data(), type,
                MPI_COMM_WORLD);
#else
  throw std::logic_error("processes::exchange_blocks: several processes without MPI");
#endif
}

}  // namespace muppm::processes
