#include "muppm/discretization/family.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "muppm/core/error.hpp"

namespace muppm {

namespace {

// Uniform cells of edge >= horizon: a point's family lies in the 3^Dim cells around its own.
template <int Dim>
struct CellList {
  Vec<Dim> origin;
  double edge = 0.0;
  std::array<long, 3> cells{1, 1, 1};
  std::vector<Index> start, members;

  long cell_coordinate(const Vec<Dim>& x, int a) const {
    long c = static_cast<long>(std::floor((x[a] - origin[a]) / edge));
    return std::clamp<long>(c, 0, cells[a] - 1);
  }
  long cell_index(const std::array<long, 3>& c) const { return (c[2] * cells[1] + c[1]) * cells[0] + c[0]; }

  CellList(const PointCloud<Dim>& cloud, double horizon) {
    Vec<Dim> lo = cloud.position[0], hi = cloud.position[0];
    for (const auto& x : cloud.position) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    origin = lo;
    // A little over the horizon, so that two grid points exactly a horizon apart never fall two
    // cells apart by rounding (they belong to each other's family, see reach2 below).
    edge = horizon * (1.0 + 1e-6);
    for (int a = 0; a < Dim; ++a) cells[a] = std::max<long>(1, static_cast<long>((hi[a] - lo[a]) / edge) + 1);
    const long total = cells[0] * cells[1] * cells[2];
    std::vector<Index> count(total + 1, 0);
    std::vector<long> cell_of(cloud.size());
    for (Index i = 0; i < cloud.size(); ++i) {
      std::array<long, 3> c{0, 0, 0};
      for (int a = 0; a < Dim; ++a) c[a] = cell_coordinate(cloud.position[i], a);
      cell_of[i] = cell_index(c);
      ++count[cell_of[i] + 1];
    }
    for (long k = 0; k < total; ++k) count[k + 1] += count[k];
    start = count;
    members.resize(cloud.size());
    std::vector<Index> fill(count.begin(), count.end() - 1);
    for (Index i = 0; i < cloud.size(); ++i) members[fill[cell_of[i]]++] = i;  // ascending i per cell
  }

  // Calls visit(j) for every point in the cells around x (j ascending within each cell).
  template <class Visit>
  void around(const Vec<Dim>& x, Visit&& visit) const {
    std::array<long, 3> c{0, 0, 0}, lo{0, 0, 0}, hi{0, 0, 0};
    for (int a = 0; a < Dim; ++a) {
      c[a] = cell_coordinate(x, a);
      lo[a] = std::max<long>(0, c[a] - 1);
      hi[a] = std::min<long>(cells[a] - 1, c[a] + 1);
    }
    std::array<long, 3> k{0, 0, 0};
    for (k[2] = lo[2]; k[2] <= hi[2]; ++k[2])
      for (k[1] = lo[1]; k[1] <= hi[1]; ++k[1])
        for (k[0] = lo[0]; k[0] <= hi[0]; ++k[0]) {
          long cell = cell_index(k);
          for (Index m = start[cell]; m < start[cell + 1]; ++m) visit(members[m]);
        }
  }
};

// Calls visit(j) for every member j of point i's family (ascending within each cell).
template <int Dim>
struct Neighbours {
  const PointCloud<Dim>& cloud;
  double reach2;  // grid points exactly at the horizon belong
  CellList<Dim> cells;
  Neighbours(const PointCloud<Dim>& c, double horizon) : cloud(c), reach2(horizon * horizon * (1.0 + 1e-10)), cells(c, horizon) {}
  template <class Visit>
  void of(Index i, Visit&& visit) const {
    const Vec<Dim>& xi = cloud.position[i];
    cells.around(xi, [&](Index j) {
      if (j != i && (cloud.position[j] - xi).squaredNorm() <= reach2) visit(j);
    });
  }
};

}  // namespace

template <int Dim>
Family build_family(const PointCloud<Dim>& cloud, double horizon, const std::vector<unsigned char>* kept) {
  const Index n = cloud.size();
  const Neighbours<Dim> neighbours(cloud, horizon);
  Family family;
  family.offset.assign(n + 1, 0);
  const auto keeps = [&](Index i) { return !kept || (*kept)[i] != 0; };
  auto for_each_neighbor = [&](Index i, auto&& visit) {
    if (keeps(i)) neighbours.of(i, visit);
  };

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Index count = 0;
    for_each_neighbor(i, [&](Index) { ++count; });
    family.offset[i + 1] = count;
  }
  for (Index i = 0; i < n; ++i) {
    if (static_cast<long>(family.offset[i]) + family.offset[i + 1] > std::numeric_limits<Index>::max())
      throw Error("too many bonds for the index range");
    family.offset[i + 1] += family.offset[i];
  }
  family.neighbor.resize(family.offset[n]);

#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Index b = family.offset[i];
    for_each_neighbor(i, [&](Index j) { family.neighbor[b++] = j; });
    std::sort(family.neighbor.begin() + family.offset[i], family.neighbor.begin() + family.offset[i + 1]);
  }
  family.inverse_length.resize(family.neighbor.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Index b = family.offset[i]; b < family.offset[i + 1]; ++b) {
      const Vec<Dim> xi = cloud.position[family.neighbor[b]] - cloud.position[i];
      family.inverse_length[b] = 1.0 / xi.norm();
    }

  // Reverse bonds: (j, i) is found by binary search in j's sorted family (none where j's family
  // is not kept).
  family.reverse.resize(family.neighbor.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    for (Index b = family.offset[i]; b < family.offset[i + 1]; ++b) {
      Index j = family.neighbor[b];
      if (!keeps(j)) {
        family.reverse[b] = -1;
        continue;
      }
      auto first = family.neighbor.begin() + family.offset[j];
      auto last = family.neighbor.begin() + family.offset[j + 1];
      family.reverse[b] = static_cast<Index>(std::lower_bound(first, last, i) - family.neighbor.begin());
    }
  return family;
}

template <int Dim>
FamilyOutline outline_families(const PointCloud<Dim>& cloud, double horizon, const std::vector<int>& owner, int parts) {
  const Index n = cloud.size();
  const Neighbours<Dim> neighbours(cloud, horizon);
  FamilyOutline outline;
  outline.sizes.assign(n, 0);
  outline.read_by.assign(parts, {});
  std::vector<std::vector<std::vector<Index>>> found;  // per thread, per part
#pragma omp parallel
  {
#pragma omp single
    found.assign(omp_get_num_threads(), std::vector<std::vector<Index>>(parts));
    auto& mine = found[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i) {
      Index count = 0;
      neighbours.of(i, [&](Index j) {
        ++count;
        if (owner[j] != owner[i]) mine[owner[i]].push_back(j);
      });
      outline.sizes[i] = count;
    }
  }
  for (int r = 0; r < parts; ++r) {
    for (auto& thread : found) outline.read_by[r].insert(outline.read_by[r].end(), thread[r].begin(), thread[r].end());
    std::sort(outline.read_by[r].begin(), outline.read_by[r].end());
    outline.read_by[r].erase(std::unique(outline.read_by[r].begin(), outline.read_by[r].end()), outline.read_by[r].end());
  }
  return outline;
}

template Family build_family<2>(const PointCloud<2>&, double, const std::vector<unsigned char>*);
template Family build_family<3>(const PointCloud<3>&, double, const std::vector<unsigned char>*);
template FamilyOutline outline_families<2>(const PointCloud<2>&, double, const std::vector<int>&, int);
template FamilyOutline outline_families<3>(const PointCloud<3>&, double, const std::vector<int>&, int);

}  // namespace muppm
