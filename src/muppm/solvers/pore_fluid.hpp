// The pore-water step of the fractional scheme (formulation.md §8): explicit forward Euler for the
// bulk pressure (12) and the fracture pressure (13), sub-cycled automatically when the fluid's
// stable step is shorter than the coupling step; boundary-layer pressures and fluxes (§7); the
// pore-pressure forces on the skeleton (8), (11); the mixture density (1).
#pragma once

#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/fluid_state.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/io/case.hpp"
#include "muppm/kernels/fluid_kernels.hpp"

namespace muppm {

template <int Dim>
class PoreFluid {
 public:
  // Sets the initial pressures (case `initial`, then the boundary layers' values at t = 0).
  PoreFluid(const Case& c, const SolidMesh<Dim>& mesh);

  // Advances p and p_f over [t, t + dt] with the skeleton's volumetric rate since the last call
  // (tr eps now - tr eps then) / dt; gives fracture spaces to newly fractured points first (p_f = p).
  void advance(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  // At t = 0, after the pre-cracks: fracture spaces on the pre-cracks' fractured points (p_f from
  // the case, else p), the skeleton's volumetric strain as the start of the first coupling step.
  void start(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  // The listed points lost bonds: their strain (17) is now measured over another family, a jump
  // that is no deformation; the next step takes no volume change from it (formulation.md §5).
  void family_changed(const std::vector<Index>& points) {
    for (Index i : points) state_.family_changed[i] = 1;
  }
  // Pore-pressure force and moment on every point (not per volume), into the solid's arrays.
  void pore_forces(const SolidMesh<Dim>& mesh, SolidState<Dim>& solid) const;
  // Mixture density (1) times volume: ((1 - phi) rho_s + S_r phi rho_w) V.
  void update_masses(const SolidMesh<Dim>& mesh, SolidState<Dim>& solid) const;

  const FluidState<Dim>& state() const { return state_; }
  FluidState<Dim>& state() { return state_; }
  int last_substeps() const { return last_substeps_; }
  int max_substeps() const { return max_substeps_; }
  // Newton iterations of the implicit fracture steps: the most in one step, and the total.
  int max_fracture_iterations() const { return max_fracture_iterations_; }
  long fracture_iterations() const { return fracture_iterations_; }
  long fracture_factorizations() const { return fracture_factorizations_; }
  double last_stable_step() const { return last_stable_step_; }
  // The largest stiffness S_r^2 / C the water can add to the skeleton (undrained): K_w / phi for
  // compressible water (S_r <= 1, C >= phi S_r / K_w); for incompressible water the largest value
  // over the current points.
  double undrained_modulus() const;
  // The fluid's explicit stable step at the current state (before the safety factor).
  FluidStableSteps stable_steps(const SolidMesh<Dim>& mesh) const { return fluid_stable_steps(mesh, stab_, ctx_, state_); }
  // Water leaving the body through pressure-prescribed layers (m^3/s; per thickness h in 2-D),
  // at the pressures of the last sub-step.
  double boundary_outflow(const SolidMesh<Dim>& mesh) const;
  // Water volume in the body (bulk + fracture spaces), for mass-balance checks.
  double water_volume(const SolidMesh<Dim>& mesh) const;

 private:
  void apply_boundary(double t);
  void register_fractures(const SolidState<Dim>& solid, bool initial);
  long substeps_for(double span, double limit) const;
  void substep(double t, double h, long fracture_steps, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);

  const Case& case_;
  FluidSpec spec_;
  FluidContext<Dim> ctx_;
  FlowStabilization stab_;
  FluidState<Dim> state_;
  struct PressureLoad {
    Index point;
    const TimeFunction* function;
  };
  std::vector<PressureLoad> pressure_loads_, flux_loads_;
  std::vector<MirrorPair> mirrors_;
  std::vector<Index> fracture_points_;  // the points with a fracture space, ascending
  FractureSystem system_;              // the implicit fracture step's sparse system
  double layer_thickness_ = 0.0;
  double pressure_limit_ = 0.0;
  std::vector<double> initial_fracture_pressure_;  // NaN: from p
  bool fracture_set_changed_ = false;
  int last_substeps_ = 0, max_substeps_ = 0;
  int max_fracture_iterations_ = 0;
  long fracture_iterations_ = 0, fracture_factorizations_ = 0;
  double last_stable_step_ = 0.0;
};

}  // namespace muppm
