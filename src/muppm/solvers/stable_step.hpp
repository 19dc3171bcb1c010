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

template <int Dim>
StableStep stable_time_step(const SolidMesh<Dim>& mesh, const MaterialSpec& material, const Stabilization& stab,
                            double horizon);

}  // namespace muppm
