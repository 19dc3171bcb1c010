#include "muppm/core/archive.hpp"

#include <fmt/format.h>

namespace muppm {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

void ArchiveWriter::block(std::string_view name, const void* data, std::size_t size) {
  const auto name_size = static_cast<std::uint32_t>(name.size());
  const auto byte_count = static_cast<std::uint64_t>(size);
  bytes_.append(reinterpret_cast<const char*>(&name_size), sizeof name_size);
  bytes_.append(name);
  bytes_.append(reinterpret_cast<const char*>(&byte_count), sizeof byte_count);
  if (size > 0) bytes_.append(static_cast<const char*>(data), size);
}

std::string_view ArchiveReader::block(std::string_view name) {
  const auto take = [&](std::size_t n) {
    if (bytes_.size() - offset_ < n)
      throw Error(fmt::format("{}: ends inside the block '{}' (truncated or not written by this muppm)", where_, name));
    const std::string_view s = bytes_.substr(offset_, n);
    offset_ += n;
    return s;
  };
  std::uint32_t name_size = 0;
  std::memcpy(&name_size, take(sizeof name_size).data(), sizeof name_size);
  const std::string_view found = take(name_size);
  if (found != name)
    throw Error(
        fmt::format("{}: holds '{}' where this muppm expects '{}' (written by another version of muppm, or for "
                    "another kind of run)",
                    where_, found, name));
  std::uint64_t byte_count = 0;
  std::memcpy(&byte_count, take(sizeof byte_count).data(), sizeof byte_count);
  return take(static_cast<std::size_t>(byte_count));
}

void ArchiveReader::mismatch(std::string_view name, std::size_t got, std::size_t unit) const {
  throw Error(fmt::format("{}: the block '{}' has {} bytes, not a whole number of {}-byte values", where_, name, got, unit));
}

}  // namespace muppm
