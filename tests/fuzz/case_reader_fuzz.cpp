// Fuzz target: any text given to the case reader either reads as a case or is refused with a
// CaseError (every problem with its key and line). Anything else — a crash, a sanitizer report,
// another exception escaping (it aborts the fuzzer) — is a defect of the reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "muppm/core/error.hpp"
#include "muppm/io/case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    muppm::read_case_text(text, "fuzz.yaml");
  } catch (const muppm::CaseError&) {
  }
  return 0;
}
