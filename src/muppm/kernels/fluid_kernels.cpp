#include "muppm/kernels/fluid_kernels.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>

#include "muppm/core/error.hpp"
#include "muppm/kernels/point_lanes.hpp"
#include "muppm/loads/symmetry.hpp"

namespace muppm {

FlowStabilization flow_stabilization(int dim, double G, double horizon, double thickness) {
  const double pi = std::numbers::pi;
  const double d3 = horizon * horizon * horizon;
  return {G, dim == 3 ? 6.0 / (pi * d3 * horizon) : 6.0 / (pi * d3 * thickness)};
}

template <int Dim>
void compute_fluid_shape(const SolidMesh<Dim>& mesh, FluidState<Dim>& f) {
  const auto [X, V, fam, n] = point_loop(mesh);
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
                               FluidState<Dim>& f, std::vector<double>* evaluated_at) {
  const RetentionSpec& r = spec.retention;
  const double saturated_mobility = spec.permeability.mobility(spec.water);
  const double beta = compressibility(spec.water);
  const Index n = static_cast<Index>(f.pressure.size());
  if (evaluated_at && evaluated_at->size() != static_cast<std::size_t>(n))
    evaluated_at->assign(n, std::numeric_limits<double>::quiet_NaN());  // none yet (NaN equals nothing)
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    // S_r, C and M are functions of p alone: at the pressure they were made at they stand.
    if (!evaluated_at || (*evaluated_at)[i] != f.pressure[i]) {
      const RetentionSpec::State st = r.state(f.pressure[i]);  // (10), (26)
      f.saturation[i] = st.saturation;
      f.storage[i] = storage_coefficient(ctx.porosity, st, spec.water);  // §5
      f.mobility[i] = st.relative_permeability * saturated_mobility;     // (24)
      if (!spec.bulk_water) f.saturation[i] = f.mobility[i] = 0.0;       // a dry bulk: no water, no flow, no leak-off
      if (evaluated_at) (*evaluated_at)[i] = f.pressure[i];
    }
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
  const auto [X, V, fam, n] = point_loop(mesh);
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

namespace {

// Phi_j - Phi_i lane by lane, Phi = p - rho_w g . X (the potential of (24)), from the bond
// vectors and the records' pressures at `pressure`.
template <int Dim>
[[gnu::always_inline]] inline lanes::Pack potential_difference(const lanes::Pack* own, const lanes::Pack* other, int pressure,
                                                               const lanes::Pack (&xi)[Dim], const Vec<Dim>& water_weight) {
  lanes::Pack fall = water_weight[0] * xi[0];
  for (int d = 1; d < Dim; ++d) fall += water_weight[d] * xi[d];
  return (other[pressure] - own[pressure]) - fall;
}

// What the potential gradient reads of a neighbour, one record per point: X, V, p.
template <int Dim>
struct GradientRecord {
  static constexpr int x = 0, volume = Dim, pressure = Dim + 1;
  static constexpr int size = (Dim + 2 + lanes::width - 1) / lanes::width * lanes::width;
};

}  // namespace

// Four points at a time, one per lane (kernels/point_lanes.hpp), each summing its bonds in the
// family's order with the scalar loop's operations.
template <int Dim>
void compute_potential_gradient(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, FluidState<Dim>& f,
                                RecordBuffer* scratch, const std::vector<Index>* points) {
  using lanes::Pack;
  using Rec = GradientRecord<Dim>;
  constexpr int W = lanes::width;
  const auto [X, V, fam, n] = point_loop(mesh);
  RecordBuffer local;
  RecordBuffer& records = scratch ? *scratch : local;
  lanes::fill_records<Rec::size>(records, n, [&](Index i, double* r) {
    std::copy_n(X[i].data(), Dim, r + Rec::x);
    r[Rec::volume] = V[i];
    r[Rec::pressure] = f.pressure[i];
  });
  const lanes::PointList walked{points, n};
  const Index listed = walked.size();
  const Index groups = (listed + W - 1) / W;
#pragma omp parallel for schedule(static)
  for (Index g = 0; g < groups; ++g) {
    const lanes::Group lane = lanes::group_of(fam, walked, g * W, [](Index) { return true; });
    Pack own[Rec::size];
    lanes::gather_records(records, lane.point, own);
    Pack sum[Dim] = {};
    for (Index t = 0; t < lane.longest; ++t) {
      const lanes::Step step = lanes::step_at(lane, fam, t, [](Index, Index) { return true; });
      Pack other[Rec::size];
      lanes::gather_records(records, step.neighbour, other);
      Pack xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = other[Rec::x + d] - own[Rec::x + d];
      const Pack dphi = potential_difference<Dim>(own, other, Rec::pressure, xi, ctx.water_weight);
      const Pack scale = step.w() * other[Rec::volume] * dphi;
      for (int d = 0; d < Dim; ++d) sum[d] += scale * xi[d];
    }
    for (int k = 0; k < W && g * W + k < listed; ++k) {
      const Index i = lane.point[k];
      Vec<Dim> s;
      for (int d = 0; d < Dim; ++d) s[d] = sum[d][k];
      f.gradient[i] = f.shape_inv[i] * s;          // (20)
      f.flux[i] = -f.mobility[i] * f.gradient[i];  // (24)
    }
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

namespace {

// What the bulk rates read of a neighbour, one record per point: X, V, p, K^-T q (the flux
// through the shape tensor), the potential gradient and the stabilization's micro-conductivity.
template <int Dim>
struct FlowRecord {
  static constexpr int x = 0, volume = Dim, pressure = Dim + 1, flux_shape = Dim + 2, gradient = 2 * Dim + 2;
  static constexpr int conductivity = 3 * Dim + 2, size = 12;
};

}  // namespace

// Four points at a time, one per lane (kernels/point_lanes.hpp).
template <int Dim>
void compute_bulk_rates(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        FluidState<Dim>& f, RecordBuffer* scratch, const std::vector<Index>* points) {
  using lanes::Pack;
  using Rec = FlowRecord<Dim>;
  constexpr int W = lanes::width;
  const auto [X, V, fam, n] = point_loop(mesh);
  const double half_g = 0.5 * stab.G;
  RecordBuffer local;
  RecordBuffer& records = scratch ? *scratch : local;
  lanes::fill_records<Rec::size>(records, n, [&](Index i, double* r) {
    // q_i . K_i^-1 xi = (K_i^-T q_i) . xi: the matrix product once per point, not twice per bond.
    const Vec<Dim> flux_shape = f.shape_inv[i].transpose() * f.flux[i];
    std::copy_n(X[i].data(), Dim, r + Rec::x);
    r[Rec::volume] = V[i];
    r[Rec::pressure] = f.pressure[i];
    std::copy_n(flux_shape.data(), Dim, r + Rec::flux_shape);
    std::copy_n(f.gradient[i].data(), Dim, r + Rec::gradient);
    r[Rec::conductivity] = stab.factor * f.mobility[i];
  });
  const lanes::PointList walked{points, n};
  const Index walked_count = walked.size();
  const Index groups = (walked_count + W - 1) / W;
#pragma omp parallel for schedule(static)
  for (Index g = 0; g < groups; ++g) {
    const lanes::Group lane = lanes::group_of(fam, walked, g * W, [](Index) { return true; });
    Pack own[Rec::size];
    lanes::gather_records(records, lane.point, own);
    Pack divergence = {};  // sum_j (Q_ij - Q_ji) V_j, the nonlocal div q (38)
    for (Index t = 0; t < lane.longest; ++t) {
      const lanes::Step step = lanes::step_at(lane, fam, t, [](Index, Index) { return true; });
      Pack other[Rec::size];
      lanes::gather_records(records, step.neighbour, other);
      Pack xi[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = other[Rec::x + d] - own[Rec::x + d];
      Pack grad_i = own[Rec::gradient] * xi[0], grad_j = other[Rec::gradient] * xi[0];
      Pack flux = (own[Rec::flux_shape] + other[Rec::flux_shape]) * xi[0];
      for (int d = 1; d < Dim; ++d) {
        grad_i += own[Rec::gradient + d] * xi[d];
        grad_j += other[Rec::gradient + d] * xi[d];
        flux += (own[Rec::flux_shape + d] + other[Rec::flux_shape + d]) * xi[d];
      }
      const Pack dphi = potential_difference<Dim>(own, other, Rec::pressure, xi, ctx.water_weight);
      const Pack r_ij = dphi - grad_i;   // (40) at i
      const Pack r_ji = -dphi + grad_j;  // (40) at j, bond xi_ji = -xi
      // (38)-(39): w (q_i K_i^-1 + q_j K_j^-1) . xi less the stabilization's (G/2) w c r / |xi|.
      const Pack q_net =
          step.w() * (flux - half_g * step.inv_len() * (own[Rec::conductivity] * r_ij - other[Rec::conductivity] * r_ji));
      divergence += other[Rec::volume] * q_net;
    }
    for (int k = 0; k < W && g * W + k < walked_count; ++k) {
      const Index i = lane.point[k];
      f.rate[i] =
          f.prescribed[i] ? 0.0 : (-f.saturation[i] * f.volumetric_rate[i] - divergence[k] + f.source[i]) / f.storage[i];  // (12)
      f.boundary_inflow[i] = f.prescribed[i] ? -divergence[k] : 0.0;
    }
  }
}

namespace {

// w 2 M_ij / lambda_ij of the fracture pair (i, j) along bond b (13).
template <int Dim>
double pair_conductivity(const Family& fam, const FluidState<Dim>& f, Index i, Index j, Index b) {
  return fracture_pair_conductivity(1.0, fam.influence(b), f.fracture_mobility[i], f.fracture_mobility[j], f.fracture_norm[i],
                                    f.fracture_norm[j]);
}

}  // namespace

template <int Dim>
void compute_fracture_rates(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
                            FluidState<Dim>& f) {
  const auto [X, V, fam, n] = point_loop(mesh);
  const Index count = static_cast<Index>(points.size());
  const double exchange_factor = ctx.exchange_factor();  // (14): 2 M (p_f - p) / d^2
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
      fracture_flow += V[j] * pair_conductivity(fam, f, i, j, b) * dphi;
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

template <int Dim>
void finish_fracture_step(const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
                          FluidState<Dim>& f) {
  const auto [X, V, fam, n] = point_loop(mesh);
  const double exchange_factor = ctx.exchange_factor();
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
      inflow += V[j] * pair_conductivity(fam, f, i, j, b) *
                ((f.fracture_pressure[j] - f.fracture_pressure[i]) - ctx.water_weight.dot(X[j] - X[i]));
    }
    f.fracture_boundary_inflow[i] = inflow;
  }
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
  const double exchange_factor = ctx.exchange_factor();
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
      fracture_rows += V[j] * pair_conductivity(fam, f, i, j, b);
    }
    if (fracture_rows + exchange > 0.0)
      fracture = std::min(fracture, 2.0 * f.fracture_storage[i] / (2.0 * fracture_rows + exchange));
  }
  return {bulk, fracture};
}

namespace {

// The crack pressure S_rf p_f each point's broken bonds carry: its own where it has a fracture
// space; else, where its broken bonds reach fractured points (a row further from the crack
// whose bonds across it broke too), their mean, weighted as the bonds; else none (NaN). Every
// bond across a crack then carries it, so a uniform p_f pushes each face with p_f per unit area
// (test PoreForces.CrackPressurePushesTheFacesWithItsTraction); over the bonds between the two
// fractured rows alone the push was 15 % of that at delta = 3 dx.
template <int Dim>
void crack_pressure_seen(const SolidMesh<Dim>& mesh, const FluidState<Dim>& f, std::vector<double>& crack) {
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  constexpr double none = std::numeric_limits<double>::quiet_NaN();
  crack.assign(n, none);
  // Only a point that a fractured point reaches over a bond that is not intact (the flags are
  // symmetric) can have a broken bond to one: those are marked with 0 first (the fractured points
  // are few, the points without a broken bond many), and only they walk their bonds below.
  bool any_fracture = false;
  for (Index j = 0; j < n; ++j) {
    if (!f.has_fracture[j]) continue;
    any_fracture = true;
    for (Index b = fam.begin(j); b < fam.end(j); ++b)
      if (!mesh.bonds.intact[b] && !f.has_fracture[fam.neighbor[b]]) crack[fam.neighbor[b]] = 0.0;
  }
  if (!any_fracture) return;
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (f.has_fracture[i]) {
      crack[i] = f.fracture_saturation[i] * f.fracture_pressure[i];
      continue;
    }
    if (std::isnan(crack[i])) continue;  // no broken bond to a fractured point
    crack[i] = none;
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
}

}  // namespace

namespace {

// What the pore forces read of a neighbour, one record per point: X, V, the bulk load's
// (S p) K^-1, the crack pressure it sees (0 where none; in 2-D in the first block's free slot, so
// that a bond without a crack reads two blocks) and, in the blocks after, K^p^-1.
template <int Dim>
struct PoreRecord {
  static constexpr int x = 0, volume = Dim, load_shape = 4, crack = Dim == 2 ? 3 : 4 + Dim * Dim;
  static constexpr int bulk_end = std::max(crack + 1, load_shape + Dim * Dim);  // what a bond reads without a crack
  static constexpr int bulk_blocks = (bulk_end + lanes::width - 1) / lanes::width;
  static constexpr int fluid_shape = bulk_blocks * lanes::width;
  static constexpr int size = fluid_shape + (Dim * Dim + lanes::width - 1) / lanes::width * lanes::width;
};

}  // namespace

// Four points at a time, one per lane (kernels/point_lanes.hpp); the crack's part only where a
// lane has a bond across a crack.
template <int Dim>
void compute_pore_forces(const SolidMesh<Dim>& mesh, const FluidState<Dim>& f, const SolidState<Dim>& solid,
                         std::vector<double>& crack, Array<Vec<Dim>>& force, Array<Rot<Dim>>& moment,
                         const std::vector<Index>* points) {
  using lanes::Pack;
  using Rec = PoreRecord<Dim>;
  constexpr int R = DimTraits<Dim>::rot;
  constexpr int W = lanes::width;
  const auto [X, V, fam, n] = point_loop(mesh);
  // Intact bonds carry the bulk pressure with the skeleton's own K^-1, the exact counterpart of
  // the volume change tr(eps) that drives the pressure (12): the coupling then stores the water's
  // energy instead of creating it (a point without correspondence strain has no volume change,
  // so no bulk term). Broken bonds carry the crack's pressure (9) with K^p, so a pressurised
  // crack pushes its faces apart.
  crack_pressure_seen(mesh, f, crack);
  RecordBuffer& records = solid.neighbour_records;                           // the lane loops' scratch
  auto bulk_load = [&](Index i) { return solid.shape_ok[i] && !f.dry[i]; };  // a point without one has none
  bool bulk_loaded = false;                                                  // does any point carry a bulk load?
#pragma omp parallel for schedule(static) reduction(|| : bulk_loaded)
  for (Index i = 0; i < n; ++i) bulk_loaded = bulk_loaded || bulk_load(i);
  lanes::fill_records<Rec::size>(records, n, [&](Index i, double* r) {
    std::copy_n(X[i].data(), Dim, r + Rec::x);
    r[Rec::volume] = V[i];
    r[Rec::crack] = std::isnan(crack[i]) ? 0.0 : crack[i];
    std::copy_n(f.shape_inv[i].data(), Dim * Dim, r + Rec::fluid_shape);
    if (!bulk_load(i)) return;
    const double load = std::isnan(f.face_load[i]) ? f.saturation[i] * f.pressure[i] : f.face_load[i];
    const Mat<Dim> load_shape = load * solid.shape_inv[i];  // (S p)_i K_i^-1 once per point, not twice per bond
    std::copy_n(load_shape.data(), Dim * Dim, r + Rec::load_shape);
  });
  // With no bulk load anywhere (a dry bulk) the intact bonds carry nothing, and only the points
  // that see a crack pressure have broken bonds that do: the rest are skipped (their terms are
  // zeros).
  const lanes::PointList walked{points, n};
  const Index listed = walked.size();
  if (points) {
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) force[i].setZero(), moment[i].setZero();
  }
  const Index groups = (listed + W - 1) / W;
  // Step t of a group: each lane's neighbour (its own point where the bond does not count) and the
  // bond's weight as an intact bond (37) or as one across a crack (9). A group none of whose
  // points sees a crack pressure (most) has no bond of the second kind: `sees_crack` false.
  struct PoreStep {
    Index neighbour[W];
    double bulk[W], crack[W];
    bool any_crack = false;
  };
  auto step_of = [&](const lanes::Group& lane, Index t, auto sees_crack) {
    PoreStep s;
    for (int k = 0; k < W; ++k) {
      const Index i = lane.point[k];
      const bool walks = t < lane.count[k];
      const Index b = walks ? lane.begin[k] + t : 0;
      const bool bulk = walks && bulk_loaded && mesh.bonds.intact[b];
      const bool across =
          sees_crack && walks && mesh.bonds.broken(b) && !std::isnan(crack[i]) && !std::isnan(crack[fam.neighbor[b]]);
      s.neighbour[k] = bulk || across ? fam.neighbor[b] : i;
      s.bulk[k] = bulk ? fam.influence(b) : 0.0;
      s.crack[k] = across ? fam.influence(b) : 0.0;
      s.any_crack = s.any_crack || across;
    }
    return s;
  };
  auto walk_group = [&](const lanes::Group& lane, auto sees_crack, Pack(&sum)[Dim], Pack(&couple)[R]) {
    Pack own[Rec::size];
    lanes::gather_records(records, lane.point, own);
    for (Index t = 0; t < lane.longest; ++t) {
      // P_ij - P_ji = w ((S p)_i K_i^-1 + (S p)_j K_j^-1) xi over the intact bonds (37), and
      // w (c_i K^p_i^-1 + c_j K^p_j^-1) xi over those across a crack (9).
      const PoreStep step = step_of(lane, t, sees_crack);
      const double(&bulk_weight)[W] = step.bulk;
      const double(&crack_weight)[W] = step.crack;
      const bool any_crack = sees_crack && step.any_crack;
      Pack other[Rec::size];
      lanes::gather_blocks<Rec::bulk_blocks>(records, Rec::size, step.neighbour, other);
      Pack xi[Dim], p_net[Dim];
      for (int d = 0; d < Dim; ++d) xi[d] = other[Rec::x + d] - own[Rec::x + d];
      const Pack w_bulk = Pack{bulk_weight[0], bulk_weight[1], bulk_weight[2], bulk_weight[3]};
      for (int a = 0; a < Dim; ++a) {
        Pack b_xi = (own[Rec::load_shape + a] + other[Rec::load_shape + a]) * xi[0];
        for (int c = 1; c < Dim; ++c) b_xi += (own[Rec::load_shape + a + Dim * c] + other[Rec::load_shape + a + Dim * c]) * xi[c];
        p_net[a] = w_bulk * b_xi;
      }
      if (any_crack) {
        lanes::gather_blocks<Rec::size / W - Rec::bulk_blocks>(records, Rec::size, step.neighbour, other + Rec::fluid_shape,
                                                               Rec::bulk_blocks);
        const Pack w_crack = Pack{crack_weight[0], crack_weight[1], crack_weight[2], crack_weight[3]};
        for (int a = 0; a < Dim; ++a) {
          Pack k_i = own[Rec::fluid_shape + a] * xi[0], k_j = other[Rec::fluid_shape + a] * xi[0];
          for (int c = 1; c < Dim; ++c) {
            k_i += own[Rec::fluid_shape + a + Dim * c] * xi[c];
            k_j += other[Rec::fluid_shape + a + Dim * c] * xi[c];
          }
          p_net[a] += w_crack * (own[Rec::crack] * k_i + other[Rec::crack] * k_j);
        }
      }
      Pack lever[R];
      lanes::cross(xi, p_net, lever);
      for (int d = 0; d < Dim; ++d) sum[d] += other[Rec::volume] * p_net[d];
      for (int r = 0; r < R; ++r) couple[r] += other[Rec::volume] * (0.5 * lever[r]);
    }
  };
#pragma omp parallel for schedule(static)
  for (Index g = 0; g < groups; ++g) {
    const lanes::Group lane = lanes::group_of(fam, walked, g * W, [&](Index i) { return bulk_loaded || !std::isnan(crack[i]); });
    bool sees_crack = false;
    for (int k = 0; k < W; ++k) sees_crack = sees_crack || !std::isnan(crack[lane.point[k]]);
    Pack sum[Dim] = {}, couple[R] = {};
    if (sees_crack)
      walk_group(lane, std::true_type{}, sum, couple);
    else
      walk_group(lane, std::false_type{}, sum, couple);
    for (int k = 0; k < W && g * W + k < listed; ++k) {
      const Index i = lane.point[k];
      for (int d = 0; d < Dim; ++d) force[i][d] = -V[i] * sum[d][k];    // (8)
      for (int r = 0; r < R; ++r) moment[i][r] = -V[i] * couple[r][k];  // (11), with xi as in the skeleton's moment
    }
  }
}

template void compute_fluid_shape<2>(const SolidMesh<2>&, FluidState<2>&);
template void compute_fluid_shape<3>(const SolidMesh<3>&, FluidState<3>&);
template void update_fracture_fractions<2>(const FluidSpec&, const FluidContext<2>&, const std::vector<double>&, FluidState<2>&);
template void update_fracture_fractions<3>(const FluidSpec&, const FluidContext<3>&, const std::vector<double>&, FluidState<3>&);
template void update_fluid_constitutive<2>(const FluidSpec&, const FluidContext<2>&, const std::vector<double>&, FluidState<2>&,
                                           std::vector<double>*);
template void update_fluid_constitutive<3>(const FluidSpec&, const FluidContext<3>&, const std::vector<double>&, FluidState<3>&,
                                           std::vector<double>*);
template void compute_fracture_norm<2>(const SolidMesh<2>&, FluidState<2>&);
template void compute_fracture_norm<3>(const SolidMesh<3>&, FluidState<3>&);
template void compute_potential_gradient<2>(const SolidMesh<2>&, const FluidContext<2>&, FluidState<2>&, RecordBuffer*,
                                            const std::vector<Index>*);
template void compute_potential_gradient<3>(const SolidMesh<3>&, const FluidContext<3>&, FluidState<3>&, RecordBuffer*,
                                            const std::vector<Index>*);
template void complete_layer_gradients<2>(const FluidContext<2>&, const std::vector<MirrorPair>&, FluidState<2>&);
template void complete_layer_gradients<3>(const FluidContext<3>&, const std::vector<MirrorPair>&, FluidState<3>&);
template void compute_bulk_rates<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&, FluidState<2>&,
                                    RecordBuffer*, const std::vector<Index>*);
template void compute_bulk_rates<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&, FluidState<3>&,
                                    RecordBuffer*, const std::vector<Index>*);
template void compute_fracture_rates<2>(const SolidMesh<2>&, const FluidContext<2>&, const std::vector<Index>&, FluidState<2>&);
template void compute_fracture_rates<3>(const SolidMesh<3>&, const FluidContext<3>&, const std::vector<Index>&, FluidState<3>&);
template void finish_fracture_step<2>(const SolidMesh<2>&, const FluidContext<2>&, const std::vector<Index>&, FluidState<2>&);
template void finish_fracture_step<3>(const SolidMesh<3>&, const FluidContext<3>&, const std::vector<Index>&, FluidState<3>&);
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
                                     Array<Vec<2>>&, Array<Rot<2>>&, const std::vector<Index>*);
template void compute_pore_forces<3>(const SolidMesh<3>&, const FluidState<3>&, const SolidState<3>&, std::vector<double>&,
                                     Array<Vec<3>>&, Array<Rot<3>>&, const std::vector<Index>*);

}  // namespace muppm
