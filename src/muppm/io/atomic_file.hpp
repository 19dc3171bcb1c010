// Output files are written whole: to a temporary file beside the target, then renamed over it,
// so a reader (or a run that dies) never sees half a file.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace muppm {

void write_file_atomic(const std::string& path, std::string_view content);
// The parts one after the other (a large file without joining them in memory first).
void write_file_atomic(const std::string& path, std::initializer_list<std::string_view> parts);

}  // namespace muppm
