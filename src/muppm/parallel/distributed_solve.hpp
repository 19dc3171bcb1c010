// A sparse linear system solved over the run's processes by PETSc's KSP (fluid.bulk_solver:
// petsc, docs/architecture.md "Distributed runs"): each process gives the values of the rows it
// owns, KSP solves with the rows spread as the processes own them, and every process gets the
// whole solution. Where the build has no PETSc (CMake MUPPM_PETSC), `available()` is false and
// the case reader refuses the solver.
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace muppm {

class DistributedSolve {
 public:
  static bool available();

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
  struct Petsc;
  std::unique_ptr<Petsc> petsc_;
  long last_iterations_ = 0;
};

}  // namespace muppm
