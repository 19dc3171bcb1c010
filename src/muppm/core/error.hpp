// One error type for the whole code: where it happened (case file line/key, point id) and what.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace muppm {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// Raised when a run stops because it went unstable (NaN, runaway energy).
class InstabilityError : public Error {
 public:
  using Error::Error;
};

// Raised when a run stops on SIGINT or SIGTERM (after writing what it had); the process then
// exits with 128 + the signal number, as a shell expects of an interrupted program.
class InterruptedError : public Error {
 public:
  InterruptedError(const std::string& what, int signal) : Error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// One problem found in a case file: the key path, the line (1-based, 0 if unknown) and why.
struct CaseIssue {
  std::string key;
  int line = 0;
  std::string reason;
  std::string format(const std::string& file) const;
};

// Every problem of a case, collected before anything runs.
class CaseError : public Error {
 public:
  CaseError(std::string file, std::vector<CaseIssue> issues);
  const std::vector<CaseIssue>& issues() const { return issues_; }

 private:
  std::vector<CaseIssue> issues_;
};

}  // namespace muppm
