// The pore-water step of the fractional scheme (formulation.md §8): explicit forward Euler for the
// bulk pressure (12) and the fracture pressure (13), sub-cycled automatically when the fluid's
// stable step is shorter than the coupling step; boundary-layer pressures and fluxes (§7); the
// pore-pressure forces on the skeleton (8), (11); the mixture density (1).
#pragma once

#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/fluid_state.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/kernels/fluid_kernels.hpp"
#include "muppm/loads/load_spec.hpp"
#include "muppm/parallel/point_exchange.hpp"
#include "muppm/physics/material.hpp"
#include "muppm/solvers/fluid_numerics.hpp"
#include "muppm/solvers/implicit_bulk.hpp"
#include "muppm/solvers/implicit_fracture.hpp"

namespace muppm {

// The water budget of the fracture spaces since t = 0 (m^3; per unit thickness in 2-D, m^2):
// injected = fracture_volume + compression_storage + leaked_off + boundary_outflow - new_space_water
// holds up to the implicit step's tolerance; docs/hydraulic-fracture.md.
struct FractureWaterBudget {
  double injected = 0.0;             // the injection's volume
  double fracture_volume = 0.0;      // growth of sum V A S_rf: the water at zero pressure in the fracture spaces
  double compression_storage = 0.0;  // growth of sum V A S_rf p_f / K_w: the water its pressure packs in
  double leaked_off = 0.0;           // into the bulk pores through the exchange (14)
  double boundary_outflow = 0.0;     // out of the body through pressure-prescribed layers
  double new_space_water = 0.0;      // the water a fracture space starts with when its point fractures (p_f = p)
  double crack_volume = 0.0;         // growth of sum V A: the space the skeleton opened (not a budget term)
  // (injected + new_space_water - the four sinks) / injected
  double relative_error() const {
    const double sinks = fracture_volume + compression_storage + leaked_off + boundary_outflow;
    return injected > 0.0 ? (injected + new_space_water - sinks) / injected : 0.0;
  }
};

// What the pore water is built from; the setup fills it from the case (pore_water_setup,
// solvers/simulation.hpp): the water and how it is stepped, the skeleton's material, the grid,
// gravity, and the case's entries that set pressures (initial values, faces, region loads, the
// injection, a prescribed crack pressure).
struct PoreWaterSetup {
  FluidSpec water;
  FluidNumerics numerics;
  MaterialSpec material;
  double horizon = 0.0, spacing = 0.0;
  long layer_rows = 0;
  Triple gravity{0, 0, 0};
  std::vector<InitialSpec> initial;
  std::vector<BoundarySpec> faces;  // one per boundary layer (PointCloud::layer indexes them)
  std::vector<RegionLoadSpec> region_loads;
  std::vector<Region> regions;
  std::optional<InjectionSpec> injection;
  TimeFunctionPtr crack_pressure;  // fluid.crack_pressure: every fracture space's pressure (Pa), or null
};

template <int Dim>
class PoreFluid {
 public:
  // Sets the initial pressures (case `initial`, then the boundary layers' values at t = 0).
  PoreFluid(const PoreWaterSetup& setup, const SolidMesh<Dim>& mesh);

  // Advances p and p_f over [t, t + dt]; gives fracture spaces to newly fractured points first
  // (p_f = p). solid_first: with the skeleton's volumetric rate since the last call, (tr eps now -
  // tr eps then) / dt; fluid_first: without it (follow_volume_change applies it).
  void advance(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  // fluid_first, after the skeleton's drift: the bulk pressure's undrained response to the step's
  // volume change, C dp = -S_r d(tr eps) (12), so that the pore forces the step ends with are those
  // of its own strain (formulation.md §8: a pressure that lags the strain by a step is unstable).
  void follow_volume_change(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  // After a relaxation pseudo-step of the quasi-static solid at time t (follows_openings only, else
  // nothing): new fracture spaces join; with the crack-compliance coupling the fracture water
  // redistributes over the new openings (no time passes: no injection, no exchange), with a
  // prescribed crack pressure the new spaces take it.
  void redistribute(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  bool coupled() const { return spec().crack_compliance > 0.0; }
  bool prescribes_crack_pressure() const { return setup_.crack_pressure != nullptr; }
  bool follows_openings() const { return coupled() || prescribes_crack_pressure(); }
  // The layers' pressures from the body's at t (pressure faces, impermeable faces' and symmetry
  // mirrors, formulation.md §7): after editing the pressures by hand.
  void apply_images(double t);
  // At t = 0, after the pre-cracks: fracture spaces on the pre-cracks' fractured points (p_f from
  // the case, else p), the skeleton's volumetric strain as the start of the first coupling step.
  void start(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  // The listed points lost bonds: their strain (17) is now measured over another family, a jump
  // that is no deformation; the next step takes no volume change from it (formulation.md §5).
  void bonds_broken(const std::vector<Index>& points) {
    for (Index i : points) state_.family_changed[i] = 1;
  }
  // The crack pressure in excess of the pore water's push at every point, dp_i = max(0, c_i -
  // max(0, S_r,i p_i)) (46a), c_i the crack pressure its broken bonds carried in the last
  // pore_forces (0 where none): the load of the crack pressure's reference state.
  void crack_excess(std::vector<double>& excess) const;
  // Pore-pressure force and moment on every point (not per volume), into the solid's arrays; with
  // `points`, on those (the others' are zero: the skeleton's mirrors, whose motion is their images').
  // Distributed: `points` are this process's, the others' forces come from their owners.
  void pore_forces(const SolidMesh<Dim>& mesh, SolidState<Dim>& solid, const std::vector<Index>* points = nullptr) const;
  // A distributed run (parallel/point_exchange.hpp): the bulk flow's bond passes (gradient,
  // rates) and the pore forces make this process's points and share them. Null: one process.
  void distribute(const PointExchange* exchange);
  // Mixture density (1) times volume: ((1 - phi) rho_s + S_r phi rho_w) V, times the quasi-static
  // solid's mass scaling.
  void update_masses(const SolidMesh<Dim>& mesh, SolidState<Dim>& solid, double scale = 1.0) const;

  const FluidState<Dim>& state() const { return state_; }
  FluidState<Dim>& state() { return state_; }
  int last_substeps() const { return last_substeps_; }
  int max_substeps() const { return max_substeps_; }
  // Newton iterations of the implicit fracture steps: the most in one step, and the total.
  int max_fracture_iterations() const { return max_fracture_iterations_; }
  long fracture_iterations() const { return fracture_iterations_; }
  const BulkSystem& bulk_system() const { return bulk_system_; }  // the implicit bulk step's solver and counts
  long fracture_factorizations() const { return fracture_factorizations_; }
  long fracture_evaluations() const { return fracture_evaluations_; }  // of the residual, line searches included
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
  // The energy the bulk water stores, sum V psi(p) over the points whose pressure is free (J, for the
  // modelled slab as the skeleton's energies), and the energy its sources have put in since t = 0, summed without sign
  // (the instability guard's allowance, formulation.md §8).
  double water_energy(const SolidMesh<Dim>& mesh) const;
  double water_work() const { return water_work_; }
  // Water volume in the body (bulk + fracture spaces), for mass-balance checks.
  double water_volume(const SolidMesh<Dim>& mesh) const;
  bool injecting() const { return setup_.injection.has_value(); }
  const std::vector<Index>& injection_points() const { return injection_points_; }
  FractureWaterBudget fracture_budget(const SolidMesh<Dim>& mesh) const;

  // The water's state between two steps, for checkpoint and restart (core/archive.hpp): the
  // fields, the fracture spaces, the budget's running terms and the counters. The sparse systems
  // are caches, rebuilt by the next step (the same matrices, the same factorisations).
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("state", state_), ar("fracture_points", fracture_points_), ar("crack_pressure", crack_pressure_);
    ar("initial_fracture_pressure", initial_fracture_pressure_), ar("budget", budget_);
    ar("initial_parts", initial_parts_), ar("initial_crack_space", initial_crack_space_);
    ar("fracture_set_changed", fracture_set_changed_), ar("last_substeps", last_substeps_);
    ar("max_substeps", max_substeps_), ar("max_fracture_iterations", max_fracture_iterations_);
    ar("fracture_iterations", fracture_iterations_), ar("fracture_factorizations", fracture_factorizations_);
    ar("fracture_evaluations", fracture_evaluations_);
    ar("last_stable_step", last_stable_step_), ar("water_work", water_work_);
  }

 private:
  // The constructor's parts, in order.
  void set_initial_pressures(const PointCloud<Dim>& cloud);
  void set_up_faces(const PointCloud<Dim>& cloud);
  void set_up_region_pressures(const PointCloud<Dim>& cloud);
  void set_up_mirrors(const PointCloud<Dim>& cloud);
  void apply_boundary(double t);
  void measure_volume_change(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid, double dt);
  void add_water_work(const SolidMesh<Dim>& mesh, double h);
  // Stops the run (InstabilityError) at a pressure that is not finite or beyond pressure_limit_.
  void check_pressures(double t, const SolidMesh<Dim>& mesh) const;
  void find_injection_points(const SolidMesh<Dim>& mesh);
  // sum V A S_rf and sum V A S_rf p_f / K_w over the body's fracture spaces.
  std::pair<double, double> fracture_water_parts(const SolidMesh<Dim>& mesh) const;
  double crack_space(const SolidMesh<Dim>& mesh) const;  // sum V A / h over the body's fracture spaces
  // The water in point i's fracture space per point volume.
  double fracture_content(Index i) const {
    return coupled() ? state_.fracture_content[i]
                     : fracture_water(spec(), ctx_.spacing, state_.fracture_fraction[i], state_.fracture_pressure[i]);
  }
  void update_crack_compliance(const SolidMesh<Dim>& mesh);
  // The last implicit fracture step's Newton counts into the run's totals (run.log).
  void count_fracture_step() {
    fracture_iterations_ += system_.last_iterations;
    fracture_factorizations_ += system_.last_factorizations;
    fracture_evaluations_ += system_.last_evaluations;
  }
  void register_fractures(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid, bool initial);
  void add_boundary_outflow(const SolidMesh<Dim>& mesh, double h);  // budget: h x the fracture outflow
  void compute_bulk_flow(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);
  long substeps_for(double span, double limit) const;
  void substep(double t, double h, long fracture_steps, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid);

  const FluidSpec& spec() const { return setup_.water; }

  PoreWaterSetup setup_;
  FluidContext<Dim> ctx_;
  FlowStabilization stab_;
  FluidState<Dim> state_;
  struct PressureLoad {
    Index point;
    const TimeFunction* function;
    Index image;            // a reflected pressure face's: the body point reflected; else -1
    unsigned axes;          // the face's axis bit (the reflection's)
    bool mirrors_skeleton;  // a reflected roller's layer (its skeleton mirrors the body's)
  };
  std::vector<PressureLoad> pressure_loads_, flux_loads_;
  std::vector<MirrorPair> mirrors_;             // impermeable faces' layers, then the symmetry layers
  std::vector<Index> fracture_points_;          // the points with a fracture space, ascending
  std::vector<Index> gradient_points_;          // the points the gradient pass makes (not the copied layers)
  const PointExchange* exchange_ = nullptr;     // several processes: the passes' exchange
  std::vector<Index> gradient_here_;            // this process's part of gradient_points_ (one process: all)
  FractureSystem system_;                       // the implicit fracture step's sparse system
  mutable std::vector<double> crack_pressure_;  // compute_pore_forces's scratch (the crack pressure each point sees)
  std::vector<double> evaluated_at_;            // update_fluid_constitutive's: the pressure of each point's S_r, C, M (not state)
  BulkSystem bulk_system_;                      // the implicit bulk step's
  double layer_thickness_ = 0.0;
  double thickness_ = 1.0;  // 2-D: the plate's thickness h (volumes are per h); 3-D: 1
  double pressure_limit_ = 0.0;
  std::vector<double> initial_fracture_pressure_;  // NaN: from p
  std::vector<Index> injection_points_;
  double injection_volume_ = 0.0;                      // sum V of the injection points
  FractureWaterBudget budget_;                         // the running terms (injected, leaked, outflow, new spaces)
  std::pair<double, double> initial_parts_{0.0, 0.0};  // fracture_water_parts at t = 0
  double initial_crack_space_ = 0.0;                   // crack_space at t = 0
  bool fracture_set_changed_ = false;
  int last_substeps_ = 0, max_substeps_ = 0;
  int max_fracture_iterations_ = 0;
  long fracture_iterations_ = 0, fracture_factorizations_ = 0, fracture_evaluations_ = 0;
  double last_stable_step_ = 0.0;
  double water_work_ = 0.0;
};

}  // namespace muppm
