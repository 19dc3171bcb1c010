// Helpers that set fields by hand and ask which points lie a horizon away from every face.
#pragma once

#include "muppm/solvers/simulation.hpp"

namespace muppm::test {

template <int Dim>
bool interior(const Simulation<Dim>& sim, Index i, double margin_factor = 1.0) {
  const auto& c = sim.spec();
  const auto& x = sim.cloud().position[i];
  const double margin = margin_factor * c.horizon + 1e-12;
  for (int a = 0; a < Dim; ++a)
    if (x[a] < c.box.min[a] + margin || x[a] > c.box.max[a] - margin) return false;
  return true;
}

template <int Dim>
Index nearest_point(const Simulation<Dim>& sim, const Vec<Dim>& x) {
  Index best = 0;
  for (Index i = 0; i < sim.cloud().size(); ++i)
    if ((sim.cloud().position[i] - x).norm() < (sim.cloud().position[best] - x).norm()) best = i;
  return best;
}

template <int Dim>
Vec<Dim> box_center(const Simulation<Dim>& sim) {
  Vec<Dim> x;
  for (int a = 0; a < Dim; ++a) x[a] = 0.5 * (sim.spec().box.min[a] + sim.spec().box.max[a]);
  return x;
}

}  // namespace muppm::test
