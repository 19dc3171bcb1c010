// The implicit step of the fracture spaces (13) (formulation.md §8): one backward-Euler step of
// length h at the listed points, Newton iterations on the water content with an exact line search
// (core/newton.hpp) to convergence, so the step conserves water; mobilities and band normalisers of
// the start of the step, the bulk pressure held and the exchange (14) implicit; prescribed points
// keep their pressure. Sets p_f, the exchange rate over the step (`exchange`) and the inflow at
// prescribed points. Reuses the system's solver between calls. With `spec.crack_compliance` the
// fracture spaces also store water in their compliance (`fracture_compliance`) and keep their
// content in `fracture_content`. `with_sources` false: no injection and no exchange, the fracture
// water only redistributes (the relaxation pseudo-steps of the quasi-static solid).
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <vector>

#include "muppm/kernels/fluid_kernels.hpp"

namespace muppm {

struct FractureSystem {
  // A step's fracture pairs (fixed within it): the neighbour, k_ij and rho_w g . xi, per point
  // of the step in order (`link_begin`); the residual and the Jacobian read these, not the families.
  struct Link {
    Index neighbor;
    double conductance, weight;
  };
  std::vector<Link> links;
  std::vector<std::size_t> link_begin;
  // The Jacobian's sparsity pattern, kept while the step's structure is the same: as its key, per
  // point of the step its unknown and its links' columns (-1: not an unknown), and the next
  // step's, being compared; where each link's conductance and each point's diagonal go among the
  // matrix's values (-1: a link to a prescribed point); the triplets that made it.
  std::vector<Index> pattern_key, next_pattern_key, link_entry, diagonal_entry;
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<Index> unknown;  // point -> unknown, -1 when the point is not one
  std::vector<Index> image;    // symmetry-layer point -> the body point it stands for, else -1
  Eigen::SparseMatrix<double> matrix;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  int last_iterations = 0;      // Newton iterations of the last step
  int last_factorizations = 0;  // of which refactorised the Jacobian
  int last_evaluations = 0;     // residuals of the last step, its line searches' included
};

template <int Dim>
void implicit_fracture_step(const FluidSpec& spec, const SolidMesh<Dim>& mesh, const FluidContext<Dim>& ctx,
                            const std::vector<Index>& points, double h, FractureSystem& system, FluidState<Dim>& f,
                            bool with_sources = true);

}  // namespace muppm
