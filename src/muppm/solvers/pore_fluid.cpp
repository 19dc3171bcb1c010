#include "muppm/solvers/pore_fluid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "muppm/core/error.hpp"
#include "muppm/loads/symmetry.hpp"

namespace muppm {

template <int Dim>
PoreFluid<Dim>::PoreFluid(const PoreWaterSetup& c, const SolidMesh<Dim>& mesh)
    : setup_(c), stab_(flow_stabilization(Dim, c.water.stabilization, c.horizon, mesh.cloud.thickness)) {
  const auto& cloud = mesh.cloud;
  const Index n = cloud.size();
  state_.resize(n);
  bulk_system_.method = c.numerics.bulk_solver;
  for (int a = 0; a < Dim; ++a) ctx_.water_weight[a] = spec().water.density * c.gravity[a];
  ctx_.spacing = cloud.spacing;
  ctx_.porosity = c.material.porosity;
  layer_thickness_ = static_cast<double>(c.layer_rows) * c.spacing;
  thickness_ = cloud.thickness;
  initial_fracture_pressure_.assign(n, std::numeric_limits<double>::quiet_NaN());
  compute_fluid_shape(mesh, state_);
  // A pressure ten times every stiffness of the problem (a volumetric strain of order ten at the
  // undrained modulus K_w / phi) means the update diverged.
  pressure_limit_ = 10.0 * (c.material.p_wave_modulus() +
                            (std::isinf(spec().water.bulk_modulus) ? 0.0 : spec().water.bulk_modulus / c.material.porosity));
  set_initial_pressures(cloud);
  set_up_faces(cloud);
  set_up_region_pressures(cloud);
  set_up_mirrors(cloud);
  apply_boundary(0.0);
}

// The case's initial pressures (`initial`), in order.
template <int Dim>
void PoreFluid<Dim>::set_initial_pressures(const PointCloud<Dim>& cloud) {
  const Index n = cloud.size();
  const PoreWaterSetup& c = setup_;
  for (const auto& init : c.initial) {
    const Region* region = region_or_all(c.regions, init.region);
    for (Index i = 0; i < n; ++i) {
      if (!in_region(region, cloud, i)) continue;
      if (init.pressure) state_.pressure[i] = *init.pressure;
      if (init.fracture_pressure) initial_fracture_pressure_[i] = *init.fracture_pressure;
    }
  }
}

template <int Dim>
void PoreFluid<Dim>::set_up_faces(const PointCloud<Dim>& cloud) {
  const Index n = cloud.size();
  const PoreWaterSetup& c = setup_;
  // The faces (formulation.md §7): a pressure face's layer holds the pressure prescribed on its
  // points or, reflected, the body's pressure reflected odd about it; an impermeable face's layer
  // mirrors the body's water (no flow crosses it) and carries no pore-pressure force; symmetry
  // layers mirror it too (after the others: a corner mirrors another face's layer).
  auto image_of = [&](Index i, const BoundarySpec& b) {
    if (cloud.face_image[i] < 0)
      throw Error(
          fmt::format("face '{}': its layer reflects the body's pore water, which needs a body at least a layer "
                      "thick there (and no removed region within a layer of the face){}",
                      b.face.name, b.pressure ? "; use method: layer" : ""));
    return cloud.face_image[i];
  };
  for (Index i = 0; i < n; ++i) {
    if (cloud.layer[i] < 0) continue;
    const BoundarySpec& b = c.faces[cloud.layer[i]];
    if (b.pressure) {
      pressure_loads_.push_back(
          {i, b.pressure.get(), b.reflected ? image_of(i, b) : Index{-1}, cloud.face_axes[i], b.reflects_displacement()});
      state_.prescribed[i] = 1;
      state_.pressure_image[i] = pressure_loads_.back().image;
      state_.image_axes[i] = pressure_loads_.back().axes;
    }
    if (b.flux) flux_loads_.push_back({i, b.flux.get(), -1, 0u, false});
    if (!b.permeable && !b.symmetry) {  // a reflected roller's layer mirrors the water as a symmetry plane does
      mirrors_.push_back({i, image_of(i, b), cloud.face_axes[i], {}});
      state_.prescribed[i] = 1;
      state_.dry[i] = b.reflects_displacement() ? 0 : 1;
    }
  }
}

// A region's prescribed pressure (`loads`): on its body points.
template <int Dim>
void PoreFluid<Dim>::set_up_region_pressures(const PointCloud<Dim>& cloud) {
  const Index n = cloud.size();
  const PoreWaterSetup& c = setup_;
  for (const auto& l : c.region_loads) {
    if (!l.pressure) continue;
    const Region* region = region_or_all(c.regions, l.region);
    for (Index i = 0; i < n; ++i) {
      if (!cloud.in_body(i) || !in_region(region, cloud, i)) continue;
      pressure_loads_.push_back({i, l.pressure.get(), Index{-1}, 0u, false});
      state_.prescribed[i] = 1;
    }
  }
}

// The water's mirrors: impermeable faces' layers (set by set_up_faces), then the symmetry layers;
// a dry bulk and dry layers carry no pore-pressure force; mirrors take their images' shape tensors.
template <int Dim>
void PoreFluid<Dim>::set_up_mirrors(const PointCloud<Dim>& cloud) {
  if (!spec().bulk_water) std::fill(state_.dry.begin(), state_.dry.end(), 1);  // no bulk pore-pressure force
  for (const auto& m : cloud.mirrors) state_.prescribed[m.point] = 1;          // takes its image's pressure
  mirrors_.insert(mirrors_.end(), cloud.mirrors.begin(), cloud.mirrors.end());
  for (const auto& m : mirrors_) state_.dry[m.point] = state_.dry[m.point] || state_.dry[m.image];  // a corner of a dry layer
  for (const auto& load : pressure_loads_)
    if (load.image >= 0) state_.shape_inv[load.point] = reflect<Dim>(state_.shape_inv[load.image], load.axes);
  for (const auto& m : mirrors_) state_.shape_inv[m.point] = reflect<Dim>(state_.shape_inv[m.image], m.axes);
  // The gradient pass leaves out the layers whose gradient complete_layer_gradients takes from
  // their images (the images themselves, a corner's among them, it makes).
  std::vector<unsigned char> copied(cloud.size(), 0), image(cloud.size(), 0);
  for (Index i = 0; i < cloud.size(); ++i)
    if (state_.pressure_image[i] >= 0) copied[i] = 1, image[state_.pressure_image[i]] = 1;
  for (const auto& m : mirrors_) copied[m.point] = 1, image[m.image] = 1;
  gradient_points_.clear();
  for (Index i = 0; i < cloud.size(); ++i)
    if (!copied[i] || image[i]) gradient_points_.push_back(i);
  gradient_here_ = gradient_points_;
}

template <int Dim>
void PoreFluid<Dim>::apply_boundary(double t) {
  // A prescribed crack pressure first, so that the mirrors take this step's value (apply_images).
  if (setup_.crack_pressure) {
    const double value = setup_.crack_pressure->value(t);
    for (Index i : fracture_points_)
      if (!state_.prescribed[i]) state_.fracture_pressure[i] = value;
  }
  apply_images(t);
  // A flux q_n (m/s) into the body spread over the layer as a source q_n / thickness (§7).
  for (const auto& load : flux_loads_) state_.source[load.point] = load.function->value(t) / layer_thickness_;
  // The injection, shared by volume: Q h / sum V per unit volume (h the 2-D thickness).
  if (!injection_points_.empty()) {
    const double per_volume = setup_.injection->rate->value(t) * thickness_ / injection_volume_;
    for (Index i : injection_points_) state_.fracture_source[i] = per_volume;
  }
}

// The layers' pressures from the body's (§7): a pressure face's, prescribed or reflected odd about
// the face's value (2 p_b - p_image), which also drains its points' fracture spaces (at p_b); then
// every mirror (impermeable faces, symmetry planes) takes its image's pressures, the fracture
// pressure too where both carry a fracture space (a crack that meets the plane).
template <int Dim>
void PoreFluid<Dim>::apply_images(double t) {
  for (const auto& load : pressure_loads_) {
    const double value = load.function->value(t);
    state_.boundary_value[load.point] = value;
    state_.pressure[load.point] = load.image >= 0 ? 2.0 * value - state_.pressure[load.image] : value;
    // A reflected pressure face's layer pushes with the face's value; a drained roller's, whose
    // skeleton mirrors the body's, with its image's (the mirrored body's pore force: pushing with
    // the face's value there made the coupled step unstable, 1 + 9e-6 a step).
    if (load.image >= 0)
      state_.face_load[load.point] = load.mirrors_skeleton ? state_.saturation[load.image] * state_.pressure[load.image]
                                                           : spec().retention.saturation(value) * value;
    if (state_.has_fracture[load.point]) state_.fracture_pressure[load.point] = value;
  }
  for (const auto& m : mirrors_) {
    state_.pressure[m.point] = state_.pressure[m.image];
    state_.face_load[m.point] = state_.face_load[m.image];  // a corner of a reflected pressure face pushes as it does
    if (state_.has_fracture[m.point] && state_.has_fracture[m.image])
      state_.fracture_pressure[m.point] = state_.fracture_pressure[m.image];
  }
}

template <int Dim>
void PoreFluid<Dim>::find_injection_points(const SolidMesh<Dim>& mesh) {
  if (!setup_.injection) return;
  const InjectionSpec& inj = *setup_.injection;
  Vec<Dim> at;
  for (int a = 0; a < Dim; ++a) at[a] = inj.at[a];
  for (Index i : fracture_points_) {
    if (state_.prescribed[i] || !mesh.cloud.in_body(i) || (mesh.cloud.position[i] - at).norm() > inj.radius) continue;
    injection_points_.push_back(i);
    injection_volume_ += mesh.cloud.volume[i];
  }
  if (injection_points_.empty())
    throw Error(
        fmt::format("fluid.injection: no point with a fracture space lies within radius {:.4g} m of the injection "
                    "point; put a pre-crack through it or enlarge the radius",
                    inj.radius));
}

template <int Dim>
std::pair<double, double> PoreFluid<Dim>::fracture_water_parts(const SolidMesh<Dim>& mesh) const {
  const double beta = compressibility(spec().water);
  double at_zero_pressure = 0.0, packed = 0.0;
  for (Index i : fracture_points_) {
    if (!mesh.cloud.in_body(i)) continue;
    const double p = state_.fracture_pressure[i];
    const double water = fracture_content(i) * mesh.cloud.volume[i] / thickness_;
    const double volume = water / (1.0 + p * beta);
    at_zero_pressure += volume;
    packed += water - volume;
  }
  return {at_zero_pressure, packed};
}

template <int Dim>
double PoreFluid<Dim>::crack_space(const SolidMesh<Dim>& mesh) const {
  double total = 0.0;
  for (Index i : fracture_points_)
    if (mesh.cloud.in_body(i)) total += state_.fracture_fraction[i] * mesh.cloud.volume[i] / thickness_;
  return total;
}

template <int Dim>
FractureWaterBudget PoreFluid<Dim>::fracture_budget(const SolidMesh<Dim>& mesh) const {
  FractureWaterBudget b = budget_;
  const auto [volume, packed] = fracture_water_parts(mesh);
  b.fracture_volume = volume - initial_parts_.first;
  b.compression_storage = packed - initial_parts_.second;
  b.crack_volume = crack_space(mesh) - initial_crack_space_;
  return b;
}

template <int Dim>
void PoreFluid<Dim>::register_fractures(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid, bool initial) {
  bool added = false;
  for (Index i = 0; i < static_cast<Index>(state_.pressure.size()); ++i) {
    if (!solid.fractured[i] || state_.has_fracture[i]) continue;
    state_.has_fracture[i] = 1;
    const double given = initial_fracture_pressure_[i];
    state_.fracture_pressure[i] = initial && !std::isnan(given) ? given : state_.pressure[i];  // §6: from p
    // The fracture space starts filled at its current opening; its later opening draws water (13).
    state_.fracture_fraction_old[i] = fracture_fraction(std::max(solid.crack_width[i], spec().residual_aperture), ctx_.spacing);
    state_.fracture_fraction[i] = state_.fracture_fraction_old[i];
    // With the crack-compliance coupling a new space starts with the water of the residual
    // aperture only; the rest of its opening is filled from the crack by the flow.
    const double start_fraction =
        initial || !coupled() ? state_.fracture_fraction[i] : fracture_fraction(spec().residual_aperture, ctx_.spacing);
    state_.fracture_content[i] = fracture_water(spec(), ctx_.spacing, start_fraction, state_.fracture_pressure[i]);
    if (!initial && mesh.cloud.in_body(i))
      budget_.new_space_water += state_.fracture_content[i] * mesh.cloud.volume[i] / thickness_;
    fracture_points_.push_back(i);
    added = true;
  }
  if (added) {
    std::sort(fracture_points_.begin(), fracture_points_.end());
    fracture_set_changed_ = true;
  }
}

template <int Dim>
void PoreFluid<Dim>::start(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid) {
  register_fractures(mesh, solid, true);
  if (fracture_set_changed_) compute_fracture_norm(mesh, state_);
  fracture_set_changed_ = false;
  find_injection_points(mesh);
  apply_boundary(0.0);
  for (Index i = 0; i < static_cast<Index>(state_.pressure.size()); ++i) state_.volumetric_strain[i] = solid.strain[i].trace();
  update_fluid_constitutive(spec(), ctx_, solid.crack_width, state_, &evaluated_at_);
  state_.fracture_fraction_old = state_.fracture_fraction;
  for (Index i : fracture_points_)
    state_.fracture_content[i] = fracture_water(spec(), ctx_.spacing, state_.fracture_fraction[i], state_.fracture_pressure[i]);
  initial_parts_ = fracture_water_parts(mesh);
  initial_crack_space_ = crack_space(mesh);
}

template <int Dim>
void PoreFluid<Dim>::advance(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid) {
  register_fractures(mesh, solid, false);
  if (fracture_set_changed_) compute_fracture_norm(mesh, state_);
  fracture_set_changed_ = false;
  if (setup_.numerics.fluid_first)
    std::fill(state_.volumetric_rate.begin(), state_.volumetric_rate.end(), 0.0);  // follow_volume_change
  else
    measure_volume_change(mesh, solid, dt);
  update_fracture_fractions(spec(), ctx_, solid.crack_width, state_);
  if (!coupled()) open_fractures(spec(), ctx_.spacing, state_);  // else the implicit step stores the opening's water
  update_fluid_constitutive(spec(), ctx_, solid.crack_width, state_, &evaluated_at_);
  if (coupled()) update_crack_compliance(mesh);
  // Multirate explicit steps: the bulk at its own stable step, the fracture spaces (whose cubic-law
  // diffusivity can be far larger) sub-cycled inside each bulk step with the bulk pressure held;
  // the exchange the fracture sub-steps took is given back to the bulk, so water is conserved.
  const FluidStableSteps limits = fluid_stable_steps(mesh, stab_, ctx_, state_);
  last_stable_step_ = std::min(limits.bulk, limits.fracture);
  const long bulk_steps = setup_.numerics.bulk_implicit ? 1 : substeps_for(dt, limits.bulk);  // backward Euler: one step
  const double h = dt / static_cast<double>(bulk_steps);
  // A prescribed crack pressure (apply_boundary) leaves the fracture spaces no flow to step.
  const long fracture_steps = fracture_points_.empty() || setup_.crack_pressure ? 0
                              : setup_.numerics.fracture_implicit               ? 1
                                                                                : substeps_for(h, limits.fracture);
  if (bulk_steps * std::max<long>(1, fracture_steps) > 10000000)
    throw InstabilityError(fmt::format(
        "the fluid's stable step {:.3g} s needs more than 1e7 sub-steps per coupling step of {:.3g} s", last_stable_step_, dt));
  last_substeps_ = static_cast<int>(bulk_steps * std::max<long>(1, fracture_steps));
  max_substeps_ = std::max(max_substeps_, last_substeps_);
  for (long k = 0; k < bulk_steps; ++k) {
    if (k > 0) update_fluid_constitutive(spec(), ctx_, solid.crack_width, state_, &evaluated_at_);
    substep(t + static_cast<double>(k) * h, h, fracture_steps, mesh, solid);
  }
  apply_boundary(t + dt);
  update_fluid_constitutive(spec(), ctx_, solid.crack_width, state_, &evaluated_at_);
  check_pressures(t + dt, mesh);
}

// V-dot = tr(eps-dot) (§2) over the span dt since the last measure; a point without
// correspondence strain (too few bonds, §2) has no measured volume change. A point that lost bonds
// since the last measure re-measures its strain over the new family: that jump is not a volume
// change, so its volume starts from the new measure.
// The prescribed layers' pressure works on their own volume change (S_r p d(tr eps) V): a source
// of the water work the instability guard allows for.
template <int Dim>
void PoreFluid<Dim>::measure_volume_change(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid, double dt) {
  const Index n = static_cast<Index>(state_.pressure.size());
  for (Index i = 0; i < n; ++i) {
    if (!solid.shape_ok[i]) {
      state_.volumetric_rate[i] = 0.0;
      continue;
    }
    const double strain = solid.strain[i].trace();
    state_.volumetric_rate[i] = state_.family_changed[i] ? 0.0 : (strain - state_.volumetric_strain[i]) / dt;
    state_.volumetric_strain[i] = strain;
    state_.family_changed[i] = 0;
  }
  for (const auto& load : pressure_loads_) {
    const Index i = load.point;
    water_work_ += std::abs(mesh.cloud.volume[i] * state_.saturation[i] * state_.pressure[i] * state_.volumetric_rate[i] * dt);
  }
}

// The energy the water's sources put in over h, summed without sign (the instability guard's
// allowance, formulation.md §8): p q at the pressure faces (bulk and fracture), the flux faces'
// and the injection's p s, and the water's weight on its flow.
template <int Dim>
void PoreFluid<Dim>::add_water_work(const SolidMesh<Dim>& mesh, double h) {
  const auto& V = mesh.cloud.volume;
  double work = 0.0;
  for (const auto& load : pressure_loads_) {
    const Index i = load.point;
    work += std::abs(V[i] * state_.pressure[i] * state_.boundary_inflow[i]);
    if (state_.has_fracture[i]) work += std::abs(V[i] * state_.fracture_pressure[i] * state_.fracture_boundary_inflow[i]);
  }
  for (const auto& load : flux_loads_) work += std::abs(V[load.point] * state_.pressure[load.point] * state_.source[load.point]);
  for (Index i : injection_points_) work += std::abs(V[i] * state_.fracture_pressure[i] * state_.fracture_source[i]);
  if (ctx_.water_weight.squaredNorm() > 0.0)
    for (Index i = 0; i < mesh.cloud.size(); ++i)
      if (!state_.prescribed[i]) work += std::abs(V[i] * state_.flux[i].dot(ctx_.water_weight));
  water_work_ += h * work;
}

template <int Dim>
double PoreFluid<Dim>::water_energy(const SolidMesh<Dim>& mesh) const {
  double total = 0.0;
  for (Index i = 0; i < mesh.cloud.size(); ++i)
    if (!state_.prescribed[i])
      total += mesh.cloud.volume[i] * water_energy_density(ctx_.porosity, spec().retention, spec().water, state_.pressure[i]);
  return total;
}

template <int Dim>
void PoreFluid<Dim>::follow_volume_change(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid) {
  measure_volume_change(mesh, solid, dt);
  const Index n = static_cast<Index>(state_.pressure.size());
  for (Index i = 0; i < n; ++i)
    if (!state_.prescribed[i])
      state_.pressure[i] -= dt * state_.saturation[i] * state_.volumetric_rate[i] / state_.storage[i];  // (12)
  apply_images(t);
  update_fluid_constitutive(spec(), ctx_, solid.crack_width, state_, &evaluated_at_);
  check_pressures(t, mesh);
}

template <int Dim>
void PoreFluid<Dim>::check_pressures(double t, const SolidMesh<Dim>& mesh) const {
  for (Index i = 0; i < mesh.cloud.size(); ++i) {
    const double p = state_.pressure[i], pf = state_.has_fracture[i] ? state_.fracture_pressure[i] : 0.0;
    if (!std::isfinite(p) || !std::isfinite(pf) || std::abs(p) > pressure_limit_ || std::abs(pf) > pressure_limit_)
      throw InstabilityError(
          fmt::format("pore pressure {:.4g} Pa (fracture {:.4g} Pa) at point {} {} at t = {:.6g} s is "
                      "not finite or beyond {:.3g} Pa",
                      p, pf, i, describe_point(mesh.cloud, i), t, pressure_limit_));
  }
}

template <int Dim>
void PoreFluid<Dim>::redistribute(double t, double dt, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid) {
  if (!follows_openings()) return;
  register_fractures(mesh, solid, false);
  if (fracture_set_changed_) compute_fracture_norm(mesh, state_);
  fracture_set_changed_ = false;
  // Only the openings changed (no time passes, the bulk pressures are held).
  update_fracture_fractions(spec(), ctx_, solid.crack_width, state_);
  if (setup_.crack_pressure) apply_boundary(t);  // the new fracture spaces at the prescribed pressure
  update_fracture_constitutive(spec(), ctx_, solid.crack_width, fracture_points_, state_);
  if (!coupled()) return;
  update_crack_compliance(mesh);
  if (fracture_points_.empty()) return;
  implicit_fracture_step(spec(), mesh, ctx_, fracture_points_, dt, system_, state_, false);
  count_fracture_step();
  add_boundary_outflow(mesh, dt);
  apply_images(t);  // the mirrors' fracture pressures from the redistributed water
}

// beta_i = C / sum V: the compliance dV_f/dp_f of a straight crack of the fracture spaces' length
// under a uniform pressure, shared by volume (docs/hydraulic-fracture.md). 2-D: C = pi L^2 / (2 E')
// per unit thickness for a crack of length L = (sum V / h) / (2 d) (two rows of points share it);
// 3-D: a penny crack of the same area, C = 16 a^3 / (3 E'). Times the case's factor.
template <int Dim>
void PoreFluid<Dim>::update_crack_compliance(const SolidMesh<Dim>& mesh) {
  double volume = 0.0;
  for (Index i : fracture_points_)
    if (mesh.cloud.in_body(i)) volume += mesh.cloud.volume[i];
  const double modulus = setup_.material.plane_strain_modulus();
  const double band = volume / thickness_, crack = band / (2.0 * ctx_.spacing);  // 2-D: length; 3-D: area
  double compliance = 0.0;
  if constexpr (Dim == 2) {
    compliance = std::numbers::pi * crack * crack / (2.0 * modulus);
  } else {
    const double radius = std::sqrt(crack / std::numbers::pi);
    compliance = 16.0 * radius * radius * radius / (3.0 * modulus);
  }
  const double beta = band > 0.0 ? spec().crack_compliance * compliance / band : 0.0;
  for (Index i : fracture_points_) state_.fracture_compliance[i] = beta;
}

template <int Dim>
long PoreFluid<Dim>::substeps_for(double span, double limit) const {
  return std::max<long>(1, static_cast<long>(std::ceil(span / (setup_.numerics.safety * limit) - 1e-9)));
}

// One bulk step of length h: the bulk rate (12) at the start, `fracture_steps` forward-Euler steps
// of the fracture spaces (13) with the exchange (14), then the bulk update with the exchanged water.
template <int Dim>
void PoreFluid<Dim>::substep(double t, double h, long fracture_steps, const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid) {
  // fracture_steps: explicit sub-steps of the fracture spaces (the implicit step takes one)
  apply_boundary(t);
  // A dry bulk (bulk_water: false) has no mobility and no saturation: its flow, rates and
  // pressure change are zero, so they are not computed (the pressures stay as they are).
  const bool bulk_water = spec().bulk_water;
  if (bulk_water) compute_bulk_flow(mesh, solid);
  const auto& points = fracture_points_;
  const Index count = static_cast<Index>(points.size());
  for (Index k = 0; k < count; ++k) state_.exchange_integral[points[k]] = 0.0;
  const double hf = fracture_steps > 0 ? h / static_cast<double>(fracture_steps) : 0.0;
  if (setup_.numerics.fracture_implicit && fracture_steps > 0) {  // none when empty or the crack pressure is prescribed
    implicit_fracture_step(spec(), mesh, ctx_, points, h, system_, state_);
    max_fracture_iterations_ = std::max(max_fracture_iterations_, system_.last_iterations);
    count_fracture_step();
    for (Index m = 0; m < count; ++m) state_.exchange_integral[points[m]] = h * state_.exchange[points[m]];
    add_boundary_outflow(mesh, h);
    fracture_steps = 0;
  }
  for (long k = 0; k < fracture_steps; ++k) {
    if (k > 0) update_fracture_constitutive(spec(), ctx_, solid.crack_width, points, state_);
    compute_fracture_rates(mesh, ctx_, points, state_);
    for (Index m = 0; m < count; ++m) {
      const Index i = points[m];
      state_.fracture_pressure[i] += hf * state_.fracture_rate[i];
      state_.exchange_integral[i] += hf * state_.exchange[i];
    }
    add_boundary_outflow(mesh, hf);
  }
  // The budget of the fracture spaces: what the injection put in and the exchange took out.
  for (Index i : injection_points_) budget_.injected += h * state_.fracture_source[i] * mesh.cloud.volume[i] / thickness_;
  for (Index i : points)
    if (mesh.cloud.in_body(i)) budget_.leaked_off -= state_.exchange_integral[i] * mesh.cloud.volume[i] / thickness_;
  if (setup_.numerics.bulk_implicit) {
    // Saturated water keeps storage and mobilities constant: one factorisation per step length.
    for (const auto& load : pressure_loads_) state_.boundary_value[load.point] = load.function->value(t + h);
    implicit_bulk_step(mesh, stab_, ctx_, mirrors_, h, spec().retention.saturated(), bulk_system_, state_);
    // The water the prescribed layers take from the body, at the new pressures (boundary_outflow).
    apply_images(t + h);
    compute_bulk_flow(mesh, solid);
    add_water_work(mesh, h);
    return;
  }
  if (bulk_water) {
    const Index n = static_cast<Index>(state_.pressure.size());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      if (state_.prescribed[i]) continue;
      state_.pressure[i] += h * state_.rate[i] - state_.exchange_integral[i] / state_.storage[i];  // (12) with -Q_s
    }
  }
  add_water_work(mesh, h);
}

// The gradient (20), the flux (24) and the bulk rates (12), (38) at the current pressures; the
// body sees the mirrored flow of symmetry layers (§7).
template <int Dim>
void PoreFluid<Dim>::compute_bulk_flow(const SolidMesh<Dim>& mesh, const SolidState<Dim>& solid) {
  compute_potential_gradient(mesh, ctx_, state_, &solid.neighbour_records, &gradient_here_);  // the lanes' scratch
  if (exchange_) exchange_->share(state_.gradient), exchange_->share(state_.flux);
  complete_layer_gradients(ctx_, mirrors_, state_);
  compute_bulk_rates(mesh, stab_, ctx_, state_, &solid.neighbour_records, exchange_ ? &exchange_->owned() : nullptr);
  if (exchange_) exchange_->share(state_.rate), exchange_->share(state_.boundary_inflow);
}

template <int Dim>
void PoreFluid<Dim>::distribute(const PointExchange* exchange) {
  exchange_ = exchange;
  gradient_here_ = exchange_ ? exchange_->mine(gradient_points_) : gradient_points_;
  bulk_system_.distribute(exchange_ ? exchange_->owners() : std::vector<int>{}, processes::rank());
}

template <int Dim>
void PoreFluid<Dim>::add_boundary_outflow(const SolidMesh<Dim>& mesh, double h) {
  for (Index i : fracture_points_)
    if (state_.prescribed[i])
      budget_.boundary_outflow += h * state_.fracture_boundary_inflow[i] * mesh.cloud.volume[i] / thickness_;
}

template <int Dim>
void PoreFluid<Dim>::pore_forces(const SolidMesh<Dim>& mesh, SolidState<Dim>& solid, const std::vector<Index>* points) const {
  if (solid.pore_force.empty()) solid.hold_pore_forces();  // a state made without the water's
  compute_pore_forces(mesh, state_, solid, crack_pressure_, solid.pore_force, solid.pore_moment, points);
  if (exchange_) exchange_->share(solid.pore_force), exchange_->share(solid.pore_moment);
}

template <int Dim>
void PoreFluid<Dim>::crack_excess(std::vector<double>& excess) const {
  const Index n = static_cast<Index>(state_.pressure.size());
  excess.assign(n, 0.0);
  if (crack_pressure_.size() != static_cast<std::size_t>(n)) return;  // no pore forces yet
  for (Index i = 0; i < n; ++i) {
    const double crack = crack_pressure_[i];
    if (std::isnan(crack)) continue;
    const double push = state_.dry[i] ? 0.0 : state_.saturation[i] * state_.pressure[i];
    excess[i] = std::max(0.0, crack - std::max(0.0, push));  // (46a)
  }
}

template <int Dim>
void PoreFluid<Dim>::update_masses(const SolidMesh<Dim>& mesh, SolidState<Dim>& solid, double scale) const {
  const MaterialSpec& m = setup_.material;
  for (Index i = 0; i < mesh.cloud.size(); ++i)
    solid.mass[i] =
        scale * (m.dry_density() + state_.saturation[i] * m.porosity * spec().water.density) * mesh.cloud.volume[i];  // (1)
}

template <int Dim>
double PoreFluid<Dim>::boundary_outflow(const SolidMesh<Dim>& mesh) const {
  double total = 0.0;
  for (Index i = 0; i < mesh.cloud.size(); ++i)
    if (state_.prescribed[i]) total += mesh.cloud.volume[i] * (state_.boundary_inflow[i] + state_.fracture_boundary_inflow[i]);
  return total;
}

template <int Dim>
double PoreFluid<Dim>::undrained_modulus() const {
  if (!spec().bulk_water) return 0.0;
  if (!std::isinf(spec().water.bulk_modulus)) return spec().water.bulk_modulus / ctx_.porosity;
  double largest = 0.0;
  for (std::size_t i = 0; i < state_.saturation.size(); ++i)
    largest = std::max(largest, state_.saturation[i] * state_.saturation[i] / state_.storage[i]);
  return largest;
}

template <int Dim>
double PoreFluid<Dim>::water_volume(const SolidMesh<Dim>& mesh) const {
  const double compressibility = std::isinf(spec().water.bulk_modulus) ? 0.0 : 1.0 / spec().water.bulk_modulus;
  double total = 0.0;
  for (Index i = 0; i < mesh.cloud.size(); ++i) {
    if (!mesh.cloud.in_body(i)) continue;
    double content = ctx_.porosity * state_.saturation[i] * (1.0 + state_.pressure[i] * compressibility);
    if (state_.has_fracture[i]) content += fracture_content(i);
    total += content * mesh.cloud.volume[i];
  }
  return total;
}

template class PoreFluid<2>;
template class PoreFluid<3>;

}  // namespace muppm
