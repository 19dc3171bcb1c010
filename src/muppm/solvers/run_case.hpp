// The driver of a run: builds the solver for the case's dimension, steps it to the end and
// writes the run directory (case.yaml, run.log, fields/*.vtu, fields.pvd, series.csv).
#pragma once

#include <optional>
#include <string>

#include "muppm/io/case.hpp"

namespace muppm {

struct RunOptions {
  std::string out_dir;
  int threads = 0;           // 0: OpenMP's default
  bool progress = true;      // progress line on stderr
  bool restart = false;      // go on from out_dir's checkpoint (docs/restart.md)
  long interrupt_after = 0;  // > 0: raise SIGINT after this step (tests of interruption and restart)
};

struct RunSummary {
  long steps = 0;
  double loop_seconds = 0.0;
  double bond_steps_per_second = 0.0;
  std::size_t points = 0, bonds = 0;
  double peak_memory_bytes = 0.0;  // the process's peak resident memory
};

// Throws InstabilityError (after writing what it had) when the run goes unstable.
RunSummary run_case(const Case& c, const RunOptions& options);

// Validates a case as far as a run would before its first step (points, families, stable step).
// Throws CaseError on the first failing check. Given ranks, returns the decomposition of its
// points over that many ranks (discretization/decomposition.hpp; Error for a bad count).
std::string check_case(const Case& c, std::optional<int> ranks = std::nullopt);

// The resolved case (YAML), as the checkpoint keeps it.
std::string resolved_case_yaml(const Case& c);

// The resolved case as a run writes it to case.yaml: the input with every default filled in, a
// case file that reads back to the same case.
std::string resolved_case_file_text(const Case& c);

}  // namespace muppm
