#include "muppm/analysis/crack_metrics.hpp"

#include <cmath>

namespace muppm {

namespace {

struct Band {
  int lo, hi;
  int left_links = 0, right_links = 0;
  double centre() const { return 0.5 * (lo + hi); }
};

bool overlap(const Band& a, const Band& b) { return a.lo <= b.hi + 1 && b.lo <= a.hi + 1; }

}  // namespace

template <int Dim>
CrackMetrics measure_cracks(const GridSpec& grid, const PointCloud<Dim>& cloud, const SolidState<Dim>& s) {
  const long nx = grid.points[0], ny = grid.points[1];
  const double dx = grid.spacing;
  std::vector<unsigned char> fractured_cell(static_cast<std::size_t>(nx * ny), 0);
  const long z_mid = Dim == 3 ? grid.points[2] / 2 : 0;
  for (Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.in_body(i) || !s.fractured[i]) continue;
    long k[3] = {0, 0, 0};
    for (int a = 0; a < Dim; ++a) k[a] = std::lround((cloud.position[i][a] - grid.box.min[a]) / dx - 0.5);
    if (Dim == 3 && k[2] != z_mid) continue;
    fractured_cell[k[1] * nx + k[0]] = 1;
  }
  // Bands along each vertical line: runs of fractured rows, where gaps of fewer than a horizon's
  // rows do not separate (the damage around one crack tip is not two cracks).
  const long min_gap = grid.layer_rows;
  std::vector<std::vector<Band>> bands(nx);
  for (long col = 0; col < nx; ++col)
    for (long row = 0; row < ny; ++row) {
      if (!fractured_cell[row * nx + col]) continue;
      auto& list = bands[col];
      if (!list.empty() && row - list.back().hi - 1 < min_gap)
        list.back().hi = static_cast<int>(row);
      else
        list.push_back({static_cast<int>(row), static_cast<int>(row)});
    }
  CrackMetrics m;
  for (long col = 0; col + 1 < nx; ++col)
    for (auto& a : bands[col])
      for (auto& b : bands[col + 1])
        if (overlap(a, b)) {
          ++a.right_links;
          ++b.left_links;
          m.length += dx * std::hypot(1.0, b.centre() - a.centre());
        }
  auto x_of = [&](long col) { return grid.box.min[0] + (col + 0.5) * dx; };
  auto y_of = [&](const Band& b) { return grid.box.min[1] + (b.centre() + 0.5) * dx; };
  m.lead_x = -1e300;
  for (long col = 0; col < nx; ++col) {
    int count = 0;
    for (const auto& b : bands[col]) {
      if (b.left_links + b.right_links == 0) continue;  // an isolated spot, not a crack
      ++count;
      m.any = true;
      const bool inner = col > 0 && col + 1 < nx;
      if (inner && b.right_links == 0) m.tips.push_back({x_of(col), y_of(b), +1});
      if (inner && b.left_links == 0) m.tips.push_back({x_of(col), y_of(b), -1});
      if (x_of(col) > m.lead_x) {
        m.lead_x = x_of(col);
        m.lead_y = y_of(b);
      }
    }
    m.branch_count = std::max(m.branch_count, count);
    m.profile.emplace_back(x_of(col), count);
  }
  if (!m.any) m.lead_x = m.lead_y = 0.0;
  return m;
}

double rayleigh_speed(double cp, double cs) {
  const double k2 = (cs / cp) * (cs / cp);
  auto f = [&](double x) {
    const double x2 = x * x;
    return (2.0 - x2) * (2.0 - x2) - 4.0 * std::sqrt(1.0 - x2 * k2) * std::sqrt(1.0 - x2);
  };
  double lo = 0.5, hi = 1.0;  // f(lo) < 0 < f(hi) = 1 for every Poisson ratio in [0, 0.5)
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * cs;
}

template CrackMetrics measure_cracks<2>(const GridSpec&, const PointCloud<2>&, const SolidState<2>&);
template CrackMetrics measure_cracks<3>(const GridSpec&, const PointCloud<3>&, const SolidState<3>&);

}  // namespace muppm
