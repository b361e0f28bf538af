#include "figures/fit/report.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

namespace cgcm::fit {

std::vector<const CoefficientFit*> select(const FitReport& r, const std::vector<std::string>& only) {
  const auto names = coefficient_names();
  const auto& groups = fit_groups();
  for (const auto& o : only) {
    if (std::find(names.begin(), names.end(), o) == names.end() &&
        std::find(groups.begin(), groups.end(), o) == groups.end()) {
      std::string valid;
      for (const auto& g : groups) valid += (valid.empty() ? "" : ", ") + g;
      for (const auto& n : names) valid += ", " + n;
      throw std::invalid_argument(fmt::format("--only: unknown fit or coefficient '{}' (valid: {})", o, valid));
    }
  }
  std::vector<const CoefficientFit*> out;
  for (const auto& c : r.coefficients) {
    if (only.empty() || std::find(only.begin(), only.end(), c.name) != only.end() ||
        std::find(only.begin(), only.end(), c.group) != only.end()) {
      out.push_back(&c);
    }
  }
  return out;
}

namespace {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : std::string("-"); }

// The index by its file name and profile, not its path: a report must not change with where the
// profile folder sits.
std::string header_line(const FitReport& r) {
  return fmt::format("index {} (profile {}); mesh {:g} d; {} non-cohesive and {} cohesive runs; {:g} % confidence "
                     "intervals (Student t with the fit's dof)",
                     r.index_file.filename().string(), r.profile, r.mesh_d, r.runs_non_cohesive, r.runs_cohesive,
                     100.0 * r.level);
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"') q += '"';
    q += ch;
  }
  return q + "\"";
}

std::string csv_num(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.10g}", v);
}

}  // namespace

std::string report_text(const FitReport& r, const std::vector<const CoefficientFit*>& rows) {
  std::string s = "cgcm fit: Table 2 coefficients re-derived from binned data (Gu et al. 2019)\n" + header_line(r) + "\n\n";
  s += fmt::format("{:<14} {:<12} {:>11} {:>25} {:>10} {:>6} {:>5} {:>4} {:>9}  {}\n", "coefficient", "group", "fitted",
                   fmt::format("{:g} % CI", 100.0 * r.level), "published", "in CI", "bins", "runs", "chi2/dof",
                   "data source");
  bool any_scaled = false;
  for (const CoefficientFit* c : rows) {
    if (c->determined) {
      any_scaled = any_scaled || c->se_scaled;
      s += fmt::format("{:<14} {:<12} {:>11} {:>25} {:>10} {:>6} {:>5} {:>4} {:>9}  {}\n", c->name, c->group,
                       num(c->value), fmt::format("[{}, {}]", num(c->ci_low), num(c->ci_high)), num(c->published),
                       c->published_inside_ci() ? (c->unconstrained() ? "(yes)" : "yes") : "NO", c->bins, c->runs,
                       num(c->chi2_dof) + (c->se_scaled ? "*" : ""), c->source);
    } else {
      s += fmt::format("{:<14} {:<12} {:>11} {:>25} {:>10} {:>6} {:>5} {:>4} {:>9}  {}\n", c->name, c->group,
                       "not det.", "-", num(c->published), "-", c->bins, c->runs, num(c->chi2_dof), c->source);
    }
  }
  if (any_scaled) s += "\n* chi2/dof > 1: standard errors and intervals scaled by sqrt(chi2/dof)\n";
  bool any_free = false;
  for (const CoefficientFit* c : rows) any_free = any_free || (c->determined && c->unconstrained());
  if (any_free) {
    s += "(yes): the interval is wider than the value itself: the data do not constrain this coefficient, so "
         "containing the published value says nothing\n";
  }
  bool header = false;
  for (const CoefficientFit* c : rows) {
    if (c->determined) continue;
    if (!header) s += "\nnot determined:\n";
    header = true;
    s += fmt::format("  {}: {}\n", c->name, c->reason);
  }
  s += "\nnotes:\n";
  for (const CoefficientFit* c : rows) s += fmt::format("  {} ({}): {}\n", c->name, c->equation, c->notes);
  for (const auto& n : r.notes) s += "  " + n + "\n";
  return s;
}

void write_report_csv(const FitReport& r, const std::vector<const CoefficientFit*>& rows, const std::filesystem::path& file) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream os(file);
  if (!os) throw std::runtime_error("cannot write " + file.string());
  os << "# cgcm fit: Table 2 coefficients re-derived from binned data (Gu et al. 2019)\n";
  os << "# " << header_line(r) << "\n";
  os << "# se: from (J^T W J)^-1, W = 1/se^2 of the tables, scaled by sqrt(chi2/dof) where se_scaled = 1; "
        "status 'not determined' rows carry the reason and value nan\n";
  for (const auto& n : r.notes) os << "# " << n << "\n";
  os << "# units: 1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1\n";
  os << "name,group,equation,status,value,se,ci_low,ci_high,published,published_in_ci,bins,runs,skipped_rows,dof,"
        "chi2_dof,se_scaled,source,reason,notes,constrained\n";
  for (const CoefficientFit* c : rows) {
    os << csv_cell(c->name) << ',' << csv_cell(c->group) << ',' << csv_cell(c->equation) << ','
       << (c->determined ? "fitted" : "not determined") << ',' << csv_num(c->value) << ',' << csv_num(c->se) << ','
       << csv_num(c->ci_low) << ',' << csv_num(c->ci_high) << ',' << csv_num(c->published) << ','
       << (c->determined ? (c->published_inside_ci() ? "1" : "0") : "nan") << ',' << c->bins << ',' << c->runs << ','
       << c->skipped << ',' << c->dof << ',' << csv_num(c->chi2_dof) << ',' << (c->se_scaled ? 1 : 0) << ','
       << csv_cell(c->source) << ',' << csv_cell(c->reason) << ',' << csv_cell(c->notes) << ','
       << (c->determined ? (c->unconstrained() ? "0" : "1") : "nan") << '\n';
  }
  if (!os) throw std::runtime_error("error writing " + file.string());
}

nlohmann::json report_json(const FitReport& r, const std::vector<const CoefficientFit*>& rows) {
  auto jnum = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["index"] = r.index_file.filename().string();
  j["profile"] = r.profile;
  j["mesh_d"] = r.mesh_d;
  j["level"] = r.level;
  j["runs"] = {{"non_cohesive", r.runs_non_cohesive}, {"cohesive", r.runs_cohesive}};
  j["notes"] = r.notes;
  j["coefficients"] = nlohmann::json::array();
  for (const CoefficientFit* c : rows) {
    nlohmann::json o{{"name", c->name},
                     {"group", c->group},
                     {"equation", c->equation},
                     {"determined", c->determined},
                     {"value", jnum(c->value)},
                     {"constrained", c->determined && !c->unconstrained()},
                     {"se", jnum(c->se)},
                     {"ci", {jnum(c->ci_low), jnum(c->ci_high)}},
                     {"published", jnum(c->published)},
                     {"published_in_ci", c->determined ? nlohmann::json(c->published_inside_ci()) : nlohmann::json(nullptr)},
                     {"bins", c->bins},
                     {"runs", c->runs},
                     {"skipped_rows", c->skipped},
                     {"dof", c->dof},
                     {"chi2_dof", jnum(c->chi2_dof)},
                     {"se_scaled", c->se_scaled},
                     {"source", c->source},
                     {"notes", c->notes}};
    if (!c->determined) o["reason"] = c->reason;
    j["coefficients"].push_back(std::move(o));
  }
  return j;
}

}  // namespace cgcm::fit
