// Pointwise skeleton constitutive models: strain and wryness in, effective stress and couple
// stress out. A model is a file that registers itself (see micropolar_elastic.cpp); the kernels
// and the time loop only see this interface.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "muppm/core/types.hpp"
#include "muppm/physics/material.hpp"

namespace muppm {

class NodeReader;  // io/node_reader.hpp: a model reads its own keys through it (the case reader calls read_extra)

template <int Dim>
class SolidModel {
 public:
  virtual ~SolidModel() = default;
  // Effective stress sigma_bar and couple stress m from strain eps and wryness kappa, with the
  // initial effective stress sigma0 (formulation.md §3).
  virtual void stress(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0, Mat<Dim>& sigma,
                      RotMat<Dim>& couple) const = 0;
  // Stored energy per unit volume whose derivatives are the stresses above.
  virtual double energy_density(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0) const = 0;
  // Out-of-plane normal stress in plane strain (2-D output only).
  virtual double out_of_plane_stress(const Mat<Dim>& eps, double sigma0_zz) const = 0;

  // Per-point history variables of a law with memory (plastic strain, damage, ...): the model
  // declares how many it keeps; each point's are stored in SolidState::history (the values
  // committed at the end of the last step) and checkpointed. The elastic model keeps none.
  virtual int history_count() const { return 0; }
  // With history: the stresses at (eps, kappa) from the committed values `history`, and the values
  // at this state in `updated` (committed when the step ends, so that a state evaluated twice in a
  // step, or a rejected one, leaves the history as it was).
  virtual void stress_with_history(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0,
                                   const double* /*history*/, double* /*updated*/, Mat<Dim>& sigma, RotMat<Dim>& couple) const {
    stress(eps, kappa, sigma0, sigma, couple);
  }
};

struct SolidModelEntry {
  // Reads the model's own keys beyond the shared elastic constants (may be empty).
  std::function<void(NodeReader&, MaterialSpec&)> read_extra;
  std::function<std::unique_ptr<SolidModel<2>>(const MaterialSpec&)> make2;
  std::function<std::unique_ptr<SolidModel<3>>(const MaterialSpec&)> make3;
};

std::map<std::string, SolidModelEntry>& solid_model_registry();
bool register_solid_model(const std::string& name, SolidModelEntry entry);

template <int Dim>
std::unique_ptr<SolidModel<Dim>> make_solid_model(const MaterialSpec& spec);

}  // namespace muppm
