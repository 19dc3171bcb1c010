// A YAML walker that collects every problem of a case (line, key path, reason) instead of stopping
// at the first, knows which keys were asked for (so unknown keys are errors, not silent defaults),
// and writes the defaults it applies back into the tree, which then is the resolved case.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "muppm/core/error.hpp"

namespace muppm {

class CaseDiagnostics {
 public:
  void add(const std::string& key, int line, const std::string& reason) { issues_.push_back({key, line, reason}); }
  const std::vector<CaseIssue>& issues() const { return issues_; }
  bool ok() const { return issues_.empty(); }

 private:
  std::vector<CaseIssue> issues_;
};

class NodeReader {
 public:
  NodeReader(YAML::Node node, std::string path, CaseDiagnostics& diag);

  const std::string& path() const { return path_; }
  int line() const;
  int line_of(const std::string& key) const;
  std::string key_path(const std::string& key) const;
  bool has(const std::string& key) const;
  YAML::Node raw(const std::string& key) const;
  CaseDiagnostics& diagnostics() const { return *diag_; }
  void error(const std::string& key, const std::string& reason) const;

  // Scalars. Absent optional keys return nullopt; a present key of the wrong type is an error.
  std::optional<double> maybe_number(const std::string& key);
  double number(const std::string& key, double default_value);  // default written to the tree
  double required_number(const std::string& key);               // NaN when missing (error noted)
  std::optional<long> maybe_integer(const std::string& key);
  long integer(const std::string& key, long default_value);
  std::optional<std::string> maybe_string(const std::string& key);
  std::string string(const std::string& key, const std::string& default_value);
  bool boolean(const std::string& key, bool default_value);
  std::optional<std::vector<double>> maybe_numbers(const std::string& key, std::size_t size = 0);
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& default_value);

  // Structure.
  bool is_map(const std::string& key) const;
  bool is_sequence(const std::string& key) const;
  NodeReader child(const std::string& key);                  // a map; error if present and not a map
  std::vector<NodeReader> sequence(const std::string& key);  // a list of maps
  void mark_known(const std::string& key) { known_.insert(key); }

  // Value checks; each notes a named error and returns whether the value passed.
  bool require_positive(const std::string& key, double value);
  bool require_non_negative(const std::string& key, double value);
  bool require_range(const std::string& key, double value, double lo, double hi, bool open_hi = false);

  // Reports every key of this map that nobody asked for. Call after reading the map.
  void finish();

  YAML::Node node() const { return node_; }

 private:
  YAML::Node node_;
  std::string path_;
  CaseDiagnostics* diag_;
  std::set<std::string> known_;
};

// Parses a number written as YAML scalar, accepting "inf" and "1e9"-style text.
std::optional<double> parse_number(const YAML::Node& scalar);
// The reason a value is not a number, with a hint for fractions (1/3) and units (5 GPa).
std::string not_a_number(const YAML::Node& value);

}  // namespace muppm
