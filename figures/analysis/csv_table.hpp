#pragma once
// CSV tables with a self-describing header:
//   # <title>
//   # <meta line>...            (source runs with their snapshot counts, mesh, options)
//   # units: <unit>,<unit>,...  (one per column, "1" for dimensionless)
//   <name>,<name>,...
//   <row>...                    (%.10g; NaN as "nan")
#include <filesystem>
#include <string>
#include <vector>

namespace cgcm::analysis {

struct CsvColumn {
  std::string name, unit;
};

struct CsvTable {
  std::string title;
  std::vector<std::string> meta;
  std::vector<CsvColumn> columns;
  std::vector<std::vector<double>> rows;
  // Throws std::invalid_argument for a row of the wrong length, std::runtime_error when the
  // file cannot be written.
  void write(const std::filesystem::path& file) const;
};

}  // namespace cgcm::analysis
