#pragma once
// Output of `cgcm fit`: the coefficient table as text, as a CSV with a commented header (like
// the cgcm-analyze tables) and as one JSON object.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/fit/table2_fits.hpp"

namespace cgcm::fit {

// Coefficients whose name or group is in `only` (all when empty). Throws
// std::invalid_argument naming the unknown entry and the valid ones.
[[nodiscard]] std::vector<const CoefficientFit*> select(const FitReport& r, const std::vector<std::string>& only);

// Columns: coefficient, fitted value, 95 % CI, published, published inside CI, bins, runs,
// chi2/dof (with a '*' where se was scaled), source; then "not determined" reasons and notes.
[[nodiscard]] std::string report_text(const FitReport& r, const std::vector<const CoefficientFit*>& rows);

// CSV columns (one row per coefficient; text cells quoted):
//   name,group,equation,status,value,se,ci_low,ci_high,published,published_in_ci,bins,runs,
//   skipped_rows,dof,chi2_dof,se_scaled,source,reason,notes
void write_report_csv(const FitReport& r, const std::vector<const CoefficientFit*>& rows,
                      const std::filesystem::path& file);

[[nodiscard]] nlohmann::json report_json(const FitReport& r, const std::vector<const CoefficientFit*>& rows);

}  // namespace cgcm::fit
