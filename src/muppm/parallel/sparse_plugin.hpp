// The interface between muppm and its PETSc plugin (plugins/petsc_solve.cpp, the module
// `muppm_petsc.so`): the plugin links PETSc and everything PETSc links (about a hundred shared
// libraries, 22 MB resident), so a run loads it only when it solves with fluid.bulk_solver: petsc
// (parallel/distributed_solve.cpp, docs/architecture.md "Distributed runs"). Both sides are built
// together from this header; `plugin_abi` guards against a plugin of another build.
#pragma once

#include <cstdint>
#include <string>

namespace muppm::plugin {

inline constexpr int plugin_abi = 1;

// A square sparse system in compressed columns (Eigen's column-major storage), held whole by
// every process, and the process that owns each row.
struct SparsePattern {
  std::int32_t size = 0;
  const std::int32_t* column_start = nullptr;  // size + 1
  const std::int32_t* row = nullptr;           // per entry
  const int* row_process = nullptr;            // per row
  int rank = 0, processes = 1;                 // this process, the run's count
  double tolerance = 0.0;                      // residual over the right-hand side's norm
};

struct SolveOutcome {
  bool converged = false;
  long iterations = 0;
  double residual = 0.0;
  std::string reason;  // PETSc's converged reason
};

// Errors inside the plugin are thrown as std::runtime_error (a type both sides share through
// libstdc++).
class SparseSolver {
 public:
  virtual ~SparseSolver() = default;
  // The pattern's values, in its entry order; the next solve makes its preconditioner for them.
  virtual void set_values(const double* values) = 0;
  // The solution of the system for `rhs` from `guess` (both whole), written whole to `solution`.
  virtual SolveOutcome solve(const double* rhs, const double* guess, double* solution) = 0;
  virtual std::string method() const = 0;  // e.g. "gmres + hypre"
};

// The plugin's entry points, found by these names (extern "C").
inline constexpr const char* abi_symbol = "muppm_plugin_abi";           // int (*)()
inline constexpr const char* make_symbol = "muppm_make_sparse_solver";  // SparseSolver* (*)(const SparsePattern&)
inline constexpr const char* finish_symbol = "muppm_finish";            // void (*)(): before MPI ends
using AbiFunction = int (*)();
using MakeFunction = SparseSolver* (*)(const SparsePattern&);
using FinishFunction = void (*)();

}  // namespace muppm::plugin
