// Four points' bond loops walked side by side, one point per SIMD lane (GCC vector extensions,
// 4 doubles: one AVX register). Lane k runs point i_k's own bonds in the family's order, so each
// point's sums are made as a loop over one point makes them, whatever the grouping or the thread
// count. Each pass first copies what its bonds read of a neighbour into one record per point,
// so that a lane's neighbour is a few contiguous loads, transposed four lanes at a time. A lane
// past its last bond, or on a bond that does not count, reads its own point as the neighbour with
// zero weight: every term it adds is a zero, and a sum that starts at +0 is not changed by adding
// a zero of either sign. (-ffp-contract=off: a multiply and an add stay two roundings, as in
// scalar code; Eigen's small matrix products fuse some of theirs, so a lane loop that replaces
// them agrees with them to round-off, not bit for bit.)
#pragma once

#include <algorithm>
#include <vector>

#include "muppm/core/types.hpp"
#include "muppm/discretization/family.hpp"

namespace muppm::lanes {

inline constexpr int width = 4;
using Pack = double __attribute__((vector_size(32)));
// Built without AVX (MUPPM_NATIVE=OFF), GCC warns that a Pack passed by value is passed otherwise
// than with AVX: every such function here is inline, called only within one build.
#pragma GCC diagnostic ignored "-Wpsabi"

// The point lanes of one group: the points, where their bonds start and how many each walks.
struct Group {
  Index point[width];
  Index begin[width];
  Index count[width];
  Index longest = 0;
};

// The points a pass walks: those of a list (ascending), or, without one, all n points.
struct PointList {
  const std::vector<Index>* list;
  Index all;
  Index size() const { return list ? static_cast<Index>(list->size()) : all; }
  Index operator[](Index k) const { return list ? (*list)[k] : k; }
};

// Points first .. first + width - 1 of the list (lanes past its end repeat its last point and walk
// nothing); a point with walk(i) false walks no bond.
template <class Walks>
Group group_of(const Family& fam, const PointList& points, Index first, Walks walk) {
  Group g;
  const Index n = points.size();
  for (int k = 0; k < width; ++k) {
    const Index i = points[std::min<Index>(first + k, n - 1)];
    const bool walks = first + k < n && walk(i);
    g.point[k] = i;
    g.begin[k] = fam.begin(i);
    g.count[k] = walks ? fam.end(i) - fam.begin(i) : 0;
    g.longest = std::max(g.longest, g.count[k]);
  }
  return g;
}

// Points first .. first + width - 1 (those below n); a point with walk(i) false walks no bond.
template <class Walks>
Group group_at(const Family& fam, Index first, Index n, Walks walk) {
  return group_of(fam, PointList{nullptr, n}, first, walk);
}

// Step t of a group's walk: each lane's bond (0 past its last), the neighbour it reads (its own
// point where the bond does not count) and the bond's weight w and 1/|xi| (0 where it does not
// count). `counts(i, b)` says whether bond b of point i, walked, counts.
struct Step {
  Index bond[width], neighbour[width];
  double weight[width], inverse_length[width];
  Pack w() const { return Pack{weight[0], weight[1], weight[2], weight[3]}; }
  Pack inv_len() const { return Pack{inverse_length[0], inverse_length[1], inverse_length[2], inverse_length[3]}; }
};

template <class Counts>
[[gnu::always_inline]] inline Step step_at(const Group& g, const Family& fam, Index t, Counts counts) {
  Step step;
  for (int k = 0; k < width; ++k) {
    const bool walks = t < g.count[k];
    const Index b = walks ? g.begin[k] + t : 0;
    const bool counted = walks && counts(g.point[k], b);
    step.bond[k] = b;
    step.neighbour[k] = counted ? fam.neighbor[b] : g.point[k];
    step.weight[k] = counted ? fam.influence(b) : 0.0;
    step.inverse_length[k] = counted ? fam.inverse_length[b] : 0.0;
  }
  return step;
}

// Each point's record of `size` doubles (a constant), zeros and then what fill(i, record) writes;
// with `only`, the listed points' records (the others' are not read).
template <int size, class Fill>
void fill_records(RecordBuffer& records, Index n, Fill fill, const std::vector<Index>* only = nullptr) {
  // A pass reads only the rows it filled: the records only grow (the passes' rows differ in size),
  // and the old ones go before the larger are made, so that the two never coexist.
  const std::size_t needed = static_cast<std::size_t>(n) * static_cast<std::size_t>(size);
  if (records.size() < needed) {
    RecordBuffer().swap(records);
    records.resize(needed);
  }
  const PointList filled{only, n};
  const Index count = filled.size();
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < count; ++k) {
    const Index i = filled[k];
    double* r = records.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(size);
    std::fill(r, r + size, 0.0);
    fill(i, r);
  }
}

// The 4 x 4 block of doubles at rows[k] (one row per lane) transposed: out[c] holds component c
// of every lane.
[[gnu::always_inline]] inline void transpose(const double* const (&rows)[width], Pack (&out)[width]) {
  using Mask = long long __attribute__((vector_size(32)));
  using Unaligned = double __attribute__((vector_size(32), aligned(8)));  // one load, whatever the alignment
  Pack r[width];
  for (int k = 0; k < width; ++k) r[k] = *reinterpret_cast<const Unaligned*>(rows[k]);
  const Pack lo01 = __builtin_shuffle(r[0], r[1], Mask{0, 4, 2, 6}), hi01 = __builtin_shuffle(r[0], r[1], Mask{1, 5, 3, 7});
  const Pack lo23 = __builtin_shuffle(r[2], r[3], Mask{0, 4, 2, 6}), hi23 = __builtin_shuffle(r[2], r[3], Mask{1, 5, 3, 7});
  out[0] = __builtin_shuffle(lo01, lo23, Mask{0, 1, 4, 5});
  out[1] = __builtin_shuffle(hi01, hi23, Mask{0, 1, 4, 5});
  out[2] = __builtin_shuffle(lo01, lo23, Mask{2, 3, 6, 7});
  out[3] = __builtin_shuffle(hi01, hi23, Mask{2, 3, 6, 7});
}

// Blocks first_block .. first_block + blocks - 1 (of width doubles each) of the records of `size`
// doubles at record[at[k] * size], lane by lane: out[c] holds entry first_block * width + c of
// every lane's record.
template <int blocks>
[[gnu::always_inline]] inline void gather_blocks(const RecordBuffer& record, int size, const Index (&at)[width], Pack* out,
                                                 int first_block = 0) {
  for (int block = first_block; block < first_block + blocks; ++block) {
    const double* rows[width];
    for (int k = 0; k < width; ++k)
      rows[k] = record.data() + static_cast<std::size_t>(at[k]) * static_cast<std::size_t>(size) + block * width;
    Pack part[width];
    transpose(rows, part);
    for (int c = 0; c < width; ++c) out[(block - first_block) * width + c] = part[c];
  }
}

// The whole records of `size` doubles (a multiple of width), lane by lane.
template <int size>
[[gnu::always_inline]] inline void gather_records(const RecordBuffer& record, const Index (&at)[width], Pack (&out)[size]) {
  static_assert(size % width == 0);
  gather_blocks<size / width>(record, size, at, out);
}

// theta x xi lane by lane, as cross() in core/types.hpp makes it (2-D: theta out of plane).
inline void cross(const Pack (&t)[1], const Pack (&x)[2], Pack (&out)[2]) {
  out[0] = -t[0] * x[1];
  out[1] = t[0] * x[0];
}
inline void cross(const Pack (&t)[3], const Pack (&x)[3], Pack (&out)[3]) {
  out[0] = t[1] * x[2] - t[2] * x[1];
  out[1] = t[2] * x[0] - t[0] * x[2];
  out[2] = t[0] * x[1] - t[1] * x[0];
}
// a x b of two in-plane vectors: the out-of-plane component.
inline void cross(const Pack (&a)[2], const Pack (&b)[2], Pack (&out)[1]) { out[0] = a[0] * b[1] - a[1] * b[0]; }

}  // namespace muppm::lanes
