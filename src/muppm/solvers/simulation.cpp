#include "muppm/solvers/simulation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <type_traits>

#include "muppm/core/deterministic_sum.hpp"
#include "muppm/discretization/decomposition.hpp"
#include "muppm/physics/bond_breakage.hpp"

namespace muppm {

PoreWaterSetup pore_water_setup(const Case& c) {
  PoreWaterSetup s;
  s.water = c.fluid;
  s.numerics = c.fluid_numerics;
  s.material = c.material;
  s.horizon = c.horizon;
  s.spacing = c.spacing;
  s.layer_rows = c.layer_rows();
  s.gravity = c.gravity;
  s.initial = c.initial;
  s.faces = c.boundaries;
  s.region_loads = c.region_loads;
  s.regions = c.regions;
  s.injection = c.injection;
  s.crack_pressure = c.crack_pressure;
  return s;
}

namespace {

// Several processes (mpirun): the decomposition of the points over them.
template <int Dim>
Decomposition decompose_over_processes(const PointCloud<Dim>& cloud, double horizon) {
  if (processes::count() == 1) return {};
  try {
    return decompose(cloud, horizon, processes::count());
  } catch (const Error& e) {  // its message names muppm check's --ranks; mpirun asked for these processes
    const std::string why = e.what();
    throw Error(fmt::format("mpirun -n {}{}", processes::count(), why.substr(why.find(':'))));
  }
}

// The families a process builds: every point's, or (own families only) its points' and ghosts'.
template <int Dim>
Family families_of(const PointCloud<Dim>& cloud, double horizon, const Decomposition& d, bool own_only) {
  if (!own_only) return build_family<Dim>(cloud, horizon);
  std::vector<unsigned char> kept(cloud.size(), 0);
  for (Index i : d.owned[processes::rank()]) kept[i] = 1;
  for (Index i : d.ghosts[processes::rank()]) kept[i] = 1;
  return build_family<Dim>(cloud, horizon, &kept);
}

}  // namespace

template <int Dim>
Simulation<Dim>::Simulation(const Case& c)
    : case_(c),
      cloud_(generate_points<Dim>(c.grid())),
      decomposition_(decompose_over_processes(cloud_, c.horizon)),
      // The water's passes (the fracture flow, the bulk's system, the crack widths it reads)
      // still read every family.
      own_families_only_(processes::count() > 1 && !c.fluid.enabled),
      family_(families_of(cloud_, c.horizon, decomposition_, own_families_only_)),
      bonds_(family_, c.fracture.enabled),
      // Where bonds can break every step's force pass counts the bond work, which takes each
      // bond's whole traction; the split sums would change the results' last bits at the steps
      // (the start, a restart) that count none.
      skeleton_(c.material, c.horizon, cloud_.thickness, c.fracture.contact,
                c.fracture.enabled ? ForceSums::per_bond : ForceSums::split),
      loads_(c.boundaries, c.region_loads, c.regions, static_cast<double>(c.layer_rows()) * c.spacing, cloud_) {
  check_regions();
  const Index n = cloud_.size();
  state_.resize(n);
  state_.set_history(skeleton_.history_count());
  for (Index i = 0; i < n; ++i) {
    state_.mass[i] = c.material.dry_density() * cloud_.volume[i];
    state_.inertia[i] = c.material.micro_inertia() * cloud_.volume[i];
  }
  detach_traction_free_layers();
  set_up_mirrors();
  distribute();
  motion_kind_.assign(n, {});
  loads_.for_each_prescribed([&](Index i, int a) { motion_kind_[i][a] = 1; });
  for (const auto& m : mirrors_) motion_kind_[m.point].fill(2);
  for (Index i = 0; i < n; ++i)
    if (!has_skeleton_[i]) motion_kind_[i].fill(2);
  apply_initial_conditions();
  compute_shape_tensors(mesh(), state_);  // intact families: sets the reference lambda_min
  set_up_fracture();
  compute_shape_tensors(mesh(), state_);
  share_shape_tensors(nullptr);
  if (c.fluid.enabled) set_up_fluid();
  refresh(true);
  choose_time_step();
  plan_steps();
}

template <int Dim>
void Simulation<Dim>::plan_steps() {
  const TimeSpec& t = case_.time;
  plan_ = plan_step({.fluid = fluid_ != nullptr,
                     .fluid_first = case_.fluid_numerics.fluid_first,
                     .fracture = failure_.enabled(),
                     .quasi_static = t.quasi_static,
                     .adaptive_damping = t.quasi_static && t.damping < 0.0,
                     .follows_openings = fluid_ && fluid_->follows_openings(),
                     .history = skeleton_.history_count() > 0});
}

// The stages of a list, in its order, under its clock.
template <int Dim>
void Simulation<Dim>::run(const StageList& list, bool with_energy) {
  drifted_ = false;
  for (const Stage stage : list.stages) {
    switch (stage) {
      case Stage::flow:
        flow();
        break;
      case Stage::accelerations:
        update_accelerations();
        break;
      case Stage::keep_previous_step:
        work_.keep_previous_step(state_, fluid_ != nullptr);
        break;
      case Stage::first_kick:
        first_kick(list.clock);
        break;
      case Stage::drift:
        drift(list.clock);
        break;
      case Stage::skeleton_forces:
        skeleton_forces(with_energy);
        break;
      case Stage::undrained_response:
        undrained_response();
        break;
      case Stage::follow_openings:
        follow_openings();
        break;
      case Stage::second_kick:
        second_kick();
        break;
      case Stage::account_work:
        work_.account(state_, verlet_, motion_kind_, mirrors_, plane_from_, plane_to_, dt_, fluid_ != nullptr);
        break;
      case Stage::adaptive_damping:
        quasi_static_.update_adaptive_damping(cloud_, state_, verlet_.half_velocity(), dt_);
        break;
      case Stage::breakage:
        fracture_update();
        break;
      case Stage::relaxation:
        relaxation(with_energy);
        break;
      case Stage::commit_history:
        state_.history = state_.history_updated;
        break;
    }
  }
}

// What the regions select, once the points exist: point ids within the cloud, a point or more for
// every load and every face entry limited to a region (one that acts on nothing is a mistake).
template <int Dim>
void Simulation<Dim>::check_regions() const {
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
void Simulation<Dim>::detach_traction_free_layers() {
  const Index n = cloud_.size();
  has_skeleton_.assign(n, 1);
  for (Index i = 0; i < n; ++i)
    if (cloud_.layer[i] >= 0 && case_.boundaries[cloud_.layer[i]].traction_free) has_skeleton_[i] = 0;
  for (Index i = 0; i < n; ++i)
    for (Index b = family_.begin(i); b < family_.end(i); ++b)
      if (!has_skeleton_[i] || !has_skeleton_[family_.neighbor[b]]) bonds_.intact[b] = bonds_.solid[b] = 0;
}

template <int Dim>
void Simulation<Dim>::mirror_fracture_into_layers() {
  for (Index i = 0; i < cloud_.size(); ++i) {
    const Index image = cloud_.face_image[i];
    if (has_skeleton_[i] || image < 0) continue;
    state_.fractured[i] = state_.fractured[image];
    state_.crack_width[i] = state_.crack_width[image];
  }
  for (const MirrorPair& m : cloud_.mirrors) {  // in order: a corner's image is mirrored before it
    state_.damage[m.point] = state_.damage[m.image];
    state_.fractured[m.point] = state_.fractured[m.image];
    state_.crack_width[m.point] = state_.crack_width[m.image];
  }
}

// The skeleton's mirrors (§7): the layers of reflected rollers, moving with their face's
// prescribed normal displacement, then the symmetry layers (a corner mirrors another layer).
template <int Dim>
void Simulation<Dim>::set_up_mirrors() {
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
  skeleton_.set_mirrors(cloud_.size(), mirrors_);
}

// Several processes (mpirun): the bond passes (the skeleton's and the water's) are split over them
// by the decomposition (recursive bisection by point count); the rest of the step runs on every
// process, on the whole state, which the passes' exchange keeps the same everywhere
// (docs/architecture.md).
template <int Dim>
void Simulation<Dim>::distribute() {
  if (processes::count() == 1) return;
  exchange_.emplace(decomposition_, family_, own_families_only_);
  skeleton_.distribute(&*exchange_, case_.fluid.enabled);
}

template <int Dim>
template <class... Arrays>
void Simulation<Dim>::share_from_owners(const std::vector<Index>* listed, Arrays&... arrays) {
  if (!own_families_only_) return;
  (..., (listed ? exchange_->share_listed(arrays, *listed) : exchange_->share(arrays)));
}

template <int Dim>
void Simulation<Dim>::share_shape_tensors(const std::vector<Index>* listed) {
  auto& s = state_;
  share_from_owners(listed, s.shape, s.shape_inv, s.shape_weighted, s.shape_ok, s.first_moment, s.first_moment_weighted,
                    s.shape_min_initial);
}

template <int Dim>
void Simulation<Dim>::share_fracture_state(const std::vector<Index>* listed) {
  share_from_owners(listed, state_.damage, state_.fractured);
}

template <int Dim>
void Simulation<Dim>::share_whole_state() {
  share_bond_work();
  skeleton_.complete(state_, mirrors_);
}

namespace {
// Visits a BondState's arrays (its own checkpoint function names them) as the whole family's
// arrays: each point's bonds from its owner, gathered on process 0 a piece of about
// `piece_bonds` bonds at a time.
struct WholeBondsWriter {
  static constexpr std::size_t piece_bonds = std::size_t{1} << 22;
  ArchiveWriter& ar;
  const PointExchange& exchange;
  const std::vector<Index>& sizes;  // of the whole families
  std::uint64_t whole;              // bonds of the whole body
  template <class T>
  void operator()(std::string_view name, const std::vector<T>& own) {
    const bool kept = processes::largest(own.empty() ? 0 : 1) != 0;  // the bond work: not without fracture
    // Only process 0 receives the pieces; the others' archives are discarded (run_case.cpp).
    ar.begin_block(name, kept && processes::root() ? whole * sizeof(T) : 0);
    const Index n = static_cast<Index>(sizes.size());
    for (Index first = 0, end = 0; kept && first < n; first = end) {
      for (std::size_t bonds = 0; end < n && bonds < piece_bonds; ++end) bonds += static_cast<std::size_t>(sizes[end]);
      const std::vector<T> piece = exchange.gather_bonds(own, sizes, first, end);
      ar.append(piece.data(), piece.size() * sizeof(T));
    }
  }
};

// Reads the whole family's arrays into the ranges of the points whose families this process keeps.
struct KeptBondsReader {
  ArchiveReader& ar;
  const Family& family;
  const std::vector<Index>& sizes;
  std::uint64_t whole;
  template <class T>
  void operator()(std::string_view name, std::vector<T>& own) {
    const std::uint64_t bytes = ar.open_block(name);
    if (bytes != (own.empty() ? 0 : whole * sizeof(T)))
      throw Error(fmt::format("the checkpoint's bond state '{}' has {} bytes; this run's {} bonds take {}", name, bytes, whole,
                              own.empty() ? 0 : whole * sizeof(T)));
    if (own.empty()) return;
    for (Index i = 0; i < static_cast<Index>(sizes.size()); ++i) {
      const Index begin = family.begin(i), count = family.end(i) - begin;
      const std::size_t piece = static_cast<std::size_t>(sizes[i]) * sizeof(T);
      if (count == sizes[i])
        ar.take(own.data() + begin, piece);
      else
        ar.skip(piece);
    }
  }
};
}  // namespace

template <int Dim>
void Simulation<Dim>::own_bonds(ArchiveWriter& ar) {
  ar.begin_block("bonds", 0);
  WholeBondsWriter whole{ar, *exchange_, decomposition_.family_sizes, total_bonds()};
  bonds_.checkpoint(whole);
}

template <int Dim>
void Simulation<Dim>::own_bonds(ArchiveReader& ar) {
  ar.open_block("bonds");
  KeptBondsReader kept{ar, family_, decomposition_.family_sizes, total_bonds()};
  bonds_.checkpoint(kept);
}

template <int Dim>
std::size_t Simulation<Dim>::total_bonds() const {
  if (!own_families_only_) return family_.bonds();
  std::size_t total = 0;
  for (Index size : decomposition_.family_sizes) total += static_cast<std::size_t>(size);
  return total;
}

template <int Dim>
void Simulation<Dim>::mirror_motion(double t) {
  mirror_layers<Dim>(mirrors_, state_.displacement, state_.micro_rotation, [t](const TimeFunction& u) { return u.value(t); });
}

template <int Dim>
void Simulation<Dim>::mirror_velocity(double t) {
  mirror_layers<Dim>(mirrors_, state_.velocity, state_.angular_velocity, [t](const TimeFunction& u) { return u.rate(t); });
}

// The pore water: initial pressures, the initial effective stress that balances them (zero total
// stress, §3), fracture spaces on the pre-cracks, the mixture density (1).
template <int Dim>
void Simulation<Dim>::set_up_fluid() {
  fluid_ = std::make_unique<PoreFluid<Dim>>(pore_water_setup(case_), mesh());
  state_.hold_pore_forces();  // the work account reads them from the first step
  if (exchange_) fluid_->distribute(&*exchange_);
  update_fluid_constitutive(case_.fluid, FluidContext<Dim>{Vec<Dim>::Zero(), cloud_.spacing, case_.material.porosity},
                            state_.crack_width, fluid_->state());
  const auto& f = fluid_->state();
  for (const auto& init : case_.initial) {
    if (!init.effective_stress_balances_pressure) continue;
    state_.hold_initial_stress();
    const Region* region = case_.region_or_all(init.region);
    for (Index i = 0; i < cloud_.size(); ++i) {
      if (!in_region(region, cloud_, i)) continue;
      const double sp = f.saturation[i] * f.pressure[i];  // sigma = sigma_bar - S p 1 = 0
      state_.initial_stress[i] = sp * Mat<Dim>::Identity();
      state_.initial_stress_zz[i] = sp;
    }
  }
  update_crack_width();
  compute_deformation(mesh(), skeleton_.stabilization(), state_);
  fluid_->start(mesh(), state_);
  fluid_->update_masses(mesh(), state_);
}

// The water's step of the fractional step (§8), then the pore forces and the mixture density it
// leaves. It covers the step the clock showed before the drift (solid_first runs it after it).
template <int Dim>
void Simulation<Dim>::flow() {
  if (failure_.enabled()) update_crack_width();
  fluid_->advance(drifted_ ? time_ - dt_ : time_, dt_, mesh(), state_);
  fluid_->update_masses(mesh(), state_, quasi_static_.mass_scale());
  fluid_->pore_forces(mesh(), state_, &skeleton_.unmirrored_here());
}

template <int Dim>
void Simulation<Dim>::apply_initial_conditions() {
  for (const auto& init : case_.initial) {
    if (init.effective_stress) state_.hold_initial_stress();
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
    if (!has_skeleton_[i]) state_.displacement[i] = state_.velocity[i] = Vec<Dim>::Zero();
  mirror_motion(0.0);
  mirror_velocity(0.0);
}

// Boundary layers that carry the skeleton's loads (tractions, motions) and no-fail regions never
// fail; a layer with only a pore-water condition (pressure, flux) is ordinary material that breaks
// like the body, so that it does not tie a crack's faces together where the crack reaches the face
// (Examples 3-4: the unbreakable side layers held the split plate and it shattered). A symmetry
// layer breaks like the body too: it is the body's mirror image, and a bond across the plane is a
// bond of the mirrored body (a crack in the plane of symmetry, the penny crack's octant, runs
// along those bonds; unbreakable, they turned it out of the plane). Pre-cracks are cut before
// the first step.
template <int Dim>
void Simulation<Dim>::set_up_fracture() {
  if (!case_.fracture.enabled) {
    std::fill(state_.can_fail.begin(), state_.can_fail.end(), 0);
    return;
  }
  const double g_cr = case_.fracture.energy_release_rate;
  FractureParams params;
  params.critical_work = case_.fracture.grid_calibrated
                             ? grid_critical_bond_energy(Dim, g_cr, case_.horizon, cloud_.spacing, cloud_.thickness)
                             : critical_bond_energy(Dim, g_cr, case_.horizon, cloud_.thickness);  // (45)
  params.critical_damage = case_.fracture.critical_damage;
  params.normal_opening = case_.fracture.normal_opening;
  failure_ = BondFailure<Dim>(params, case_.fracture.precracks);
  for (Index i = 0; i < cloud_.size(); ++i) {
    const int layer = cloud_.layer[i];
    bool fails = layer < 0 || case_.boundaries[layer].loads.empty();
    for (const auto& r : case_.regions)
      if (r.no_fail && in_region(&r, cloud_, i)) fails = false;
    state_.can_fail[i] = fails ? 1 : 0;
  }
  for (const MirrorPair& m : cloud_.mirrors) state_.can_fail[m.point] = state_.can_fail[m.image];  // as its image
  failure_.start(cloud_, family_, bonds_, state_, exchange());
  failure_.bonds_broken(mesh(), state_, nullptr);
  share_fracture_state(nullptr);
  mirror_fracture_into_layers();
}

// A step's breakage and what the bonds it broke change: the skeleton's shape tensors (17), the
// damage (47) (both ends of a broken bond are listed), the free layers' mirrors, the pore water's
// volume change.
template <int Dim>
void Simulation<Dim>::fracture_update() {
  const std::vector<Index>& broken = failure_.advance(cloud_, family_, bonds_, state_, exchange());
  if (broken.empty()) return;
  // With its own families only a process makes its own points' shape tensors and damage, and the
  // owners share them.
  const std::vector<Index> mine = own_families_only_ ? exchange_->mine(broken) : std::vector<Index>{};
  const std::vector<Index>& made = own_families_only_ ? mine : broken;
  compute_shape_tensors(mesh(), state_, &made);
  failure_.bonds_broken(mesh(), state_, &made);
  share_shape_tensors(&broken);
  share_fracture_state(&broken);
  mirror_fracture_into_layers();
  if (fluid_) fluid_->bonds_broken(broken);
}

template <int Dim>
void Simulation<Dim>::choose_time_step() {
  stable_ = stable_time_step(mesh(), case_.material, skeleton_.stabilization(), case_.horizon,
                             fluid_ ? fluid_->undrained_modulus() : 0.0);
  if (own_families_only_) stable_ = smallest_over_processes(stable_);  // each has its points' limits
  double limit = stable_.value();
  if (case_.time.quasi_static) {
    limit = quasi_static_.scale_masses(*case_.time.step, limit, case_.time.safety, case_.time.mass_scaling, case_.time.damping,
                                       state_);
    update_accelerations();  // the first step moves with the scaled masses too
    quasi_static_.start(state_);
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
void Simulation<Dim>::refresh(bool with_energy) {
  skeleton_.deform(mesh(), mirrors_, state_);
  skeleton_.add_forces(mesh(), state_, with_energy);
  if (fluid_) fluid_->pore_forces(mesh(), state_, &skeleton_.unmirrored_here());
  update_accelerations();
}

template <int Dim>
void Simulation<Dim>::update_accelerations() {
  const Index n = cloud_.size();
  Vec<Dim> gravity;
  for (int a = 0; a < Dim; ++a) gravity[a] = case_.gravity[a];
  for (Index i = 0; i < n; ++i) {
    state_.external_force[i] =
        (state_.mass[i] / quasi_static_.mass_scale()) * gravity;  // the real weight (quasi-static: masses scaled)
    state_.external_moment[i].setZero();
  }
  loads_.add_tractions(time_, state_.external_force);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!has_skeleton_[i]) {  // a traction-free layer's point does not move
      state_.acceleration[i].setZero();
      state_.angular_acceleration[i].setZero();
      continue;
    }
    state_.acceleration[i] = (state_.force[i] + state_.pore_force_at(i) + state_.external_force[i]) / state_.mass[i];
    state_.angular_acceleration[i] =
        (state_.moment[i] + state_.pore_moment_at(i) + state_.external_moment[i]) / state_.inertia[i];
  }
}

// Quasi-static solid: bonds that broke change the equilibrium; relax at the frozen load (and
// frozen pore pressures) and break again until a relaxation step breaks nothing, so that no bond
// of the step's final state is over W_cr (at most max_relaxation pseudo-steps, counted in run.log).
template <int Dim>
void Simulation<Dim>::relaxation(bool with_energy) {
  int k = 0;
  for (; k < QuasiStatic<Dim>::max_relaxation && !failure_.last_broken().empty(); ++k) run(plan_.relaxation, with_energy);
  quasi_static_.count_relaxation(k, !failure_.last_broken().empty());
}

// Half-step velocities; prescribed components take the load's motion over the step, mirrors their
// images'. Viscous damping: the quasi-static solid's (c = 0 otherwise).
template <int Dim>
void Simulation<Dim>::first_kick(StageList::Clock clock) {
  auto& s = state_;
  const double dt = dt_;
  const bool held = clock == StageList::Clock::held;
  verlet_.first_kick(s, dt, quasi_static_.damping());
  const double step_start = held ? time_ - dt : time_;  // held: lands on now
  loads_.prescribe_step_velocity(step_start, dt, s.displacement, s.velocity);
  plane_from_ = time_;  // a moving mirror plane moves over the step (a held clock holds it)
  plane_to_ = held ? time_ : time_ + dt;
  mirror_layers<Dim>(mirrors_, s.velocity, s.angular_velocity,
                     [&](const TimeFunction& u) { return (u.value(plane_to_) - u.value(plane_from_)) / dt; });
  verlet_.keep_half_step(s);
}

// The positions at the step's end (and the clock, unless the list holds it).
template <int Dim>
void Simulation<Dim>::drift(StageList::Clock clock) {
  verlet_.drift(state_, dt_);
  if (clock == StageList::Clock::advances) {
    time_ += dt_;
    ++steps_done_;
  }
  drifted_ = true;
  mirror_motion(time_);
}

// Deformation, stresses and the skeleton's forces at the new positions; with fracture the bond
// work (44) of the step in the same pass, from the crack pressure's own state (46) when asked.
template <int Dim>
void Simulation<Dim>::skeleton_forces(bool with_energy) {
  auto& s = state_;
  skeleton_.deform(mesh(), mirrors_, s, with_energy);
  if (!failure_.enabled()) return skeleton_.add_forces(mesh(), s, with_energy);
  const bool from_reference = fluid_ && case_.fracture.crack_pressure_reference;
  if (from_reference) {  // the crack pressure's own state (46a)-(46b), at the pressures the step started with
    fluid_->crack_excess(crack_excess_);
    // (46a) under a confining stress: the faces carried it before the pressure rose.
    if (const double confining = case_.fracture.confining_stress; confining > 0.0)
      for (double& excess : crack_excess_) excess = std::max(0.0, excess - confining);
    update_crack_reference(mesh(), crack_excess_, case_.material.lambda, case_.material.shear, s, !reference_started_);
    reference_started_ = true;
  }
  const BondWorkStep<Dim> work_step{verlet_.half_velocity(), verlet_.half_angular_velocity(), dt_, bonds_.work, from_reference};
  skeleton_.add_forces(mesh(), s, with_energy, &work_step);
}

// fluid_first, after the drift: the bulk's undrained response to the step's volume change (the
// flow ran before the step), and the pore forces and masses it leaves.
template <int Dim>
void Simulation<Dim>::undrained_response() {
  fluid_->follow_volume_change(time_, dt_, mesh(), state_);
  fluid_->update_masses(mesh(), state_, quasi_static_.mass_scale());
  fluid_->pore_forces(mesh(), state_, &skeleton_.unmirrored_here());
}

// A relaxation pseudo-step's water: the crack's water over the new openings (no time passes).
template <int Dim>
void Simulation<Dim>::follow_openings() {
  update_crack_width();
  fluid_->redistribute(time_, dt_, mesh(), state_);
  fluid_->pore_forces(mesh(), state_, &skeleton_.unmirrored_here());
}

// The velocities at the step's end (damped implicitly), prescribed and mirrored components set.
template <int Dim>
void Simulation<Dim>::second_kick() {
  verlet_.second_kick(state_, dt_, quasi_static_.damping());
  loads_.prescribe_velocity(time_, state_.velocity);
  mirror_velocity(time_);
}

template <int Dim>
Energies Simulation<Dim>::energies() const {
  Energies e;
  e.external_work = work_.external_work();
  e.load_work = work_.load_work();
  e.dissipated = failure_.dissipated();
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
    e.pore_work = work_.pore_work();
    e.water_energy = fluid_->water_energy(mesh());
    e.water_work = fluid_->water_work();
    // A prescribed crack pressure is a load: what it does on the skeleton is put in from outside.
    if (fluid_->prescribes_crack_pressure()) e.water_work += std::abs(work_.pore_work());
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
std::string Simulation<Dim>::find_non_finite() const {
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
std::string Simulation<Dim>::describe_extremes() const {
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

template class Simulation<2>;
template class Simulation<3>;

}  // namespace muppm
