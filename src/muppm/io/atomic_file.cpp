#include "muppm/io/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <utility>

#include "muppm/core/error.hpp"

namespace muppm {

void write_file_atomic(const std::string& path, std::string_view content) { write_file_atomic(path, {content}); }

void write_file_atomic(const std::string& path, std::initializer_list<std::string_view> parts) {
  AtomicFileWriter file(path);
  for (const std::string_view part : parts) file.write(part);
  file.commit();
}

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), tmp_(fmt::format("{}.tmp.{}", path_, static_cast<long>(::getpid()))) {
  file_ = std::fopen(tmp_.c_str(), "wb");
  if (!file_) throw Error(fmt::format("cannot write '{}'", tmp_));
}

AtomicFileWriter::~AtomicFileWriter() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(tmp_.c_str());
}

void AtomicFileWriter::fail() {
  if (file_) std::fclose(std::exchange(file_, nullptr));
  std::remove(tmp_.c_str());
  throw Error(fmt::format("failed writing '{}' (disk full?)", path_));
}

void AtomicFileWriter::write(std::string_view part) {
  if (std::fwrite(part.data(), 1, part.size(), file_) != part.size()) fail();
}

void AtomicFileWriter::write_at(std::uint64_t offset, std::string_view part) {
  const long end = std::ftell(file_);
  if (end < 0 || std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0) fail();
  write(part);
  if (std::fseek(file_, end, SEEK_SET) != 0) fail();
}

void AtomicFileWriter::commit() {
  if (std::fflush(file_) != 0) fail();  // a full disk shows here or in fclose
  if (std::fclose(std::exchange(file_, nullptr)) != 0) fail();
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw Error(fmt::format("cannot rename '{}' to '{}': {}", tmp_, path_, ec.message()));
}

}  // namespace muppm
