#include "muppm/io/node_reader.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace muppm {

std::optional<double> parse_number(const YAML::Node& scalar) {
  if (!scalar.IsScalar()) return std::nullopt;
  std::string text = scalar.Scalar();
  if (text == "inf" || text == ".inf" || text == "+inf" || text == "infinity") return std::numeric_limits<double>::infinity();
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!text.empty() && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

// Why a value is not a number, with the hint that fits what was written: a fraction such as
// 1/3 gets its decimal value, a unit gets the SI form.
std::string not_a_number(const YAML::Node& value) {
  if (!value.IsScalar()) return "expected a number in SI units, got a map or list";
  const std::string text = value.Scalar();
  if (const auto slash = text.find('/'); slash != std::string::npos) {
    YAML::Node top(text.substr(0, slash)), bottom(text.substr(slash + 1));
    const auto a = parse_number(top), b = parse_number(bottom);
    if (a && b && *b != 0.0)
      return fmt::format("expected a number, got the fraction '{}': write it as a decimal, {:.10g} (YAML has no arithmetic)",
                         text, *a / *b);
  }
  return fmt::format("expected a number in SI units, got '{}' (write 5 GPa as 5.0e9)", text);
}

NodeReader::NodeReader(YAML::Node node, std::string path, CaseDiagnostics& diag)
    : node_(std::move(node)), path_(std::move(path)), diag_(&diag) {}

int NodeReader::line() const { return node_.IsDefined() ? node_.Mark().line + 1 : 0; }

int NodeReader::line_of(const std::string& key) const {
  const YAML::Node& c = node_;
  if (!c.IsMap()) return line();
  YAML::Node sub = c[key];
  if (sub.IsDefined() && sub.Mark().line >= 0) return sub.Mark().line + 1;
  return line();
}

std::string NodeReader::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool NodeReader::has(const std::string& key) const {
  const YAML::Node& c = node_;
  return c.IsMap() && c[key].IsDefined() && !c[key].IsNull();
}

YAML::Node NodeReader::raw(const std::string& key) const {
  const YAML::Node& c = node_;
  if (!c.IsMap()) return YAML::Node();
  const YAML::Node sub = c[key];
  return sub.IsDefined() ? sub : YAML::Node();  // an absent key: a null node, not an invalid one
}

void NodeReader::error(const std::string& key, const std::string& reason) const {
  diag_->add(key_path(key), line_of(key), reason);
}

std::optional<double> NodeReader::maybe_number(const std::string& key) {
  known_.insert(key);
  if (!has(key)) return std::nullopt;
  auto value = parse_number(raw(key));
  if (!value) {
    error(key, not_a_number(raw(key)));
    return std::nullopt;
  }
  return value;
}

double NodeReader::number(const std::string& key, double default_value) {
  bool present = has(key);
  auto value = maybe_number(key);
  if (value) return *value;
  if (!present && node_.IsMap()) node_[key] = default_value;
  return default_value;
}

double NodeReader::required_number(const std::string& key) {
  bool present = has(key);
  auto value = maybe_number(key);
  if (!present) error(key, "required key is missing");
  return value.value_or(std::numeric_limits<double>::quiet_NaN());
}

std::optional<long> NodeReader::maybe_integer(const std::string& key) {
  known_.insert(key);
  if (!has(key)) return std::nullopt;
  auto value = parse_number(raw(key));
  if (!value || std::floor(*value) != *value || std::abs(*value) > 1e15) {
    error(key, "expected an integer");
    return std::nullopt;
  }
  return static_cast<long>(*value);
}

long NodeReader::integer(const std::string& key, long default_value) {
  bool present = has(key);
  auto value = maybe_integer(key);
  if (value) return *value;
  if (!present && node_.IsMap()) node_[key] = default_value;
  return default_value;
}

std::optional<std::string> NodeReader::maybe_string(const std::string& key) {
  known_.insert(key);
  if (!has(key)) return std::nullopt;
  if (!raw(key).IsScalar()) {
    error(key, "expected a text value");
    return std::nullopt;
  }
  return raw(key).Scalar();
}

std::string NodeReader::string(const std::string& key, const std::string& default_value) {
  bool present = has(key);
  auto value = maybe_string(key);
  if (value) return *value;
  if (!present && node_.IsMap()) node_[key] = default_value;
  return default_value;
}

bool NodeReader::boolean(const std::string& key, bool default_value) {
  known_.insert(key);
  if (!has(key)) {
    if (node_.IsMap()) node_[key] = default_value;
    return default_value;
  }
  const std::string text = raw(key).IsScalar() ? raw(key).Scalar() : "";
  if (text == "true" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "no" || text == "off") return false;
  error(key, "expected true or false");
  return default_value;
}

std::optional<std::vector<double>> NodeReader::maybe_numbers(const std::string& key, std::size_t size) {
  known_.insert(key);
  if (!has(key)) return std::nullopt;
  YAML::Node list = raw(key);
  if (!list.IsSequence()) {
    error(key, size ? fmt::format("expected a list of {} numbers", size) : "expected a list of numbers");
    return std::nullopt;
  }
  if (size && list.size() != size) {
    error(key, fmt::format("expected {} numbers, got {}", size, list.size()));
    return std::nullopt;
  }
  std::vector<double> values;
  for (const auto& item : list) {
    auto value = parse_number(item);
    if (!value) {
      error(key, "every entry must be a number: " + not_a_number(item));
      return std::nullopt;
    }
    values.push_back(*value);
  }
  return values;
}

std::vector<std::string> NodeReader::strings(const std::string& key, const std::vector<std::string>& default_value) {
  known_.insert(key);
  if (!has(key)) {
    if (node_.IsMap()) node_[key] = default_value;
    return default_value;
  }
  YAML::Node list = raw(key);
  if (!list.IsSequence()) {
    error(key, "expected a list of names");
    return default_value;
  }
  std::vector<std::string> values;
  for (const auto& item : list) {
    if (!item.IsScalar()) {
      error(key, "every entry must be a name");
      return default_value;
    }
    values.push_back(item.Scalar());
  }
  return values;
}

bool NodeReader::is_map(const std::string& key) const { return has(key) && raw(key).IsMap(); }
bool NodeReader::is_sequence(const std::string& key) const { return has(key) && raw(key).IsSequence(); }

NodeReader NodeReader::child(const std::string& key) {
  known_.insert(key);
  if (has(key) && !raw(key).IsMap()) {
    error(key, "expected a map of keys");
    return NodeReader(YAML::Node(YAML::NodeType::Map), key_path(key), *diag_);
  }
  if (!has(key)) {
    // An absent section: read defaults into a new map that becomes part of the resolved case.
    if (node_.IsMap()) node_[key] = YAML::Node(YAML::NodeType::Map);
    return NodeReader(node_.IsMap() ? node_[key] : YAML::Node(YAML::NodeType::Map), key_path(key), *diag_);
  }
  return NodeReader(node_[key], key_path(key), *diag_);
}

std::vector<NodeReader> NodeReader::sequence(const std::string& key) {
  known_.insert(key);
  std::vector<NodeReader> items;
  if (!has(key)) return items;
  YAML::Node list = node_[key];
  if (!list.IsSequence()) {
    error(key, "expected a list");
    return items;
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    std::string item_path = fmt::format("{}[{}]", key_path(key), k);
    if (!list[k].IsMap()) {
      diag_->add(item_path, list[k].Mark().line + 1, "expected a map of keys");
      continue;
    }
    items.emplace_back(list[k], item_path, *diag_);
  }
  return items;
}

bool NodeReader::require_positive(const std::string& key, double value) {
  if (std::isnan(value)) return false;
  if (value > 0.0) return true;
  error(key, fmt::format("must be positive, got {}", value));
  return false;
}

bool NodeReader::require_non_negative(const std::string& key, double value) {
  if (std::isnan(value)) return false;
  if (value >= 0.0) return true;
  error(key, fmt::format("must not be negative, got {}", value));
  return false;
}

bool NodeReader::require_range(const std::string& key, double value, double lo, double hi, bool open_hi) {
  if (std::isnan(value)) return false;
  bool ok = value >= lo && (open_hi ? value < hi : value <= hi);
  if (!ok) error(key, fmt::format("must lie in [{}, {}{}, got {}", lo, hi, open_hi ? ")" : "]", value));
  return ok;
}

void NodeReader::finish() {
  const YAML::Node& c = node_;
  if (!c.IsMap()) return;
  for (const auto& entry : c) {
    const std::string key = entry.first.Scalar();
    if (!known_.count(key)) {
      diag_->add(key_path(key), entry.first.Mark().line + 1, "unknown key (check its spelling in docs/case-format.md)");
    }
  }
}

}  // namespace muppm
