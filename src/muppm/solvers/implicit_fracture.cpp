#include "muppm/solvers/implicit_fracture.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "muppm/core/error.hpp"
#include "muppm/core/newton.hpp"

namespace muppm {

namespace {

// Backward Euler, row i times V_i (so the system is symmetric), theta the water content:
//   R_i(p) = V (theta(p_i) - theta(p^n_i)) / h + V e (p_i - p_bulk) + sum_j k_ij (p_i - p_j + rho_w g . xi) - V s_i = 0
// with s_i the injection per unit volume. R is the gradient of a strictly convex function (theta
// rises with p, k_ij >= 0), so Newton steps with an exact line search on that function converge
// from any start, also across the saturated / unsaturated switch where a fixed number of (modified
// Picard) iterations can overshoot by orders of magnitude; prescribed neighbours enter with their
// pressure. With the crack-compliance coupling theta_i(p) = A'_i(p) S_rf(p) (1 + p/K_w), the space
// the skeleton will give at p: A'_i = max(A_i + beta_i (p - p^n_i), A_min) ((13c), formulation.md
// §8), and the water of the step's start is the stored content; else A'_i = A_i.
template <int Dim>
class FractureStep {
 public:
  FractureStep(const FluidSpec& spec, const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx, const std::vector<Index>& points,
               double h, FractureSystem& sys, FluidState<Dim>& f, bool with_sources)
      : spec_(spec),
        mesh_(mesh),
        ctx_(ctx),
        points_(points),
        h_(h),
        sys_(sys),
        f_(f),
        with_sources_(with_sources),
        exchange_factor_(with_sources ? ctx.exchange_factor() : 0.0),
        compliant_(spec.crack_compliance > 0.0),
        floor_fraction_(fracture_fraction(spec.residual_aperture, ctx.spacing)) {}

  void run();

 private:
  Index number_unknowns();
  void stand_in_layers();
  // A symmetry layer's point stands for its image; one that joins no flow is detached.
  bool joins(Index j) const { return sys_.image[j] >= 0 || (sys_.image[j] == -1 && f_.has_fracture[j]); }
  Index stand_in(Index j) const { return sys_.image[j] >= 0 ? sys_.image[j] : j; }
  Index unknown_of(Index j) const { return sys_.unknown[stand_in(j)]; }
  double conductance(Index i, Index j, Index b) const;
  void link_pairs();
  void start(Eigen::VectorXd& p, Eigen::VectorXd& water_scale);
  double water(std::size_t m, double q) const;
  double capacity(std::size_t m, double q) const;
  double pressure_of(const Eigen::VectorXd& q, Index j) const {
    return unknown_of(j) >= 0 ? q[unknown_of(j)] : f_.fracture_pressure[j];
  }
  void residual(const Eigen::VectorXd& q, Eigen::VectorXd& r) const;
  template <class Visit>
  void each_entry(Visit&& visit) const;
  void prepare_pattern();
  void factorize_jacobian(const Eigen::VectorXd& q);
  void store(const Eigen::VectorXd& p);

  static constexpr Index detached = -2;
  const FluidSpec& spec_;
  const SolidMesh<Dim>& mesh_;
  const FluidContext<Dim>& ctx_;
  const std::vector<Index>& points_;
  const double h_;
  FractureSystem& sys_;
  FluidState<Dim>& f_;
  const bool with_sources_;
  const double exchange_factor_;  // 2 / d^2 of the exchange (14), 0 without sources
  const bool compliant_;
  const double floor_fraction_;
  Index count_ = 0;
  std::vector<double> water_start_, p_start_;
};

template <int Dim>
Index FractureStep<Dim>::number_unknowns() {
  sys_.unknown.assign(f_.pressure.size(), -1);
  Index count = 0;
  for (Index i : points_)
    if (!f_.prescribed[i]) sys_.unknown[i] = count++;
  return count;
}

// A symmetry layer's point stands for its image (§7): its pressure is the image's unknown and its
// mobility and band normaliser the image's, so that the pair (i, j') and its reflection (j, i')
// carry opposite fluxes within the step and no water crosses the symmetry plane. Whether a layer
// point joins the fracture flow is its image's: a pre-crack drawn across the face may reach further
// into the layer than its reflection does into the body, and layers never break, so the layer's own
// fracture spaces differ from the reflection of the body's; a pair (i, j') must join exactly when
// its reflection (j, i') does, or water is made or lost.
template <int Dim>
void FractureStep<Dim>::stand_in_layers() {
  sys_.image.assign(f_.pressure.size(), -1);
  for (const auto& m : mesh_.cloud.mirrors)
    sys_.image[m.point] = f_.has_fracture[m.image] && sys_.unknown[m.image] >= 0 ? m.image : detached;
}

// k_ij = V_i V_j w 2 M_ij / lambda_ij: the pair conductance of the explicit form (mobilities of the
// start of the step), with a layer point's stand-in.
template <int Dim>
double FractureStep<Dim>::conductance(Index i, Index j, Index b) const {
  const Index jj = stand_in(j);
  const auto& V = mesh_.cloud.volume;
  return fracture_pair_conductivity(V[i] * V[j], mesh_.family.influence(b), f_.fracture_mobility[i], f_.fracture_mobility[jj],
                                    f_.fracture_norm[i], f_.fracture_norm[jj]);
}

// The step's pairs: every joined neighbour of a point with an unknown, its conductance and the
// water's weight along the pair (the values the residual and the Jacobian would compute per bond).
template <int Dim>
void FractureStep<Dim>::link_pairs() {
  const auto& X = mesh_.cloud.position;
  const Family& fam = mesh_.family;
  sys_.links.clear();
  sys_.link_begin.assign(points_.size() + 1, 0);
  for (std::size_t m = 0; m < points_.size(); ++m) {
    const Index i = points_[m];
    sys_.link_begin[m] = sys_.links.size();
    if (sys_.unknown[i] < 0) continue;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      if (joins(j)) sys_.links.push_back({j, conductance(i, j, b), ctx_.water_weight.dot(X[j] - X[i])});
    }
  }
  sys_.link_begin[points_.size()] = sys_.links.size();
}

// The pressures and water contents of the step's start, and each unknown's water scale V A / h
// (its fracture space, at least the residual aperture's), which sets its tolerance.
template <int Dim>
void FractureStep<Dim>::start(Eigen::VectorXd& p, Eigen::VectorXd& water_scale) {
  const auto& V = mesh_.cloud.volume;
  water_start_.resize(points_.size());
  p_start_.resize(points_.size());
  for (std::size_t m = 0; m < points_.size(); ++m) {
    const Index i = points_[m];
    p_start_[m] = f_.fracture_pressure[i];
    water_start_[m] = compliant_ ? f_.fracture_content[i]
                                 : fracture_water(spec_, ctx_.spacing, f_.fracture_fraction[i], f_.fracture_pressure[i]);
    if (sys_.unknown[i] < 0) continue;
    p[sys_.unknown[i]] = f_.fracture_pressure[i];
    water_scale[sys_.unknown[i]] = V[i] * std::max({f_.fracture_fraction[i], floor_fraction_, 1e-12}) / h_;
  }
}

template <int Dim>
double FractureStep<Dim>::water(std::size_t m, double q) const {
  const double fraction = f_.fracture_fraction[points_[m]];
  if (!compliant_) return fracture_water(spec_, ctx_.spacing, fraction, q);
  const double predicted = std::max(fraction + f_.fracture_compliance[points_[m]] * (q - p_start_[m]), floor_fraction_);
  return predicted / fraction * fracture_water(spec_, ctx_.spacing, fraction, q);
}

template <int Dim>
double FractureStep<Dim>::capacity(std::size_t m, double q) const {
  const Index i = points_[m];
  const double fraction = f_.fracture_fraction[i];
  if (!compliant_) return fracture_capacity(spec_, ctx_.spacing, fraction, q);
  const double predicted = fraction + f_.fracture_compliance[i] * (q - p_start_[m]);
  double slope = std::max(predicted, floor_fraction_) / fraction * fracture_capacity(spec_, ctx_.spacing, fraction, q);
  if (predicted > floor_fraction_)
    slope += f_.fracture_compliance[i] * fracture_water(spec_, ctx_.spacing, fraction, q) / fraction;
  return slope;
}

template <int Dim>
void FractureStep<Dim>::residual(const Eigen::VectorXd& q, Eigen::VectorXd& r) const {
  const auto& V = mesh_.cloud.volume;
  const Index count = static_cast<Index>(points_.size());
#pragma omp parallel for schedule(static)  // each row its own: the same sums at any thread count
  for (Index k = 0; k < count; ++k) {
    const std::size_t m = static_cast<std::size_t>(k);
    const Index i = points_[m], row = sys_.unknown[i];
    if (row < 0) continue;
    double value = V[i] * (water(m, q[row]) - water_start_[m]) / h_ +
                   exchange_factor_ * f_.mobility[i] * V[i] * (q[row] - f_.pressure[i]) -
                   (with_sources_ ? V[i] * f_.fracture_source[i] : 0.0);
    for (std::size_t l = sys_.link_begin[m]; l < sys_.link_begin[m + 1]; ++l) {
      const auto& link = sys_.links[l];
      value += link.conductance * (q[row] - pressure_of(q, link.neighbor) + link.weight);
    }
    r[row] = value;
  }
}

// Visits every entry of the step's Jacobian in the order the factorisation adds to them, as
// (the point's place m in the step, link index, row, column): per point with an unknown, its links
// to unknowns, then its diagonal (link index -1).
template <int Dim>
template <class Visit>
void FractureStep<Dim>::each_entry(Visit&& visit) const {
  for (std::size_t m = 0; m < points_.size(); ++m) {
    const Index row = sys_.unknown[points_[m]];
    if (row < 0) continue;
    for (std::size_t l = sys_.link_begin[m]; l < sys_.link_begin[m + 1]; ++l)
      if (const Index column = unknown_of(sys_.links[l].neighbor); column >= 0) visit(m, static_cast<Index>(l), row, column);
    visit(m, Index{-1}, row, row);
  }
}

// The Jacobian's sparsity pattern (fixed within a step, and from step to step while the fracture
// spaces and their links are the same): made, with the LDLT's symbolic analysis, only when the
// step's points and links differ from the last one's; the factorisations write values in place.
template <int Dim>
void FractureStep<Dim>::prepare_pattern() {
  std::vector<Index>& key = sys_.next_pattern_key;  // kept between steps: no allocation per step
  key.clear();
  for (std::size_t m = 0; m < points_.size(); ++m) {  // every link, those to prescribed points too
    key.push_back(sys_.unknown[points_[m]]);
    for (std::size_t l = sys_.link_begin[m]; l < sys_.link_begin[m + 1]; ++l) key.push_back(unknown_of(sys_.links[l].neighbor));
  }
  if (key == sys_.pattern_key && sys_.matrix.rows() == count_) return;
  std::swap(key, sys_.pattern_key);
  sys_.entries.clear();
  each_entry([this](std::size_t, Index, Index row, Index column) { sys_.entries.emplace_back(row, column, 0.0); });
  Eigen::SparseMatrix<double>& a = sys_.matrix;
  a.resize(count_, count_);
  a.setFromTriplets(sys_.entries.begin(), sys_.entries.end());
  a.makeCompressed();
  sys_.link_entry.assign(sys_.links.size(), -1);
  sys_.diagonal_entry.assign(points_.size(), -1);
  each_entry([this, &a](std::size_t m, Index l, Index row, Index column) {
    const int* rows = a.innerIndexPtr();  // column-major: the rows of a column are sorted
    const auto at =
        static_cast<Index>(std::lower_bound(rows + a.outerIndexPtr()[column], rows + a.outerIndexPtr()[column + 1], row) - rows);
    (l >= 0 ? sys_.link_entry[static_cast<std::size_t>(l)] : sys_.diagonal_entry[m]) = at;
  });
  sys_.solver.analyzePattern(a);
}

// The Jacobian at q: storage slope / h + exchange on the diagonal, the pair conductances; a pair
// that meets one column twice (a layer point and its image) adds up there in the links' order.
template <int Dim>
void FractureStep<Dim>::factorize_jacobian(const Eigen::VectorXd& q) {
  const auto& V = mesh_.cloud.volume;
  double* values = sys_.matrix.valuePtr();
  std::fill(values, values + sys_.matrix.nonZeros(), 0.0);
  for (std::size_t m = 0; m < points_.size(); ++m) {
    const Index i = points_[m], row = sys_.unknown[i];
    if (row < 0) continue;
    double diagonal = V[i] * capacity(m, q[row]) / h_ + exchange_factor_ * f_.mobility[i] * V[i];
    for (std::size_t l = sys_.link_begin[m]; l < sys_.link_begin[m + 1]; ++l) {
      const double k = sys_.links[l].conductance;
      diagonal += k;
      if (sys_.link_entry[l] >= 0) values[sys_.link_entry[l]] -= k;
    }
    values[sys_.diagonal_entry[m]] += diagonal;
  }
  sys_.solver.factorize(sys_.matrix);
  if (sys_.solver.info() != Eigen::Success) throw InstabilityError("the implicit fracture-flow system could not be factorised");
  ++sys_.last_factorizations;
}

// The converged pressures and contents, the exchange and the prescribed points' inflow; a symmetry
// layer takes its image's pressure and no water.
template <int Dim>
void FractureStep<Dim>::store(const Eigen::VectorXd& p) {
  for (Index i : points_)
    if (sys_.unknown[i] >= 0) f_.fracture_pressure[i] = p[sys_.unknown[i]];
  if (compliant_)
    for (std::size_t m = 0; m < points_.size(); ++m) {
      const Index i = points_[m];
      f_.fracture_content[i] = sys_.unknown[i] >= 0
                                   ? water(m, f_.fracture_pressure[i])
                                   : fracture_water(spec_, ctx_.spacing, f_.fracture_fraction[i], f_.fracture_pressure[i]);
    }
  finish_fracture_step(mesh_, ctx_, points_, f_);
  for (const auto& m : mesh_.cloud.mirrors) {
    if (sys_.image[m.point] >= 0) f_.fracture_pressure[m.point] = f_.fracture_pressure[m.image];
    f_.fracture_boundary_inflow[m.point] = 0.0;
  }
  if (!with_sources_)
    for (Index i : points_) f_.exchange[i] = 0.0;
}

template <int Dim>
void FractureStep<Dim>::run() {
  count_ = number_unknowns();
  sys_.last_iterations = 0;
  sys_.last_factorizations = 0;
  sys_.last_evaluations = 0;
  if (count_ == 0) return finish_fracture_step(mesh_, ctx_, points_, f_);
  stand_in_layers();
  link_pairs();
  prepare_pattern();
  Eigen::VectorXd p(count_), r(count_), water_scale(count_);
  start(p, water_scale);
  // Converged when no point's water content is off by more than 1e-10 of its own fracture space,
  // or of a hundredth of the largest where its own is smaller (round-off in its flows sets a
  // floor). With 1e-9 of the largest for all, the small new spaces at the tips were so loosely
  // converged that Example 4's broken bonds at 2 ms moved by 10 % with the line search's path.
  water_scale = water_scale.cwiseMax(0.01 * water_scale.maxCoeff());
  residual(p, r);
  constexpr int max_iterations = 200;
  constexpr double tolerance = 1e-10;
  const NewtonResult result = convex_newton(
      p, r, [this](const Eigen::VectorXd& q, Eigen::VectorXd& out) { residual(q, out); },
      [this](const Eigen::VectorXd& q) { factorize_jacobian(q); },
      [this](const Eigen::VectorXd& rhs) -> Eigen::VectorXd { return sys_.solver.solve(rhs); }, water_scale, tolerance,
      max_iterations);
  if (result.residual > 1e-6)
    throw InstabilityError(
        fmt::format("the implicit fracture-flow step did not converge in {} iterations (water content "
                    "residual {:.3g} of a fracture space)",
                    max_iterations, result.residual));
  sys_.last_iterations = result.iterations;
  sys_.last_evaluations = 1 + result.evaluations;
  store(p);
}

}  // namespace

template <int Dim>
void implicit_fracture_step(const FluidSpec& spec, const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx,
                            const std::vector<Index>& points, double h, FractureSystem& system, FluidState<Dim>& f,
                            bool with_sources) {
  FractureStep<Dim>(spec, mesh, ctx, points, h, system, f, with_sources).run();
}

template void implicit_fracture_step<2>(const FluidSpec&, const SolidMesh<2>&, const FluidContext<2>&, const std::vector<Index>&,
                                        double, FractureSystem&, FluidState<2>&, bool);
template void implicit_fracture_step<3>(const FluidSpec&, const SolidMesh<3>&, const FluidContext<3>&, const std::vector<Index>&,
                                        double, FractureSystem&, FluidState<3>&, bool);

}  // namespace muppm
