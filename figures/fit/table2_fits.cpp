#include "figures/fit/table2_fits.hpp"

#include <fmt/format.h>
#include <stdexcept>

#include "figures/fit/coefficients.hpp"
#include "figures/fit/fitter.hpp"

namespace cgcm::fit {

const CoefficientFit& FitReport::at(const std::string& name) const {
  for (const auto& c : coefficients) {
    if (c.name == name) return c;
  }
  throw std::out_of_range("no coefficient '" + name + "' in the fit report");
}

const std::vector<std::string>& fit_groups() {
  // the groups of the coefficient table, in its (fit) order
  static const std::vector<std::string> g = [] {
    std::vector<std::string> out;
    for (const Coefficient& c : table2_coefficients()) {
      if (out.empty() || out.back() != c.group) out.emplace_back(c.group);
    }
    return out;
  }();
  return g;
}

std::vector<std::string> coefficient_names() {
  std::vector<std::string> out;
  for (const Coefficient& c : table2_coefficients()) out.emplace_back(c.name);
  return out;
}

FitReport fit_table2(const FitInput& input, const FitOptions& options) {
  FitReport rep;
  rep.index_file = input.index_file;
  rep.profile = input.profile;
  rep.mesh_d = input.mesh_d;
  rep.level = options.level;
  for (const auto& r : input.runs) {
    (r.cohesive ? rep.runs_cohesive : rep.runs_non_cohesive)++;
    if (!r.problem.empty()) rep.notes.push_back(fmt::format("run '{}': {}", r.name, r.problem));
  }
  detail::Fitter(input, options, rep).run();
  return rep;
}

}  // namespace cgcm::fit
