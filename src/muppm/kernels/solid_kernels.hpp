// Loops over points and bonds for the dry skeleton (formulation.md §2-§5). Each point gathers
// from its own full family, so there are no atomics and sums never depend on the thread count.
#pragma once

#include "muppm/discretization/family.hpp"
#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/bond_state.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/physics/solid_model.hpp"
#include "muppm/physics/stabilization.hpp"

namespace muppm {

// A point carries correspondence stress only while its shape tensor K_i is well conditioned
// (formulation.md §2): lambda_min(K_i) >= shape_rcond_min lambda_max(K_i), and, once bonds break,
// lambda_min(K_i) > shape_retained_min lambda_min(K_i at t = 0) (1 + shape_limit_tolerance). The
// second keeps a damaged point no stiffer than a free-surface point of the intact body, for which
// the stable step holds. A point beside a crack along a grid plane sits on the second limit (half
// its family cut) and loses its correspondence stress: the tolerance raises the limit so that
// round-off does not decide (keeping them instead stiffened a pressurised Griffith crack: −5.9 %
// of Sneddon's opening against −4.1 %).
inline constexpr double shape_rcond_min = 1e-2;
inline constexpr double shape_retained_min = 0.5;
inline constexpr double shape_limit_tolerance = 1e-9;

template <int Dim>
struct SolidMesh {
  const PointCloud<Dim>& cloud;
  const Family& family;
  const BondState& bonds;
};

// What a loop over the points reads of the mesh, for `const auto [X, V, fam, n] = point_loop(mesh);`.
template <int Dim>
struct PointLoop {
  const Array<Vec<Dim>>& X;      // reference positions
  const std::vector<double>& V;  // volumes
  const Family& fam;
  Index n;  // points
};
template <int Dim>
PointLoop<Dim> point_loop(const SolidMesh<Dim>& mesh) {
  return {mesh.cloud.position, mesh.cloud.volume, mesh.family, mesh.cloud.size()};
}

// Solid shape tensor K_i over intact bonds, its inverse, the conditioning flag (§2) and the
// family's first moments (the force pass's per-point half, ForceSums::split), for every point
// or, with `only`, for the listed points (those that lost bonds).
template <int Dim>
void compute_shape_tensors(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, const std::vector<Index>* only = nullptr);

// Nonlocal strain (17) and wryness (18) from the current u and theta, and the consistency
// stresses Z of the stabilization (formulation.md §4). With `points` (ascending), only those
// points' are made; the others (the mirrors, whose deformation mirror_solid_state copies from
// their images) are left as they are. With `read` (ascending, a superset of `points` and their
// partners: a distributed run's points and ghosts), only those points' neighbour records are made.
template <int Dim>
void compute_deformation(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s,
                         const std::vector<Index>* points = nullptr, const std::vector<Index>* read = nullptr);

// Effective stress, couple stress (22)-(23) and the factors (sigma - Z) K^-1, (m - Z_theta) K^-1
// of the force and moment states (29)-(30); of the listed points only, where `points` is given.
template <int Dim>
void compute_stresses(const SolidModel<Dim>& model, SolidState<Dim>& s, const std::vector<Index>* points = nullptr);

// What the force pass needs to accumulate the bond work (44) of the step just taken: the
// half-step velocities that moved the points (so dU~ = dt (v_j - v_i - mean(omega) x xi)).
template <int Dim>
struct BondWorkStep {
  const Array<Vec<Dim>>& half_velocity;
  const Array<Rot<Dim>>& half_angular_velocity;
  double dt;
  std::vector<double>& work;
  // Count the work from the crack pressure's reference state (46c) (SolidState::reference_*).
  bool from_crack_reference = false;
};

// How the force pass sums a point's bonds (formulation.md §5). `per_bond`: each bond's whole
// T_ij - T_ji and M_ij - M_ji, which the bond work (44) needs. `split`: the terms that carry only
// i's factors are summed once per point from the family's moments (sum w V_j xi, sum w V_j xi/|xi|,
// K_i, K'_i), the bonds carry the rest: the same forces to round-off, about a third fewer
// operations per bond; without bond work only.
enum class ForceSums { per_bond, split };

// Net force (8) and moment (11) of each point from the stabilized states (29)-(30); with
// `with_energy`, also the stored energy density (local + stabilization) of each point; with
// `work_step` (ForceSums::per_bond only), adds (T_ij - T_ji) . dU~ + (M_ij - M_ji) . dOmega to W_ij
// of every stretched bond (44), or, from the crack pressure's reference state, (46c). With
// `points` (ascending), only those points' forces, moments and energies are made; the others'
// are zero; `read` as for compute_deformation.
template <int Dim>
void compute_internal_forces(const SolidMesh<Dim>& mesh, const Stabilization& stab, SolidState<Dim>& s, bool with_energy,
                             const BondWorkStep<Dim>* work_step = nullptr, ForceSums sums = ForceSums::per_bond,
                             const std::vector<Index>* points = nullptr, const std::vector<Index>* read = nullptr);

}  // namespace muppm
