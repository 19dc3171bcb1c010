// Output files are written whole: to a temporary file beside the target, then renamed over it,
// so a reader (or a run that dies) never sees half a file.
#pragma once

#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>

namespace muppm {

void write_file_atomic(const std::string& path, std::string_view content);
// The parts one after the other (a large file without joining them in memory first).
void write_file_atomic(const std::string& path, std::initializer_list<std::string_view> parts);

// A file written part by part (a checkpoint of gigabytes, never whole in memory): the parts go to
// the temporary file, commit() renames it over `path`; without commit() (an error on the way) the
// temporary file is removed and `path` is left as it was.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();
  void write(std::string_view part);
  // Over bytes written already (a header whose sizes are known only at the end).
  void write_at(std::uint64_t offset, std::string_view part);
  void commit();

 private:
  [[noreturn]] void fail();
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
};

}  // namespace muppm
