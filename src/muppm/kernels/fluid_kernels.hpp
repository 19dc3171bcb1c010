// Loops over points and bonds for the pore water (formulation.md §2-§5): the fluid shape tensor,
// the potential gradient (20), Darcy flux (24), the stabilized flow states (38)-(39), the
// fracture-space flow, the bulk <-> fracture exchange (14) and the pore-pressure force states
// (37) with the saturation switch (9). Each point gathers from its own family (no atomics).
#pragma once

#include <Eigen/Sparse>
#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/fluid_state.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/kernels/solid_kernels.hpp"
#include "muppm/physics/pore_water.hpp"

namespace muppm {

// Micro-conductivity of the flow stabilization (formulation.md §4 table, the paper's C3, C4):
// c_p = factor x mobility, factor 3-D 6/(pi d^4), 2-D 6/(pi d^3 h).
struct FlowStabilization {
  double G = 0.5;
  double factor = 0.0;
};
FlowStabilization flow_stabilization(int dim, double G, double horizon, double thickness);

// What the fluid kernels need besides the mesh: the water's weight rho_w g (the potential is
// Phi = p - rho_w g . X) and the grid spacing d of (14).
template <int Dim>
struct FluidContext {
  Vec<Dim> water_weight = Vec<Dim>::Zero();
  double spacing = 0.0;
  double porosity = 0.0;
  // The exchange (14) per mobility and pressure difference, 2 / d^2 (d the grid spacing).
  double exchange_factor() const { return 2.0 / (spacing * spacing); }
};

// K^p_i over all bonds (intact or not: water flows across cracks) and its inverse (§2), and the
// sum of V_j / |xi| used by the stable step.
template <int Dim>
void compute_fluid_shape(const SolidMesh<Dim>& mesh, FluidState<Dim>& f);

// S_r, C, the mobility at every point; at points with a fracture space also S_rf, A, its storage
// A (dS/dp + S/K_w) and mobility (25), (28), from the crack width (49) (floored at a_min).
// `evaluated_at` (kept by the caller, or none): the pressure each point's S_r, C and mobility were
// made at; a point still at it keeps them (the retention's pow calls are a tenth of Example 4's step).
template <int Dim>
void update_fluid_constitutive(const FluidSpec& spec, const FluidContext<Dim>& ctx, const std::vector<double>& crack_width,
                               FluidState<Dim>& f, std::vector<double>* evaluated_at = nullptr);

// A_i of the points with a fracture space, from the crack width (49) floored at a_min.
template <int Dim>
void update_fracture_fractions(const FluidSpec& spec, const FluidContext<Dim>& ctx, const std::vector<double>& crack_width,
                               FluidState<Dim>& f);

// The fracture band's normaliser at points with a fracture space: the largest eigenvalue of
// sum_j w xi (x) xi V_j over the fractured neighbours (the band's direction, formulation.md §5).
template <int Dim>
void compute_fracture_norm(const SolidMesh<Dim>& mesh, FluidState<Dim>& f);

// grad Phi (20) over all bonds and the Darcy flux q = -M grad Phi (24); `scratch` (optional) holds
// the neighbour records between calls. With `points` (ascending), at those points only; the
// others' are left as they are.
template <int Dim>
void compute_potential_gradient(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, FluidState<Dim>& f,
                                RecordBuffer* scratch = nullptr, const std::vector<Index>* points = nullptr);

// The layers' potential gradient and flux from the body's (§7), after compute_potential_gradient:
// a reflected pressure face's point carries the odd reflection of its image's pressure, so its
// gradient is the reflection's, grad Phi = -R (grad Phi_image + w) - w (w the water's weight), its
// flux -M grad Phi with its own mobility (its shape tensor is the image's reflected); then every
// mirror takes its image's, reflected.
template <int Dim>
void complete_layer_gradients(const FluidContext<Dim>& ctx, const std::vector<MirrorPair>& mirrors, FluidState<Dim>& f);

// dp/dt of (12) at the current pressures without the exchange (the fracture step adds it), the
// volumetric rate of the solid held over the step; at prescribed points the inflow from the body.
// `scratch` (kept by the caller between steps, or none) holds each point's record for the lane
// loop (kernels/point_lanes.hpp), K^p^-T q among them. With `points` (ascending), at those points
// only; the others' are left as they are.
template <int Dim>
void compute_bulk_rates(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        FluidState<Dim>& f, RecordBuffer* scratch = nullptr, const std::vector<Index>* points = nullptr);

// dp_f/dt of (13) (without the opening term, see open_fractures) and the exchange Q_s (14) at the
// listed points with a fracture space, the bulk pressure held.
template <int Dim>
void compute_fracture_rates(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
                            FluidState<Dim>& f);

// After an implicit fracture step (solvers/implicit_fracture.hpp): the exchange (14) at the new
// p_f, and the water the prescribed points take from the body.
template <int Dim>
void finish_fracture_step(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
                          FluidState<Dim>& f);

// S_rf, storage and mobility of the listed points' fracture spaces (the fracture sub-steps).
template <int Dim>
void update_fracture_constitutive(const FluidSpec& spec, const FluidContext<Dim>& ctx, const std::vector<double>& crack_width,
                                  const std::vector<Index>& points, FluidState<Dim>& f);

// The opening storage of the fracture space, -S_rf dA/dt in (13), as an exact mass update: the
// water in the fracture, A S_rf(p_f) (1 + p_f/K_w), is kept while A changes to its new value
// (S_rf from the retention of the aperture before and after, RetentionSpec::for_aperture).
template <int Dim>
void open_fractures(const FluidSpec& spec, double spacing, FluidState<Dim>& f);

// Largest stable forward-Euler steps of the bulk and of the fracture spaces at the current state
// (Gershgorin-type bounds of the bond-based equivalent of each flow operator, formulation.md §8).
struct FluidStableSteps {
  double bulk = 0.0, fracture = 0.0;
};
template <int Dim>
FluidStableSteps fluid_stable_steps(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                                    const FluidState<Dim>& f);

// The pore-pressure part of (8) and (11): -sum_j (P_ij - P_ji) V_j with P_ij = w (S p)_i K_i^-1 xi
// (37) over the intact bonds (K the skeleton's shape tensor, so the force is the counterpart of
// the volume change tr eps), and P_ij = w c_i K^p_i^-1 xi over the broken bonds (9), c_i the crack
// pressure S_rf p_f a point sees (its own, or the mean of its fractured neighbours across broken
// bonds; formulation.md §5). `crack` is scratch for c (kept by the caller between steps); the lane
// loop's records ((S p)_i K_i^-1 among them) go in solid.neighbour_records. With `points`
// (ascending), the forces on those points only; the others' are zero.
template <int Dim>
void compute_pore_forces(const SolidMesh<Dim>& mesh, const FluidState<Dim>& f, const SolidState<Dim>& solid,
                         std::vector<double>& crack, Array<Vec<Dim>>& force, Array<Rot<Dim>>& moment,
                         const std::vector<Index>* points = nullptr);

}  // namespace muppm
