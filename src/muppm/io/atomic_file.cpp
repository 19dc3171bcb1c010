#include "muppm/io/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "muppm/core/error.hpp"

namespace muppm {

void write_file_atomic(const std::string& path, std::string_view content) { write_file_atomic(path, {content}); }

void write_file_atomic(const std::string& path, std::initializer_list<std::string_view> parts) {
  const std::string tmp = fmt::format("{}.tmp.{}", path, static_cast<long>(::getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw Error(fmt::format("cannot write '{}'", tmp));
  bool ok = true;
  for (const std::string_view part : parts) ok = ok && std::fwrite(part.data(), 1, part.size(), f) == part.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    std::remove(tmp.c_str());
    throw Error(fmt::format("failed writing '{}' (disk full?)", path));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(fmt::format("cannot rename '{}' to '{}': {}", tmp, path, ec.message()));
}

}  // namespace muppm
