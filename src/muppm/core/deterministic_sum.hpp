// Sums over points that give the same bits for any thread count: fixed blocks summed in
// parallel, then the block sums added in order (an OpenMP reduction's order depends on threads).
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "muppm/core/types.hpp"

namespace muppm {

// `partial` is scratch for the block sums; pass one kept between calls to avoid allocating.
template <int N, class Term>
std::array<double, N> deterministic_sums(Index n, Term&& term, std::vector<std::array<double, N>>& partial) {
  constexpr Index block = 1024;
  const Index blocks = (n + block - 1) / block;
  partial.resize(blocks);
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < blocks; ++k) {
    std::array<double, N> acc{};
    const Index end = std::min(n, (k + 1) * block);
    for (Index i = k * block; i < end; ++i) {
      const std::array<double, N> t = term(i);
      for (int c = 0; c < N; ++c) acc[c] += t[c];
    }
    partial[k] = acc;
  }
  std::array<double, N> total{};
  for (const auto& p : partial)
    for (int c = 0; c < N; ++c) total[c] += p[c];
  return total;
}

template <int N, class Term>
std::array<double, N> deterministic_sums(Index n, Term&& term) {
  std::vector<std::array<double, N>> partial;
  return deterministic_sums<N>(n, std::forward<Term>(term), partial);
}

}  // namespace muppm
