#include "figures/analysis/csv_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>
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

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].name == name) return c;
  }
  std::string have;
  for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c.name;
  throw std::out_of_range("table '" + title + "' has no column '" + name + "' (columns: " + have + ")");
}

bool CsvTable::has_column(const std::string& name) const noexcept {
  for (const auto& c : columns) {
    if (c.name == name) return true;
  }
  return false;
}

std::vector<double> CsvTable::values(const std::string& name) const {
  const std::size_t c = column(name);
  std::vector<double> v;
  v.reserve(rows.size());
  for (const auto& r : rows) v.push_back(r[c]);
  return v;
}

namespace {
std::vector<std::string> split_commas(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t k = line.find(',', start);
    out.emplace_back(line.substr(start, k == std::string_view::npos ? std::string_view::npos : k - start));
    if (k == std::string_view::npos) break;
    start = k + 1;
  }
  return out;
}
}  // namespace

CsvTable read_csv_table(const std::filesystem::path& file) {
  std::ifstream is(file);
  if (!is) throw std::runtime_error("cannot read " + file.string());
  CsvTable t;
  std::vector<std::string> comments;
  std::string line;
  std::size_t line_no = 0;
  bool have_names = false;
  while (std::getline(is, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (have_names) continue;
      std::string text = line.substr(line.size() > 1 && line[1] == ' ' ? 2 : 1);
      comments.push_back(std::move(text));
      continue;
    }
    if (!have_names) {
      for (auto& n : split_commas(line)) t.columns.push_back({n, ""});
      have_names = true;
      continue;
    }
    const auto cells = split_commas(line);
    if (cells.size() != t.columns.size()) {
      throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(cells.size()) +
                               " values, the header names " + std::to_string(t.columns.size()) + " columns");
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& s = cells[c];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);  // accepts nan, inf, -inf
      if (s.empty() || end != s.c_str() + s.size()) {
        throw std::runtime_error(file.string() + ":" + std::to_string(line_no) + ": column '" + t.columns[c].name +
                                 "': '" + s + "' is not a number");
      }
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (!have_names) throw std::runtime_error(file.string() + ": no header line (column names)");
  // comments: title, meta..., "units: ..."
  std::vector<std::string> units;
  for (std::size_t k = 0; k < comments.size(); ++k) {
    const std::string& c = comments[k];
    if (c.starts_with("units:")) {
      std::string u = c.substr(6);
      if (!u.empty() && u[0] == ' ') u.erase(0, 1);
      units = split_commas(u);
    } else if (k == 0) {
      t.title = c;
    } else {
      t.meta.push_back(c);
    }
  }
  if (units.size() == t.columns.size()) {
    for (std::size_t c = 0; c < units.size(); ++c) t.columns[c].unit = units[c];
  }
  return t;
}

}  // namespace cgcm::analysis
