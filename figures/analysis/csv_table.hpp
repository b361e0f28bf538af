#pragma once
// CSV tables with a self-describing header:
//   # <title>
//   # <meta line>...            (source runs with their snapshot counts, mesh, options)
//   # units: <unit>,<unit>,...  (one per column, "1" for dimensionless)
//   <name>,<name>,...
//   <row>...                    (%.10g; NaN as "nan")
#include <cstddef>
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

  // Index of the column `name`; throws std::out_of_range naming the table and the columns.
  [[nodiscard]] std::size_t column(const std::string& name) const;
  [[nodiscard]] bool has_column(const std::string& name) const noexcept;
  // All values of column `name` (row order).
  [[nodiscard]] std::vector<double> values(const std::string& name) const;
};

// Reads a table written by CsvTable::write ("nan", "inf" and "-inf" allowed). Throws
// std::runtime_error naming the file and line for a missing file, a missing header, a row of
// the wrong length or a cell that is not a number.
[[nodiscard]] CsvTable read_csv_table(const std::filesystem::path& file);

}  // namespace cgcm::analysis
