// A simulation: the points, families and state, the micropolar skeleton (skeleton.hpp) with its
// boundary-layer loads (§7), its pore water (PoreFluid, when the case has it) and its bonds'
// breakage, advanced by the step plan's stages (step_plan.hpp, formulation.md §8): velocity Verlet
// (verlet.hpp), the quasi-static mode's masses, damping and relaxation (quasi_static.hpp), the
// water's fractional step (pore_fluid.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <type_traits>

#include "muppm/core/archive.hpp"
#include "muppm/discretization/decomposition.hpp"
#include "muppm/discretization/family.hpp"
#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/bond_state.hpp"
#include "muppm/fields/solid_state.hpp"
#include "muppm/io/case.hpp"
#include "muppm/kernels/fracture_kernels.hpp"
#include "muppm/kernels/solid_kernels.hpp"
#include "muppm/loads/boundary_loads.hpp"
#include "muppm/parallel/point_exchange.hpp"
#include "muppm/solvers/bond_failure.hpp"
#include "muppm/solvers/pore_fluid.hpp"
#include "muppm/solvers/quasi_static.hpp"
#include "muppm/solvers/skeleton.hpp"
#include "muppm/solvers/stable_step.hpp"
#include "muppm/solvers/step_plan.hpp"
#include "muppm/solvers/verlet.hpp"
#include "muppm/solvers/work_account.hpp"

namespace muppm {

struct Energies {
  double kinetic = 0.0;           // translational + rotational
  double kinetic_rotation = 0.0;  // the rotational part
  double strain = 0.0;            // stored energy (local + stabilization)
  double external_work = 0.0;     // work done on the body by loads, reactions and gravity
  double dissipated = 0.0;        // sum over broken pairs of W_ij V_i V_j (bond work at breakage)
  // With pore water: the work the pore forces did on the points that move freely (not the layers
  // whose motion is prescribed or mirrored), the energy the bulk water stores and the energy the water's sources put in (summed
  // without sign; PoreFluid).
  double pore_work = 0.0;
  double water_energy = 0.0;
  double water_work = 0.0;
  // The work of the loads alone: tractions and gravity on the points that move freely, and the
  // reactions of prescribed motions (not the symmetry layers', which do none on the mirrored body,
  // nor the damping's, which only takes energy out).
  double load_work = 0.0;
};

// The case's parts the pore water is built from (the setup's side of PoreFluid's constructor).
PoreWaterSetup pore_water_setup(const Case& c);

template <int Dim>
class Simulation {
 public:
  // Builds points, families and state, applies initial conditions and chooses dt.
  // Throws CaseError (key time.step) when a given dt exceeds the stable limit.
  explicit Simulation(const Case& c);

  // One step of length dt() (the plan's step stages); with `with_energy`, the stored energy is
  // evaluated at the new state.
  void step(bool with_energy) { run(plan_.step, with_energy); }
  const StepPlan& plan() const { return plan_; }
  Energies energies() const;  // valid after construction and after step(true)

  const Case& spec() const { return case_; }
  const PointCloud<Dim>& cloud() const { return cloud_; }
  const Family& family() const { return family_; }
  const SolidState<Dim>& state() const { return state_; }
  SolidState<Dim>& state() { return state_; }
  const SolidModel<Dim>& model() const { return skeleton_.model(); }
  const Stabilization& stabilization() const { return skeleton_.stabilization(); }
  const StableStep& stable_step() const { return stable_; }
  // A distributed run's exchange (parallel/point_exchange.hpp); null on one process.
  const PointExchange* exchange() const { return exchange_ ? &*exchange_ : nullptr; }
  // Distributed: every bond's work on every process (each holds its own bonds' between steps that
  // break none; the bond-work ratio and the checkpoint read them all). Every process calls it.
  // With its own families only a process's bonds are current where it reads them.
  void share_bond_work() {
    if (exchange_ && failure_.enabled() && !own_families_only_) exchange_->share_bonds(bonds_.work);
  }
  // Distributed: the whole state on every process, as the checkpoint holds it (a step without
  // the energies leaves other processes' points' deformation and stresses behind,
  // Skeleton::deform; a snapshot piece holds the process's own points). Every process calls it.
  void share_whole_state();
  // Directed bonds of the whole body (a process with its own families only holds fewer).
  std::size_t total_bonds() const;
  const BondState& bonds() const { return bonds_; }
  bool fracture_enabled() const { return failure_.enabled(); }
  const PoreFluid<Dim>* fluid() const { return fluid_.get(); }
  PoreFluid<Dim>* fluid() { return fluid_.get(); }
  const FractureParams& fracture_params() const { return failure_.params(); }
  long broken_bonds() const { return failure_.broken_bonds(); }
  // Recomputes the crack width (49) and the bond-work ratio at the current state (for output).
  void update_fracture_output() {
    share_bond_work();
    update_crack_width();
    muppm::update_work_ratio(mesh(), state_, failure_.params().critical_work);
    if (own_families_only_) exchange_->share(state_.work_ratio);
  }
  SolidMesh<Dim> mesh() const { return {cloud_, family_, bonds_}; }
  // The crack width (49) or (49') at the current state, by the case's rule.
  void update_crack_width() {
    muppm::update_crack_width(mesh(), state_, failure_.params().normal_opening);
    if (own_families_only_) exchange_->share(state_.crack_width);
    mirror_fracture_into_layers();
  }
  double dt() const { return dt_; }
  double time() const { return time_; }
  long steps_done() const { return steps_done_; }
  long total_steps() const { return total_steps_; }
  // Quasi-static solid (time.quasi_static): the factor on masses and inertias, the damping and the
  // relaxation pseudo-steps after breakage.
  const QuasiStatic<Dim>& quasi_static() const { return quasi_static_; }

  // The instability guard's views of the state (formulation.md §8): the first value that is not
  // finite ("velocity at point 12 (x, y) in the body is nan"), "" if there is none; and where the
  // largest speed and the largest pore pressure are.
  std::string find_non_finite() const;
  std::string describe_extremes() const;

  // Recomputes stresses and forces at the current state (after editing the state by hand).
  void refresh(bool with_energy = true);

  // The state between two steps, for checkpoint and restart (core/archive.hpp): what the
  // constructor rebuilds from the case (points, families, loads, mirrors) is not in it.
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("state", state_);
    if (!own_families_only_)
      ar("bonds", bonds_);
    else  // in the whole family's order, which no process holds
      own_bonds(ar);
    ar("dt", dt_), ar("time", time_), ar("steps_done", steps_done_);
    ar("work", work_), ar("failure", failure_), ar("reference_started", reference_started_);
    ar("quasi_static", quasi_static_);
    if (fluid_) ar("fluid", *fluid_);
  }
  // After a restart: the run goes on to t_end with the checkpoint's step (a changed time.end).
  void continue_to(double t_end) {
    total_steps_ = std::max(steps_done_, steps_done_ + static_cast<long>(std::ceil((t_end - time_) / dt_ - 1e-9)));
  }

 private:
  void check_regions() const;
  // Own families only: the owners' shape tensors (17) and fracture state (47) of the listed points
  // (null: every point) on every process.
  void share_shape_tensors(const std::vector<Index>* listed);
  void share_fracture_state(const std::vector<Index>* listed);
  template <class... Arrays>
  void share_from_owners(const std::vector<Index>* listed, Arrays&... arrays);
  // Own families only, the checkpoint's bond state in the whole family's order: written piece by
  // piece from the owners (every process takes part; process 0's archive writes), read into the
  // ranges of the points this process keeps.
  void own_bonds(ArchiveWriter& ar);
  void own_bonds(ArchiveReader& ar);
  void detach_traction_free_layers();
  // A traction-free layer (no skeleton, §7) takes its image's fracture state and crack width, so
  // that a crack which reaches a drained face drains into its layer; a symmetry layer its image's
  // damage, fracture state and crack width, so that it is the body's mirror image there too (its
  // own damage counts a family cut off at the layer's outer rows).
  void mirror_fracture_into_layers();
  void set_up_mirrors();
  void distribute();
  void mirror_motion(double t);    // u, theta of the mirrors at t
  void mirror_velocity(double t);  // v, omega of the mirrors at t
  void apply_initial_conditions();
  void set_up_fracture();
  void fracture_update();
  void choose_time_step();
  void update_accelerations();
  void set_up_fluid();
  void plan_steps();
  void run(const StageList& list, bool with_energy);
  // The stages (step_plan.hpp); `clock` the list's.
  void flow();
  void first_kick(StageList::Clock clock);
  void drift(StageList::Clock clock);
  void skeleton_forces(bool with_energy);
  void undrained_response();
  void follow_openings();
  void second_kick();
  void relaxation(bool with_energy);

  Case case_;
  PointCloud<Dim> cloud_;
  Decomposition decomposition_;  // several processes: the points' owners and ghosts
  // Several processes in a dry run: each holds the families (and bond state) of its own points
  // and its ghosts only; every per-point value made from bonds is its owner's (share_* below).
  bool own_families_only_ = false;
  Family family_;
  BondState bonds_;
  SolidState<Dim> state_;
  Skeleton<Dim> skeleton_;
  std::optional<PointExchange> exchange_;  // several processes: the bond passes are split over them
  BoundaryLoads<Dim> loads_;
  StableStep stable_;
  std::unique_ptr<PoreFluid<Dim>> fluid_;  // null: the dry skeleton
  double dt_ = 0.0;
  double time_ = 0.0;
  long steps_done_ = 0;
  long total_steps_ = 0;
  BondFailure<Dim> failure_;
  std::vector<double> crack_excess_;                    // PoreFluid::crack_excess, reused every step
  bool reference_started_ = false;                      // the crack reference state has been computed once
  typename WorkAccount<Dim>::MotionKinds motion_kind_;  // free, prescribed or mirrored, per component
  std::vector<MirrorPair> mirrors_;                     // reflected rollers' layers, then the symmetry layers
  std::vector<unsigned char> mirrored_;                 // 1: a point of mirrors_
  double plane_from_ = 0.0, plane_to_ = 0.0;            // the span a moving mirror plane moves over this step
  std::vector<unsigned char> has_skeleton_;             // 0: a point of a traction-free layer (no skeleton, §7)
  VelocityVerlet<Dim> verlet_;
  WorkAccount<Dim> work_;
  QuasiStatic<Dim> quasi_static_;
  StepPlan plan_;
  bool drifted_ = false;  // the running list's drift has moved the clock
};

}  // namespace muppm
