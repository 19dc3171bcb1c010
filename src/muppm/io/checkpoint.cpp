#include "muppm/io/checkpoint.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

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

void write_checkpoint(const std::string& path, std::string_view case_text, std::string_view state) {
  Header h{};
  std::memcpy(h.magic, magic, sizeof magic);
  h.version = checkpoint_format_version;
  h.case_bytes = case_text.size();
  h.state_bytes = state.size();
  h.checksum = fnv1a64(state, fnv1a64(case_text));
  write_file_atomic(path, {std::string_view(reinterpret_cast<const char*>(&h), sizeof h), case_text, state});
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(
        fmt::format("no checkpoint '{}' (a run writes one when it is interrupted, SIGINT or SIGTERM, and as "
                    "output.checkpoint asks)",
                    path));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  Header h{};
  if (bytes.size() < sizeof h || std::memcmp(bytes.data(), magic, sizeof magic) != 0)
    throw Error(fmt::format("'{}' is not a muppm checkpoint (no MUPPMCKP header)", path));
  std::memcpy(&h, bytes.data(), sizeof h);
  if (h.version != checkpoint_format_version)
    throw Error(
        fmt::format("checkpoint '{}' has format version {}; this muppm reads version {} (restart it with the "
                    "muppm that wrote it)",
                    path, h.version, checkpoint_format_version));
  const std::uint64_t expected = sizeof h + h.case_bytes + h.state_bytes;
  if (bytes.size() != expected)
    throw Error(fmt::format("checkpoint '{}' is {} ({} bytes, its header says {})", path,
                            bytes.size() < expected ? "truncated" : "longer than written", bytes.size(), expected));
  Checkpoint c{bytes.substr(sizeof h, h.case_bytes), bytes.substr(sizeof h + h.case_bytes)};
  if (fnv1a64(c.state, fnv1a64(c.case_text)) != h.checksum)
    throw Error(fmt::format("checkpoint '{}' is corrupt: its checksum does not match its contents", path));
  return c;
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
