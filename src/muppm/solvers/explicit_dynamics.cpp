#include "muppm/solvers/explicit_dynamics.hpp"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>

#include "muppm/core/deterministic_sum.hpp"
#include "muppm/physics/bond_breakage.hpp"
#include "muppm/physics/crack_contact.hpp"

namespace muppm {

template <int Dim>
ExplicitDynamics<Dim>::ExplicitDynamics(const Case& c)
    : case_(c),
      cloud_(generate_points<Dim>(c.grid())),
      family_(build_family<Dim>(cloud_, c.horizon)),
      bonds_(family_, c.fracture.enabled),
      model_(make_solid_model<Dim>(c.material)),
      stab_(stabilization_micromoduli(Dim, c.material, c.horizon, cloud_.thickness)),
      contact_micromodulus_(contact_micromodulus<Dim>(c.material.youngs(), c.horizon, cloud_.thickness)),
      loads_(c, cloud_) {
  check_regions();
  const Index n = cloud_.size();
  state_.resize(n);
  state_.set_history(model_->history_count());
  for (Index i = 0; i < n; ++i) {
    state_.mass[i] = c.material.dry_density() * cloud_.volume[i];
    state_.inertia[i] = c.material.micro_inertia() * cloud_.volume[i];
  }
  detach_traction_free_layers();
  set_up_mirrors();
  motion_kind_.assign(n, {});
  loads_.for_each_prescribed([&](Index i, int a) { motion_kind_[i][a] = 1; });
  for (const auto& m : mirrors_) motion_kind_[m.point].fill(2);
  for (Index i = 0; i < n; ++i)
    if (!skeleton_[i]) motion_kind_[i].fill(2);
  apply_initial_conditions();
  compute_shape_tensors(mesh(), state_);  // intact families: sets the reference lambda_min
  set_up_fracture();
  compute_shape_tensors(mesh(), state_);
  if (c.fluid.enabled) set_up_fluid();
  refresh(true);
  choose_time_step();
}

// What the regions select, once the points exist: point ids within the cloud, a point or more for
// every load and every face entry limited to a region (one that acts on nothing is a mistake).
template <int Dim>
void ExplicitDynamics<Dim>::check_regions() const {
  const auto line_of = [&](const YAML::Node& node) { return node ? node.Mark().line + 1 : 0; };
  std::vector<CaseIssue> issues;
  for (const auto& r : case_.regions)
    if (r.shape == Region::Shape::points && !r.ids.empty() && r.ids.back() >= cloud_.size())
      issues.push_back({"regions." + r.name + ".points", line_of(case_.resolved["regions"][r.name]["points"]),
                        fmt::format("point id {} is beyond the case's {} points (ids run from 0)", r.ids.back(), cloud_.size())});
  for (std::size_t k = 0; k < case_.region_loads.size(); ++k) {
    const RegionLoadSpec& l = case_.region_loads[k];
    const Region* region = case_.region_or_all(l.region);
    bool any = false;
    for (Index i = 0; i < cloud_.size() && !any; ++i) any = cloud_.in_body(i) && in_region(region, cloud_, i);
    if (!any)
      issues.push_back({fmt::format("loads[{}].region", k), line_of(case_.resolved["loads"][k]["region"]),
                        fmt::format("the region '{}' holds no body point: the load would act on nothing", l.region)});
  }
  std::vector<int> layer_points(case_.boundaries.size(), 0);
  for (Index i = 0; i < cloud_.size(); ++i)
    if (cloud_.layer[i] >= 0) ++layer_points[cloud_.layer[i]];
  for (std::size_t k = 0; k < case_.boundaries.size(); ++k)
    if (!case_.boundaries[k].region.empty() && layer_points[k] == 0)
      issues.push_back({fmt::format("boundaries[{}].region", k), line_of(case_.resolved["boundaries"][k]["region"]),
                        fmt::format("the region '{}' holds no part of the face '{}'", case_.boundaries[k].region,
                                    case_.boundaries[k].face.name)});
  if (!issues.empty()) throw CaseError(case_.file, issues);
}

// The layer of a traction-free face (a drained face free of load, §7) carries pore water but no
// skeleton: its bonds carry no skeleton force (never intact, never broken), its points never move,
// and the body's skeleton ends at the face.
template <int Dim>
void ExplicitDynamics<Dim>::detach_traction_free_layers() {
  const Index n = cloud_.size();
  skeleton_.assign(n, 1);
  for (Index i = 0; i < n; ++i)
    if (cloud_.layer[i] >= 0 && case_.boundaries[cloud_.layer[i]].traction_free) skeleton_[i] = 0;
  for (Index i = 0; i < n; ++i)
    for (Index b = family_.begin(i); b < family_.end(i); ++b)
      if (!skeleton_[i] || !skeleton_[family_.neighbor[b]]) bonds_.intact[b] = bonds_.solid[b] = 0;
}

template <int Dim>
void ExplicitDynamics<Dim>::mirror_fracture_into_free_layers() {
  for (Index i = 0; i < cloud_.size(); ++i) {
    const Index image = cloud_.face_image[i];
    if (skeleton_[i] || image < 0) continue;
    state_.fractured[i] = state_.fractured[image];
    state_.crack_width[i] = state_.crack_width[image];
  }
}

// The skeleton's mirrors (§7): the layers of reflected rollers, moving with their face's
// prescribed normal displacement, then the symmetry layers (a corner mirrors another layer).
template <int Dim>
void ExplicitDynamics<Dim>::set_up_mirrors() {
  for (Index i = 0; i < cloud_.size(); ++i) {
    if (cloud_.layer[i] < 0) continue;
    const BoundarySpec& b = case_.boundaries[cloud_.layer[i]];
    if (!b.reflects_displacement()) continue;
    if (cloud_.face_image[i] < 0)
      throw Error(
          fmt::format("face '{}': a reflected displacement needs a body at least a layer thick there (and no removed "
                      "region within a layer of the face); use method: layer",
                      b.face.name));
    MirrorPair m{i, cloud_.face_image[i], cloud_.face_axes[i], {}};
    for (const auto& face : case_.boundaries) {  // the rollers the point lies outside of (a corner: two)
      const int a = face.face.axis;
      const bool outside =
          face.face.side < 0 ? cloud_.position[i][a] < case_.box.min[a] : cloud_.position[i][a] > case_.box.max[a];
      if (face.reflects_displacement() && outside) m.plane[a] = face.loads[0].function.get();
    }
    mirrors_.push_back(m);
  }
  mirrors_.insert(mirrors_.end(), cloud_.mirrors.begin(), cloud_.mirrors.end());
  mirrored_.assign(cloud_.size(), 0);
  for (const auto& m : mirrors_) mirrored_[m.point] = 1;
}

template <int Dim>
void ExplicitDynamics<Dim>::mirror_motion(double t) {
  mirror_layers<Dim>(mirrors_, state_.displacement, state_.micro_rotation, [t](const TimeFunction& u) { return u.value(t); });
}

template <int Dim>
void ExplicitDynamics<Dim>::mirror_velocity(double t) {
  mirror_layers<Dim>(mirrors_, state_.velocity, state_.angular_velocity, [t](const TimeFunction& u) { return u.rate(t); });
}

// The pore water: initial pressures, the initial effective stress that balances them (zero total
// stress, §3), fracture spaces on the pre-cracks, the mixture density (1).
template <int Dim>
void ExplicitDynamics<Dim>::set_up_fluid() {
  fluid_ = std::make_unique<PoreFluid<Dim>>(case_, mesh());
  update_fluid_constitutive(case_.fluid, FluidContext<Dim>{Vec<Dim>::Zero(), cloud_.spacing, case_.material.porosity},
                            state_.crack_width, fluid_->state());
  const auto& f = fluid_->state();
  for (const auto& init : case_.initial) {
    if (!init.effective_stress_balances_pressure) continue;
    const Region* region = case_.region_or_all(init.region);
    for (Index i = 0; i < cloud_.size(); ++i) {
      if (!in_region(region, cloud_, i)) continue;
      const double sp = f.saturation[i] * f.pressure[i];  // sigma = sigma_bar - S p 1 = 0
      state_.initial_stress[i] = sp * Mat<Dim>::Identity();
      state_.initial_stress_zz[i] = sp;
    }
  }
  update_crack_width();
  compute_deformation(mesh(), stab_, state_);
  fluid_->start(mesh(), state_);
  fluid_->update_masses(mesh(), state_);
}

// The fluid sub-step of the fractional step over [t_start, t_start + dt] (§8), then the pore
// forces and the mixture density it leaves.
template <int Dim>
void ExplicitDynamics<Dim>::fluid_update(double t_start) {
  if (case_.fracture.enabled) update_crack_width();
  fluid_->advance(t_start, dt_, mesh(), state_);
  fluid_->update_masses(mesh(), state_, mass_scale_);
  fluid_->pore_forces(mesh(), state_);
}

// Kilic & Madenci's adaptive damping for dynamic relaxation: c = 2 (u.K u / u.u)^1/2 with the
// diagonal stiffness K_aa = -(a_new - a_old)_a / (dt v_half_a) of each body point's components: the
// damping of the mode the body moves in now, critical for it.
template <int Dim>
void ExplicitDynamics<Dim>::update_adaptive_damping() {
  double num = 0.0, den = 0.0;
  for (Index i = 0; i < cloud_.size(); ++i) {
    if (!cloud_.in_body(i)) continue;
    for (int a = 0; a < Dim; ++a) {
      const double u = state_.displacement[i][a], v = half_velocity_[i][a];
      den += u * u;
      if (v != 0.0) num += u * u * (-(state_.acceleration[i][a] - previous_acceleration_[i][a]) / (dt_ * v));
    }
  }
  damping_ = (num > 0.0 && den > 0.0) ? std::min(2.0 * std::sqrt(num / den), 2.0 / dt_) : 0.0;
  previous_acceleration_ = state_.acceleration;
}

template <int Dim>
void ExplicitDynamics<Dim>::apply_initial_conditions() {
  for (const auto& init : case_.initial) {
    const Region* region = case_.region_or_all(init.region);
    for (Index i = 0; i < cloud_.size(); ++i) {
      if (!in_region(region, cloud_, i)) continue;
      for (int a = 0; a < Dim; ++a) {
        if (init.displacement) state_.displacement[i][a] = (*init.displacement)[a];
        if (init.velocity) state_.velocity[i][a] = (*init.velocity)[a];
      }
      for (int a = 0; a < DimTraits<Dim>::rot; ++a) {
        if (init.micro_rotation) state_.micro_rotation[i][a] = (*init.micro_rotation)[a];
        if (init.angular_velocity) state_.angular_velocity[i][a] = (*init.angular_velocity)[a];
      }
      if (init.effective_stress) {
        const auto& s = *init.effective_stress;
        for (int a = 0; a < Dim; ++a)
          for (int b = 0; b < Dim; ++b) state_.initial_stress[i](a, b) = s[3 * a + b];
        state_.initial_stress_zz[i] = s[8];
      }
    }
  }
  loads_.prescribe_displacement(0.0, state_.displacement);
  loads_.prescribe_velocity(0.0, state_.velocity);
  for (Index i = 0; i < cloud_.size(); ++i)
    if (!skeleton_[i]) state_.displacement[i] = state_.velocity[i] = Vec<Dim>::Zero();
  mirror_motion(0.0);
  mirror_velocity(0.0);
}

// Boundary layers that carry the skeleton's loads (tractions, motions, symmetry) and no-fail
// regions never fail; a layer with only a pore-water condition (pressure, flux) is ordinary
// material that breaks like the body, so that it does not tie a crack's faces together where
// the crack reaches the face (Examples 3-4: the unbreakable side layers held the split plate
// and it shattered). Pre-cracks are cut before the first step.
template <int Dim>
void ExplicitDynamics<Dim>::set_up_fracture() {
  if (!case_.fracture.enabled) {
    std::fill(state_.can_fail.begin(), state_.can_fail.end(), 0);
    return;
  }
  const double g_cr = case_.fracture.energy_release_rate;
  fracture_.critical_work = case_.fracture.grid_calibrated
                                ? grid_critical_bond_energy(Dim, g_cr, case_.horizon, cloud_.spacing, cloud_.thickness)
                                : critical_bond_energy(Dim, g_cr, case_.horizon, cloud_.thickness);  // (45)
  fracture_.critical_damage = case_.fracture.critical_damage;
  fracture_.normal_opening = case_.fracture.normal_opening;
  for (Index i = 0; i < cloud_.size(); ++i) {
    const int layer = cloud_.layer[i];
    bool fails = layer < 0 || (case_.boundaries[layer].loads.empty() && !case_.boundaries[layer].symmetry);
    for (const auto& r : case_.regions)
      if (r.no_fail && in_region(&r, cloud_, i)) fails = false;
    state_.can_fail[i] = fails ? 1 : 0;
  }
  apply_precracks(cloud_, family_, bonds_, state_, case_.fracture.precracks);
  for (Index b = 0; b < static_cast<Index>(bonds_.intact.size()); ++b) broken_bonds_ += bonds_.broken(b) ? 1 : 0;
  update_damage(mesh(), state_, fracture_);
  mirror_fracture_into_free_layers();
}

template <int Dim>
void ExplicitDynamics<Dim>::fracture_update() {
  break_bonds(cloud_, family_, bonds_, state_, fracture_, breakage_);
  if (breakage_.points.empty()) return;
  broken_bonds_ += breakage_.bonds;
  dissipated_ += breakage_.released;
  compute_shape_tensors(mesh(), state_, &breakage_.points);
  update_damage(mesh(), state_, fracture_, &breakage_.points);  // both ends of a broken bond are listed
  mirror_fracture_into_free_layers();
  if (fluid_) fluid_->family_changed(breakage_.points);
}

template <int Dim>
void ExplicitDynamics<Dim>::choose_time_step() {
  stable_ = stable_time_step(mesh(), case_.material, stab_, case_.horizon, fluid_ ? fluid_->undrained_modulus() : 0.0);
  double limit = stable_.value();
  if (case_.time.quasi_static) {
    // Masses scaled so that the given step is `safety` of the stable one (the limit scales as
    // the square root of the mass), or by the given factor, which must make it stable.
    const double step = *case_.time.step;
    mass_scale_ =
        case_.time.mass_scaling > 0.0 ? case_.time.mass_scaling : std::max(1.0, std::pow(step / (case_.time.safety * limit), 2));
    limit *= std::sqrt(mass_scale_);
    for (Index i = 0; i < cloud_.size(); ++i) {
      state_.mass[i] *= mass_scale_;
      state_.inertia[i] *= mass_scale_;
    }
    damping_ = case_.time.damping >= 0.0 ? case_.time.damping : 0.0;
    update_accelerations();  // the first step moves with the scaled masses too
    previous_acceleration_ = state_.acceleration;
  }
  double chosen = case_.time.safety * limit;
  if (case_.time.step) {
    if (*case_.time.step > limit && !case_.time.override_stable_limit) {
      const YAML::Node time_node = case_.resolved["time"];
      const int line = time_node && time_node["step"] ? time_node["step"].Mark().line + 1 : 0;
      throw CaseError(case_.file, {{case_.time.quasi_static ? "time.quasi_static.mass_scaling" : "time.step", line,
                                    fmt::format("step {:.4g} s exceeds the stable limit {:.4g} s "
                                                "(translation {:.4g} s, rotation {:.4g} s); use at most {:.4g} s or 'auto'",
                                                *case_.time.step, limit, stable_.translation, stable_.rotation, limit)}});
    }
    chosen = *case_.time.step;
  }
  // Land exactly on time.end with equal steps no longer than the chosen one.
  total_steps_ = std::max<long>(1, static_cast<long>(std::ceil(case_.time.end / chosen - 1e-9)));
  dt_ = case_.time.end / static_cast<double>(total_steps_);
}

template <int Dim>
void ExplicitDynamics<Dim>::refresh(bool with_energy) {
  compute_deformation(mesh(), stab_, state_);
  compute_stresses(*model_, state_);
  mirror_solid_state(mirrors_, state_);
  compute_internal_forces(mesh(), stab_, state_, with_energy);
  add_crack_contact(with_energy);
  if (with_energy) store_energy_density();
  if (fluid_) fluid_->pore_forces(mesh(), state_);
  update_accelerations();
}

template <int Dim>
void ExplicitDynamics<Dim>::add_crack_contact(bool with_energy) {
  if (case_.fracture.contact) muppm::add_crack_contact(mesh(), contact_micromodulus_, state_, with_energy);  // (50)
}

template <int Dim>
void ExplicitDynamics<Dim>::store_energy_density() {
  const Index n = cloud_.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    if (state_.shape_ok[i])
      state_.energy_density[i] += model_->energy_density(state_.strain[i], state_.wryness[i], state_.initial_stress[i]);
}

template <int Dim>
void ExplicitDynamics<Dim>::update_accelerations() {
  const Index n = cloud_.size();
  Vec<Dim> gravity;
  for (int a = 0; a < Dim; ++a) gravity[a] = case_.gravity[a];
  for (Index i = 0; i < n; ++i) {
    state_.external_force[i] = (state_.mass[i] / mass_scale_) * gravity;  // the real weight (quasi-static: masses scaled)
    state_.external_moment[i].setZero();
  }
  loads_.add_tractions(time_, state_.external_force);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!skeleton_[i]) {  // a traction-free layer's point does not move
      state_.acceleration[i].setZero();
      state_.angular_acceleration[i].setZero();
      continue;
    }
    state_.acceleration[i] = (state_.force[i] + state_.pore_force[i] + state_.external_force[i]) / state_.mass[i];
    state_.angular_acceleration[i] = (state_.moment[i] + state_.pore_moment[i] + state_.external_moment[i]) / state_.inertia[i];
  }
}

template <int Dim>
void ExplicitDynamics<Dim>::step(bool with_energy) {
  if (fluid_ && case_.fluid.fluid_first) {  // fluid sub-step with the skeleton's last volume change
    fluid_update(time_);
    update_accelerations();
  }
  verlet_step(with_energy, true);
  if (case_.fracture.enabled) {
    fracture_update();
    if (case_.time.quasi_static) relax_after_breakage(with_energy);
  }
  if (state_.history_count > 0) state_.history = state_.history_updated;  // the step's end commits the model's history
}

// Quasi-static solid: bonds that broke change the equilibrium; relax at the frozen load (and
// frozen pore pressures) and break again until a relaxation step breaks nothing, so that no bond
// of the step's final state is over W_cr (at most max_relaxation pseudo-steps, counted in run.log).
template <int Dim>
void ExplicitDynamics<Dim>::relax_after_breakage(bool with_energy) {
  int k = 0;
  for (; k < max_relaxation && !breakage_.points.empty(); ++k) {
    verlet_step(with_energy, false);
    fracture_update();
  }
  relaxation_steps_ += k;
  max_relaxation_in_step_ = std::max(max_relaxation_in_step_, k);
  if (k == max_relaxation && !breakage_.points.empty()) ++relaxation_capped_;
}

// One velocity-Verlet step of the skeleton; `advance` false: a relaxation pseudo-step at the
// current time (prescribed motions held, no fluid step; with the crack-compliance coupling the
// fracture water redistributes over the new openings). The stages in order (formulation.md §8):
template <int Dim>
void ExplicitDynamics<Dim>::verlet_step(bool with_energy, bool advance) {
  keep_previous_step();
  first_kick(advance);
  drift(advance);
  skeleton_forces(with_energy);
  if (fluid_) couple_fluid(advance);
  update_accelerations();
  second_kick();
  account_work(dt_);
  if (case_.time.quasi_static && case_.time.damping < 0.0) update_adaptive_damping();
}

// The buffers of the work account: the state the step starts from (copies into kept storage).
template <int Dim>
void ExplicitDynamics<Dim>::keep_previous_step() {
  const auto& s = state_;
  previous_velocity_ = s.velocity;
  previous_force_ = s.force;
  previous_angular_velocity_ = s.angular_velocity;
  previous_moment_ = s.moment;
  previous_external_force_ = s.external_force;
  if (fluid_) {
    previous_pore_force_ = s.pore_force;
    previous_pore_moment_ = s.pore_moment;
  }
}

// Half-step velocities; prescribed components take the load's motion over the step, mirrors their
// images'. Viscous damping (quasi-static solid only, c = 0 otherwise): a = F/m' - c v, the second
// kick implicit in v so that any c is stable.
template <int Dim>
void ExplicitDynamics<Dim>::first_kick(bool advance) {
  auto& s = state_;
  const Index n = cloud_.size();
  const double dt = dt_, c = damping_;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.velocity[i] += 0.5 * dt * (s.acceleration[i] - c * s.velocity[i]);
    s.angular_velocity[i] += 0.5 * dt * (s.angular_acceleration[i] - c * s.angular_velocity[i]);
  }
  const double step_start = advance ? time_ : time_ - dt;  // held: lands on now
  loads_.prescribe_step_velocity(step_start, dt, s.displacement, s.velocity);
  plane_from_ = time_;  // a moving mirror plane moves over the step (a pseudo-step holds it)
  plane_to_ = advance ? time_ + dt : time_;
  mirror_layers<Dim>(mirrors_, s.velocity, s.angular_velocity,
                     [&](const TimeFunction& u) { return (u.value(plane_to_) - u.value(plane_from_)) / dt; });
  half_velocity_ = s.velocity;
  half_angular_velocity_ = s.angular_velocity;
}

// The positions at the step's end (and the clock, unless a pseudo-step holds it).
template <int Dim>
void ExplicitDynamics<Dim>::drift(bool advance) {
  auto& s = state_;
  const Index n = cloud_.size();
  const double dt = dt_;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.displacement[i] += dt * s.velocity[i];
    s.micro_rotation[i] += dt * s.angular_velocity[i];
  }
  if (advance) {
    time_ += dt;
    ++steps_done_;
  }
  mirror_motion(time_);
}

// Deformation, stresses and the skeleton's forces at the new positions; with fracture the bond
// work (44) of the step in the same pass, from the crack pressure's own state (46) when asked.
template <int Dim>
void ExplicitDynamics<Dim>::skeleton_forces(bool with_energy) {
  auto& s = state_;
  compute_deformation(mesh(), stab_, s);
  compute_stresses(*model_, s);
  mirror_solid_state(mirrors_, s);
  if (case_.fracture.enabled) {
    const bool from_reference = fluid_ && case_.fracture.crack_pressure_reference;
    if (from_reference) {  // the crack pressure's own state (46a)-(46b), at the pressures the step started with
      fluid_->crack_excess(crack_excess_);
      update_crack_reference(mesh(), crack_excess_, case_.material.lambda, case_.material.shear, s, !reference_started_);
      reference_started_ = true;
    }
    const BondWorkStep<Dim> work_step{half_velocity_, half_angular_velocity_, dt_, bonds_.work, from_reference};
    compute_internal_forces(mesh(), stab_, s, with_energy, &work_step);
  } else {
    compute_internal_forces(mesh(), stab_, s, with_energy);
  }
  add_crack_contact(with_energy);
  if (with_energy) store_energy_density();
}

// The pore water's part of the step: solid_first, the fluid step with this step's volume change;
// fluid_first, the bulk's undrained response to it (the flow ran before the step); a pseudo-step,
// the crack's water following the new openings.
template <int Dim>
void ExplicitDynamics<Dim>::couple_fluid(bool advance) {
  auto& s = state_;
  if (advance && !case_.fluid.fluid_first) fluid_update(time_ - dt_);
  if (advance && case_.fluid.fluid_first) {
    fluid_->follow_volume_change(time_, dt_, mesh(), s);
    fluid_->update_masses(mesh(), s, mass_scale_);
    fluid_->pore_forces(mesh(), s);
  }
  if (!advance && fluid_->follows_openings()) {
    update_crack_width();
    fluid_->redistribute(time_, dt_, mesh(), s);
    fluid_->pore_forces(mesh(), s);
  }
}

// The velocities at the step's end (damped implicitly), prescribed and mirrored components set.
template <int Dim>
void ExplicitDynamics<Dim>::second_kick() {
  auto& s = state_;
  const Index n = cloud_.size();
  const double dt = dt_, damped = 1.0 / (1.0 + 0.5 * damping_ * dt);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    s.velocity[i] = damped * (half_velocity_[i] + 0.5 * dt * s.acceleration[i]);
    s.angular_velocity[i] = damped * (half_angular_velocity_[i] + 0.5 * dt * s.angular_acceleration[i]);
  }
  loads_.prescribe_velocity(time_, s.velocity);
  mirror_velocity(time_);
}

// The work of the step, each force's impulse over the two half-kicks times v_half. External
// work: dW = sum [m (v_new - v_old) - dt/2 (f_old + f_new)] . v_half, with f the internal force;
// for a free component exactly the applied forces (traction, gravity, pore forces, damping) times
// the displacement increment, for a prescribed one the reaction's work. The load work (the
// instability guard's) takes the tractions and gravity on free components and the reactions of
// prescribed ones; the pore work the pore forces on free points.
template <int Dim>
void ExplicitDynamics<Dim>::account_work(double dt) {
  auto& s = state_;
  const bool with_fluid = fluid_ != nullptr;
  const auto work = deterministic_sums<3>(
      cloud_.size(),
      [&](Index i) {
        const Vec<Dim> impulse =
            s.mass[i] * (s.velocity[i] - previous_velocity_[i]) - 0.5 * dt * (previous_force_[i] + s.force[i]);
        const Rot<Dim> angular_impulse = s.inertia[i] * (s.angular_velocity[i] - previous_angular_velocity_[i]) -
                                         0.5 * dt * (previous_moment_[i] + s.moment[i]);
        const Vec<Dim>& v = half_velocity_[i];
        const Vec<Dim> applied = 0.5 * dt * (previous_external_force_[i] + s.external_force[i]);
        double load = 0.0, pore = 0.0;
        for (int a = 0; a < Dim; ++a) {
          if (motion_kind_[i][a] == 0)
            load += applied[a] * v[a];
          else if (motion_kind_[i][a] == 1)
            load += impulse[a] * v[a];
        }
        if (with_fluid && motion_kind_[i][0] != 2)
          pore = 0.5 * dt *
                 ((previous_pore_force_[i] + s.pore_force[i]).dot(v) +
                  (previous_pore_moment_[i] + s.pore_moment[i]).dot(half_angular_velocity_[i]));
        if (motion_kind_[i][0] == 2) return std::array<double, 3>{0.0, 0.0, 0.0};  // a mirror: the body's energy is the half's
        return std::array<double, 3>{impulse.dot(v) + angular_impulse.dot(half_angular_velocity_[i]), load, pore};
      },
      work_blocks_);
  // A moving mirror plane (a reflected roller) works on the body: with E the body's energy and the
  // mirror points at R u_image + 2 u_b n, dE/du_b = -sum_m f_m . n over its layer's points (f_m
  // their internal forces), so it puts in -sum_m f_m . n du_b over the step.
  double plane = 0.0;
  for (const auto& m : mirrors_)
    for (int a = 0; a < Dim; ++a)
      if (m.plane[a])
        plane -= 0.5 * (previous_force_[m.point][a] + s.force[m.point][a]) *
                 (m.plane[a]->value(plane_to_) - m.plane[a]->value(plane_from_));
  external_work_ += work[0] + plane;
  load_work_ += work[1] + plane;
  pore_work_ += work[2];
}

template <int Dim>
Energies ExplicitDynamics<Dim>::energies() const {
  Energies e;
  e.external_work = external_work_;
  e.load_work = load_work_;
  e.dissipated = dissipated_;
  const Index n = cloud_.size();
  // Over every point but the mirrors (symmetry layers, reflected rollers): the body's points hold
  // the energy of the half the mirror completes (§7).
  const auto sums = deterministic_sums<3>(n, [&](Index i) {
    if (mirrored_[i]) return std::array<double, 3>{0.0, 0.0, 0.0};
    return std::array<double, 3>{0.5 * state_.mass[i] * state_.velocity[i].squaredNorm(),
                                 0.5 * state_.inertia[i] * state_.angular_velocity[i].squaredNorm(),
                                 cloud_.volume[i] * state_.energy_density[i]};
  });
  const double kin = sums[0], kin_rot = sums[1], strain = sums[2];
  e.kinetic = kin + kin_rot;
  e.kinetic_rotation = kin_rot;
  e.strain = strain;
  if (fluid_) {
    e.pore_work = pore_work_;
    e.water_energy = fluid_->water_energy(mesh());
    e.water_work = fluid_->water_work();
    // A prescribed crack pressure is a load: what it does on the skeleton is put in from outside.
    if (fluid_->prescribes_crack_pressure()) e.water_work += std::abs(pore_work_);
  }
  return e;
}

namespace {

template <typename Array>
bool all_finite(const Array& values, Index i) {
  if constexpr (std::is_same_v<typename Array::value_type, double>)
    return std::isfinite(values[i]);
  else
    return values[i].allFinite();
}

}  // namespace

template <int Dim>
std::string ExplicitDynamics<Dim>::find_non_finite() const {
  std::string found;
  auto scan = [&](const char* field, const auto& values, const std::vector<unsigned char>* only) {
    for (Index i = 0; found.empty() && i < static_cast<Index>(values.size()); ++i)
      if ((!only || (*only)[i]) && !all_finite(values, i))
        found = fmt::format("{} at point {} {} is not finite", field, i, describe_point(cloud_, i));
  };
  scan("displacement", state_.displacement, nullptr);
  scan("velocity", state_.velocity, nullptr);
  scan("micro-rotation", state_.micro_rotation, nullptr);
  scan("angular velocity", state_.angular_velocity, nullptr);
  scan("internal force", state_.force, nullptr);
  if (fluid_) {
    scan("pore pressure", fluid_->state().pressure, nullptr);
    scan("fracture pressure", fluid_->state().fracture_pressure, &fluid_->state().has_fracture);
  }
  return found;
}

template <int Dim>
std::string ExplicitDynamics<Dim>::describe_extremes() const {
  Index fastest = 0;
  for (Index i = 1; i < cloud_.size(); ++i)
    if (state_.velocity[i].squaredNorm() > state_.velocity[fastest].squaredNorm()) fastest = i;
  std::string text = fmt::format("largest speed {:.4g} m/s at point {} {}", state_.velocity[fastest].norm(), fastest,
                                 describe_point(cloud_, fastest));
  if (!fluid_) return text;
  const auto& p = fluid_->state().pressure;
  Index largest = 0;
  for (Index i = 1; i < cloud_.size(); ++i)
    if (std::abs(p[i]) > std::abs(p[largest])) largest = i;
  return text +
         fmt::format("; largest |pore pressure| {:.4g} Pa at point {} {}", p[largest], largest, describe_point(cloud_, largest));
}

template class ExplicitDynamics<2>;
template class ExplicitDynamics<3>;

}  // namespace muppm
