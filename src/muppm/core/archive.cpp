#include "muppm/core/archive.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace muppm {

namespace {
// A writer with a sink hands its bytes on once this many are buffered; a block at least this
// large goes to the sink straight from its memory.
constexpr std::size_t sink_part = std::size_t{4} << 20;
}  // namespace

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

void ArchiveWriter::block(std::string_view name, const void* data, std::size_t size) {
  begin_block(name, size);
  append(data, size);
}

void ArchiveWriter::begin_block(std::string_view name, std::uint64_t size) {
  if (open_left_ != 0) throw std::logic_error("ArchiveWriter: a block begun before the last one was whole");
  const auto name_size = static_cast<std::uint32_t>(name.size());
  bytes_.append(reinterpret_cast<const char*>(&name_size), sizeof name_size);
  bytes_.append(name);
  bytes_.append(reinterpret_cast<const char*>(&size), sizeof size);
  open_left_ = size;
}

void ArchiveWriter::append(const void* data, std::size_t size) {
  if (size > open_left_) throw std::logic_error("ArchiveWriter: more bytes than the block's count");
  open_left_ -= size;
  if (sink_ && size >= sink_part) {
    hand_on();
    sink_(std::string_view(static_cast<const char*>(data), size));
    return;
  }
  if (size > 0) bytes_.append(static_cast<const char*>(data), size);
  if (sink_ && bytes_.size() >= sink_part) hand_on();
}

void ArchiveWriter::flush() {
  if (open_left_ != 0) throw std::logic_error("ArchiveWriter: flushed inside a block");
  hand_on();
}

void ArchiveWriter::hand_on() {
  if (!sink_ || bytes_.empty()) return;
  sink_(bytes_);
  bytes_.clear();
}

ArchiveReader::ArchiveReader(std::string_view bytes, std::string where)
    : ArchiveReader(
          [bytes, offset = std::size_t{0}](char* to, std::size_t n) mutable {
            std::memcpy(to, bytes.data() + offset, n);
            offset += n;
          },
          bytes.size(), std::move(where)) {}

void ArchiveReader::ends_inside(std::string_view block_name) const {
  throw Error(fmt::format("{}: ends inside the block '{}' (truncated or not written by this muppm)", where_, block_name));
}

void ArchiveReader::take_known(void* to, std::size_t n, std::string_view block_name) {
  if (remaining_ < n) ends_inside(block_name);
  if (n > 0) source_(static_cast<char*>(to), n);
  remaining_ -= n;
}

std::uint64_t ArchiveReader::open_block(std::string_view name) {
  std::uint32_t name_size = 0;
  take_known(&name_size, sizeof name_size, name);
  if (name_size > remaining_) ends_inside(name);
  std::string found(name_size, '\0');
  take_known(found.data(), name_size, name);
  if (found != name)
    throw Error(
        fmt::format("{}: holds '{}' where this muppm expects '{}' (written by another version of muppm, or for "
                    "another kind of run)",
                    where_, found, name));
  std::uint64_t byte_count = 0;
  take_known(&byte_count, sizeof byte_count, name);
  if (byte_count > remaining_) ends_inside(name);
  block_name_ = name;
  return byte_count;
}

void ArchiveReader::take(void* to, std::size_t n) { take_known(to, n, block_name_); }

void ArchiveReader::skip(std::uint64_t n) {
  char scratch[4096];
  while (n > 0) {
    const std::size_t part = static_cast<std::size_t>(std::min<std::uint64_t>(n, sizeof scratch));
    take(scratch, part);
    n -= part;
  }
}

void ArchiveReader::mismatch(std::string_view name, std::size_t got, std::size_t unit) const {
  throw Error(fmt::format("{}: the block '{}' has {} bytes, not a whole number of {}-byte values", where_, name, got, unit));
}

}  // namespace muppm
