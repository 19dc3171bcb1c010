// VTK XML UnstructuredGrid (.vtu, appended raw binary) with one vertex cell per point; the
// parallel file (.pvtu) that joins a distributed run's pieces, one a process; and the ParaView
// collection (.pvd) that lists the snapshots in time.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "muppm/core/types.hpp"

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

// The points of one snapshot (or of one process's piece of it) and their arrays.
struct PointData {
  std::vector<double> positions;  // points x 3 (2-D points carry z = 0)
  std::vector<PointArray> reals;
  std::vector<PointIntArray> ints;

  std::size_t size() const { return positions.size() / 3; }
  // The rows `points` (indices into this data, in their order) of every array.
  PointData rows(const std::vector<Index>& points) const;
};

std::string vtu_document(const PointData& data);

// The .pvtu of a snapshot whose pieces (file names relative to the .pvtu's folder) each hold
// some of the points with `layout`'s arrays (their names and components; the values are not read).
std::string pvtu_document(const PointData& layout, const std::vector<std::string>& pieces);

std::string pvd_document(const std::vector<std::pair<double, std::string>>& snapshots);

}  // namespace muppm
