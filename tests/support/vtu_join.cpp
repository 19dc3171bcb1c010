// vtu_join IN OUT: the snapshot IN (one .vtu, or a distributed run's .pvtu and its pieces) as one
// .vtu of muppm's writer, its points in point_id order. The distributed-run tests compare a run's
// snapshots with the one-process run's by joining both (tests/mpi/compare_runs.sh): the same
// bytes out means every point carries the same position and fields, bit for bit.
// Reads only what muppm writes (appended raw data, UInt64 headers); anything else is an error.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "muppm/io/atomic_file.hpp"
#include "muppm/io/vtu_writer.hpp"

namespace {

using muppm::Index;
using muppm::PointData;

std::string read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The value of attribute `key` in the XML tag `tag` ("" if it has none).
std::string attribute(const std::string& tag, const std::string& key) {
  const std::string start = " " + key + "=\"";
  const auto at = tag.find(start);
  if (at == std::string::npos) return "";
  const auto from = at + start.size();
  return tag.substr(from, tag.find('"', from) - from);
}

// The lines of the XML part (before the appended data).
std::vector<std::string> tags(const std::string& xml) {
  std::vector<std::string> lines;
  std::istringstream in(xml);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

template <class T>
std::vector<T> block(const std::string& appended, const std::string& offset) {
  const std::size_t at = std::stoull(offset);
  std::uint64_t bytes = 0;
  if (at + sizeof(bytes) > appended.size()) throw std::runtime_error("an offset past the appended data");
  std::memcpy(&bytes, appended.data() + at, sizeof(bytes));
  if (at + sizeof(bytes) + bytes > appended.size() || bytes % sizeof(T) != 0)
    throw std::runtime_error("a block past the appended data");
  std::vector<T> values(bytes / sizeof(T));
  std::memcpy(values.data(), appended.data() + at + sizeof(bytes), bytes);
  return values;
}

PointData read_vtu(const std::filesystem::path& path) {
  const std::string text = read_whole(path);
  const std::string marker = "<AppendedData encoding=\"raw\">\n_";
  const auto data_at = text.find(marker);
  if (data_at == std::string::npos) throw std::runtime_error(path.string() + ": no appended raw data");
  const std::string appended = text.substr(data_at + marker.size());
  PointData points;
  std::string section;
  for (const auto& tag : tags(text.substr(0, data_at))) {
    if (tag == "<PointData>" || tag == "<Points>" || tag == "<Cells>") section = tag;
    if (tag.rfind("<DataArray", 0) != 0) continue;
    const std::string type = attribute(tag, "type"), name = attribute(tag, "Name"), offset = attribute(tag, "offset");
    if (section == "<Points>") {
      points.positions = block<double>(appended, offset);
    } else if (section == "<PointData>" && type == "Float64") {
      points.reals.push_back({name, std::stoi(attribute(tag, "NumberOfComponents")), block<double>(appended, offset)});
    } else if (section == "<PointData>" && type == "Int32") {
      points.ints.push_back({name, block<int>(appended, offset)});
    } else if (section == "<PointData>") {
      throw std::runtime_error(path.string() + ": an array of type " + type);
    }
  }
  return points;
}

// Appends `piece`'s rows to `all` (the same arrays in the same order).
void append(PointData& all, const PointData& piece, const std::string& name) {
  if (all.positions.empty() && all.reals.empty() && all.ints.empty()) {
    all = piece;
    return;
  }
  if (piece.reals.size() != all.reals.size() || piece.ints.size() != all.ints.size())
    throw std::runtime_error(name + ": other arrays than the first piece's");
  all.positions.insert(all.positions.end(), piece.positions.begin(), piece.positions.end());
  for (std::size_t a = 0; a < all.reals.size(); ++a) {
    if (piece.reals[a].name != all.reals[a].name) throw std::runtime_error(name + ": array " + piece.reals[a].name);
    all.reals[a].values.insert(all.reals[a].values.end(), piece.reals[a].values.begin(), piece.reals[a].values.end());
  }
  for (std::size_t a = 0; a < all.ints.size(); ++a) {
    if (piece.ints[a].name != all.ints[a].name) throw std::runtime_error(name + ": array " + piece.ints[a].name);
    all.ints[a].values.insert(all.ints[a].values.end(), piece.ints[a].values.begin(), piece.ints[a].values.end());
  }
}

PointData read_snapshot(const std::filesystem::path& path) {
  if (path.extension() != ".pvtu") return read_vtu(path);
  PointData all;
  int pieces = 0;
  for (const auto& tag : tags(read_whole(path)))
    if (tag.rfind("<Piece ", 0) == 0) {
      const auto piece = path.parent_path() / attribute(tag, "Source");
      append(all, read_vtu(piece), piece.string());
      ++pieces;
    }
  if (pieces == 0) throw std::runtime_error(path.string() + ": no pieces");
  return all;
}

// The rows in point_id order; every id 0 ... n-1 once.
PointData in_id_order(const PointData& points) {
  const auto ids = std::find_if(points.ints.begin(), points.ints.end(), [](const auto& a) { return a.name == "point_id"; });
  if (ids == points.ints.end()) throw std::runtime_error("no point_id array");
  std::vector<Index> order(ids->values.size(), -1);
  for (std::size_t k = 0; k < ids->values.size(); ++k) {
    const int id = ids->values[k];
    if (id < 0 || static_cast<std::size_t>(id) >= order.size() || order[id] != -1)
      throw std::runtime_error("point ids are not 0 ... n-1 once each");
    order[id] = static_cast<Index>(k);
  }
  return points.rows(order);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: vtu_join IN.vtu|IN.pvtu OUT.vtu\n";
    return 2;
  }
  try {
    muppm::write_file_atomic(argv[2], muppm::vtu_document(in_id_order(read_snapshot(argv[1]))));
  } catch (const std::exception& e) {
    std::cerr << "vtu_join: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
