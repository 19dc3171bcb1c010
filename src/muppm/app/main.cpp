// The muppm command line: run a case, check a case (every error at once), version, help.
#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "muppm/core/error.hpp"
#include "muppm/io/atomic_file.hpp"
#include "muppm/io/case.hpp"
#include "muppm/parallel/distributed_solve.hpp"
#include "muppm/parallel/processes.hpp"
#include "muppm/solvers/run_case.hpp"
#include "muppm_git_version.hpp"

namespace {

// OpenMP threads wait passively unless the user chose (OMP_WAIT_POLICY): libgomp's default spins
// at every barrier, and a run whose partner core is taken by another process then crawls (V11:
// 35 s alone, 754 s next to another 2-thread run; docs/performance.md). libgomp reads the variable
// when it is loaded, before main, so the setting takes a re-exec of this program.
void wait_passively_by_default(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
  execv("/proc/self/exe", argv);  // returns only if it failed: run on with libgomp's default
}

// Under mpirun: MPI from the start of main to its end, whichever way main returns.
struct Processes {
  Processes(int& argc, char**& argv) { muppm::processes::start(argc, argv); }
  ~Processes() { muppm::processes::finish(); }
  Processes(const Processes&) = delete;
  Processes& operator=(const Processes&) = delete;
};

// An error of muppm's (muppm::Error) is met by every process at the same point: they all read the
// same case and hold the same state (the first process's files, which only it writes, end the
// whole run where they fail: run_case.cpp). Each process ends with its status. Anything else may
// have met only this one, and the others would wait for it: it ends the whole run.
int fail(int status, bool met_by_all, const std::string& message) {
  if (muppm::processes::root()) fmt::print(stderr, "{}\n", message);
  if (!met_by_all && muppm::processes::count() > 1) {
    if (!muppm::processes::root()) fmt::print(stderr, "muppm (process {}): {}\n", muppm::processes::rank(), message);
    muppm::processes::abort(status);
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  wait_passively_by_default(argv);
  const Processes processes(argc, argv);
  const bool root = muppm::processes::root();
  CLI::App app{"muppm: coupled micro-periporomechanics (dynamic fracture of unsaturated porous media)"};
  // Made only when asked for: whether PETSc is there loads its plugin.
  app.set_version_flag("--version", [] {
    return std::string("muppm ") + MUPPM_VERSION + " (git " + MUPPM_GIT_COMMIT + ")" +
           (muppm::processes::compiled_with_mpi() ? "; MPI" : "") + (muppm::DistributedSolve::available() ? "; PETSc" : "");
  });
  app.require_subcommand(1);

  std::string run_file, out_dir, check_file;
  int threads = 0;
  bool quiet = false;
  std::string restart_dir;
  long interrupt_after = 0;
  CLI::App* run = app.add_subcommand("run", "run a case; progress on stderr, results in --out");
  run->add_option("case", run_file, "case file (YAML)")->required();
  run->add_option("--out", out_dir, "output directory (default: out/<case name>)");
  run->add_option("--threads", threads, "OpenMP threads (default: all)")->check(CLI::PositiveNumber);
  run->add_flag("--quiet", quiet, "no progress line");
  run->add_option("--restart", restart_dir, "go on from the checkpoint of the run in this directory (its output directory)");
  run->add_option("--interrupt-after", interrupt_after, "raise SIGINT after this step (to test interruption and restart)")
      ->check(CLI::PositiveNumber);
  CLI::App* check = app.add_subcommand("check", "validate a case and report every error with its line and key");
  check->add_option("case", check_file, "case file (YAML)")->required();
  std::string resolved_file;
  check->add_option("--resolved", resolved_file, "write the resolved case (every default filled in, as a run's case.yaml) here");
  int ranks = 0;
  check->add_option("--ranks", ranks,
                    "print the decomposition of the points over this many ranks (owned points, bonds, ghosts, messages)");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run) {
      muppm::Case c = muppm::read_case_file(run_file);
      muppm::RunOptions options;
      if (!restart_dir.empty() && !out_dir.empty() && std::filesystem::path(out_dir) != std::filesystem::path(restart_dir))
        throw muppm::Error("--restart DIR goes on in DIR: leave --out out, or give the same directory");
      options.out_dir = !restart_dir.empty() ? restart_dir
                        : out_dir.empty()    ? (std::filesystem::path("out") / c.name).string()
                                             : out_dir;
      options.restart = !restart_dir.empty();
      options.interrupt_after = interrupt_after;
      options.threads = threads;
      options.progress = !quiet;
      auto summary = muppm::run_case(c, options);
      if (root)
        fmt::print("muppm: {} steps in {:.2f} s, {:.3e} bond-steps/s; results in {}\n", summary.steps, summary.loop_seconds,
                   summary.bond_steps_per_second, options.out_dir);
    } else if (*check) {
      muppm::Case c = muppm::read_case_file(check_file);
      const std::string decomposition =
          muppm::check_case(c, check->count("--ranks") > 0 ? std::optional<int>(ranks) : std::nullopt);
      if (root && !decomposition.empty()) fmt::print("{}\n", decomposition);
      if (root && !resolved_file.empty()) muppm::write_file_atomic(resolved_file, muppm::resolved_case_file_text(c));
      if (root) fmt::print("{}: ok\n", check_file);
    }
  } catch (const muppm::InterruptedError& e) {
    return fail(128 + e.signal(), true, fmt::format("\nmuppm: {}", e.what()));
  } catch (const muppm::InstabilityError& e) {
    return fail(3, true, fmt::format("muppm: {}", e.what()));
  } catch (const muppm::Error& e) {
    return fail(2, true, fmt::format("muppm: {}", e.what()));
  } catch (const std::exception& e) {
    return fail(4, false, fmt::format("muppm: unexpected error: {}", e.what()));
  }
  return 0;
}
