#include "muppm/parallel/processes.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef MUPPM_HAVE_MPI
#include <mpi.h>
#endif

namespace muppm::processes {

namespace {

int this_rank = 0;
int process_count = 1;

#ifdef MUPPM_HAVE_MPI
bool started = false;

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

void finish() {
#ifdef MUPPM_HAVE_MPI
  if (started) MPI_Finalize();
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

void gather_blocks([[maybe_unused]] void* buffer, [[maybe_unused]] std::size_t element_bytes,
                   [[maybe_unused]] const std::vector<int>& counts, [[maybe_unused]] const std::vector<int>& first) {
  if (process_count == 1) return;
#ifdef MUPPM_HAVE_MPI
  // One element as one MPI type, so that the counts stay elements (a bond field of 250 M bonds is
  // 2 GB: more bytes than an int counts).
  MPI_Datatype element;
  MPI_Type_contiguous(static_cast<int>(element_bytes), MPI_BYTE, &element);
  MPI_Type_commit(&element);
  MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, buffer, counts.data(), first.data(), element, MPI_COMM_WORLD);
  MPI_Type_free(&element);
#else
  throw std::logic_error("processes::gather_blocks: several processes without MPI");
#endif
}

}  // namespace muppm::processes
