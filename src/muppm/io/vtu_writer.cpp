#include "muppm/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <cstring>

namespace muppm {

namespace {

// Appended raw data: each block is a UInt64 byte count followed by the bytes.
class AppendedData {
 public:
  template <class T>
  std::uint64_t add(const T* data, std::size_t count) {
    const std::uint64_t offset = bytes_.size();
    const std::uint64_t size = count * sizeof(T);
    append(&size, sizeof(size));
    append(data, size);
    return offset;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void append(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

}  // namespace

std::string vtu_document(const std::vector<double>& positions, const std::vector<PointArray>& arrays,
                         const std::vector<PointIntArray>& int_arrays) {
  const std::size_t n = positions.size() / 3;
  AppendedData data;
  std::string xml;
  xml += "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  xml += "<UnstructuredGrid>\n";
  xml += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);
  xml += "<PointData>\n";
  for (const auto& a : arrays) {
    auto offset = data.add(a.values.data(), a.values.size());
    xml += fmt::format("<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
                       a.name, a.components, offset);
  }
  for (const auto& a : int_arrays) {
    auto offset = data.add(a.values.data(), a.values.size());
    xml += fmt::format("<DataArray type=\"Int32\" Name=\"{}\" NumberOfComponents=\"1\" format=\"appended\" offset=\"{}\"/>\n",
                       a.name, offset);
  }
  xml += "</PointData>\n<Points>\n";
  xml += fmt::format("<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"{}\"/>\n",
                     data.add(positions.data(), positions.size()));
  xml += "</Points>\n<Cells>\n";
  std::vector<std::int64_t> connectivity(n), offsets(n);
  std::vector<std::uint8_t> types(n, 1);  // VTK_VERTEX
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  xml += fmt::format("<DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n",
                     data.add(connectivity.data(), n));
  xml += fmt::format("<DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n",
                     data.add(offsets.data(), n));
  xml += fmt::format("<DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/>\n", data.add(types.data(), n));
  xml += "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
  xml += "<AppendedData encoding=\"raw\">\n_";
  xml += data.bytes();
  xml += "\n</AppendedData>\n</VTKFile>\n";
  return xml;
}

std::string pvd_document(const std::vector<std::pair<double, std::string>>& snapshots) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : snapshots) xml += fmt::format("<DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", t, file);
  xml += "</Collection>\n</VTKFile>\n";
  return xml;
}

}  // namespace muppm
