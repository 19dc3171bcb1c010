// How the water's equations are stepped (formulation.md §8), apart from what the water is
// (physics/pore_water.hpp, FluidSpec): the order of the fractional step, implicit or explicit
// bulk and fracture flow, the implicit bulk step's linear solver, the explicit steps' safety
// factor. Case keys fluid.order, fluid.fracture_flow, fluid.bulk_flow, fluid.bulk_solver,
// fluid.safety.
#pragma once

namespace muppm {

struct FluidNumerics {
  bool fluid_first = false;       // order of the fractional step
  bool fracture_implicit = true;  // backward Euler for the fracture spaces (else explicit, sub-cycled)
  bool bulk_implicit = false;     // backward Euler for the bulk pressure (else explicit, sub-cycled)
  // The implicit bulk step's solver: sparse LU (exact, its fill grows fast in 3-D), BiCGSTAB
  // with the incomplete LU of each step's matrix (docs/performance.md), or PETSc's KSP over the
  // processes (parallel/distributed_solve.hpp).
  enum class BulkSolver { direct, iterative, petsc };
  BulkSolver bulk_solver = BulkSolver::direct;
  double safety = 0.5;  // factor on the fluid's explicit stable step
};

}  // namespace muppm
