// VTK XML UnstructuredGrid (.vtu, appended raw binary) with one vertex cell per point, and the
// ParaView collection (.pvd) that lists the snapshots in time.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace muppm {

struct PointArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // points x components, row-major
};

struct PointIntArray {
  std::string name;
  std::vector<int> values;
};

// positions: points x 3 (2-D points carry z = 0).
std::string vtu_document(const std::vector<double>& positions, const std::vector<PointArray>& arrays,
                         const std::vector<PointIntArray>& int_arrays);

std::string pvd_document(const std::vector<std::pair<double, std::string>>& snapshots);

}  // namespace muppm
