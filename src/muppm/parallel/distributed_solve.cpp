#include "muppm/parallel/distributed_solve.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "muppm/core/error.hpp"
#include "muppm/core/types.hpp"
#include "muppm/parallel/processes.hpp"

#ifdef MUPPM_HAVE_PETSC
#include <petscksp.h>
#endif
#ifdef _OPENMP
#include <omp.h>
#endif

namespace muppm {

#ifdef MUPPM_HAVE_PETSC

namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(fmt::format("PETSc error {} in {}", static_cast<int>(code), what));
}

// Debian's hypre runs OpenMP threads of its own: KSP runs on one, so that the solve's sums do not
// depend on the thread count (results are the same for any).
class OneThread {
 public:
#ifdef _OPENMP
  OneThread() : threads_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(threads_); }

 private:
  int threads_;
#endif
};

// PETSc starts at the first solve that needs it, on the processes' MPI (or, by itself, on one
// process); its signal handlers stay off, muppm's interrupt handling is its own. It ends in
// processes::finish(), before MPI.
void start_petsc() {
  PetscBool started = PETSC_FALSE;
  check(PetscInitialized(&started), "PetscInitialized");
  if (started) return;
  check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "PetscOptionsSetValue");
  check(PetscInitializeNoArguments(), "PetscInitialize");
  processes::before_finish([] { PetscFinalize(); });
}

}  // namespace

// This process's rows in PETSc's numbering (each process's rows form a block, in ascending row),
// and where each of their entries is in the pattern's (column-major) values.
struct DistributedSolve::Petsc {
  std::vector<PetscInt> global;     // per row of the system: its PETSc number
  std::vector<Index> local_rows;    // this process's rows, ascending
  std::vector<PetscInt> row_start;  // per local row: its first entry (CSR), and the end
  std::vector<PetscInt> columns;    // per entry: the PETSc column, ascending within a row
  std::vector<Index> source;        // per entry: its index in the pattern's values
  std::vector<PetscScalar> values;
  ::Mat matrix = nullptr;                         // PETSc's types (muppm has a Mat and a Vec of its own)
  ::Vec x = nullptr, b = nullptr, all = nullptr;  // `all`: the whole solution, on every process
  VecScatter to_all = nullptr;
  KSP ksp = nullptr;

  ~Petsc() {
    PetscBool ended = PETSC_FALSE;
    PetscFinalized(&ended);
    if (ended) return;
    KSPDestroy(&ksp), VecScatterDestroy(&to_all), VecDestroy(&all), VecDestroy(&x), VecDestroy(&b), MatDestroy(&matrix);
  }
};

bool DistributedSolve::available() { return true; }

DistributedSolve::DistributedSolve(const Eigen::SparseMatrix<double>& pattern, const std::vector<int>& row_process,
                                   double tolerance)
    : petsc_(std::make_unique<Petsc>()) {
  start_petsc();
  Petsc& p = *petsc_;
  const Index n = static_cast<Index>(pattern.rows());
  const int me = processes::rank();
  std::vector<PetscInt> first(processes::count() + 1, 0);
  for (int q : row_process) ++first[q + 1];
  for (std::size_t q = 1; q < first.size(); ++q) first[q] += first[q - 1];
  p.global.resize(n);
  std::vector<PetscInt> next(first.begin(), first.end() - 1);
  std::vector<Index> local(n, -1);
  for (Index r = 0; r < n; ++r) {
    p.global[r] = next[row_process[r]]++;
    if (row_process[r] == me) local[r] = static_cast<Index>(p.local_rows.size()), p.local_rows.push_back(r);
  }
  struct Entry {
    PetscInt column;
    Index source;
  };
  std::vector<std::vector<Entry>> rows(p.local_rows.size());
  for (Index c = 0; c < n; ++c)
    for (Index k = pattern.outerIndexPtr()[c]; k < pattern.outerIndexPtr()[c + 1]; ++k)
      if (const Index r = pattern.innerIndexPtr()[k]; local[r] >= 0) rows[local[r]].push_back({p.global[c], k});
  p.row_start.push_back(0);
  for (auto& row : rows) {
    std::sort(row.begin(), row.end(), [](const Entry& a, const Entry& b) { return a.column < b.column; });
    for (const Entry& e : row) p.columns.push_back(e.column), p.source.push_back(e.source);
    p.row_start.push_back(static_cast<PetscInt>(p.columns.size()));
  }
  p.values.assign(p.columns.size(), 0.0);
  const PetscInt mine = static_cast<PetscInt>(p.local_rows.size());
  check(MatCreate(PETSC_COMM_WORLD, &p.matrix), "MatCreate");
  check(MatSetSizes(p.matrix, mine, mine, n, n), "MatSetSizes");
  check(MatSetType(p.matrix, MATAIJ), "MatSetType");
  check(MatSeqAIJSetPreallocationCSR(p.matrix, p.row_start.data(), p.columns.data(), p.values.data()), "preallocation");
  check(MatMPIAIJSetPreallocationCSR(p.matrix, p.row_start.data(), p.columns.data(), p.values.data()), "preallocation");
  check(MatSetOption(p.matrix, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE), "MatSetOption");
  check(MatCreateVecs(p.matrix, &p.x, &p.b), "MatCreateVecs");
  check(VecScatterCreateToAll(p.x, &p.to_all, &p.all), "VecScatterCreateToAll");
  // GMRES, right-preconditioned (it stops on the true residual), with BoomerAMG: the bulk
  // operator is a diffusion's, nearly symmetric; PETSC_OPTIONS (-ksp_type, -pc_type ...) overrides.
  check(KSPCreate(PETSC_COMM_WORLD, &p.ksp), "KSPCreate");
  check(KSPSetOperators(p.ksp, p.matrix, p.matrix), "KSPSetOperators");
  check(KSPSetType(p.ksp, KSPGMRES), "KSPSetType");
  check(KSPSetPCSide(p.ksp, PC_RIGHT), "KSPSetPCSide");
  check(KSPSetNormType(p.ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  check(KSPSetTolerances(p.ksp, tolerance, 0.0, PETSC_DEFAULT, 2000), "KSPSetTolerances");
  check(KSPSetInitialGuessNonzero(p.ksp, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  PC pc = nullptr;
  check(KSPGetPC(p.ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCHYPRE), "PCSetType");
  check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType");
  check(KSPSetFromOptions(p.ksp), "KSPSetFromOptions");
}

DistributedSolve::~DistributedSolve() = default;

void DistributedSolve::set_matrix(const Eigen::SparseMatrix<double>& matrix) {
  Petsc& p = *petsc_;
  const double* values = matrix.valuePtr();
  for (std::size_t e = 0; e < p.source.size(); ++e) p.values[e] = values[p.source[e]];
  for (std::size_t k = 0; k < p.local_rows.size(); ++k) {
    const PetscInt row = p.global[p.local_rows[k]], begin = p.row_start[k];
    check(MatSetValues(p.matrix, 1, &row, p.row_start[k + 1] - begin, p.columns.data() + begin, p.values.data() + begin,
                       INSERT_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(p.matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(p.matrix, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

Eigen::VectorXd DistributedSolve::solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd& guess) {
  Petsc& p = *petsc_;
  PetscScalar *x = nullptr, *b = nullptr;
  check(VecGetArray(p.x, &x), "VecGetArray");
  check(VecGetArray(p.b, &b), "VecGetArray");
  for (std::size_t k = 0; k < p.local_rows.size(); ++k) x[k] = guess[p.local_rows[k]], b[k] = rhs[p.local_rows[k]];
  check(VecRestoreArray(p.b, &b), "VecRestoreArray");
  check(VecRestoreArray(p.x, &x), "VecRestoreArray");
  {
    OneThread one;
    check(KSPSolve(p.ksp, p.b, p.x), "KSPSolve");
  }
  KSPConvergedReason reason;
  PetscInt its = 0;
  PetscReal residual = 0.0;
  check(KSPGetConvergedReason(p.ksp, &reason), "KSPGetConvergedReason");
  check(KSPGetIterationNumber(p.ksp, &its), "KSPGetIterationNumber");
  check(KSPGetResidualNorm(p.ksp, &residual), "KSPGetResidualNorm");
  last_iterations_ = its;
  if (reason < 0)
    throw InstabilityError(
        fmt::format("the implicit bulk-flow system did not converge: PETSc's {} stopped ({}) at residual "
                    "{:.3g} after {} iterations (fluid.bulk_solver: direct solves it exactly)",
                    method(), KSPConvergedReasons[reason], residual, static_cast<long>(its)));
  check(VecScatterBegin(p.to_all, p.x, p.all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  check(VecScatterEnd(p.to_all, p.x, p.all, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* all = nullptr;
  check(VecGetArrayRead(p.all, &all), "VecGetArrayRead");
  Eigen::VectorXd solution(static_cast<Index>(p.global.size()));
  for (std::size_t r = 0; r < p.global.size(); ++r) solution[static_cast<Index>(r)] = all[p.global[r]];
  check(VecRestoreArrayRead(p.all, &all), "VecRestoreArrayRead");
  return solution;
}

std::string DistributedSolve::method() const {
  KSPType ksp = nullptr;
  PCType pc = nullptr;
  PC preconditioner = nullptr;
  KSPGetType(petsc_->ksp, &ksp);
  KSPGetPC(petsc_->ksp, &preconditioner);
  PCGetType(preconditioner, &pc);
  return fmt::format("{} + {}", ksp ? ksp : "?", pc ? pc : "?");
}

#else  // no PETSc in this build: the case reader refuses fluid.bulk_solver: petsc

struct DistributedSolve::Petsc {};

bool DistributedSolve::available() { return false; }

DistributedSolve::DistributedSolve(const Eigen::SparseMatrix<double>&, const std::vector<int>&, double) {
  throw Error("fluid.bulk_solver: petsc: this muppm was built without PETSc (CMake MUPPM_PETSC)");
}
DistributedSolve::~DistributedSolve() = default;
void DistributedSolve::set_matrix(const Eigen::SparseMatrix<double>&) {}
Eigen::VectorXd DistributedSolve::solve(const Eigen::VectorXd&, const Eigen::VectorXd&) { return {}; }
std::string DistributedSolve::method() const { return ""; }

#endif

}  // namespace muppm
