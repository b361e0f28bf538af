#pragma once
// CSV tables: '#' comment lines (what, how), then one header line "name [unit],...",
// then rows. Values are written with 6 significant digits (%.6g).
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgcm::accuracy {

class CsvTable {
 public:
  CsvTable(const std::filesystem::path& file, const std::vector<std::string>& comments,
           const std::vector<std::string>& columns)
      : n_columns_(columns.size()) {
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    f_ = std::fopen(file.string().c_str(), "w");
    if (f_ == nullptr) throw std::runtime_error("cannot write " + file.string());
    for (const auto& c : comments) std::fprintf(f_, "# %s\n", c.c_str());
    for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(f_, "%s%s", i ? "," : "", columns[i].c_str());
    std::fprintf(f_, "\n");
  }
  CsvTable(const CsvTable&) = delete;
  CsvTable& operator=(const CsvTable&) = delete;
  ~CsvTable() {
    if (f_ != nullptr) std::fclose(f_);
  }
  void row(const std::vector<double>& values) {
    if (values.size() != n_columns_) throw std::logic_error("CsvTable::row: wrong number of values");
    for (std::size_t i = 0; i < values.size(); ++i) std::fprintf(f_, "%s%.6g", i ? "," : "", values[i]);
    std::fprintf(f_, "\n");
    std::fflush(f_);
  }

 private:
  std::FILE* f_ = nullptr;
  std::size_t n_columns_;
};

}  // namespace cgcm::accuracy
