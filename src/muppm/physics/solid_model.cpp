#include "muppm/physics/solid_model.hpp"

#include "muppm/core/error.hpp"

namespace muppm {

std::map<std::string, SolidModelEntry>& solid_model_registry() {
  static std::map<std::string, SolidModelEntry> registry;
  return registry;
}

bool register_solid_model(const std::string& name, SolidModelEntry entry) {
  solid_model_registry()[name] = std::move(entry);
  return true;
}

template <int Dim>
std::unique_ptr<SolidModel<Dim>> make_solid_model(const MaterialSpec& spec) {
  auto it = solid_model_registry().find(spec.model);
  if (it == solid_model_registry().end()) throw Error("unknown material model '" + spec.model + "'");
  if constexpr (Dim == 2)
    return it->second.make2(spec);
  else
    return it->second.make3(spec);
}

template std::unique_ptr<SolidModel<2>> make_solid_model<2>(const MaterialSpec&);
template std::unique_ptr<SolidModel<3>> make_solid_model<3>(const MaterialSpec&);

}  // namespace muppm
