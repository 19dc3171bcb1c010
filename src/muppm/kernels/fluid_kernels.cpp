#include "muppm/kernels/fluid_kernels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "muppm/core/error.hpp"
#include "muppm/loads/symmetry.hpp"

namespace muppm {

FlowStabilization flow_stabilization(int dim, double G, double horizon, double thickness) {
  const double pi = std::numbers::pi;
  const double d3 = horizon * horizon * horizon;
  return {G, dim == 3 ? 6.0 / (pi * d3 * horizon) : 6.0 / (pi * d3 * thickness)};
}

template <int Dim>
void compute_fluid_shape(const SolidMesh<Dim>& mesh, FluidState<Dim>& f) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Mat<Dim> K = Mat<Dim>::Zero();
    double inverse_lengths = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Vec<Dim> xi = X[fam.neighbor[b]] - X[i];
      K += (fam.influence(b) * V[fam.neighbor[b]]) * xi * xi.transpose();  // K^p_i (§2)
      inverse_lengths += V[fam.neighbor[b]] / xi.norm();
    }
    f.shape_inv[i] = K.inverse();
    f.inverse_length_sum[i] = inverse_lengths;
  }
}

template <int Dim>
void update_fracture_fractions(const FluidSpec& spec, const FluidContext<Dim>& ctx, const std::vector<double>& crack_width,
                               FluidState<Dim>& f) {
  const Index n = static_cast<Index>(f.pressure.size());
  for (Index i = 0; i < n; ++i)
    if (f.has_fracture[i])
      f.fracture_fraction[i] = fracture_fraction(std::max(crack_width[i], spec.residual_aperture), ctx.spacing);
}

// The fracture space's saturation, storage and mobility at point i from its pressure and crack
// width (its fracture fraction already set); beta the water's compressibility.
template <int Dim>
void update_fracture_point(const FluidSpec& spec, const FluidContext<Dim>& ctx, double crack_width, double beta, Index i,
                           FluidState<Dim>& f) {
  const double aperture = std::max(crack_width, spec.residual_aperture);
  const RetentionSpec::State sf = spec.retention.for_aperture(aperture, spec.water.surface_tension, spec.cavitation_pressure)
                                      .state(f.fracture_pressure[i]);  // (27)
  f.fracture_saturation[i] = sf.saturation;
  f.fracture_storage[i] = f.fracture_fraction[i] * (sf.slope + sf.saturation * beta);
  f.fracture_mobility[i] =
      sf.relative_permeability * fracture_mobility(aperture, ctx.spacing, spec.water.viscosity);  // (25), (28)
}

template <int Dim>
void update_fluid_constitutive(const FluidSpec& spec, const FluidContext<Dim>& ctx, const std::vector<double>& crack_width,
                               FluidState<Dim>& f) {
  const RetentionSpec& r = spec.retention;
  const double saturated_mobility = spec.permeability.mobility(spec.water);
  const double beta = compressibility(spec.water);
  const Index n = static_cast<Index>(f.pressure.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const RetentionSpec::State st = r.state(f.pressure[i]);  // (10), (26)
    f.saturation[i] = st.saturation;
    f.storage[i] = storage_coefficient(ctx.porosity, st, spec.water);  // §5
    f.mobility[i] = st.relative_permeability * saturated_mobility;     // (24)
    if (!spec.bulk_water) f.saturation[i] = f.mobility[i] = 0.0;       // a dry bulk: no water, no flow, no leak-off
    if (!f.has_fracture[i]) continue;
    f.fracture_fraction[i] = fracture_fraction(std::max(crack_width[i], spec.residual_aperture), ctx.spacing);
    update_fracture_point(spec, ctx, crack_width[i], beta, i, f);
  }
}

template <int Dim>
void update_fracture_constitutive(const FluidSpec& spec, const FluidContext<Dim>& ctx, const std::vector<double>& crack_width,
                                  const std::vector<Index>& points, FluidState<Dim>& f) {
  const double beta = compressibility(spec.water);
  const Index count = static_cast<Index>(points.size());
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < count; ++k) {
    const Index i = points[k];
    update_fracture_point(spec, ctx, crack_width[i], beta, i, f);
  }
}

template <int Dim>
void compute_fracture_norm(const SolidMesh<Dim>& mesh, FluidState<Dim>& f) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!f.has_fracture[i]) {
      f.fracture_norm[i] = 0.0;
      continue;
    }
    Mat<Dim> K = Mat<Dim>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!f.has_fracture[j]) continue;
      const Vec<Dim> xi = X[j] - X[i];
      K += (fam.influence(b) * V[j]) * xi * xi.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Mat<Dim>> eig;
    eig.computeDirect(K, Eigen::EigenvaluesOnly);
    f.fracture_norm[i] = std::max(0.0, eig.eigenvalues().maxCoeff());
  }
}

template <int Dim>
void compute_potential_gradient(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, FluidState<Dim>& f) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    Vec<Dim> sum = Vec<Dim>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      // Phi_j - Phi_i with Phi = p - rho_w g . X (the potential of (24)).
      const double dphi = (f.pressure[j] - f.pressure[i]) - ctx.water_weight.dot(xi);
      sum += (fam.influence(b) * V[j] * dphi) * xi;
    }
    f.gradient[i] = f.shape_inv[i] * sum;        // (20)
    f.flux[i] = -f.mobility[i] * f.gradient[i];  // (24)
  }
}

template <int Dim>
void complete_layer_gradients(const FluidContext<Dim>& ctx, const std::vector<MirrorPair>& mirrors, FluidState<Dim>& f) {
  const Vec<Dim>& w = ctx.water_weight;
  for (Index i = 0; i < static_cast<Index>(f.pressure.size()); ++i) {
    const Index image = f.pressure_image[i];
    if (image < 0) continue;
    f.gradient[i] = -reflect<Dim>(Vec<Dim>(f.gradient[image] + w), f.image_axes[i]) - w;
    f.flux[i] = -f.mobility[i] * f.gradient[i];  // (24)
  }
  for (const auto& m : mirrors) {
    f.gradient[m.point] = reflect<Dim>(f.gradient[m.image], m.axes);
    f.flux[m.point] = reflect<Dim>(f.flux[m.image], m.axes);
  }
}

template <int Dim>
void compute_bulk_rates(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        FluidState<Dim>& f) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  const double half_g = 0.5 * stab.G;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const double c_i = stab.factor * f.mobility[i];
    double divergence = 0.0;  // sum_j (Q_ij - Q_ji) V_j, the nonlocal div q (38)
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      const double w = fam.influence(b);
      const double dphi = (f.pressure[j] - f.pressure[i]) - ctx.water_weight.dot(xi);
      const double r_ij = dphi - f.gradient[i].dot(xi);   // (40) at i
      const double r_ji = -dphi + f.gradient[j].dot(xi);  // (40) at j, bond xi_ji = -xi
      const double c_j = stab.factor * f.mobility[j];
      const double q_net = w * (f.flux[i].dot(f.shape_inv[i] * xi) + f.flux[j].dot(f.shape_inv[j] * xi)) -
                           half_g * w / xi.norm() * (c_i * r_ij - c_j * r_ji);
      divergence += V[j] * q_net;
    }
    f.rate[i] =
        f.prescribed[i] ? 0.0 : (-f.saturation[i] * f.volumetric_rate[i] - divergence + f.source[i]) / f.storage[i];  // (12)
    f.boundary_inflow[i] = f.prescribed[i] ? -divergence : 0.0;
  }
}

namespace {

// w 2 M_ij / lambda_ij of the fracture pair (i, j) along bond b (13): mean mobility over mean
// band normaliser; times V_i V_j it is the pair conductance of the implicit step.
template <int Dim>
double fracture_pair_conductivity(const Family& fam, const FluidState<Dim>& f, Index i, Index j, Index b) {
  return fam.influence(b) * (f.fracture_mobility[i] + f.fracture_mobility[j]) / (0.5 * (f.fracture_norm[i] + f.fracture_norm[j]));
}

}  // namespace

template <int Dim>
void compute_fracture_rates(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
                            FluidState<Dim>& f) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index count = static_cast<Index>(points.size());
  const double exchange_factor = 2.0 / (ctx.spacing * ctx.spacing);  // (14): 2 M (p_f - p) / d^2
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < count; ++k) {
    const Index i = points[k];
    // Fracture space (13): sum_j 2 M_ij (Phi_f,j - Phi_f,i) V_j / lambda_ij over the fractured
    // neighbours, lambda the band normalisers (exact for a quadratic potential along the band).
    double fracture_flow = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!f.has_fracture[j]) continue;
      const Vec<Dim> xi = X[j] - X[i];
      const double dphi = (f.fracture_pressure[j] - f.fracture_pressure[i]) - ctx.water_weight.dot(xi);
      fracture_flow += V[j] * fracture_pair_conductivity(fam, f, i, j, b) * dphi;
    }
    if (f.prescribed[i]) {
      f.exchange[i] = 0.0;
      f.fracture_rate[i] = 0.0;
      f.fracture_boundary_inflow[i] = fracture_flow;
    } else {
      f.exchange[i] = -exchange_factor * f.mobility[i] * (f.fracture_pressure[i] - f.pressure[i]);          // (14)
      f.fracture_rate[i] = (fracture_flow + f.exchange[i] + f.fracture_source[i]) / f.fracture_storage[i];  // (13) + injection
    }
  }
}

namespace {

// After the implicit step: the exchange (14) at the new p_f, and the water the prescribed
// points take from the body.
template <int Dim>
void finish_fracture_step(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
                          FluidState<Dim>& f) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const double exchange_factor = 2.0 / (ctx.spacing * ctx.spacing);
  for (Index i : points) {
    f.exchange[i] = 0.0;
    if (!f.prescribed[i]) {
      f.exchange[i] = -exchange_factor * f.mobility[i] * (f.fracture_pressure[i] - f.pressure[i]);  // (14) at the new p_f
      continue;
    }
    double inflow = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!f.has_fracture[j]) continue;
      inflow += V[j] * fracture_pair_conductivity(fam, f, i, j, b) *
                ((f.fracture_pressure[j] - f.fracture_pressure[i]) - ctx.water_weight.dot(X[j] - X[i]));
    }
    f.fracture_boundary_inflow[i] = inflow;
  }
}

}  // namespace

template <int Dim>
void implicit_fracture_step(const FluidSpec& spec, const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx,
                            const std::vector<Index>& points, double h, FractureSystem& sys, FluidState<Dim>& f,
                            bool with_sources) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const double exchange_factor = with_sources ? 2.0 / (ctx.spacing * ctx.spacing) : 0.0;
  const double injection = with_sources ? 1.0 : 0.0;
  sys.unknown.assign(f.pressure.size(), -1);
  Index count = 0;
  for (Index i : points)
    if (!f.prescribed[i]) sys.unknown[i] = count++;
  sys.last_iterations = 0;
  sys.last_factorizations = 0;
  if (count == 0) return finish_fracture_step(mesh, ctx, points, f);
  // A symmetry layer's point stands for its image (§7): its pressure is the image's unknown and
  // its mobility and band normaliser the image's, so that the pair (i, j') and its reflection
  // (j, i') carry opposite fluxes within the step and no water crosses the symmetry plane.
  // Whether a layer point joins the fracture flow is its image's: a pre-crack drawn across the
  // face may reach further into the layer than its reflection does into the body, and layers never
  // break, so the layer's own fracture spaces differ from the reflection of the body's; a pair
  // (i, j') must join exactly when its reflection (j, i') does, or water is made or lost.
  constexpr Index detached = -2;
  sys.image.assign(f.pressure.size(), -1);
  for (const auto& m : mesh.cloud.mirrors)
    sys.image[m.point] = f.has_fracture[m.image] && sys.unknown[m.image] >= 0 ? m.image : detached;
  auto joins = [&](Index j) { return sys.image[j] >= 0 || (sys.image[j] == -1 && f.has_fracture[j]); };
  auto stand_in = [&](Index j) { return sys.image[j] >= 0 ? sys.image[j] : j; };
  auto unknown_of = [&](Index j) { return sys.unknown[stand_in(j)]; };
  // k_ij = w V_i V_j 2 M_ij / lambda_ij: the pair conductance of the explicit form (mobilities of
  // the start of the step), fracture_pair_conductivity with a layer point's stand-in; written out
  // because that helper groups the product differently, and the stick-slip growth of V11 turns a
  // round-off difference into a different sequence of advances.
  auto conductance = [&](Index i, Index j, Index b) {
    const Index jj = stand_in(j);
    return V[i] * V[j] * fam.influence(b) * (f.fracture_mobility[i] + f.fracture_mobility[jj]) /
           (0.5 * (f.fracture_norm[i] + f.fracture_norm[jj]));
  };
  // Backward Euler, row i times V_i (so the system is symmetric), theta the water content:
  //   R_i(p) = V (theta(p_i) - theta(p^n_i)) / h + V e (p_i - p_bulk) + sum_j k_ij (p_i - p_j + rho_w g . xi) - V s_i = 0
  // with s_i the injection per unit volume.
  // R is the gradient of a strictly convex function (theta rises with p, k_ij >= 0), so Newton
  // steps with an exact line search on that function converge from any start, also across the
  // saturated / unsaturated switch where a fixed number of (modified Picard) iterations can
  // overshoot by orders of magnitude; prescribed neighbours enter with their pressure.
  // With the crack-compliance coupling theta_i(p) = A'_i(p) S_rf(p) (1 + p/K_w), the space the
  // skeleton will give at p: A'_i = max(A_i + beta_i (p - p^n_i), A_min) ((13c), formulation.md §8), and
  // the water of the step's start is the stored content; else A'_i = A_i.
  const bool compliant = spec.crack_compliance > 0.0;
  const double floor_fraction = fracture_fraction(spec.residual_aperture, ctx.spacing);
  std::vector<double> water_start(points.size()), p_start(points.size());
  Eigen::VectorXd p(count);
  for (std::size_t m = 0; m < points.size(); ++m) {
    const Index i = points[m];
    p_start[m] = f.fracture_pressure[i];
    water_start[m] =
        compliant ? f.fracture_content[i] : fracture_water(spec, ctx.spacing, f.fracture_fraction[i], f.fracture_pressure[i]);
    if (sys.unknown[i] >= 0) p[sys.unknown[i]] = f.fracture_pressure[i];
  }
  auto water = [&](std::size_t m, double q) {
    const Index i = points[m];
    const double fraction = f.fracture_fraction[i];
    if (!compliant) return fracture_water(spec, ctx.spacing, fraction, q);
    const double predicted = std::max(fraction + f.fracture_compliance[i] * (q - p_start[m]), floor_fraction);
    return predicted / fraction * fracture_water(spec, ctx.spacing, fraction, q);
  };
  auto capacity = [&](std::size_t m, double q) {
    const Index i = points[m];
    const double fraction = f.fracture_fraction[i];
    if (!compliant) return fracture_capacity(spec, ctx.spacing, fraction, q);
    const double predicted = fraction + f.fracture_compliance[i] * (q - p_start[m]);
    double slope = std::max(predicted, floor_fraction) / fraction * fracture_capacity(spec, ctx.spacing, fraction, q);
    if (predicted > floor_fraction) slope += f.fracture_compliance[i] * fracture_water(spec, ctx.spacing, fraction, q) / fraction;
    return slope;
  };
  auto pressure_of = [&](const Eigen::VectorXd& q, Index j) {
    return unknown_of(j) >= 0 ? q[unknown_of(j)] : f.fracture_pressure[j];
  };
  auto residual = [&](const Eigen::VectorXd& q, Eigen::VectorXd& r, double& water_scale) {
    water_scale = 0.0;
    for (std::size_t m = 0; m < points.size(); ++m) {
      const Index i = points[m], row = sys.unknown[i];
      if (row < 0) continue;
      const double fraction = f.fracture_fraction[i];
      double value = V[i] * (water(m, q[row]) - water_start[m]) / h +
                     exchange_factor * f.mobility[i] * V[i] * (q[row] - f.pressure[i]) - injection * V[i] * f.fracture_source[i];
      for (Index b = fam.begin(i); b < fam.end(i); ++b) {
        const Index j = fam.neighbor[b];
        if (joins(j)) value += conductance(i, j, b) * (q[row] - pressure_of(q, j) + ctx.water_weight.dot(X[j] - X[i]));
      }
      r[row] = value;
      water_scale = std::max(water_scale, V[i] * std::max(fraction, 1e-12) / h);
    }
  };
  Eigen::VectorXd r(count), trial(count), r_trial(count), direction(count);
  double water_scale = 0.0;
  residual(p, r, water_scale);
  // The Jacobian at q: storage slope / h + exchange on the diagonal, the pair conductances.
  auto factorize_jacobian = [&](const Eigen::VectorXd& q) {
    sys.entries.clear();
    for (std::size_t m = 0; m < points.size(); ++m) {
      const Index i = points[m], row = sys.unknown[i];
      if (row < 0) continue;
      double diagonal = V[i] * capacity(m, q[row]) / h + exchange_factor * f.mobility[i] * V[i];
      for (Index b = fam.begin(i); b < fam.end(i); ++b) {
        const Index j = fam.neighbor[b];
        if (!joins(j)) continue;
        const double k = conductance(i, j, b);
        diagonal += k;
        if (unknown_of(j) >= 0) sys.entries.emplace_back(row, unknown_of(j), -k);
      }
      sys.entries.emplace_back(row, row, diagonal);
    }
    sys.matrix.resize(count, count);
    sys.matrix.setFromTriplets(sys.entries.begin(), sys.entries.end());
    if (sys.analysed_points != points) {  // the pattern follows from the set of fracture points
      sys.solver.analyzePattern(sys.matrix);
      sys.analysed_points = points;
    }
    sys.solver.factorize(sys.matrix);
    if (sys.solver.info() != Eigen::Success) throw InstabilityError("the implicit fracture-flow system could not be factorised");
    ++sys.last_factorizations;
  };
  // Converged when no point's water content is off by more than 1e-9 of its fracture space.
  const double tolerance = 1e-9 * water_scale;
  constexpr int max_iterations = 200;
  // The Jacobian is factorised again only when an iteration reduced the residual by less than
  // half: any symmetric positive definite matrix gives a descent direction of the convex
  // function, so the line search keeps the iteration convergent with an older factorisation,
  // and a fragmented plate's fracture system (10^4 points) costs a factorisation per Newton
  // step otherwise (83 % of the run time in Example 4).
  bool refactor = true;
  double previous_norm = r.lpNorm<Eigen::Infinity>();
  int iteration = 0;
  for (; iteration < max_iterations && previous_norm > tolerance; ++iteration) {
    if (refactor) factorize_jacobian(p);
    direction = -sys.solver.solve(r);
    // Exact line search: the slope R(p + a d) . d rises with a; take a = 1 where it is still <= 0,
    // else bisect for its zero.
    auto slope = [&](double a) {
      trial = p + a * direction;
      residual(trial, r_trial, water_scale);
      return r_trial.dot(direction);
    };
    double step = 1.0;
    if (slope(1.0) > 0.0) {
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < 16; ++k) {
        step = 0.5 * (lo + hi);
        (slope(step) > 0.0 ? hi : lo) = step;
      }
      step = lo > 0.0 ? lo : hi;
      slope(step);
    }
    p = trial;
    r = r_trial;
    const double norm = r.lpNorm<Eigen::Infinity>();
    refactor = norm > 0.5 * previous_norm;
    previous_norm = norm;
  }
  if (r.lpNorm<Eigen::Infinity>() > 1e-6 * water_scale)
    throw InstabilityError(
        fmt::format("the implicit fracture-flow step did not converge in {} iterations (water content "
                    "residual {:.3g} of the fracture space)",
                    max_iterations, r.lpNorm<Eigen::Infinity>() / std::max(water_scale, 1e-300)));
  sys.last_iterations = iteration;
  for (Index i : points)
    if (sys.unknown[i] >= 0) f.fracture_pressure[i] = p[sys.unknown[i]];
  if (compliant)
    for (std::size_t m = 0; m < points.size(); ++m) {
      const Index i = points[m];
      f.fracture_content[i] = sys.unknown[i] >= 0
                                  ? water(m, f.fracture_pressure[i])
                                  : fracture_water(spec, ctx.spacing, f.fracture_fraction[i], f.fracture_pressure[i]);
    }
  finish_fracture_step(mesh, ctx, points, f);
  for (const auto& m : mesh.cloud.mirrors) {  // a symmetry layer takes no water
    if (sys.image[m.point] >= 0) f.fracture_pressure[m.point] = f.fracture_pressure[m.image];
    f.fracture_boundary_inflow[m.point] = 0.0;
  }
  if (!with_sources)
    for (Index i : points) f.exchange[i] = 0.0;
}

namespace {

// Water in a unit of space at pressure p, per unit of pore volume: S_r(p) (1 + p / K_w).
double water_content(const RetentionSpec& r, double compressibility, double p) {
  return r.saturation(p) * (1.0 + p * compressibility);
}

// The pressure whose water content is `target` (monotone in p): bisection, bracketed.
double pressure_for_content(const RetentionSpec& r, double compressibility, double target, double p_start) {
  double lo = p_start, hi = p_start;
  double span = std::max(1.0, std::abs(p_start));
  for (int k = 0; k < 200 && water_content(r, compressibility, lo) > target; ++k) lo -= (span *= 2.0);
  span = std::max(1.0, std::abs(p_start));
  for (int k = 0; k < 200 && water_content(r, compressibility, hi) < target; ++k) hi += (span *= 2.0);
  for (int k = 0; k < 100 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    (water_content(r, compressibility, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

template <int Dim>
void open_fractures(const FluidSpec& spec, double spacing, FluidState<Dim>& f) {
  const double compressibility = std::isinf(spec.water.bulk_modulus) ? 0.0 : 1.0 / spec.water.bulk_modulus;
  const double sigma = spec.water.surface_tension;
  auto aperture = [&](double fraction) { return 2.0 * spacing * fraction; };  // A = a / (2 d)
  const Index n = static_cast<Index>(f.pressure.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (!f.has_fracture[i]) continue;
    const double old_fraction = f.fracture_fraction_old[i], new_fraction = f.fracture_fraction[i];
    if (old_fraction == new_fraction) continue;
    const RetentionSpec before = spec.retention.for_aperture(aperture(old_fraction), sigma, spec.cavitation_pressure);
    const RetentionSpec after = spec.retention.for_aperture(aperture(new_fraction), sigma, spec.cavitation_pressure);
    const double target = water_content(before, compressibility, f.fracture_pressure[i]) * old_fraction / new_fraction;
    // Incompressible water that cannot fit (saturated, closing) keeps its pressure.
    if (compressibility > 0.0 || target < 1.0)
      f.fracture_pressure[i] = pressure_for_content(after, compressibility, target, f.fracture_pressure[i]);
    f.fracture_fraction_old[i] = new_fraction;
  }
}

template <int Dim>
FluidStableSteps fluid_stable_steps(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                                    const FluidState<Dim>& f) {
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  const double exchange_factor = 2.0 / (ctx.spacing * ctx.spacing);
  // The correspondence flow behaves like a bond-based diffusion of micro-conductivity c_p; the
  // stabilization adds G of it. The row sum of that diffusion over-estimates the largest
  // eigenvalue about fourfold on the grid (test_pore_water.cpp, StableStepBoundsTheFlowOperator:
  // the bound with this factor is 0.4 of the true limit), hence the 1/2.
  const double bulk_factor = 0.5 * (1.0 + stab.G) * stab.factor;
  double bulk = std::numeric_limits<double>::infinity(), fracture = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : bulk, fracture)
  for (Index i = 0; i < n; ++i) {
    if (f.prescribed[i]) continue;
    const double exchange = f.has_fracture[i] ? exchange_factor * f.mobility[i] : 0.0;
    const double bulk_rows = bulk_factor * f.mobility[i] * f.inverse_length_sum[i];
    if (bulk_rows + exchange > 0.0) bulk = std::min(bulk, 2.0 * f.storage[i] / (2.0 * bulk_rows + exchange));
    if (!f.has_fracture[i]) continue;
    double fracture_rows = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!f.has_fracture[j]) continue;
      fracture_rows += V[j] * fracture_pair_conductivity(fam, f, i, j, b);
    }
    if (fracture_rows + exchange > 0.0)
      fracture = std::min(fracture, 2.0 * f.fracture_storage[i] / (2.0 * fracture_rows + exchange));
  }
  return {bulk, fracture};
}

template <int Dim>
void compute_pore_forces(const SolidMesh<Dim>& mesh, const FluidState<Dim>& f, const SolidState<Dim>& solid,
                         std::vector<double>& crack, Array<Vec<Dim>>& force, Array<Rot<Dim>>& moment) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  // Intact bonds carry the bulk pressure with the skeleton's own K^-1, the exact counterpart of
  // the volume change tr(eps) that drives the pressure (12): the coupling then stores the water's
  // energy instead of creating it (a point without correspondence strain has no volume change,
  // so no bulk term). Broken bonds carry the crack's pressure (9) with K^p, so a pressurised
  // crack pushes its faces apart.
  auto bulk_term = [&](Index i) {
    if (!solid.shape_ok[i] || f.dry[i]) return 0.0;
    return std::isnan(f.face_load[i]) ? f.saturation[i] * f.pressure[i] : f.face_load[i];
  };
  // The crack pressure S_rf p_f each point's broken bonds carry: its own where it has a fracture
  // space; else, where its broken bonds reach fractured points (a row further from the crack
  // whose bonds across it broke too), their mean, weighted as the bonds; else none (NaN). Every
  // bond across a crack then carries it, so a uniform p_f pushes each face with p_f per unit area
  // (test PoreForces.CrackPressurePushesTheFacesWithItsTraction); over the bonds between the two
  // fractured rows alone the push was 15 % of that at delta = 3 dx.
  crack.resize(n);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    crack[i] = std::numeric_limits<double>::quiet_NaN();
    if (f.has_fracture[i]) {
      crack[i] = f.fracture_saturation[i] * f.fracture_pressure[i];
      continue;
    }
    double weighted = 0.0, weight = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (!mesh.bonds.broken(b) || !f.has_fracture[j]) continue;
      const double w = fam.influence(b) * V[j];
      weighted += w * f.fracture_saturation[j] * f.fracture_pressure[j];
      weight += w;
    }
    if (weight > 0.0) crack[i] = weighted / weight;
  }
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const double bulk_i = bulk_term(i);
    Vec<Dim> sum = Vec<Dim>::Zero();
    Rot<Dim> couple = Rot<Dim>::Zero();
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      Vec<Dim> p_net;
      if (mesh.bonds.intact[b]) {  // P_ij - P_ji = w ((S p)_i K_i^-1 + (S p)_j K_j^-1) xi (37)
        p_net = Vec<Dim>::Zero();  // K^-1 of a point without correspondence strain is not used
        if (solid.shape_ok[i]) p_net += bulk_i * (solid.shape_inv[i] * xi);
        if (solid.shape_ok[j]) p_net += bulk_term(j) * (solid.shape_inv[j] * xi);
        p_net *= fam.influence(b);
      } else if (mesh.bonds.broken(b) && !std::isnan(crack[i]) && !std::isnan(crack[j])) {  // (9): across the crack
        p_net = fam.influence(b) * (crack[i] * (f.shape_inv[i] * xi) + crack[j] * (f.shape_inv[j] * xi));
      } else {
        continue;
      }
      sum += V[j] * p_net;
      couple += V[j] * (0.5 * cross(xi, p_net));
    }
    force[i] = -V[i] * sum;      // (8)
    moment[i] = -V[i] * couple;  // (11), with xi as in the skeleton's moment
  }
}

template void compute_fluid_shape<2>(const SolidMesh<2>&, FluidState<2>&);
template void compute_fluid_shape<3>(const SolidMesh<3>&, FluidState<3>&);
template void update_fracture_fractions<2>(const FluidSpec&, const FluidContext<2>&, const std::vector<double>&, FluidState<2>&);
template void update_fracture_fractions<3>(const FluidSpec&, const FluidContext<3>&, const std::vector<double>&, FluidState<3>&);
template void update_fluid_constitutive<2>(const FluidSpec&, const FluidContext<2>&, const std::vector<double>&, FluidState<2>&);
template void update_fluid_constitutive<3>(const FluidSpec&, const FluidContext<3>&, const std::vector<double>&, FluidState<3>&);
template void compute_fracture_norm<2>(const SolidMesh<2>&, FluidState<2>&);
template void compute_fracture_norm<3>(const SolidMesh<3>&, FluidState<3>&);
template void compute_potential_gradient<2>(const SolidMesh<2>&, const FluidContext<2>&, FluidState<2>&);
template void compute_potential_gradient<3>(const SolidMesh<3>&, const FluidContext<3>&, FluidState<3>&);
template void complete_layer_gradients<2>(const FluidContext<2>&, const std::vector<MirrorPair>&, FluidState<2>&);
template void complete_layer_gradients<3>(const FluidContext<3>&, const std::vector<MirrorPair>&, FluidState<3>&);
template void compute_bulk_rates<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&, FluidState<2>&);
template void compute_bulk_rates<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&, FluidState<3>&);
template void compute_fracture_rates<2>(const SolidMesh<2>&, const FluidContext<2>&, const std::vector<Index>&, FluidState<2>&);
template void compute_fracture_rates<3>(const SolidMesh<3>&, const FluidContext<3>&, const std::vector<Index>&, FluidState<3>&);
template void implicit_fracture_step<2>(const FluidSpec&, const SolidMesh<2>&, const FluidContext<2>&, const std::vector<Index>&,
                                        double, FractureSystem&, FluidState<2>&, bool);
template void implicit_fracture_step<3>(const FluidSpec&, const SolidMesh<3>&, const FluidContext<3>&, const std::vector<Index>&,
                                        double, FractureSystem&, FluidState<3>&, bool);
template void update_fracture_constitutive<2>(const FluidSpec&, const FluidContext<2>&, const std::vector<double>&,
                                              const std::vector<Index>&, FluidState<2>&);
template void update_fracture_constitutive<3>(const FluidSpec&, const FluidContext<3>&, const std::vector<double>&,
                                              const std::vector<Index>&, FluidState<3>&);
template void open_fractures<2>(const FluidSpec&, double, FluidState<2>&);
template void open_fractures<3>(const FluidSpec&, double, FluidState<3>&);
template FluidStableSteps fluid_stable_steps<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&,
                                                const FluidState<2>&);
template FluidStableSteps fluid_stable_steps<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&,
                                                const FluidState<3>&);
template void compute_pore_forces<2>(const SolidMesh<2>&, const FluidState<2>&, const SolidState<2>&, std::vector<double>&,
                                     Array<Vec<2>>&, Array<Rot<2>>&);
template void compute_pore_forces<3>(const SolidMesh<3>&, const FluidState<3>&, const SolidState<3>&, std::vector<double>&,
                                     Array<Vec<3>>&, Array<Rot<3>>&);

}  // namespace muppm
