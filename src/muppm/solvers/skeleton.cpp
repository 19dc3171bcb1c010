#include "muppm/solvers/skeleton.hpp"

#include "muppm/kernels/fracture_kernels.hpp"
#include "muppm/physics/crack_contact.hpp"

namespace muppm {

template <int Dim>
Skeleton<Dim>::Skeleton(const MaterialSpec& material, double horizon, double thickness, bool contact, ForceSums sums)
    : model_(make_solid_model<Dim>(material)),
      stab_(stabilization_micromoduli(Dim, material, horizon, thickness)),
      contact_(contact),
      contact_micromodulus_(contact_micromodulus<Dim>(material.youngs(), horizon, thickness)),
      sums_(sums) {}

template <int Dim>
void Skeleton<Dim>::deform(const SolidMesh<Dim>& mesh, const std::vector<MirrorPair>& mirrors,
                           const std::vector<unsigned char>& mirrored, SolidState<Dim>& s) const {
  // A symmetry layer's deformation is copied from its image after the pass (its own family is cut
  // at the layer's outer rows): the pass leaves its points alone.
  compute_deformation(mesh, stab_, s, &mirrored);
  compute_stresses(*model_, s);
  mirror_solid_state(mirrors, s);
}

template <int Dim>
void Skeleton<Dim>::add_forces(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, bool with_energy,
                               const BondWorkStep<Dim>* work_step) const {
  compute_internal_forces(mesh, stab_, s, with_energy, work_step, sums_);
  if (contact_) add_crack_contact(mesh, contact_micromodulus_, s, with_energy);  // (50)
  if (with_energy) store_energy_density(s);
}

template <int Dim>
void Skeleton<Dim>::store_energy_density(SolidState<Dim>& s) const {
  const Index n = static_cast<Index>(s.energy_density.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    if (s.shape_ok[i]) s.energy_density[i] += model_->energy_density(s.strain[i], s.wryness[i], s.initial_stress[i]);
}

template class Skeleton<2>;
template class Skeleton<3>;

}  // namespace muppm
