// The Silling-Askari stable step of central differences, over translation and micro-rotation
// (formulation.md §8): dt_i = sqrt(2 rho / sum_j V_j C_ij) with an equivalent bond micromodulus.
#pragma once

#include "muppm/kernels/solid_kernels.hpp"
#include "muppm/physics/material.hpp"

namespace muppm {

struct StableStep {
  double translation = 0.0;  // smallest translational limit over the points (s)
  double rotation = 0.0;     // smallest rotational limit (s)
  Index translation_point = -1, rotation_point = -1;
  double value() const { return std::min(translation, rotation); }
};

// `undrained_modulus`: the stiffness S_r^2 / C the pore water adds to the skeleton when it has no
// time to drain (0 when dry), added to the translational modulus.
template <int Dim>
StableStep stable_time_step(const SolidMesh<Dim>& mesh, const MaterialSpec& material, const Stabilization& stab, double horizon,
                            double undrained_modulus = 0.0);

// The smallest limits over the processes of a distributed run, each of which made them for its
// own points (the lowest point id among equal limits, as one process finds them).
StableStep smallest_over_processes(const StableStep& mine);

}  // namespace muppm
