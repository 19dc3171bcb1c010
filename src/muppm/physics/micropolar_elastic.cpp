// Registers the linear micropolar elastic skeleton under the name "micropolar_elastic".
#include "muppm/physics/micropolar_elastic.hpp"

#include "muppm/physics/solid_model.hpp"

namespace muppm {
namespace {

template <int Dim>
class MicropolarElasticModel final : public SolidModel<Dim> {
 public:
  explicit MicropolarElasticModel(const MaterialSpec& s) : law_{s.lambda, s.shear, s.cosserat_shear, s.cosserat_length} {}

  void stress(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0, Mat<Dim>& sigma,
              RotMat<Dim>& couple) const override {
    sigma = law_.stress<Dim>(eps, sigma0);
    couple = law_.couple<Dim>(kappa);
  }
  double energy_density(const Mat<Dim>& eps, const RotMat<Dim>& kappa, const Mat<Dim>& sigma0) const override {
    return law_.energy<Dim>(eps, kappa, sigma0);
  }
  double out_of_plane_stress(const Mat<Dim>& eps, double sigma0_zz) const override {
    return sigma0_zz + law_.lambda * eps.trace();
  }

 private:
  MicropolarElastic law_;
};

const bool registered = register_solid_model(
    "micropolar_elastic", SolidModelEntry{[](NodeReader&, MaterialSpec&) {},
                                          [](const MaterialSpec& s) { return std::make_unique<MicropolarElasticModel<2>>(s); },
                                          [](const MaterialSpec& s) { return std::make_unique<MicropolarElasticModel<3>>(s); }});

}  // namespace
}  // namespace muppm
