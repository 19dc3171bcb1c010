// What the case says a load is (docs/case-format.md `boundaries`, `loads`): the faces' entries and
// the regions' loads, as loads/ and the pore water take them.
#pragma once

#include <string>
#include <vector>

#include "muppm/discretization/geometry.hpp"
#include "muppm/loads/time_function.hpp"

namespace muppm {

enum class LoadKind { traction, displacement, velocity, body_force };

struct ComponentLoad {
  LoadKind kind;
  int component;  // 0..dim-1
  TimeFunctionPtr function;
};

struct BoundarySpec {
  Face face;
  std::string region;  // the part of the face the entry covers ("": all of it)
  std::vector<ComponentLoad> loads;
  TimeFunctionPtr pressure;  // prescribed pore pressure of the layer points (Pa), or null
  TimeFunctionPtr flux;      // water flux into the body through the face (m/s), or null
  bool symmetry = false;     // the layer mirrors the body: a plane of symmetry (§7)
  // How a prescribed pressure or displacement acts (formulation.md §7): true, the layer's values
  // are the body's reflected about the face (odd about the prescribed value, second order); false,
  // the value is prescribed on the layer's points (the boundary-layer method, first order).
  bool reflected = true;
  // With pore water: whether water crosses the face (false: the layer's pore water mirrors the
  // body's, no flow, and its layer carries no pore-pressure force), and whether the layer carries
  // no skeleton (a drained face free of load: the skeleton ends at the face).
  bool permeable = true;
  bool traction_free = false;
  // Whether the layer mirrors the body about the face moved by its prescribed normal
  // displacement (a reflected roller: only the normal component prescribed; formulation.md §7).
  bool reflects_displacement() const {
    return reflected && loads.size() == 1 && loads[0].kind == LoadKind::displacement && loads[0].component == face.axis;
  }
};

// A load on the body points of a region (docs/case-format.md, `loads`): prescribed displacement or
// velocity components, a body force (N/m^3), a prescribed pore pressure.
struct RegionLoadSpec {
  std::string region = "all";
  std::vector<ComponentLoad> loads;
  TimeFunctionPtr pressure;
};

}  // namespace muppm
