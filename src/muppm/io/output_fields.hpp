// The registry of snapshot fields (docs/case-format.md, `output.fields`): every field's name, its
// components, the part of the model that owns it and so which runs have it. The case reader checks
// `output.fields` against it and the VTU snapshot writes from it (io/snapshot.cpp, where each entry
// also holds its writer).
#pragma once

#include <string>
#include <vector>

namespace muppm {

enum class FieldOwner {
  skeleton,    // every run
  fracture,    // runs with `fracture`
  pore_water,  // runs with `fluid`
  history,     // runs whose material model keeps history variables (SolidModel::history_count)
};

struct OutputFieldInfo {
  std::string name;
  FieldOwner owner;
  int components_2d, components_3d;  // per point in the VTU file; 0: the material model's history count
  int components(int dim) const { return dim == 2 ? components_2d : components_3d; }
};

const std::vector<OutputFieldInfo>& output_fields();
const OutputFieldInfo* find_output_field(const std::string& name);  // null: no such field
// The case section a field's owner needs ("fracture", "fluid", "material.model"), "" for the skeleton's.
const char* owner_section(FieldOwner owner);

}  // namespace muppm
