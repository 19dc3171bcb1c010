#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <limits>

#include "muppm/core/archive.hpp"
#include "muppm/core/types.hpp"
#include "muppm/io/checkpoint.hpp"

using namespace muppm;

namespace {
// An owner of state as the solvers are: one visit function for both directions.
struct Owner {
  Array<Vec<2>> vectors;
  std::vector<unsigned char> flags;
  std::vector<std::string> lines;
  std::vector<std::vector<double>> rows;
  std::vector<std::pair<double, std::string>> named;
  double scalar = 0.0;
  long count = 0;
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("vectors", vectors), ar("flags", flags), ar("lines", lines), ar("rows", rows), ar("named", named);
    ar("scalar", scalar), ar("count", count);
  }
};

Owner sample() {
  Owner o;
  o.vectors = {Vec<2>(1.0, -0.0), Vec<2>(std::numeric_limits<double>::denorm_min(), 1.0 / 3.0)};
  o.flags = {0, 1, 255};
  o.lines = {"first", "", "third line"};
  o.rows = {{1.0, 2.0}, {}, {std::nan("")}};
  o.named = {{0.5, "fields/step_00000001.vtu"}};
  o.scalar = std::nextafter(1.0, 2.0);
  o.count = -7;
  return o;
}
}  // namespace

// Every value comes back bit for bit (signed zero, denormals, NaN, empty lists and strings).
TEST(Archive, RoundTripsEveryBit) {
  Owner saved = sample();
  ArchiveWriter w;
  saved.checkpoint(w);
  Owner restored;
  ArchiveReader r(w.bytes(), "test");
  restored.checkpoint(r);
  EXPECT_TRUE(r.done());
  ASSERT_EQ(restored.vectors.size(), 2u);
  EXPECT_TRUE(std::signbit(restored.vectors[0][1]));
  EXPECT_EQ(restored.vectors[1][0], std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(restored.vectors[1][1], 1.0 / 3.0);
  EXPECT_EQ(restored.flags, saved.flags);
  EXPECT_EQ(restored.lines, saved.lines);
  ASSERT_EQ(restored.rows.size(), 3u);
  EXPECT_TRUE(restored.rows[1].empty());
  EXPECT_TRUE(std::isnan(restored.rows[2][0]));
  EXPECT_EQ(restored.named, saved.named);
  EXPECT_EQ(restored.scalar, saved.scalar);
  EXPECT_EQ(restored.count, -7);
}

// A reader that meets another block than it expects, or runs out, says which block.
TEST(Archive, NamesTheBlockItCannotRead) {
  ArchiveWriter w;
  double x = 1.0;
  w("alpha", x);
  ArchiveReader wrong(w.bytes(), "ck");
  EXPECT_THROW(
      {
        try {
          wrong("beta", x);
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("holds 'alpha' where this muppm expects 'beta'"), std::string::npos);
          throw;
        }
      },
      Error);
  const std::string cut = w.bytes().substr(0, w.bytes().size() - 3);
  ArchiveReader short_read(cut, "ck");
  EXPECT_THROW(short_read("alpha", x), Error);
}

// A writer with a sink hands on the same bytes as one that keeps them, whether a block comes
// whole (a large one straight from its memory) or in parts; a reader with a source that gives a
// few bytes at a time reads them back, keeping parts of a block and skipping the rest.
TEST(Archive, StreamsTheSameBytesBothWays) {
  Owner saved = sample();
  const std::vector<double> large(700000, 0.25);  // over the writer's 4 MiB part
  std::vector<double> pieces(1000);
  for (std::size_t k = 0; k < pieces.size(); ++k) pieces[k] = 0.5 * static_cast<double>(k);
  const auto write = [&](ArchiveWriter& w) {
    saved.checkpoint(w);
    w("large", large);
    w.begin_block("pieces", pieces.size() * sizeof(double));
    w.append(pieces.data(), 300 * sizeof(double));
    w.append(pieces.data() + 300, 700 * sizeof(double));
    w("count", saved.count);
  };
  ArchiveWriter kept;
  write(kept);
  std::string streamed;
  std::size_t parts = 0;
  ArchiveWriter sunk([&](std::string_view part) { streamed.append(part), ++parts; });
  write(sunk);
  sunk.flush();
  EXPECT_EQ(streamed, kept.bytes());
  EXPECT_GE(parts, 3u);  // before the large block, the block itself, the rest

  std::size_t offset = 0;
  ArchiveReader r(
      [&](char* to, std::size_t n) {
        for (std::size_t k = 0; k < n; k += 7) {  // seven bytes a call at most
          const std::size_t part = std::min<std::size_t>(7, n - k);
          std::memcpy(to + k, streamed.data() + offset, part);
          offset += part;
        }
      },
      streamed.size(), "stream");
  Owner restored;
  restored.checkpoint(r);
  EXPECT_EQ(restored.lines, saved.lines);
  std::vector<double> large_back;
  r("large", large_back);
  EXPECT_EQ(large_back, large);
  ASSERT_EQ(r.open_block("pieces"), pieces.size() * sizeof(double));
  double second_half_first = 0.0;
  r.skip(500 * sizeof(double));
  r.take(&second_half_first, sizeof(double));
  EXPECT_EQ(second_half_first, 250.0);
  r.skip(499 * sizeof(double));
  long count = 0;
  r("count", count);
  EXPECT_EQ(count, -7);
  EXPECT_TRUE(r.done());
}

TEST(Archive, ChecksumSeesOneFlippedBit) {
  const std::string a = "the state of a run";
  std::string b = a;
  b[5] ^= 1;
  EXPECT_NE(fnv1a64(a), fnv1a64(b));
  EXPECT_EQ(fnv1a64("bc", fnv1a64("a")), fnv1a64("abc"));  // continues across parts
}

// The file streams both ways: the state read back from it is the state written; a write that
// fails on the way leaves the last checkpoint as it was and no temporary file.
TEST(Checkpoint, StreamsTheStateThroughTheFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("muppm-ck-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string path = checkpoint_path(dir.string());
  Owner saved = sample();
  const std::vector<double> large(700000, -1.5);
  write_checkpoint(path, "case: text\n", [&](ArchiveWriter& w) { saved.checkpoint(w), w("large", large); });
  const Checkpoint c = read_checkpoint(path);
  EXPECT_EQ(c.case_text, "case: text\n");
  ArchiveReader r = state_reader(c);
  Owner restored;
  std::vector<double> large_back;
  restored.checkpoint(r), r("large", large_back);
  EXPECT_TRUE(r.done());
  EXPECT_EQ(restored.named, saved.named);
  EXPECT_EQ(large_back, large);

  const auto size = std::filesystem::file_size(path);
  EXPECT_THROW(write_checkpoint(path, "another case\n",
                                [&](ArchiveWriter& w) {
                                  w("large", large);
                                  throw Error("the visit fails");
                                }),
               Error);
  EXPECT_EQ(std::filesystem::file_size(path), size);
  EXPECT_EQ(read_checkpoint(path).case_text, "case: text\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  std::filesystem::remove_all(dir);
}

// A restart may change time.end and output's schedule, not the physics nor output.probes.
TEST(Checkpoint, ChangedCaseKey) {
  const std::string base = "material: {youngs_modulus: 5e9}\ntime: {end: 1}\noutput: {every: 10, probes: {a: [0, 1]}}\n";
  EXPECT_EQ(changed_case_key(base, base), "");
  EXPECT_EQ(changed_case_key(base, "material: {youngs_modulus: 5e9}\ntime: {end: 2}\noutput: {every: 3, probes: {a: [0, 1]}}\n"),
            "");
  EXPECT_EQ(changed_case_key(base, "material: {youngs_modulus: 6e9}\ntime: {end: 1}\noutput: {every: 10, probes: {a: [0, 1]}}\n"),
            "material.youngs_modulus: 5e9 in the checkpoint, 6e9 now");
  EXPECT_EQ(changed_case_key(base, "material: {youngs_modulus: 5e9}\ntime: {end: 1}\noutput: {every: 10, probes: {a: [0, 2]}}\n"),
            "output.probes.a[1]: 1 in the checkpoint, 2 now");
  EXPECT_EQ(
      changed_case_key(
          base, "material: {youngs_modulus: 5e9, porosity: 0.2}\ntime: {end: 1}\noutput: {every: 10, probes: {a: [0, 1]}}\n"),
      "material.porosity: (absent) in the checkpoint, 0.2 now");
}
