// The micropolar skeleton as a module (formulation.md §2, §4): its constitutive law (a SolidModel
// with the history it keeps), the stabilization micromoduli (29)-(30) and the crack faces' contact
// (50). Two passes over the state at the current positions: `deform` (the deformation, the law's
// stresses, the layers' mirrored copies), then `add_forces` (the internal forces (8), (11), the
// contact, the energy density); between them the step may set the crack pressure's reference state.
#pragma once

#include <memory>
#include <vector>

#include "muppm/fields/solid_state.hpp"
#include "muppm/kernels/solid_kernels.hpp"
#include "muppm/loads/symmetry.hpp"
#include "muppm/parallel/point_exchange.hpp"
#include "muppm/physics/material.hpp"
#include "muppm/physics/solid_model.hpp"
#include "muppm/physics/stabilization.hpp"

namespace muppm {

template <int Dim>
class Skeleton {
 public:
  // `contact`: fracture.contact, closed crack faces push apart (50). `sums`: how the force pass
  // sums the bonds (ForceSums::per_bond where bonds can break: the bond work needs it).
  Skeleton(const MaterialSpec& material, double horizon, double thickness, bool contact, ForceSums sums);

  const SolidModel<Dim>& model() const { return *model_; }
  const Stabilization& stabilization() const { return stab_; }
  int history_count() const { return model_->history_count(); }

  // The mirrors of a body of `points` points (§7), before the first pass: a mirror's deformation
  // is its image's (`deform` copies it), and a mirror whose plane does not move (a symmetry
  // layer) has no force of its own that anything reads: its motion is its image's, its energy
  // is not the body's. The passes leave them out.
  void set_mirrors(Index points, const std::vector<MirrorPair>& mirrors);
  const std::vector<Index>& unmirrored() const { return unmirrored_; }            // the points that are no mirror
  const std::vector<Index>& unmirrored_here() const { return unmirrored_here_; }  // this process's part of them
  // A distributed run (parallel/point_exchange.hpp): each pass makes its results for this
  // process's points and shares them. Null: one process. `strain_read_everywhere`: another module
  // reads every point's strain at every step (the pore water's volume change).
  void distribute(const PointExchange* exchange, bool strain_read_everywhere);
  // Deformation (17)-(19), (29), stresses by the law, copied into the mirrored layers. `whole`:
  // every process gets every point's (the step's energies read them). Else, in a distributed run
  // without history or a reader elsewhere (and no mirror whose image is a mirror), only what
  // this process's force pass reads: its points' deformation and stresses and its ghosts'
  // force-pass inputs; the other points' stay as they were until complete().
  void deform(const SolidMesh<Dim>& mesh, const std::vector<MirrorPair>& mirrors, SolidState<Dim>& s, bool whole = true) const;
  // After a deform that was not whole: every point's deformation and stresses on every process,
  // as a whole one leaves them (the checkpoint holds them). Every process calls it.
  void complete(SolidState<Dim>& s, const std::vector<MirrorPair>& mirrors) const;
  // Internal forces and moments (8), (11), with `work_step` the step's bond work (44); crack
  // contact (50); with `with_energy` the stored energy density of every point. Without the bond
  // work a symmetry layer's force and moment are zero (with it they are made: its bonds' work is).
  void add_forces(const SolidMesh<Dim>& mesh, SolidState<Dim>& s, bool with_energy,
                  const BondWorkStep<Dim>* work_step = nullptr) const;

 private:
  void store_energy_density(SolidState<Dim>& s) const;
  void share_force_inputs(SolidState<Dim>& s, const GhostLists* lists) const;
  void choose_pass_points();  // the passes' point lists, from the mirrors and the exchange's owned points

  std::unique_ptr<SolidModel<Dim>> model_;
  Stabilization stab_;
  bool contact_;
  double contact_micromodulus_;  // c of (50)
  ForceSums sums_;
  std::vector<Index> unmirrored_;  // the points whose deformation the pass makes: all but the mirrors
  std::vector<Index> forced_;      // the points whose forces the pass makes: all but the fixed mirrors
  const PointExchange* exchange_ = nullptr;
  bool strain_read_everywhere_ = false;
  mutable bool partial_ = false;          // the last deform left other processes' points out
  std::vector<unsigned char> is_mirror_;  // per point (empty: no mirrors set)
  bool mirror_of_mirror_ = false;         // a mirror's image is a mirror: deform is always whole
  GhostLists mirror_ghosts_;              // the ghosts that are mirrors
  // This process's part of unmirrored_ and forced_ (one process: the same lists).
  std::vector<Index> unmirrored_here_, forced_here_;
};

}  // namespace muppm
