#include "figures/analysis/csv_table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace cgcm::analysis {

void CsvTable::write(const std::filesystem::path& file) const {
  for (const auto& r : rows) {
    if (r.size() != columns.size()) throw std::invalid_argument("CsvTable " + title + ": row of wrong length");
  }
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream os(file);
  if (!os) throw std::runtime_error("cannot write " + file.string());
  os << "# " << title << '\n';
  for (const auto& m : meta) os << "# " << m << '\n';
  os << "# units:";
  for (std::size_t c = 0; c < columns.size(); ++c) os << (c ? "," : " ") << columns[c].unit;
  os << '\n';
  for (std::size_t c = 0; c < columns.size(); ++c) os << (c ? "," : "") << columns[c].name;
  os << '\n';
  char buf[64];
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (std::isnan(r[c])) {
        os << (c ? "," : "") << "nan";
      } else {
        std::snprintf(buf, sizeof buf, "%.10g", r[c]);
        os << (c ? "," : "") << buf;
      }
    }
    os << '\n';
  }
  if (!os) throw std::runtime_error("error writing " + file.string());
}

}  // namespace cgcm::analysis
