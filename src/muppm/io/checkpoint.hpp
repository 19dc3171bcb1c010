// Checkpoint files (docs/restart.md): the resolved case the run was started with and the run's
// state (core/archive.hpp) behind a header with a format version and a checksum, written whole.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace muppm {

inline constexpr std::uint32_t checkpoint_format_version = 3;

struct Checkpoint {
  std::string case_text;  // the resolved case (YAML) of the run that wrote it
  std::string state;      // the archive of the run's state
};

// DIR/checkpoint.bin: the one checkpoint of a run directory (each replaces the last).
std::string checkpoint_path(const std::string& run_dir);

void write_checkpoint(const std::string& path, std::string_view case_text, std::string_view state);

// Throws Error naming what is wrong: no file, not a checkpoint, another format version, truncated,
// a checksum that does not match.
Checkpoint read_checkpoint(const std::string& path);

// The first key in which `now` (a resolved case, YAML) differs from the checkpoint's resolved case, as "key: A in the
// checkpoint, B now" ("" when none). time.end and output's schedule and fields may change: they do
// not touch the state; output.probes may not (they are series columns).
std::string changed_case_key(const std::string& checkpoint_case, const std::string& now);

}  // namespace muppm
