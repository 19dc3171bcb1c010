#include <gtest/gtest.h>

#include <cmath>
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

TEST(Archive, ChecksumSeesOneFlippedBit) {
  const std::string a = "the state of a run";
  std::string b = a;
  b[5] ^= 1;
  EXPECT_NE(fnv1a64(a), fnv1a64(b));
  EXPECT_EQ(fnv1a64("bc", fnv1a64("a")), fnv1a64("abc"));  // continues across parts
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
