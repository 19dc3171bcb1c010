// series.csv as one list of columns (docs/case-format.md, "series.csv"): each column's name, format
// and the value it reads, so that the header and the rows come from the same entries.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace muppm {

class SeriesTable {
 public:
  enum class Format { real, count };  // %.9e, or a whole number
  void column(std::string name, Format format, std::function<double()> value) {
    columns_.push_back({std::move(name), format, std::move(value)});
  }
  // A row of every column's value now.
  void record() {
    std::vector<double> row;
    row.reserve(columns_.size());
    for (const auto& c : columns_) row.push_back(c.value());
    rows_.push_back(std::move(row));
  }
  std::string csv() const;
  std::vector<std::vector<double>>& rows() { return rows_; }  // the recorded rows (checkpoint)

 private:
  struct Column {
    std::string name;
    Format format;
    std::function<double()> value;
  };
  std::vector<Column> columns_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace muppm
