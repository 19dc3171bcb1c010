#include "muppm/core/error.hpp"

#include <fmt/format.h>

namespace muppm {

std::string CaseIssue::format(const std::string& file) const {
  if (line > 0) return fmt::format("{}:{}: {}: {}", file, line, key, reason);
  return fmt::format("{}: {}: {}", file, key, reason);
}

static std::string join_issues(const std::string& file, const std::vector<CaseIssue>& issues) {
  std::string text = fmt::format("{} error(s) in case {}", issues.size(), file);
  for (const auto& issue : issues) text += "\n  " + issue.format(file);
  return text;
}

CaseError::CaseError(std::string file, std::vector<CaseIssue> issues)
    : Error(join_issues(file, issues)), issues_(std::move(issues)) {}

}  // namespace muppm
