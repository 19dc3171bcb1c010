// The PETSc plugin (module muppm_petsc.so, parallel/sparse_plugin.hpp): a sparse system over the
// run's processes solved by PETSc's KSP. Each process puts its own rows into an MPIAIJ matrix (its
// rows numbered process by process), KSP solves, and every process gets the whole solution.
// PETSc starts at the first solver made, on the processes' MPI (or by itself on one process), and
// ends in muppm_finish(), before MPI.
#include <petscksp.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "muppm/parallel/sparse_plugin.hpp"

namespace {

using muppm::plugin::SolveOutcome;
using muppm::plugin::SparsePattern;

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw std::runtime_error("PETSc error " + std::to_string(static_cast<int>(code)) + " in " + what);
}

// Its signal handlers stay off: muppm's interrupt handling is its own.
void start_petsc() {
  PetscBool started = PETSC_FALSE;
  check(PetscInitialized(&started), "PetscInitialized");
  if (started) return;
  check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "PetscOptionsSetValue");
  check(PetscInitializeNoArguments(), "PetscInitialize");
}

class PetscSolver final : public muppm::plugin::SparseSolver {
 public:
  explicit PetscSolver(const SparsePattern& pattern);
  ~PetscSolver() override;
  void set_values(const double* values) override;
  SolveOutcome solve(const double* rhs, const double* guess, double* solution) override;
  std::string method() const override;

 private:
  void number_rows(const SparsePattern& pattern);
  void gather_rows(const SparsePattern& pattern);
  void make_ksp(double tolerance);

  std::vector<PetscInt> global_;      // per row of the system: its PETSc number
  std::vector<std::int32_t> local_;   // this process's rows, ascending
  std::vector<PetscInt> row_start_;   // per local row: its first entry (CSR), and the end
  std::vector<PetscInt> columns_;     // per entry: the PETSc column, ascending within a row
  std::vector<std::int32_t> source_;  // per entry: its index in the pattern's entries
  std::vector<PetscScalar> values_;
  Mat matrix_ = nullptr;
  Vec x_ = nullptr, b_ = nullptr, all_ = nullptr;  // `all_`: the whole solution, on every process
  VecScatter to_all_ = nullptr;
  KSP ksp_ = nullptr;
};

// Each process's rows form a block of PETSc's numbering, in ascending row.
void PetscSolver::number_rows(const SparsePattern& pattern) {
  std::vector<PetscInt> first(pattern.processes + 1, 0);
  for (std::int32_t r = 0; r < pattern.size; ++r) ++first[pattern.row_process[r] + 1];
  for (std::size_t q = 1; q < first.size(); ++q) first[q] += first[q - 1];
  std::vector<PetscInt> next(first.begin(), first.end() - 1);
  global_.resize(pattern.size);
  for (std::int32_t r = 0; r < pattern.size; ++r) {
    global_[r] = next[pattern.row_process[r]]++;
    if (pattern.row_process[r] == pattern.rank) local_.push_back(r);
  }
}

// This process's rows in CSR, and where each entry is in the pattern's (column-major) entries.
void PetscSolver::gather_rows(const SparsePattern& pattern) {
  std::vector<std::int32_t> local_of(pattern.size, -1);
  for (std::size_t k = 0; k < local_.size(); ++k) local_of[local_[k]] = static_cast<std::int32_t>(k);
  struct Entry {
    PetscInt column;
    std::int32_t source;
  };
  std::vector<std::vector<Entry>> rows(local_.size());
  for (std::int32_t c = 0; c < pattern.size; ++c)
    for (std::int32_t k = pattern.column_start[c]; k < pattern.column_start[c + 1]; ++k)
      if (const std::int32_t r = local_of[pattern.row[k]]; r >= 0) rows[r].push_back({global_[c], k});
  row_start_.push_back(0);
  for (auto& row : rows) {
    std::sort(row.begin(), row.end(), [](const Entry& a, const Entry& b) { return a.column < b.column; });
    for (const Entry& e : row) columns_.push_back(e.column), source_.push_back(e.source);
    row_start_.push_back(static_cast<PetscInt>(columns_.size()));
  }
  values_.assign(columns_.size(), 0.0);
}

// GMRES, right-preconditioned (it stops on the true residual), with BoomerAMG: the bulk operator
// is a diffusion's, nearly symmetric; PETSC_OPTIONS (-ksp_type, -pc_type ...) overrides.
void PetscSolver::make_ksp(double tolerance) {
  check(KSPCreate(PETSC_COMM_WORLD, &ksp_), "KSPCreate");
  check(KSPSetOperators(ksp_, matrix_, matrix_), "KSPSetOperators");
  check(KSPSetType(ksp_, KSPGMRES), "KSPSetType");
  check(KSPSetPCSide(ksp_, PC_RIGHT), "KSPSetPCSide");
  check(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  check(KSPSetTolerances(ksp_, tolerance, 0.0, PETSC_DEFAULT, 2000), "KSPSetTolerances");
  check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  PC pc = nullptr;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  check(PCSetType(pc, PCHYPRE), "PCSetType");
  check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
}

PetscSolver::PetscSolver(const SparsePattern& pattern) {
  start_petsc();
  number_rows(pattern);
  gather_rows(pattern);
  const PetscInt mine = static_cast<PetscInt>(local_.size()), n = pattern.size;
  check(MatCreate(PETSC_COMM_WORLD, &matrix_), "MatCreate");
  check(MatSetSizes(matrix_, mine, mine, n, n), "MatSetSizes");
  check(MatSetType(matrix_, MATAIJ), "MatSetType");
  check(MatSeqAIJSetPreallocationCSR(matrix_, row_start_.data(), columns_.data(), values_.data()), "preallocation");
  check(MatMPIAIJSetPreallocationCSR(matrix_, row_start_.data(), columns_.data(), values_.data()), "preallocation");
  check(MatSetOption(matrix_, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE), "MatSetOption");
  check(MatCreateVecs(matrix_, &x_, &b_), "MatCreateVecs");
  check(VecScatterCreateToAll(x_, &to_all_, &all_), "VecScatterCreateToAll");
  make_ksp(pattern.tolerance);
}

PetscSolver::~PetscSolver() {
  PetscBool ended = PETSC_FALSE;
  PetscFinalized(&ended);
  if (ended) return;
  KSPDestroy(&ksp_), VecScatterDestroy(&to_all_), VecDestroy(&all_), VecDestroy(&x_), VecDestroy(&b_);
  MatDestroy(&matrix_);
}

void PetscSolver::set_values(const double* values) {
  for (std::size_t e = 0; e < source_.size(); ++e) values_[e] = values[source_[e]];
  for (std::size_t k = 0; k < local_.size(); ++k) {
    const PetscInt row = global_[local_[k]], begin = row_start_[k];
    check(
        MatSetValues(matrix_, 1, &row, row_start_[k + 1] - begin, columns_.data() + begin, values_.data() + begin, INSERT_VALUES),
        "MatSetValues");
  }
  check(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

SolveOutcome PetscSolver::solve(const double* rhs, const double* guess, double* solution) {
  PetscScalar *x = nullptr, *b = nullptr;
  check(VecGetArray(x_, &x), "VecGetArray");
  check(VecGetArray(b_, &b), "VecGetArray");
  for (std::size_t k = 0; k < local_.size(); ++k) x[k] = guess[local_[k]], b[k] = rhs[local_[k]];
  check(VecRestoreArray(b_, &b), "VecRestoreArray");
  check(VecRestoreArray(x_, &x), "VecRestoreArray");
  check(KSPSolve(ksp_, b_, x_), "KSPSolve");
  KSPConvergedReason reason;
  PetscInt its = 0;
  PetscReal residual = 0.0;
  check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
  check(KSPGetResidualNorm(ksp_, &residual), "KSPGetResidualNorm");
  SolveOutcome outcome{reason > 0, static_cast<long>(its), static_cast<double>(residual), KSPConvergedReasons[reason]};
  if (!outcome.converged) return outcome;
  check(VecScatterBegin(to_all_, x_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(to_all_, x_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* all = nullptr;
  check(VecGetArrayRead(all_, &all), "VecGetArrayRead");
  for (std::size_t r = 0; r < global_.size(); ++r) solution[r] = all[global_[r]];
  check(VecRestoreArrayRead(all_, &all), "VecRestoreArrayRead");
  return outcome;
}

std::string PetscSolver::method() const {
  KSPType ksp = nullptr;
  PCType pc = nullptr;
  PC preconditioner = nullptr;
  KSPGetType(ksp_, &ksp);
  KSPGetPC(ksp_, &preconditioner);
  PCGetType(preconditioner, &pc);
  return std::string(ksp ? ksp : "?") + " + " + (pc ? pc : "?");
}

}  // namespace

extern "C" {

int muppm_plugin_abi() { return muppm::plugin::plugin_abi; }

muppm::plugin::SparseSolver* muppm_make_sparse_solver(const SparsePattern& pattern) { return new PetscSolver(pattern); }

void muppm_finish() {
  PetscBool started = PETSC_FALSE, ended = PETSC_FALSE;
  PetscInitialized(&started);
  PetscFinalized(&ended);
  if (started && !ended) PetscFinalize();
}

}  // extern "C"
