#include "muppm/solvers/implicit_bulk.hpp"

#include <fmt/format.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <algorithm>
#include <utility>

#include "muppm/core/error.hpp"
#include "muppm/loads/symmetry.hpp"

namespace muppm {

namespace {

#ifdef _OPENMP
int thread_count() { return omp_get_max_threads(); }
int thread_index() { return omp_get_thread_num(); }
#else
int thread_count() { return 1; }
int thread_index() { return 0; }
#endif

// A point's pressure and gradient belong to its owner: itself, or for a mirror (symmetry layer)
// the point it reflects, followed through corners; `axes` composes the reflections.
struct Owner {
  Index point;
  unsigned axes;
};

std::vector<Owner> owners(Index n, const std::vector<MirrorPair>& mirrors) {
  std::vector<Owner> own(n);
  std::vector<Index> image(n, -1);
  std::vector<unsigned> axes(n, 0u);
  for (const auto& m : mirrors) image[m.point] = m.image, axes[m.point] = m.axes;
  for (Index i = 0; i < n; ++i) {
    Owner o{i, 0u};
    for (int hops = 0; image[o.point] >= 0 && hops < 8; ++hops) o = {image[o.point], o.axes ^ axes[o.point]};
    own[i] = o;
  }
  return own;
}

// One row of the bulk operator (12) at a time: the terms merged per column, the known pressures
// (prescribed points, layers) into the row's constant.
template <int Dim>
class RowAssembly {
 public:
  RowAssembly(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx, const FluidState<Dim>& f,
              const std::vector<Owner>& own, const std::vector<Index>& unknown)
      : mesh_(mesh), stab_(stab), ctx_(ctx), f_(f), own_(own), unknown_(unknown) {}

  // (38)-(40) as compute_bulk_rates evaluates them, with q = -M grad Phi, sorted by what they
  // multiply: grad Phi_i, grad Phi_j and Phi_j - Phi_i. The same divergence in a second form: the
  // explicit rate sums it with the points' fluxes, this one needs each unknown's coefficient, and
  // one expression for both would regroup one side's products (new round-off in every coupled
  // run). ImplicitBulk.AssembledOperatorIsTheExplicitDivergence(3D) holds the two within 1e-10.
  void assemble(Index i, BulkRows& rows, std::vector<Index>& slot) {
    const auto& X = mesh_.cloud.position;
    const auto& V = mesh_.cloud.volume;
    const Family& fam = mesh_.family;
    const Index r = unknown_[i];
    columns_ = &rows.columns[r], coefficients_ = &rows.coefficients[r], constant_ = &rows.constant[r], slot_ = &slot;
    const double half_g = 0.5 * stab_.G, c_i = stab_.factor * f_.mobility[i];
    // What multiplies grad Phi_i and p_i, over all bonds: (20) expanded once, one merge into p_i.
    Vec<Dim> along_i = Vec<Dim>::Zero();
    double to_i = 0.0;
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      const double w = fam.influence(b);
      const double c_j = stab_.factor * f_.mobility[j];
      const double spring = half_g * w / xi.norm();
      const double flux_mobility_j =
          f_.mobility[own_[j].point];  // a mirror's flux is its image's, reflected (a reflected face's point's own)
      along_i += V[j] * (-w * f_.mobility[i] * (f_.shape_inv[i] * xi) + spring * c_i * xi);
      add_gradient(j, V[j] * (-w * flux_mobility_j * (f_.shape_inv[j] * xi) + spring * c_j * xi));
      const double potential = -V[j] * spring * (c_i + c_j);
      add_pressure(j, potential);
      to_i -= potential;
      *constant_ -= potential * ctx_.water_weight.dot(xi);
    }
    add_pressure(i, to_i);
    add_gradient(i, along_i);
    for (Index col : *columns_) slot[col] = -1;
  }

 private:
  // coef x p_k, merged into the row's term of p_k.
  void add_pressure(Index k, double coef) {
    const Index o = own_[k].point;
    const Index col = unknown_[o];
    auto& slot = *slot_;
    if (col < 0) {
      *constant_ += coef * f_.pressure[o];
    } else if (slot[col] < 0) {
      slot[col] = static_cast<Index>(columns_->size());
      columns_->push_back(col);
      coefficients_->push_back(coef);
    } else {
      (*coefficients_)[slot[col]] += coef;
    }
  }
  // u . grad Phi_k, (20) expanded.
  void add_gradient(Index k, const Vec<Dim>& u) {
    const auto& X = mesh_.cloud.position;
    const auto& V = mesh_.cloud.volume;
    const Family& fam = mesh_.family;
    Index o = own_[k].point;
    Vec<Dim> v = reflect<Dim>(u, own_[k].axes);  // u . R g_o = (R u) . g_o
    if (f_.pressure_image[o] >= 0) {             // a reflected pressure face's point: g_o = -R (g_image + w) - w
      const Vec<Dim> rv = reflect<Dim>(v, f_.image_axes[o]);
      *constant_ -= rv.dot(ctx_.water_weight) + v.dot(ctx_.water_weight);
      v = -rv;
      o = f_.pressure_image[o];
    }
    const Vec<Dim> su = f_.shape_inv[o] * v;
    double to_o = 0.0, weight = 0.0;  // the terms of p_o and of the water's weight, merged once
    for (Index b = fam.begin(o); b < fam.end(o); ++b) {
      const Index m = fam.neighbor[b];
      const Vec<Dim> xi = X[m] - X[o];
      const double c = fam.influence(b) * V[m] * su.dot(xi);
      add_pressure(m, c);
      to_o -= c;
      weight += c * ctx_.water_weight.dot(xi);
    }
    add_pressure(o, to_o);
    *constant_ -= weight;
  }

  const SolidMesh<Dim>& mesh_;
  const FlowStabilization& stab_;
  const FluidContext<Dim>& ctx_;
  const FluidState<Dim>& f_;
  const std::vector<Owner>& own_;
  const std::vector<Index>& unknown_;
  std::vector<Index>* columns_ = nullptr;
  std::vector<double>* coefficients_ = nullptr;
  double* constant_ = nullptr;
  std::vector<Index>* slot_ = nullptr;
};

}  // namespace

template <int Dim>
void assemble_bulk_rows(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        const FluidState<Dim>& f, const std::vector<MirrorPair>& mirrors, const std::vector<Index>& unknown,
                        BulkRows& rows) {
  const Index n = mesh.cloud.size();
  const std::vector<Owner> own = owners(n, mirrors);
  Index count = 0;
  for (Index i = 0; i < n; ++i) count = std::max(count, unknown[i] + 1);
  rows.columns.resize(count);
  rows.coefficients.resize(count);
  rows.constant.assign(count, 0.0);
  rows.slots.resize(static_cast<std::size_t>(thread_count()));
  for (auto& slot : rows.slots) slot.resize(count, -1);
#pragma omp parallel
  {
    RowAssembly<Dim> assembly(mesh, stab, ctx, f, own, unknown);
#pragma omp for schedule(static)
    for (Index i = 0; i < n; ++i) {
      if (unknown[i] < 0) continue;
      rows.columns[unknown[i]].clear();  // keeps its capacity
      rows.coefficients[unknown[i]].clear();
      if (f.prescribed[i]) continue;  // a prescribed unknown's row is its face's condition
      if (!rows.elsewhere.empty() && rows.elsewhere[i]) continue;
      assembly.assemble(i, rows, rows.slots[static_cast<std::size_t>(thread_index())]);
    }
  }
}

template <int Dim>
void assemble_bulk_operator(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                            const FluidState<Dim>& f, const std::vector<MirrorPair>& mirrors, const std::vector<Index>& unknown,
                            Eigen::SparseMatrix<double>& operator_matrix, Eigen::VectorXd& offset) {
  BulkRows rows;
  assemble_bulk_rows(mesh, stab, ctx, f, mirrors, unknown, rows);
  const Index count = static_cast<Index>(rows.constant.size());
  std::vector<Eigen::Triplet<double>> triplets;
  offset.resize(count);
  for (Index r = 0; r < count; ++r) {
    for (std::size_t k = 0; k < rows.columns[r].size(); ++k)
      triplets.emplace_back(r, rows.columns[r][k], rows.coefficients[r][k]);
    offset[r] = rows.constant[r];
  }
  operator_matrix.resize(count, count);
  operator_matrix.setFromTriplets(triplets.begin(), triplets.end());
}

namespace {

// The index of entry (row, col) in a column-major matrix's values (it must be in the pattern).
Index value_position(const Eigen::SparseMatrix<double>& m, Index row, Index col) {
  const int* inner = m.innerIndexPtr();
  const int* begin = inner + m.outerIndexPtr()[col];
  const int* end = inner + m.outerIndexPtr()[col + 1];
  return static_cast<Index>(std::lower_bound(begin, end, row) - inner);
}

// The pattern of C/h + L with the faces' condition entries, and where each of its terms goes.
void make_pattern(BulkSystem& sys, const std::vector<unsigned char>& condition, const std::vector<Index>& image) {
  const Index count = static_cast<Index>(sys.points.size());
  std::vector<Eigen::Triplet<double>> triplets;
  for (Index r = 0; r < count; ++r) {
    triplets.emplace_back(r, r, 0.0);
    if (condition[r] && image[r] >= 0) triplets.emplace_back(r, image[r], 0.0);
    for (Index col : sys.rows.columns[r]) triplets.emplace_back(r, col, 0.0);
  }
  sys.matrix.resize(count, count);
  sys.matrix.setFromTriplets(triplets.begin(), triplets.end());
  sys.positions.resize(count);
  sys.diagonal_position.assign(count, -1);
  sys.image_position.assign(count, -1);
  for (Index r = 0; r < count; ++r) {
    sys.diagonal_position[r] = value_position(sys.matrix, r, r);
    if (condition[r] && image[r] >= 0) sys.image_position[r] = value_position(sys.matrix, r, image[r]);
    sys.positions[r].clear();
    for (Index col : sys.rows.columns[r]) sys.positions[r].push_back(value_position(sys.matrix, r, col));
  }
  if (sys.method == FluidNumerics::BulkSolver::petsc) {
    std::vector<int> row_process(count, 0);
    if (!sys.point_process.empty())
      for (Index r = 0; r < count; ++r) row_process[r] = sys.point_process[sys.points[r]];
    sys.distributed_solver = std::make_unique<DistributedSolve>(sys.matrix, row_process, BulkSystem::iterative_tolerance);
  } else if (sys.iterative()) {
    sys.iterative_solver.setTolerance(BulkSystem::iterative_tolerance);
    sys.iterative_solver.preconditioner().setFillfactor(BulkSystem::fill_factor);
    sys.iterative_solver.preconditioner().setDroptol(BulkSystem::drop_tolerance);
  } else {
    sys.solver.analyzePattern(sys.matrix);
  }
  sys.pattern_ready = true;
}

// The step's matrix, numbered and factorised for step h: storage / h plus the divergence's rows;
// a pressure face's row its condition.
template <int Dim>
void factorise_bulk_system(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                           const std::vector<MirrorPair>& mirrors, double h, BulkSystem& sys, const FluidState<Dim>& f) {
  const Index n = mesh.cloud.size();
  // Unknowns: every point but the mirrors (they take their images'). A pressure face's point is
  // an unknown whose row is its face's condition, scaled as a storage row: p = p_b, or reflected
  // p + p_image = 2 p_b (§7); its value then follows the step's end, and the factorisation
  // holds while the face's value changes.
  std::vector<unsigned char> mirrored(n, 0);
  for (const auto& m : mirrors) mirrored[m.point] = 1;
  sys.unknown.assign(n, -1);
  sys.points.clear();
  for (Index i = 0; i < n; ++i)
    if (!mirrored[i]) {
      sys.unknown[i] = static_cast<Index>(sys.points.size());
      sys.points.push_back(i);
    }
  assemble_bulk_rows(mesh, stab, ctx, f, mirrors, sys.unknown, sys.rows);
  const Index count = static_cast<Index>(sys.points.size());
  std::vector<unsigned char> condition(count, 0);
  std::vector<Index> image(count, -1);
  for (Index r = 0; r < count; ++r) {
    const Index i = sys.points[r];
    condition[r] = f.prescribed[i];
    if (f.prescribed[i] && f.pressure_image[i] >= 0) image[r] = sys.unknown[f.pressure_image[i]];
  }
  if (!sys.pattern_ready) make_pattern(sys, condition, image);
  double* values = sys.matrix.valuePtr();
  std::fill(values, values + sys.matrix.nonZeros(), 0.0);
  sys.offset.resize(count);
  sys.condition_scale.assign(count, 0.0);
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < count; ++r) {  // each row's entries are its own: no two rows share a value
    const Index i = sys.points[r];
    sys.offset[r] = sys.rows.constant[r];
    for (std::size_t k = 0; k < sys.positions[r].size(); ++k) values[sys.positions[r][k]] += sys.rows.coefficients[r][k];
    if (!condition[r]) {
      values[sys.diagonal_position[r]] += f.storage[i] / h;
      continue;
    }
    sys.condition_scale[r] = (f.storage[i] > 0.0 ? f.storage[i] : 1.0) / h;  // incompressible and saturated: no storage
    values[sys.diagonal_position[r]] += sys.condition_scale[r];
    if (image[r] >= 0) values[sys.image_position[r]] += sys.condition_scale[r];
  }
  sys.factorised_step = h;
  if (sys.distributed_solver) return sys.distributed_solver->set_matrix(sys.matrix);
  if (sys.iterative()) {
    // The incomplete LU of this matrix, its ordering included: Eigen 3.4's analyzePattern alone
    // reads IncompleteLUT's status before anything sets it (UBSan: an invalid ComputationInfo).
    sys.iterative_solver.compute(sys.matrix);
    if (sys.iterative_solver.info() != Eigen::Success)
      throw InstabilityError("the implicit bulk-flow system's incomplete LU could not be made");
    return;
  }
  sys.solver.factorize(sys.matrix);
  if (sys.solver.info() != Eigen::Success) throw InstabilityError("the implicit bulk-flow system could not be factorised");
}

// The step's pressures at the unknowns: LU's solve, or BiCGSTAB from the present pressures.
template <int Dim>
Eigen::VectorXd solve_bulk_system(BulkSystem& sys, const Eigen::VectorXd& rhs, const FluidState<Dim>& f) {
  if (!sys.iterative()) return sys.solver.solve(rhs);
  Eigen::VectorXd guess(rhs.size());
  for (std::size_t r = 0; r < sys.points.size(); ++r) guess[r] = f.pressure[sys.points[r]];
  Eigen::VectorXd p;
  long its = 0;
  if (sys.distributed_solver) {
    p = sys.distributed_solver->solve(rhs, guess);
    its = sys.distributed_solver->last_iterations();
  } else {
    p = sys.iterative_solver.solveWithGuess(rhs, guess);
    its = static_cast<long>(sys.iterative_solver.iterations());
    if (sys.iterative_solver.info() != Eigen::Success)
      throw InstabilityError(
          fmt::format("the implicit bulk-flow system did not converge: BiCGSTAB stopped at relative "
                      "residual {:.3g} after {} iterations (fluid.bulk_solver: direct solves it exactly)",
                      sys.iterative_solver.error(), its));
  }
  ++sys.solves;
  sys.iterations += its;
  sys.most_iterations = std::max(sys.most_iterations, its);
  return p;
}

}  // namespace

void BulkSystem::distribute(std::vector<int> owner, int rank) {
  point_process.clear();
  rows.elsewhere.clear();
  if (method != FluidNumerics::BulkSolver::petsc || owner.empty()) return;
  point_process = std::move(owner);
  rows.elsewhere.resize(point_process.size());
  for (std::size_t i = 0; i < point_process.size(); ++i) rows.elsewhere[i] = point_process[i] != rank;
}

template <int Dim>
void implicit_bulk_step(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        const std::vector<MirrorPair>& mirrors, double h, bool reuse, BulkSystem& sys, FluidState<Dim>& f) {
  const Index n = mesh.cloud.size();
  if (!(reuse && sys.factorised_step == h && static_cast<Index>(sys.unknown.size()) == n))
    factorise_bulk_system(mesh, stab, ctx, mirrors, h, sys, f);
  Eigen::VectorXd rhs(static_cast<Index>(sys.points.size()));
  for (std::size_t r = 0; r < sys.points.size(); ++r) {
    const Index i = sys.points[r];
    if (f.prescribed[i]) {  // the face's condition at the step's end
      rhs[r] = sys.condition_scale[r] * (f.pressure_image[i] >= 0 ? 2.0 : 1.0) * f.boundary_value[i];
      continue;
    }
    rhs[r] = f.storage[i] / h * f.pressure[i] - f.saturation[i] * f.volumetric_rate[i] + f.source[i] -
             f.exchange_integral[i] / h - sys.offset[r];  // (12), the exchange as the fracture step took it
  }
  const Eigen::VectorXd p = solve_bulk_system(sys, rhs, f);
  for (std::size_t r = 0; r < sys.points.size(); ++r) f.pressure[sys.points[r]] = p[r];
}

template void assemble_bulk_operator<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&,
                                        const FluidState<2>&, const std::vector<MirrorPair>&, const std::vector<Index>&,
                                        Eigen::SparseMatrix<double>&, Eigen::VectorXd&);
template void assemble_bulk_operator<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&,
                                        const FluidState<3>&, const std::vector<MirrorPair>&, const std::vector<Index>&,
                                        Eigen::SparseMatrix<double>&, Eigen::VectorXd&);
template void assemble_bulk_rows<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&, const FluidState<2>&,
                                    const std::vector<MirrorPair>&, const std::vector<Index>&, BulkRows&);
template void assemble_bulk_rows<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&, const FluidState<3>&,
                                    const std::vector<MirrorPair>&, const std::vector<Index>&, BulkRows&);
template void implicit_bulk_step<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&,
                                    const std::vector<MirrorPair>&, double, bool, BulkSystem&, FluidState<2>&);
template void implicit_bulk_step<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&,
                                    const std::vector<MirrorPair>&, double, bool, BulkSystem&, FluidState<3>&);

}  // namespace muppm
