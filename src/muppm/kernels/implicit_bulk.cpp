#include "muppm/kernels/implicit_bulk.hpp"

#include <algorithm>
#include <utility>

#include "muppm/core/error.hpp"
#include "muppm/loads/symmetry.hpp"

namespace muppm {

namespace {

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

// One row of L p + d: coefficients on unknowns (merged later) and the constant part.
struct Row {
  std::vector<std::pair<Index, double>> terms;
  double constant = 0.0;
};

}  // namespace

template <int Dim>
void assemble_bulk_operator(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                            const FluidState<Dim>& f, const std::vector<MirrorPair>& mirrors, const std::vector<Index>& unknown,
                            Eigen::SparseMatrix<double>& operator_matrix, Eigen::VectorXd& offset) {
  const auto& X = mesh.cloud.position;
  const auto& V = mesh.cloud.volume;
  const Family& fam = mesh.family;
  const Index n = mesh.cloud.size();
  const std::vector<Owner> own = owners(n, mirrors);
  Index count = 0;
  for (Index i = 0; i < n; ++i) count = std::max(count, unknown[i] + 1);
  const double half_g = 0.5 * stab.G;
  std::vector<Row> rows(count);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    if (unknown[i] < 0 || f.prescribed[i]) continue;  // a prescribed unknown's row is its face's condition
    Row& row = rows[unknown[i]];
    auto add_pressure = [&](Index k, double coef) {  // coef x p_k
      const Index o = own[k].point;
      if (unknown[o] >= 0)
        row.terms.emplace_back(unknown[o], coef);
      else
        row.constant += coef * f.pressure[o];
    };
    auto add_gradient = [&](Index k, const Vec<Dim>& u) {  // u . grad Phi_k, (20) expanded
      Index o = own[k].point;
      Vec<Dim> v = reflect<Dim>(u, own[k].axes);  // u . R g_o = (R u) . g_o
      if (f.pressure_image[o] >= 0) {             // a reflected pressure face's point: g_o = -R (g_image + w) - w
        const Vec<Dim> rv = reflect<Dim>(v, f.image_axes[o]);
        row.constant -= rv.dot(ctx.water_weight) + v.dot(ctx.water_weight);
        v = -rv;
        o = f.pressure_image[o];
      }
      const Vec<Dim> su = f.shape_inv[o] * v;
      for (Index b = fam.begin(o); b < fam.end(o); ++b) {
        const Index m = fam.neighbor[b];
        const Vec<Dim> xi = X[m] - X[o];
        const double c = fam.influence[b] * V[m] * su.dot(xi);
        add_pressure(m, c);
        add_pressure(o, -c);
        row.constant -= c * ctx.water_weight.dot(xi);
      }
    };
    // (38)-(40) as compute_bulk_rates evaluates them, with q = -M grad Phi, sorted by what they
    // multiply: grad Phi_i, grad Phi_j and Phi_j - Phi_i.
    const double c_i = stab.factor * f.mobility[i];
    for (Index b = fam.begin(i); b < fam.end(i); ++b) {
      const Index j = fam.neighbor[b];
      const Vec<Dim> xi = X[j] - X[i];
      const double w = fam.influence[b];
      const double c_j = stab.factor * f.mobility[j];
      const double spring = half_g * w / xi.norm();
      const double flux_mobility_j =
          f.mobility[own[j].point];  // a mirror's flux is its image's, reflected (a reflected face's point's own)
      add_gradient(i, V[j] * (-w * f.mobility[i] * (f.shape_inv[i] * xi) + spring * c_i * xi));
      add_gradient(j, V[j] * (-w * flux_mobility_j * (f.shape_inv[j] * xi) + spring * c_j * xi));
      const double potential = -V[j] * spring * (c_i + c_j);
      add_pressure(j, potential);
      add_pressure(i, -potential);
      row.constant -= potential * ctx.water_weight.dot(xi);
    }
  }
  std::vector<Eigen::Triplet<double>> triplets;
  offset.resize(count);
  for (Index r = 0; r < count; ++r) {
    for (const auto& [col, coef] : rows[r].terms) triplets.emplace_back(r, col, coef);
    offset[r] = rows[r].constant;
  }
  operator_matrix.resize(count, count);
  operator_matrix.setFromTriplets(triplets.begin(), triplets.end());  // sums the duplicates
}

template <int Dim>
void implicit_bulk_step(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        const std::vector<MirrorPair>& mirrors, double h, bool reuse, BulkSystem& sys, FluidState<Dim>& f) {
  const Index n = mesh.cloud.size();
  if (!(reuse && sys.factorised_step == h && static_cast<Index>(sys.unknown.size()) == n)) {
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
    Eigen::SparseMatrix<double> divergence;
    assemble_bulk_operator(mesh, stab, ctx, f, mirrors, sys.unknown, divergence, sys.offset);
    Eigen::SparseMatrix<double> storage(divergence.rows(), divergence.cols());
    std::vector<Eigen::Triplet<double>> diagonal;
    sys.condition_scale.assign(sys.points.size(), 0.0);
    for (std::size_t r = 0; r < sys.points.size(); ++r) {
      const Index i = sys.points[r];
      if (!f.prescribed[i]) {
        diagonal.emplace_back(r, r, f.storage[i] / h);
        continue;
      }
      sys.condition_scale[r] = (f.storage[i] > 0.0 ? f.storage[i] : 1.0) / h;  // incompressible and saturated: no storage
      diagonal.emplace_back(r, r, sys.condition_scale[r]);
      if (f.pressure_image[i] >= 0) diagonal.emplace_back(r, sys.unknown[f.pressure_image[i]], sys.condition_scale[r]);
    }
    storage.setFromTriplets(diagonal.begin(), diagonal.end());
    sys.matrix = storage + divergence;
    sys.solver.analyzePattern(sys.matrix);
    sys.solver.factorize(sys.matrix);
    if (sys.solver.info() != Eigen::Success) throw InstabilityError("the implicit bulk-flow system could not be factorised");
    sys.factorised_step = h;
  }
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
  const Eigen::VectorXd p = sys.solver.solve(rhs);
  for (std::size_t r = 0; r < sys.points.size(); ++r) f.pressure[sys.points[r]] = p[r];
}

template void assemble_bulk_operator<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&,
                                        const FluidState<2>&, const std::vector<MirrorPair>&, const std::vector<Index>&,
                                        Eigen::SparseMatrix<double>&, Eigen::VectorXd&);
template void assemble_bulk_operator<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&,
                                        const FluidState<3>&, const std::vector<MirrorPair>&, const std::vector<Index>&,
                                        Eigen::SparseMatrix<double>&, Eigen::VectorXd&);
template void implicit_bulk_step<2>(const SolidMesh<2>&, const FlowStabilization&, const FluidContext<2>&,
                                    const std::vector<MirrorPair>&, double, bool, BulkSystem&, FluidState<2>&);
template void implicit_bulk_step<3>(const SolidMesh<3>&, const FlowStabilization&, const FluidContext<3>&,
                                    const std::vector<MirrorPair>&, double, bool, BulkSystem&, FluidState<3>&);

}  // namespace muppm
