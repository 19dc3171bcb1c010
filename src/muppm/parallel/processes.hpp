// The processes of a distributed run (docs/architecture.md, "Distributed runs"): MPI when the
// build has it (CMake option MUPPM_MPI) and the program was started by mpirun; one process
// otherwise. Nothing else in muppm names MPI: the passes that are split over the processes share
// their results through PointExchange (point_exchange.hpp), the driver asks `root()` before it
// writes a file. PETSc's solves (distributed_solve.hpp) run on the same processes.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace muppm::processes {

// Starts MPI if this process was launched by mpirun (OpenMPI's or a PMI launcher's environment);
// a program run by itself stays one process and never initialises MPI.
void start(int& argc, char**& argv);
// Ends MPI (if started): every process must call it once, after its last exchange.
void finish();
// What finish() does first, before MPI ends (PETSc's end: parallel/distributed_solve.cpp).
void before_finish(void (*work)());
// Ends every process of the run at once (an error only some of them met, e.g. a file rank 0
// could not write): the others would wait for it forever.
[[noreturn]] void abort(int status);

int rank();   // this process, 0 ... count() - 1
int count();  // the run's processes (1 without MPI)
inline bool root() { return rank() == 0; }
// Whether MPI was compiled in (muppm --version says so).
bool compiled_with_mpi();

// The largest of `value` over the processes (every process gets it).
int largest(int value);
// Returns when every process has called it.
void wait_for_all();

// Every process's block of `element_bytes`-sized elements to every process, in place: process r's
// `counts[r]` elements start at element `first[r]` of `buffer`, which holds them all.
void gather_blocks(void* buffer, std::size_t element_bytes, const std::vector<int>& counts, const std::vector<int>& first);
// Each process's `count` elements to process 0, which gets process r's `counts[r]` at element
// `first[r]` of `receive` (MPI's gather; `receive` is not read on the others).
void gather_blocks_to_root(const void* send, int count, void* receive, std::size_t element_bytes, const std::vector<int>& counts,
                           const std::vector<int>& first);
// The sum of `value` over the processes (every process gets it).
long total(long value);
// Each process's blocks to the processes they are for (MPI's all-to-all): `send` holds
// `send_counts[r]` elements for process r from element `send_first[r]`, and `receive` gets
// `receive_counts[q]` from process q at `receive_first[q]`.
void exchange_blocks(const void* send, const std::vector<int>& send_counts, const std::vector<int>& send_first, void* receive,
                     const std::vector<int>& receive_counts, const std::vector<int>& receive_first, std::size_t element_bytes);

// Where each process's block starts in a buffer of all the blocks, for their element counts.
inline std::vector<int> block_starts(const std::vector<int>& counts) {
  std::vector<int> first(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) first[r] = first[r - 1] + counts[r - 1];
  return first;
}
// Every process's `values`, one block a process in process order, on every process.
template <class T>
std::vector<T> gather_all(const std::vector<T>& values) {
  const std::vector<int> ones(static_cast<std::size_t>(count()), 1);
  std::vector<int> counts(ones.size(), 0);
  counts[static_cast<std::size_t>(rank())] = static_cast<int>(values.size());
  gather_blocks(counts.data(), sizeof(int), ones, block_starts(ones));
  const std::vector<int> first = block_starts(counts);
  std::vector<T> all(static_cast<std::size_t>(first.back() + counts.back()));
  std::copy(values.begin(), values.end(), all.begin() + first[static_cast<std::size_t>(rank())]);
  gather_blocks(all.data(), sizeof(T), counts, first);
  return all;
}
}  // namespace muppm::processes
