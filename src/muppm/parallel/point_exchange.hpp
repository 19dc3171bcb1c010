// The exchange of a distributed run's split passes (docs/architecture.md, "Distributed runs"):
// every process holds the whole state, each makes a bond pass's results for the points it owns
// (the decomposition's), and `share` gives every process every owner's values. A point's value
// is made by the same code from the same inputs whichever process owns it, so the run's results
// are those of one process, bit for bit.
#pragma once

#include <cstring>
#include <type_traits>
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
  // The decomposition's owners, seen from this process (processes::rank()).
  PointExchange(const Decomposition& d, const Family& family);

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
  // Per bond values (one element a bond, in the family's order): every bond of a point's family
  // takes the value the point's owner made.
  void share_bonds(std::vector<double>& values) const;

 private:
  int rank_ = 0;
  std::vector<std::vector<Index>> owned_;  // per process
  std::vector<unsigned char> owns_;        // per point: 1 if this process owns it
  std::vector<int> point_counts_, point_first_;
  const Family* family_;  // a point's bonds are its family's range
  std::vector<int> bond_counts_, bond_first_;
  mutable std::vector<unsigned char> buffer_;  // every process's values, process by process
  GhostLists ghosts_;
  std::vector<Index> local_;
  mutable std::vector<unsigned char> send_buffer_;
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
