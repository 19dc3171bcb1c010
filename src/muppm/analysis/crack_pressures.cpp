#include "muppm/analysis/crack_pressures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace muppm {

namespace {

// Fractured points bucketed in square cells of the far-field distance, to find in 3^d cells
// whether a point has a fractured point within that distance.
template <int Dim>
class FracturedBuckets {
 public:
  FracturedBuckets(const PointCloud<Dim>& cloud, const std::vector<unsigned char>& fractured, double reach)
      : cloud_(cloud), reach_(reach) {
    for (Index i = 0; i < cloud.size(); ++i)
      if (fractured[i] && cloud.in_body(i)) cells_[key(cell_of(cloud.position[i]))].push_back(i);
  }
  bool near(const Vec<Dim>& x) const {
    const auto c = cell_of(x);
    std::array<long, 3> k{0, 0, 0};
    const long hi2 = Dim == 3 ? 1 : 0;
    for (k[2] = -hi2; k[2] <= hi2; ++k[2])
      for (k[1] = -1; k[1] <= 1; ++k[1])
        for (k[0] = -1; k[0] <= 1; ++k[0]) {
          std::array<long, 3> n = c;
          for (int a = 0; a < 3; ++a) n[a] += k[a];
          const auto found = cells_.find(key(n));
          if (found == cells_.end()) continue;
          for (Index j : found->second)
            if ((cloud_.position[j] - x).norm() <= reach_) return true;
        }
    return false;
  }

 private:
  std::array<long, 3> cell_of(const Vec<Dim>& x) const {
    std::array<long, 3> c{0, 0, 0};
    for (int a = 0; a < Dim; ++a) c[a] = static_cast<long>(std::floor(x[a] / reach_));
    return c;
  }
  static long long key(const std::array<long, 3>& c) {
    return ((c[2] + 1048576LL) * 2097152LL + (c[1] + 1048576LL)) * 2097152LL + (c[0] + 1048576LL);
  }
  const PointCloud<Dim>& cloud_;
  double reach_;
  std::unordered_map<long long, std::vector<Index>> cells_;
};

// The median (the mean of the two middle values for an even count; NaN for none): what a
// contour map shows along a set, not moved by the few compressed points that saturate.
double median(std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t half = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(half), values.end());
  const double upper = values[half];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + static_cast<long>(half)));
}

}  // namespace

template <int Dim>
CrackPressures measure_crack_pressures(const PointCloud<Dim>& cloud, const std::vector<unsigned char>& fractured,
                                       const std::vector<double>& pressure, const std::vector<CrackTip>& tips, double horizon) {
  CrackPressures out;
  std::vector<double> at_tips, on_path, far_away;
  const FracturedBuckets<Dim> buckets(cloud, fractured, 5.0 * horizon);
  auto distance_to_tips = [&](const Vec<Dim>& x) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& t : tips) d = std::min(d, std::hypot(x[0] - t.x, x[1] - t.y));
    return d;
  };
  for (Index i = 0; i < cloud.size(); ++i) {
    if (!cloud.in_body(i)) continue;
    const double to_tip = distance_to_tips(cloud.position[i]);
    if (to_tip <= horizon) at_tips.push_back(pressure[i]);
    if (fractured[i] && to_tip > 2.0 * horizon) on_path.push_back(pressure[i]);
    if (!fractured[i] && !buckets.near(cloud.position[i])) far_away.push_back(pressure[i]);
  }
  out.tip_points = static_cast<long>(at_tips.size());
  out.path_points = static_cast<long>(on_path.size());
  out.far_points = static_cast<long>(far_away.size());
  out.tips = median(at_tips);
  out.path = median(on_path);
  out.far = median(far_away);
  return out;
}

template CrackPressures measure_crack_pressures<2>(const PointCloud<2>&, const std::vector<unsigned char>&,
                                                   const std::vector<double>&, const std::vector<CrackTip>&, double);
template CrackPressures measure_crack_pressures<3>(const PointCloud<3>&, const std::vector<unsigned char>&,
                                                   const std::vector<double>&, const std::vector<CrackTip>&, double);

}  // namespace muppm
