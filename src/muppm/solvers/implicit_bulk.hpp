// The bulk pore-pressure equation (12) as a sparse linear operator, for the backward-Euler step
// (fluid.bulk_flow: implicit, docs/formulation.md §8): the nonlocal divergence of the stabilised
// flow states (38)-(40) is linear in p once the mobilities are frozen, div q = L p + d, with a
// stencil of two horizons (the gradient (20) of each neighbour enters).
#pragma once

#include <Eigen/Sparse>
#include <memory>
#include <vector>

#include "muppm/discretization/point_cloud.hpp"
#include "muppm/fields/fluid_state.hpp"
#include "muppm/kernels/fluid_kernels.hpp"
#include "muppm/parallel/distributed_solve.hpp"
#include "muppm/solvers/fluid_numerics.hpp"

namespace muppm {

// L and d over the unknowns: point i is unknown number `unknown[i]` (-1: known, its pressure is
// given, or one of `mirrors`, which takes its image's). Row r is the divergence at the r-th
// unknown point, per unit volume, exactly as compute_bulk_rates computes it; the row of a
// prescribed unknown (a pressure face's point) is left empty for its face's condition.
template <int Dim>
void assemble_bulk_operator(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                            const FluidState<Dim>& f, const std::vector<MirrorPair>& mirrors, const std::vector<Index>& unknown,
                            Eigen::SparseMatrix<double>& operator_matrix, Eigen::VectorXd& offset);

// The rows of L p + d, merged: per row the unknowns it touches (in the order the stencil meets
// them, the same at every call), their coefficients and the constant. Kept between calls, so
// that re-assembling allocates nothing (the storage and mobilities of unsaturated water change
// every step; the stencil does not).
struct BulkRows {
  std::vector<std::vector<Index>> columns;
  std::vector<std::vector<double>> coefficients;
  std::vector<double> constant;
  std::vector<std::vector<Index>> slots;  // per thread: each unknown's place in the row being built (-1: none)
  // Per point, 1: its row is another process's (PETSc's solve reads only its own rows): left empty.
  std::vector<unsigned char> elsewhere;
};

template <int Dim>
void assemble_bulk_rows(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        const FluidState<Dim>& f, const std::vector<MirrorPair>& mirrors, const std::vector<Index>& unknown,
                        BulkRows& rows);

// The sparse system of the backward-Euler bulk step, kept between steps: its sparsity pattern and
// symbolic factorisation are made once (the stencil never changes), the values are written in
// place at every step; with saturated water (constant storage and mobility) it is factorised once
// per step length. Iterative (`iterative`): BiCGSTAB from the present pressures to a relative
// residual of `iterative_tolerance`, preconditioned by the incomplete LU of the step's matrix:
// what LU's fill makes too costly in 3-D. PETSc (`petsc`): KSP (GMRES with BoomerAMG) to the
// same tolerance over the processes, each giving its own points' rows.
struct BulkSystem {
  FluidNumerics::BulkSolver method = FluidNumerics::BulkSolver::direct;
  bool iterative() const { return method != FluidNumerics::BulkSolver::direct; }
  static constexpr double iterative_tolerance = 1e-12;
  // The incomplete LU keeps at most fill_factor x a row's entries per row, dropping those below
  // drop_tolerance x the row's norm (a row reaches two horizons: ~900 entries in 3-D at delta = 3 dx).
  static constexpr int fill_factor = 1;
  static constexpr double drop_tolerance = 1e-4;
  std::vector<Index> unknown;          // unknown number of each point, -1 if known
  std::vector<Index> points;           // the point of each unknown
  Eigen::SparseMatrix<double> matrix;  // C/h + L
  Eigen::VectorXd offset;              // d
  Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
  Eigen::BiCGSTAB<Eigen::SparseMatrix<double>, Eigen::IncompleteLUT<double>> iterative_solver;
  std::vector<int> point_process;                        // petsc: the process that owns each point (empty: one process)
  std::unique_ptr<DistributedSolve> distributed_solver;  // petsc: made with the pattern
  long solves = 0, iterations = 0, most_iterations = 0;  // the iterative solvers', for run.log
  double factorised_step = 0.0;                          // h of the factorisation (0: none)
  std::vector<double> condition_scale;                   // a face's row: its scale (storage / h), else 0
  BulkRows rows;
  std::vector<std::vector<Index>> positions;             // per row, per column of `rows`: its index in matrix's values
  std::vector<Index> diagonal_position, image_position;  // per row: (r, r) and a reflected face's (r, image), or -1
  bool pattern_ready = false;

  // A distributed run (`owner`: the process of each point; empty: one process). PETSc's solve
  // takes the rows of this process's points from this process, so only those are assembled;
  // the other solvers keep every row on every process.
  void distribute(std::vector<int> owner, int rank);
};

// One backward-Euler step of length h of (12): C (p - p^n) / h = -S_r Vdot - div q(p) + source
// - exchange / h, mobilities and storage of the start of the step; `reuse` keeps the last
// factorisation when h is unchanged.
template <int Dim>
void implicit_bulk_step(const SolidMesh<Dim>& mesh, const FlowStabilization& stab, const FluidContext<Dim>& ctx,
                        const std::vector<MirrorPair>& mirrors, double h, bool reuse, BulkSystem& sys, FluidState<Dim>& f);

}  // namespace muppm
