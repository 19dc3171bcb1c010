#include "muppm/parallel/point_exchange.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace muppm {

using processes::block_starts;

PointExchange::PointExchange(const Decomposition& d, const Family& family, bool own_families_only)
    : rank_(processes::rank()), own_families_only_(own_families_only), owned_(d.owned), family_(&family) {
  if (d.ranks != processes::count()) throw std::logic_error("PointExchange: the decomposition is not over this run's processes");
  owns_.assign(d.owner.size(), 0);
  for (Index i : owned()) owns_[i] = 1;
  owner_ = d.owner;
  for (int r = 0; r < d.ranks; ++r) {
    point_counts_.push_back(static_cast<int>(owned_[r].size()));
    bond_counts_.push_back(static_cast<int>(d.bonds[r]));
  }
  point_first_ = block_starts(point_counts_);
  bond_first_ = block_starts(bond_counts_);
  GhostLists& g = ghosts_;
  g.send_counts.assign(d.ranks, 0);
  g.receive_counts.assign(d.ranks, 0);
  for (int r = 0; r < d.ranks; ++r) {
    if (r == rank_) continue;
    for (Index i : d.ghosts[r])
      if (d.owner[i] == rank_) g.send.push_back(i), ++g.send_counts[r];
  }
  for (int q = 0; q < d.ranks; ++q)
    for (Index i : d.ghosts[rank_])
      if (d.owner[i] == q) g.receive.push_back(i), ++g.receive_counts[q];
  g.send_first = block_starts(g.send_counts);
  g.receive_first = block_starts(g.receive_counts);
  ghost_bonds_ = g;  // the same points, their bonds' counts
  const auto bonds_of = [&](const std::vector<Index>& points, const std::vector<int>& first, const std::vector<int>& counts,
                            std::vector<int>& bond_counts) {
    for (int r = 0; r < d.ranks; ++r) {
      bond_counts[r] = 0;
      for (int k = first[r]; k < first[r] + counts[r]; ++k) bond_counts[r] += d.family_sizes[points[k]];
    }
  };
  bonds_of(g.send, g.send_first, g.send_counts, ghost_bonds_.send_counts);
  bonds_of(g.receive, g.receive_first, g.receive_counts, ghost_bonds_.receive_counts);
  ghost_bonds_.send_first = block_starts(ghost_bonds_.send_counts);
  ghost_bonds_.receive_first = block_starts(ghost_bonds_.receive_counts);
  std::merge(owned().begin(), owned().end(), d.ghosts[rank_].begin(), d.ghosts[rank_].end(), std::back_inserter(local_));
}

GhostLists PointExchange::ghosts_among(const std::vector<unsigned char>& chosen) const {
  GhostLists among;
  const auto keep = [&](const std::vector<Index>& points, const std::vector<int>& counts, const std::vector<int>& first,
                        std::vector<Index>& kept, std::vector<int>& kept_counts) {
    kept_counts.assign(counts.size(), 0);
    for (std::size_t r = 0; r < counts.size(); ++r)
      for (int k = first[r]; k < first[r] + counts[r]; ++k)
        if (chosen[points[k]]) kept.push_back(points[k]), ++kept_counts[r];
  };
  keep(ghosts_.send, ghosts_.send_counts, ghosts_.send_first, among.send, among.send_counts);
  keep(ghosts_.receive, ghosts_.receive_counts, ghosts_.receive_first, among.receive, among.receive_counts);
  among.send_first = block_starts(among.send_counts);
  among.receive_first = block_starts(among.receive_counts);
  return among;
}

std::vector<Index> PointExchange::mine(const std::vector<Index>& points) const {
  std::vector<Index> here;
  for (Index i : points)
    if (owns_[i]) here.push_back(i);
  return here;
}

std::vector<int> PointExchange::owners() const { return owner_; }

// As share, a point's bonds at a time (its family's range, contiguous in both).
void PointExchange::share_bonds(std::vector<double>& values) const {
  if (owned_.size() == 1) return;
  if (own_families_only_) throw std::logic_error("PointExchange::share_bonds: this process holds its own families only");
  constexpr std::size_t size = sizeof(double);
  buffer_.resize((static_cast<std::size_t>(bond_first_.back()) + static_cast<std::size_t>(bond_counts_.back())) * size);
  const auto copy_blocks = [&](int r, bool pack) {
    unsigned char* at = buffer_.data() + static_cast<std::size_t>(bond_first_[r]) * size;
    for (Index i : owned_[r]) {
      const std::size_t bytes = static_cast<std::size_t>(family_->end(i) - family_->begin(i)) * size;
      double* own = values.data() + family_->begin(i);
      pack ? std::memcpy(at, own, bytes) : std::memcpy(own, at, bytes);
      at += bytes;
    }
  };
  copy_blocks(rank_, true);
  processes::gather_blocks(buffer_.data(), size, bond_counts_, bond_first_);
  for (int r = 0; r < static_cast<int>(owned_.size()); ++r)
    if (r != rank_) copy_blocks(r, false);
}

// The ghosts' bonds (their families' ranges, contiguous in the family) by the ghost lists.
void PointExchange::share_ghost_bonds(std::vector<double>& values) const {
  if (owned_.size() == 1) return;
  const GhostLists& g = ghost_bonds_;
  const auto bonds_in = [&](const std::vector<int>& counts, const std::vector<int>& first) {
    return static_cast<std::size_t>(first.back() + counts.back());
  };
  std::vector<double>&send = bond_send_, &receive = bond_receive_;  // kept: a breaking step does not allocate
  send.resize(bonds_in(g.send_counts, g.send_first));
  receive.resize(bonds_in(g.receive_counts, g.receive_first));
  auto at = send.begin();
  for (Index i : g.send) at = std::copy(values.begin() + family_->begin(i), values.begin() + family_->end(i), at);
  processes::exchange_blocks(send.data(), g.send_counts, g.send_first, receive.data(), g.receive_counts, g.receive_first,
                             sizeof(double));
  auto from = receive.begin();
  for (Index i : g.receive) {
    std::copy_n(from, family_->end(i) - family_->begin(i), values.begin() + family_->begin(i));
    from += family_->end(i) - family_->begin(i);
  }
}

}  // namespace muppm
