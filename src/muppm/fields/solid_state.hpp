// The skeleton's state: per-point arrays (structure of arrays), aligned with the point cloud.
#pragma once

#include "muppm/core/types.hpp"

namespace muppm {

template <int Dim>
struct SolidState {
  using V = Vec<Dim>;
  using M = Mat<Dim>;
  using R = Rot<Dim>;
  using RM = RotMat<Dim>;

  // Degrees of freedom and their rates.
  Array<V> displacement, velocity, acceleration;
  Array<R> micro_rotation, angular_velocity, angular_acceleration;
  // Point masses and micro-inertias (per point, not per volume).
  std::vector<double> mass, inertia;

  // Kinematics (formulation.md §2): inverse solid shape tensor, strain (17), wryness (18).
  Array<M> shape_inv;
  Array<M> shape;                         // K_i = sum rho w xi(x)xi V_j
  Array<M> shape_weighted;                // K'_i = sum rho w xi(x)xi / |xi| V_j, the stabilization's shape tensor
  Array<V> first_moment;                  // sum rho w xi V_j over the intact bonds
  Array<V> first_moment_weighted;         // sum rho w xi / |xi| V_j
  std::vector<unsigned char> shape_ok;    // 0: too few intact bonds, no correspondence stress
  std::vector<double> shape_min_initial;  // lambda_min(K_i) with every bond intact (0: not yet set)
  Array<M> strain;
  Array<RM> wryness;

  // Constitutive results (§3) and the per-point factors of the force states (29)-(30).
  Array<M> initial_stress;                // sigma_bar_0; empty in a run without one (initial_stress_at)
  std::vector<double> initial_stress_zz;  // 2-D out-of-plane part of sigma_bar_0 (output only)
  Array<M> stress;                        // sigma_bar
  Array<RM> couple_stress;                // m
  // Consistency stresses of the stabilization, Z_i (formulation.md §4): zero on affine fields.
  Array<M> stab_stress;
  Array<RM> stab_couple;
  Array<M> stress_shape;   // (sigma_bar - Z) K^-1
  Array<RM> couple_shape;  // (m - Z_theta) K^-1

  // Internal and external force and moment per point (not per volume).
  Array<V> force, external_force;
  Array<R> moment, external_moment;
  // The pore water's push on the skeleton, -sum (P_ij - P_ji) V_j of (8), (11); empty in a run
  // without water (hold_pore_forces, pore_force_at).
  Array<V> pore_force;
  Array<R> pore_moment;
  std::vector<double> energy_density;  // local + stabilization stored energy per unit volume

  // Fracture (§6): damage (47), the fractured flag (sticky), crack width (49), and whether the
  // point's bonds may break (0 in boundary layers and no-fail regions).
  std::vector<double> damage, crack_width;
  std::vector<double> work_ratio;  // largest W_ij / W_cr over the point's intact bonds (output)
  std::vector<unsigned char> fractured, can_fail;
  // The crack pressure's own state (46a)-(46b) from which the bond work is counted: its force
  // factor sigma^r K^-1, its strain eps^r and the strain's change over the last step (empty
  // until update_crack_reference first makes them).
  Array<M> reference_shape, reference_strain, reference_strain_change;
  // The solid model's history variables (SolidModel::history_count per point, point-major): the
  // values committed at the end of the last step, and those of the current state.
  int history_count = 0;
  std::vector<double> history, history_updated;
  // Scratch of the lane loops (kernels/point_lanes.hpp), the skeleton's and the water's: each
  // point's neighbour record, rebuilt by every pass that reads it; not state, not checkpointed
  // (mutable: a pass that reads the skeleton only still needs it).
  mutable RecordBuffer neighbour_records;

  // Every array, for checkpoint and restart (core/archive.hpp).
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("displacement", displacement), ar("velocity", velocity), ar("acceleration", acceleration);
    ar("micro_rotation", micro_rotation), ar("angular_velocity", angular_velocity);
    ar("angular_acceleration", angular_acceleration), ar("mass", mass), ar("inertia", inertia);
    ar("shape_inv", shape_inv), ar("shape", shape), ar("shape_weighted", shape_weighted), ar("shape_ok", shape_ok);
    ar("first_moment", first_moment), ar("first_moment_weighted", first_moment_weighted);
    ar("shape_min_initial", shape_min_initial), ar("strain", strain), ar("wryness", wryness);
    ar("initial_stress", initial_stress), ar("initial_stress_zz", initial_stress_zz), ar("stress", stress);
    ar("couple_stress", couple_stress), ar("stab_stress", stab_stress), ar("stab_couple", stab_couple);
    ar("stress_shape", stress_shape), ar("couple_shape", couple_shape), ar("force", force);
    ar("external_force", external_force), ar("moment", moment), ar("external_moment", external_moment);
    ar("pore_force", pore_force), ar("pore_moment", pore_moment), ar("energy_density", energy_density);
    ar("damage", damage), ar("crack_width", crack_width), ar("work_ratio", work_ratio), ar("fractured", fractured);
    ar("can_fail", can_fail), ar("reference_shape", reference_shape), ar("reference_strain", reference_strain);
    ar("reference_strain_change", reference_strain_change), ar("history_count", history_count), ar("history", history);
    ar("history_updated", history_updated);
  }
  // The solid model's history variables: `count` per point, zero at the start.
  void set_history(int count) {
    history_count = count;
    history.assign(static_cast<std::size_t>(count) * mass.size(), 0.0);
    history_updated = history;
  }

  // Zero pore forces at every point (a run with water fills them); zero initial stresses (a run
  // that sets some).
  void hold_pore_forces() {
    pore_force.assign(mass.size(), V::Zero());
    pore_moment.assign(mass.size(), R::Zero());
  }
  void hold_initial_stress() {
    if (initial_stress.empty()) initial_stress.assign(mass.size(), M::Zero());
  }
  template <class T>
  static const T& zero() {
    static const T value = T::Zero();
    return value;
  }
  // The values of point i, zero where the run holds none.
  const M& initial_stress_at(Index i) const { return initial_stress.empty() ? zero<M>() : initial_stress[i]; }
  const V& pore_force_at(Index i) const { return pore_force.empty() ? zero<V>() : pore_force[i]; }
  const R& pore_moment_at(Index i) const { return pore_moment.empty() ? zero<R>() : pore_moment[i]; }

  void resize(Index n) {
    for (auto* a : {&displacement, &velocity, &acceleration, &force, &external_force, &first_moment, &first_moment_weighted})
      a->assign(n, V::Zero());
    for (auto* a : {&micro_rotation, &angular_velocity, &angular_acceleration, &moment, &external_moment})
      a->assign(n, R::Zero());
    for (auto* a : {&shape_inv, &shape, &shape_weighted, &strain, &stress, &stab_stress, &stress_shape}) a->assign(n, M::Zero());
    pore_force.clear(), pore_moment.clear(), initial_stress.clear();                             // held by the runs that use them
    for (auto* a : {&reference_shape, &reference_strain, &reference_strain_change}) a->clear();  // update_crack_reference's
    for (auto* a : {&wryness, &couple_stress, &stab_couple, &couple_shape}) a->assign(n, RM::Zero());
    mass.assign(n, 0.0);
    inertia.assign(n, 0.0);
    shape_ok.assign(n, 0);
    shape_min_initial.assign(n, 0.0);
    initial_stress_zz.assign(n, 0.0);
    energy_density.assign(n, 0.0);
    damage.assign(n, 0.0);
    crack_width.assign(n, 0.0);
    work_ratio.assign(n, 0.0);
    fractured.assign(n, 0);
    can_fail.assign(n, 1);
  }
};

}  // namespace muppm
