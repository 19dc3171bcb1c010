#include "muppm/io/checkpoint.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "muppm/core/archive.hpp"
#include "muppm/core/error.hpp"
#include "muppm/io/atomic_file.hpp"

namespace muppm {

namespace {

constexpr char magic[8] = {'M', 'U', 'P', 'P', 'M', 'C', 'K', 'P'};

// magic, format version, reserved, case bytes, state bytes, checksum of case + state.
struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t reserved;
  std::uint64_t case_bytes;
  std::uint64_t state_bytes;
  std::uint64_t checksum;
};

// Every scalar of a YAML tree by its key path ("material.youngs_modulus", "boundaries[2].face").
void flatten(const YAML::Node& node, const std::string& path, std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& entry : node)
      flatten(entry.second, path.empty() ? entry.first.Scalar() : path + "." + entry.first.Scalar(), out);
  } else if (node.IsSequence()) {
    for (std::size_t k = 0; k < node.size(); ++k) flatten(node[k], fmt::format("{}[{}]", path, k), out);
  } else {
    out[path] = node.IsNull() ? "null" : node.Scalar();
  }
}

// Keys a restart may change: they do not touch the state.
bool may_change(const std::string& key) {
  const auto under = [&](const char* prefix) {
    return key == prefix || key.rfind(std::string(prefix) + ".", 0) == 0 || key.rfind(std::string(prefix) + "[", 0) == 0;
  };
  if (under("output.probes")) return false;
  return under("time.end") || under("output");
}

}  // namespace

std::string checkpoint_path(const std::string& run_dir) { return (std::filesystem::path(run_dir) / "checkpoint.bin").string(); }

void write_checkpoint(const std::string& path, std::string_view case_text,
                      const std::function<void(ArchiveWriter&)>& write_state) {
  Header h{};
  std::memcpy(h.magic, magic, sizeof magic);
  h.version = checkpoint_format_version;
  h.case_bytes = case_text.size();
  AtomicFileWriter file(path);
  file.write(std::string_view(reinterpret_cast<const char*>(&h), sizeof h));  // its sizes come at the end
  file.write(case_text);
  std::uint64_t checksum = fnv1a64(case_text);
  ArchiveWriter state([&](std::string_view part) {
    checksum = fnv1a64(part, checksum);
    h.state_bytes += part.size();
    file.write(part);
  });
  write_state(state);
  state.flush();
  h.checksum = checksum;
  file.write_at(0, std::string_view(reinterpret_cast<const char*>(&h), sizeof h));
  file.commit();
}

namespace {
// Fills `n` bytes at `to` from `in`, or throws naming the file.
void read_exactly(std::ifstream& in, char* to, std::size_t n, const std::string& path) {
  if (!in.read(to, static_cast<std::streamsize>(n)))
    throw Error(fmt::format("checkpoint '{}' could not be read (changed while it was read?)", path));
}
}  // namespace

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(
        fmt::format("no checkpoint '{}' (a run writes one when it is interrupted, SIGINT or SIGTERM, and as "
                    "output.checkpoint asks)",
                    path));
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  Header h{};
  if (ec || size < sizeof h || !in.read(reinterpret_cast<char*>(&h), sizeof h) || std::memcmp(h.magic, magic, sizeof magic) != 0)
    throw Error(fmt::format("'{}' is not a muppm checkpoint (no MUPPMCKP header)", path));
  if (h.version != checkpoint_format_version)
    throw Error(
        fmt::format("checkpoint '{}' has format version {}; this muppm reads version {} (restart it with the "
                    "muppm that wrote it)",
                    path, h.version, checkpoint_format_version));
  const std::uint64_t expected = sizeof h + h.case_bytes + h.state_bytes;
  if (size != expected)
    throw Error(fmt::format("checkpoint '{}' is {} ({} bytes, its header says {})", path,
                            size < expected ? "truncated" : "longer than written", size, expected));
  Checkpoint c{path, std::string(h.case_bytes, '\0'), sizeof h + h.case_bytes, h.state_bytes};
  read_exactly(in, c.case_text.data(), c.case_text.size(), path);
  std::uint64_t checksum = fnv1a64(c.case_text);
  std::string part(std::size_t{16} << 20, '\0');
  for (std::uint64_t left = h.state_bytes; left > 0;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, part.size()));
    read_exactly(in, part.data(), n, path);
    checksum = fnv1a64(std::string_view(part.data(), n), checksum);
    left -= n;
  }
  if (checksum != h.checksum)
    throw Error(fmt::format("checkpoint '{}' is corrupt: its checksum does not match its contents", path));
  return c;
}

ArchiveReader state_reader(const Checkpoint& checkpoint) {
  auto in = std::make_shared<std::ifstream>(checkpoint.path, std::ios::binary);
  if (!*in || !in->seekg(static_cast<std::streamoff>(checkpoint.state_offset)))
    throw Error(fmt::format("checkpoint '{}' could not be read (changed while it was read?)", checkpoint.path));
  return ArchiveReader([in, path = checkpoint.path](char* to, std::size_t n) { read_exactly(*in, to, n, path); },
                       checkpoint.state_bytes, checkpoint.path);
}

std::string changed_case_key(const std::string& checkpoint_case, const std::string& now) {
  std::map<std::string, std::string> before, after;
  flatten(YAML::Load(checkpoint_case), "", before);
  flatten(YAML::Load(now), "", after);
  for (auto& [key, value] : before) after.try_emplace(key, "(absent)");
  for (auto& [key, value] : after) before.try_emplace(key, "(absent)");
  for (const auto& [key, value] : before)
    if (!may_change(key) && after.at(key) != value)
      return fmt::format("{}: {} in the checkpoint, {} now", key, value, after.at(key));
  return "";
}

}  // namespace muppm
