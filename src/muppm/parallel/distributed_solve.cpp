#include "muppm/parallel/distributed_solve.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "muppm/core/error.hpp"
#include "muppm/parallel/processes.hpp"
#include "muppm/parallel/sparse_plugin.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace muppm {

namespace {

#ifdef MUPPM_HAVE_PETSC
namespace fs = std::filesystem;

// Where the plugin may be: MUPPM_PLUGIN_DIR, else beside the code that holds this function:
// libmuppm's folder (`<folder>/muppm`), or the executable's (`<folder>/../<libdir>/muppm` in an
// installed tree, wherever its prefix is moved; `<folder>/../lib/muppm` in the build tree, for
// bin/muppm, the tests and the benchmarks).
std::vector<fs::path> plugin_folders() {
  std::vector<fs::path> folders;
  if (const char* dir = std::getenv("MUPPM_PLUGIN_DIR"); dir && *dir) folders.emplace_back(dir);
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&plugin_folders), &info) != 0 && info.dli_fname) {
    const fs::path here = fs::path(info.dli_fname).parent_path();
    folders.push_back(here / "muppm");
    folders.push_back(here / ".." / MUPPM_INSTALL_LIBDIR / "muppm");
    folders.push_back(here / ".." / "lib" / "muppm");
  }
  return folders;
}
#endif

// The PETSc plugin, loaded once (and never unloaded: PETSc and MPI keep state to the end).
struct Plugin {
  plugin::MakeFunction make = nullptr;
  std::string failure;  // why it could not be loaded
};

const Plugin& petsc_plugin() {
  static const Plugin loaded = [] {
    Plugin p;
#ifdef MUPPM_HAVE_PETSC
    std::string tried;
    for (const fs::path& folder : plugin_folders()) {
      const fs::path file = folder / "muppm_petsc.so";
      std::error_code ignored;
      if (!fs::exists(file, ignored)) continue;
      void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        tried += fmt::format("; {}: {}", file.string(), dlerror());
        continue;
      }
      auto abi = reinterpret_cast<plugin::AbiFunction>(dlsym(handle, plugin::abi_symbol));
      auto make = reinterpret_cast<plugin::MakeFunction>(dlsym(handle, plugin::make_symbol));
      auto finish = reinterpret_cast<plugin::FinishFunction>(dlsym(handle, plugin::finish_symbol));
      if (!abi || !make || !finish || abi() != plugin::plugin_abi) {
        tried += fmt::format("; {}: not this build's plugin", file.string());
        continue;
      }
      processes::before_finish(finish);
      p.make = make;
      return p;
    }
    p.failure = "its plugin muppm_petsc.so was not found or did not load (MUPPM_PLUGIN_DIR names its folder)" + tried;
#else
    p.failure = "this muppm was built without PETSc (CMake MUPPM_PETSC; Debian's libpetsc-real-dev)";
#endif
    return p;
  }();
  return loaded;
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

// The plugin's errors are std::runtime_error; muppm's are Error.
template <class Work>
auto in_plugin(Work&& work) {
  try {
    return work();
  } catch (const std::runtime_error& e) {
    throw Error(fmt::format("fluid.bulk_solver: petsc: {}", e.what()));
  }
}

}  // namespace

bool DistributedSolve::available() { return petsc_plugin().make != nullptr; }

std::string DistributedSolve::unavailable_reason() { return petsc_plugin().failure; }

DistributedSolve::DistributedSolve(const Eigen::SparseMatrix<double>& pattern, const std::vector<int>& row_process,
                                   double tolerance) {
  const Plugin& plugin = petsc_plugin();
  if (!plugin.make) throw Error("fluid.bulk_solver: petsc: " + unavailable_reason());
  plugin::SparsePattern view;
  view.size = static_cast<std::int32_t>(pattern.rows());
  view.column_start = pattern.outerIndexPtr();
  view.row = pattern.innerIndexPtr();
  view.row_process = row_process.data();
  view.rank = processes::rank();
  view.processes = processes::count();
  view.tolerance = tolerance;
  solver_.reset(in_plugin([&] { return plugin.make(view); }));
}

DistributedSolve::~DistributedSolve() = default;

void DistributedSolve::set_matrix(const Eigen::SparseMatrix<double>& matrix) {
  in_plugin([&] { solver_->set_values(matrix.valuePtr()); });
}

Eigen::VectorXd DistributedSolve::solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd& guess) {
  Eigen::VectorXd solution(rhs.size());
  const plugin::SolveOutcome outcome = in_plugin([&] {
    OneThread one;
    return solver_->solve(rhs.data(), guess.data(), solution.data());
  });
  last_iterations_ = outcome.iterations;
  if (!outcome.converged)
    throw InstabilityError(
        fmt::format("the implicit bulk-flow system did not converge: PETSc's {} stopped ({}) at residual "
                    "{:.3g} after {} iterations (fluid.bulk_solver: direct solves it exactly)",
                    method(), outcome.reason, outcome.residual, outcome.iterations));
  return solution;
}

std::string DistributedSolve::method() const {
  return in_plugin([&] { return solver_->method(); });
}

}  // namespace muppm
