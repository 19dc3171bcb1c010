#include "muppm/io/series_table.hpp"

#include <fmt/format.h>

namespace muppm {

std::string SeriesTable::csv() const {
  std::string text;
  for (std::size_t k = 0; k < columns_.size(); ++k) text += (k > 0 ? "," : "") + columns_[k].name;
  text += "\n";
  for (const auto& row : rows_) {
    for (std::size_t k = 0; k < row.size(); ++k) {
      if (k > 0) text += ",";
      text += columns_[k].format == Format::count ? fmt::format("{:.0f}", row[k]) : fmt::format("{:.9e}", row[k]);
    }
    text += "\n";
  }
  return text;
}

}  // namespace muppm
