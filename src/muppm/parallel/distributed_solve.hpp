// A sparse linear system solved over the run's processes by PETSc's KSP (fluid.bulk_solver:
// petsc, docs/architecture.md "Distributed runs"): each process gives the values of the rows it
// owns, KSP solves with the rows spread as the processes own them, and every process gets the
// whole solution. PETSc is in a plugin (muppm_petsc.so, parallel/sparse_plugin.hpp) loaded at the
// first use. Where the build has no PETSc (CMake MUPPM_PETSC) or the plugin does not load,
// `available()` is false and the case reader refuses the solver.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace muppm {

namespace plugin {
class SparseSolver;
}

class DistributedSolve {
 public:
  static bool available();                  // loads the plugin, the first time
  static std::string unavailable_reason();  // why not, where not available

  // `pattern`: the system's sparsity (every process holds all of it); `row_process`: the
  // process that owns each row. KSP stops at a residual of `tolerance` x the right-hand side's.
  DistributedSolve(const Eigen::SparseMatrix<double>& pattern, const std::vector<int>& row_process, double tolerance);
  ~DistributedSolve();
  DistributedSolve(const DistributedSolve&) = delete;
  DistributedSolve& operator=(const DistributedSolve&) = delete;

  // The values of `matrix` (the pattern's) in this process's rows; the next solve makes its
  // preconditioner for them.
  void set_matrix(const Eigen::SparseMatrix<double>& matrix);
  // The solution of matrix x = rhs, from `guess`, on every process. Throws InstabilityError when
  // KSP does not converge.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd& guess);

  long last_iterations() const { return last_iterations_; }
  std::string method() const;  // KSP's and the preconditioner's types, e.g. "gmres + hypre"

 private:
  std::unique_ptr<plugin::SparseSolver> solver_;
  long last_iterations_ = 0;
};

}  // namespace muppm
