#include "muppm/solvers/skeleton.hpp"

#include <algorithm>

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
void Skeleton<Dim>::set_mirrors(Index points, const std::vector<MirrorPair>& mirrors) {
  std::vector<unsigned char> kind(points, 0);  // 1 a mirror, 2 a fixed one
  for (const auto& m : mirrors)
    kind[m.point] = std::none_of(m.plane.begin(), m.plane.end(), [](const TimeFunction* f) { return f != nullptr; }) ? 2 : 1;
  is_mirror_.assign(points, 0);
  for (const auto& m : mirrors) is_mirror_[m.point] = 1;
  mirror_of_mirror_ = std::any_of(mirrors.begin(), mirrors.end(), [&](const MirrorPair& m) { return is_mirror_[m.image] != 0; });
  unmirrored_.clear();
  forced_.clear();
  for (Index i = 0; i < points; ++i) {
    if (kind[i] == 0) unmirrored_.push_back(i);
    if (kind[i] != 2) forced_.push_back(i);
  }
  choose_pass_points();
}

template <int Dim>
void Skeleton<Dim>::distribute(const PointExchange* exchange, bool strain_read_everywhere) {
  exchange_ = exchange;
  strain_read_everywhere_ = strain_read_everywhere;
  choose_pass_points();
}

template <int Dim>
void Skeleton<Dim>::choose_pass_points() {
  unmirrored_here_ = exchange_ ? exchange_->mine(unmirrored_) : unmirrored_;
  forced_here_ = exchange_ ? exchange_->mine(forced_) : forced_;
  if (exchange_ && !is_mirror_.empty()) mirror_ghosts_ = exchange_->ghosts_among(is_mirror_);
}

template <int Dim>
void Skeleton<Dim>::deform(const SolidMesh<Dim>& mesh, const std::vector<MirrorPair>& mirrors, SolidState<Dim>& s,
                           bool whole) const {
  // A mirror's deformation is copied from its image after the pass (its own family is cut at the
  // layer's outer rows): the pass leaves its points alone.
  const std::vector<Index>* read = exchange_ ? &exchange_->local() : nullptr;
  compute_deformation(mesh, stab_, s, &unmirrored_here_, read);
  partial_ = exchange_ && !whole && !strain_read_everywhere_ && !mirror_of_mirror_ && history_count() == 0;
  if (partial_) {
    compute_stresses(*model_, s, &unmirrored_here_);
    share_force_inputs(s, nullptr);
    if (mirrors.empty()) return;
    // This process's mirrors copy their images (its points or ghosts; the others' copies are
    // stale and not read), then the ghost mirrors take their owners' copies.
    mirror_solid_state(mirrors, s);
    share_force_inputs(s, &mirror_ghosts_);
    return;
  }
  if (exchange_) {
    exchange_->share(s.strain), exchange_->share(s.wryness);
    exchange_->share(s.stab_stress), exchange_->share(s.stab_couple);
  }
  compute_stresses(*model_, s);
  mirror_solid_state(mirrors, s);
}

// What the force pass reads of a neighbour (solid_kernels.cpp, ForceRecord), at the ghosts.
template <int Dim>
void Skeleton<Dim>::share_force_inputs(SolidState<Dim>& s, const GhostLists* lists) const {
  exchange_->share_ghosts(s.strain, lists), exchange_->share_ghosts(s.wryness, lists);
  exchange_->share_ghosts(s.stress_shape, lists), exchange_->share_ghosts(s.couple_shape, lists);
}

// The owners' values are those a whole deform makes everywhere: the same law on the same strain;
// the mirrors then copy their images' as a whole deform does.
template <int Dim>
void Skeleton<Dim>::complete(SolidState<Dim>& s, const std::vector<MirrorPair>& mirrors) const {
  if (!partial_) return;
  exchange_->share(s.strain), exchange_->share(s.wryness);
  exchange_->share(s.stab_stress), exchange_->share(s.stab_couple);
  exchange_->share(s.stress), exchange_->share(s.couple_stress);
  exchange_->share(s.stress_shape), exchange_->share(s.couple_shape);
  mirror_solid_state(mirrors, s);
  partial_ = false;
}

template <int Dim>
void Skeleton<Dim>::add_forces(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, bool with_energy,
                               const BondWorkStep<Dim>* work_step) const {
  // With the bond work every point's forces are made (a fixed mirror's bonds have work too).
  const std::vector<Index>* all_here = exchange_ ? &exchange_->owned() : nullptr;
  compute_internal_forces(mesh, stab_, s, with_energy, work_step, sums_, work_step ? all_here : &forced_here_,
                          exchange_ ? &exchange_->local() : nullptr);
  // (50) at the points whose forces the process makes, from their own bonds (a process may hold
  // its own points' families only).
  if (contact_) add_crack_contact(mesh, contact_micromodulus_, s, with_energy, all_here);
  if (exchange_) {
    exchange_->share(s.force), exchange_->share(s.moment);
    if (with_energy) exchange_->share(s.energy_density);  // the bond work stays each process's (BondFailure::advance)
  }
  if (with_energy) store_energy_density(s);
}

template <int Dim>
void Skeleton<Dim>::store_energy_density(SolidState<Dim>& s) const {
  const Index n = static_cast<Index>(s.energy_density.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i)
    if (s.shape_ok[i]) s.energy_density[i] += model_->energy_density(s.strain[i], s.wryness[i], s.initial_stress_at(i));
}

template class Skeleton<2>;
template class Skeleton<3>;

}  // namespace muppm
