#include "muppm/solvers/stable_step.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "muppm/parallel/processes.hpp"

namespace muppm {

// Translation: C_ij = (c(M) + G c_u / 2) / |xi| with c(M) the bond micromodulus of modulus
// M = lambda + 2 mu + mu_c (the P-wave modulus plus the Cosserat shear stiffening).
// Rotation:    C_ij = (c_theta + G c_theta / 2) / |xi| plus the local Cosserat term 4 mu_c,
// the stiffness of a uniform micro-rotation (V6). tests/verification/test_stiffness_spectrum.cpp (StableStep) checks
// against the largest eigenfrequency of the assembled operator that the bound is conservative.
template <int Dim>
StableStep stable_time_step(const SolidMesh<Dim>& mesh, const MaterialSpec& m, const Stabilization& stab, double horizon,
                            double undrained_modulus) {
  const double modulus = m.p_wave_modulus() + m.cosserat_shear + undrained_modulus;
  const double c_trans = bond_micromodulus_for_modulus(Dim, modulus, horizon, mesh.cloud.thickness) + 0.5 * stab.G * stab.c_u;
  const double c_rot = (1.0 + 0.5 * stab.G) * stab.c_theta;
  const double rho = m.dry_density();
  const double inertia = m.micro_inertia();
  StableStep result;
  result.translation = result.rotation = std::numeric_limits<double>::infinity();
  const Family& fam = mesh.family;
  for (Index i = 0; i < mesh.cloud.size(); ++i) {
    double sum = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      sum += fam.influence(b) * mesh.cloud.volume[j] / (mesh.cloud.position[j] - mesh.cloud.position[i]).norm();
    }
    if (sum <= 0.0) continue;
    const double dt_u = std::sqrt(2.0 * rho / (sum * c_trans));
    const double dt_r = std::sqrt(2.0 * inertia / (sum * c_rot + 4.0 * m.cosserat_shear));
    if (dt_u < result.translation) {
      result.translation = dt_u;
      result.translation_point = i;
    }
    if (dt_r < result.rotation) {
      result.rotation = dt_r;
      result.rotation_point = i;
    }
  }
  return result;
}

StableStep smallest_over_processes(const StableStep& mine) {
  StableStep least = mine;
  const auto better = [](double value, Index point, double best, Index best_point) {
    return value < best || (value == best && point >= 0 && (best_point < 0 || point < best_point));
  };
  for (const StableStep& other : processes::gather_all(std::vector<StableStep>{mine})) {
    if (better(other.translation, other.translation_point, least.translation, least.translation_point))
      least.translation = other.translation, least.translation_point = other.translation_point;
    if (better(other.rotation, other.rotation_point, least.rotation, least.rotation_point))
      least.rotation = other.rotation, least.rotation_point = other.rotation_point;
  }
  return least;
}

template StableStep stable_time_step<2>(const SolidMesh<2>&, const MaterialSpec&, const Stabilization&, double, double);
template StableStep stable_time_step<3>(const SolidMesh<3>&, const MaterialSpec&, const Stabilization&, double, double);

}  // namespace muppm
