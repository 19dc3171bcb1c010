// Checkpoint files (docs/restart.md): the resolved case the run was started with and the run's
// state (core/archive.hpp) behind a header with a format version and a checksum, written whole
// (a temporary file renamed over the last). The state streams to and from the file: neither end
// holds the file's bytes in memory.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "muppm/core/archive.hpp"

namespace muppm {

inline constexpr std::uint32_t checkpoint_format_version = 3;

struct Checkpoint {
  std::string path;
  std::string case_text;                            // the resolved case (YAML) of the run that wrote it
  std::uint64_t state_offset = 0, state_bytes = 0;  // where in the file the archive of the run's state is
};

// DIR/checkpoint.bin: the one checkpoint of a run directory (each replaces the last).
std::string checkpoint_path(const std::string& run_dir);

// `write_state` visits the run's state with an archive that streams it to the file.
void write_checkpoint(const std::string& path, std::string_view case_text,
                      const std::function<void(ArchiveWriter&)>& write_state);

// Checks the file and reads its case: throws Error naming what is wrong (no file, not a
// checkpoint, another format version, truncated, a checksum that does not match).
Checkpoint read_checkpoint(const std::string& path);
// A reader of the checkpoint's state, straight from the file.
ArchiveReader state_reader(const Checkpoint& checkpoint);

// The first key in which `now` (a resolved case, YAML) differs from the checkpoint's resolved case, as "key: A in the
// checkpoint, B now" ("" when none). time.end and output's schedule and fields may change: they do
// not touch the state; output.probes may not (they are series columns).
std::string changed_case_key(const std::string& checkpoint_case, const std::string& now);

}  // namespace muppm
