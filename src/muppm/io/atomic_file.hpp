// Output files are written whole: to a temporary file beside the target, then renamed over it,
// so a reader (or a run that dies) never sees half a file.
#pragma once

#include <string>
#include <string_view>

namespace muppm {

void write_file_atomic(const std::string& path, std::string_view content);

}  // namespace muppm
