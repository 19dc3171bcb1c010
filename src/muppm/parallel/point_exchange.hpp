// The exchange of a distributed run's split passes (docs/architecture.md, "Distributed runs"):
// every process holds the whole state, each makes a bond pass's results for the points it owns
// (the decomposition's), and `share` gives every process every owner's values. A point's value
// is made by the same code from the same inputs whichever process owns it, so the run's results
// are those of one process, bit for bit.
#pragma once

#include <algorithm>
#include <cstring>
#include <type_traits>
#include <utility>
#include <vector>

#include "muppm/core/types.hpp"
#include "muppm/discretization/decomposition.hpp"
#include "muppm/discretization/family.hpp"
#include "muppm/parallel/processes.hpp"

namespace muppm {

// Which points a ghost exchange moves: this process's points that each other process reads
// (process by process), and this process's ghosts by the process that owns them.
struct GhostLists {
  std::vector<Index> send, receive;
  std::vector<int> send_counts, send_first, receive_counts, receive_first;  // per process
};

class PointExchange {
 public:
  // The decomposition's owners, seen from this process (processes::rank()). `own_families_only`:
  // `family` holds the families of this process's points and ghosts only.
  PointExchange(const Decomposition& d, const Family& family, bool own_families_only = false);
  bool own_families_only() const { return own_families_only_; }

  const std::vector<Index>& owned() const { return owned_[rank_]; }  // this process's points, ascending
  // This process's points and ghosts, ascending: all that its bond passes read.
  const std::vector<Index>& local() const { return local_; }
  // The points of `points` this process owns, in their order (a pass's list, split).
  std::vector<Index> mine(const std::vector<Index>& points) const;
  int processes() const { return static_cast<int>(owned_.size()); }
  std::vector<int> owners() const;                                        // per point: the process that owns it
  const std::vector<int>& point_counts() const { return point_counts_; }  // per process

  // Per point values (one element a point): every point takes its owner's.
  template <class Values>
  void share(Values& values) const;
  // Per point values: only this process's ghosts (the points its bond passes read and another
  // process owns, decomposition.hpp) take their owners' values; the others keep theirs. With
  // `lists`, the ghosts of ghosts_among() only.
  template <class Values>
  void share_ghosts(Values& values, const GhostLists* lists = nullptr) const;
  // The ghost lists of the points with chosen[point] != 0 (the same choice on every process).
  GhostLists ghosts_among(const std::vector<unsigned char>& chosen) const;
  // Per point values of the points of `points` (the same ascending list on every process): each
  // takes its owner's value (a few points' values, e.g. those whose bonds broke in a step).
  template <class Values>
  void share_listed(Values& values, const std::vector<Index>& points) const;
  // Per bond values (one element a bond, in the family's order): every bond of a point's family
  // takes the value the point's owner made. Only where every process holds every family.
  void share_bonds(std::vector<double>& values) const;
  // Per bond values: the bonds of this process's ghosts take their owners' values (a run whose
  // processes hold their own points' and their ghosts' families only).
  void share_ghost_bonds(std::vector<double>& values) const;
  // Per bond values of the points first ≤ i < end, on process 0 in the order of the whole family
  // (the points ascending, `family_sizes` bonds each), each point's from its owner; empty on the
  // others.
  template <class T>
  std::vector<T> gather_bonds(const std::vector<T>& values, const std::vector<Index>& family_sizes, Index first, Index end) const;

 private:
  int rank_ = 0;
  bool own_families_only_ = false;
  std::vector<std::vector<Index>> owned_;  // per process
  std::vector<unsigned char> owns_;        // per point: 1 if this process owns it
  std::vector<int> owner_;                 // per point: the process that owns it
  std::vector<int> point_counts_, point_first_;
  const Family* family_;  // a point's bonds are its family's range
  std::vector<int> bond_counts_, bond_first_;
  mutable std::vector<unsigned char> buffer_;  // every process's values, process by process
  GhostLists ghosts_;
  GhostLists ghost_bonds_;  // the ghosts' bonds: counts and starts in bonds, the points' as ghosts_
  std::vector<Index> local_;
  mutable std::vector<unsigned char> send_buffer_;
  mutable std::vector<double> bond_send_, bond_receive_;  // share_ghost_bonds'
};

namespace exchange_detail {
// A value's bytes: a number's own, a fixed-size Eigen matrix's coefficients.
template <class T>
constexpr std::size_t bytes() {
  if constexpr (std::is_arithmetic_v<T>)
    return sizeof(T);
  else
    return sizeof(typename T::Scalar) * static_cast<std::size_t>(T::SizeAtCompileTime);
}
template <class T>
auto* data_of(T& value) {
  if constexpr (std::is_arithmetic_v<T>)
    return &value;
  else
    return value.data();
}
}  // namespace exchange_detail

// Each process's points' values go to its block of the buffer; after the gather every point
// takes the value in its owner's block.
template <class Values>
void PointExchange::share(Values& values) const {
  using T = typename Values::value_type;
  if (owned_.size() == 1) return;
  constexpr std::size_t size = exchange_detail::bytes<T>();
  buffer_.resize((static_cast<std::size_t>(point_first_.back()) + owned_.back().size()) * size);
  const auto block = [&](int r, std::size_t k) {
    return buffer_.data() + (static_cast<std::size_t>(point_first_[r]) + k) * size;
  };
  for (std::size_t k = 0; k < owned().size(); ++k)
    std::memcpy(block(rank_, k), exchange_detail::data_of(values[owned()[k]]), size);
  processes::gather_blocks(buffer_.data(), size, point_counts_, point_first_);
  for (int r = 0; r < processes(); ++r) {
    if (r == rank_) continue;
    for (std::size_t k = 0; k < owned_[r].size(); ++k)
      std::memcpy(exchange_detail::data_of(values[owned_[r][k]]), block(r, k), size);
  }
}

template <class Values>
void PointExchange::share_listed(Values& values, const std::vector<Index>& points) const {
  using T = typename Values::value_type;
  if (owned_.size() == 1) return;
  constexpr std::size_t size = exchange_detail::bytes<T>();
  std::vector<int> counts(owned_.size(), 0);
  for (Index i : points) ++counts[owner_[i]];
  const std::vector<int> first = processes::block_starts(counts);
  buffer_.resize(points.size() * size);
  std::vector<int> at = first;
  for (Index i : points)
    if (owner_[i] == rank_)
      std::memcpy(buffer_.data() + static_cast<std::size_t>(at[rank_]++) * size, exchange_detail::data_of(values[i]), size);
  processes::gather_blocks(buffer_.data(), size, counts, first);
  at = first;
  for (Index i : points) {
    const int r = owner_[i];
    const std::size_t k = static_cast<std::size_t>(at[r]++);
    if (r != rank_) std::memcpy(exchange_detail::data_of(values[i]), buffer_.data() + k * size, size);
  }
}

template <class T>
std::vector<T> PointExchange::gather_bonds(const std::vector<T>& values, const std::vector<Index>& family_sizes, Index first,
                                           Index end) const {
  const auto in_range = [&](std::size_t r) {  // process r's points in [first, end)
    const std::vector<Index>& points = owned_[r];
    return std::pair(std::lower_bound(points.begin(), points.end(), first), std::lower_bound(points.begin(), points.end(), end));
  };
  std::vector<int> counts(owned_.size(), 0);
  for (std::size_t r = 0; r < owned_.size(); ++r)
    for (auto [i, last] = in_range(r); i != last; ++i) counts[r] += family_sizes[*i];
  const std::vector<int> starts = processes::block_starts(counts);
  std::vector<T> own;
  own.reserve(static_cast<std::size_t>(counts[rank_]));
  for (auto [i, last] = in_range(static_cast<std::size_t>(rank_)); i != last; ++i)
    own.insert(own.end(), values.begin() + family_->begin(*i), values.begin() + family_->end(*i));
  std::vector<T> by_process(processes::root() ? static_cast<std::size_t>(starts.back() + counts.back()) : 0);
  processes::gather_blocks_to_root(own.data(), counts[rank_], by_process.data(), sizeof(T), counts, starts);
  if (!processes::root()) return {};
  std::vector<std::size_t> start(static_cast<std::size_t>(end - first) + 1, 0);  // the whole family's order
  for (Index i = first; i < end; ++i) start[i - first + 1] = start[i - first] + static_cast<std::size_t>(family_sizes[i]);
  std::vector<T> whole(start.back());
  for (std::size_t r = 0; r < owned_.size(); ++r) {
    std::size_t k = static_cast<std::size_t>(starts[r]);
    for (auto [i, last] = in_range(r); i != last; ++i) {
      std::copy_n(by_process.begin() + static_cast<std::ptrdiff_t>(k), family_sizes[*i],
                  whole.begin() + static_cast<std::ptrdiff_t>(start[*i - first]));
      k += static_cast<std::size_t>(family_sizes[*i]);
    }
  }
  return whole;
}

template <class Values>
void PointExchange::share_ghosts(Values& values, const GhostLists* lists) const {
  using T = typename Values::value_type;
  if (owned_.size() == 1) return;
  const GhostLists& g = lists ? *lists : ghosts_;
  constexpr std::size_t size = exchange_detail::bytes<T>();
  send_buffer_.resize(g.send.size() * size);
  buffer_.resize(g.receive.size() * size);
  for (std::size_t k = 0; k < g.send.size(); ++k)
    std::memcpy(send_buffer_.data() + k * size, exchange_detail::data_of(values[g.send[k]]), size);
  processes::exchange_blocks(send_buffer_.data(), g.send_counts, g.send_first, buffer_.data(), g.receive_counts, g.receive_first,
                             size);
  for (std::size_t k = 0; k < g.receive.size(); ++k)
    std::memcpy(exchange_detail::data_of(values[g.receive[k]]), buffer_.data() + k * size, size);
}

}  // namespace muppm
