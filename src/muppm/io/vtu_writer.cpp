#include "muppm/io/vtu_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <type_traits>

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

PointData PointData::rows(const std::vector<Index>& points) const {
  const auto pick = [&](const auto& values, std::size_t width) {
    std::remove_cvref_t<decltype(values)> picked(points.size() * width);
    for (std::size_t k = 0; k < points.size(); ++k)
      std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(points[k] * width), width,
                  picked.begin() + static_cast<std::ptrdiff_t>(k * width));
    return picked;
  };
  PointData out{pick(positions, 3), {}, {}};
  for (const auto& a : reals) out.reals.push_back({a.name, a.components, pick(a.values, static_cast<std::size_t>(a.components))});
  for (const auto& a : ints) out.ints.push_back({a.name, pick(a.values, 1)});
  return out;
}

std::string vtu_document(const PointData& points) {
  const std::vector<double>& positions = points.positions;
  const std::vector<PointArray>& arrays = points.reals;
  const std::vector<PointIntArray>& int_arrays = points.ints;
  const std::size_t n = points.size();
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

std::string pvtu_document(const PointData& layout, const std::vector<std::string>& pieces) {
  std::string xml = "<?xml version=\"1.0\"?>\n";
  xml += "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  xml += "<PUnstructuredGrid GhostLevel=\"0\">\n<PPointData>\n";
  for (const auto& a : layout.reals)
    xml += fmt::format("<PDataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\"/>\n", a.name, a.components);
  for (const auto& a : layout.ints)
    xml += fmt::format("<PDataArray type=\"Int32\" Name=\"{}\" NumberOfComponents=\"1\"/>\n", a.name);
  xml += "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n<PCells>\n";
  xml += "<PDataArray type=\"Int64\" Name=\"connectivity\"/>\n<PDataArray type=\"Int64\" Name=\"offsets\"/>\n";
  xml += "<PDataArray type=\"UInt8\" Name=\"types\"/>\n</PCells>\n";
  for (const auto& piece : pieces) xml += fmt::format("<Piece Source=\"{}\"/>\n", piece);
  xml += "</PUnstructuredGrid>\n</VTKFile>\n";
  return xml;
}

std::string pvd_document(const std::vector<std::pair<double, std::string>>& snapshots) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : snapshots) xml += fmt::format("<DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", t, file);
  xml += "</Collection>\n</VTKFile>\n";
  return xml;
}

}  // namespace muppm
