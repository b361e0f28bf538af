#pragma once
// `cgcm figures INDEX_JSON --out DIR [--only 3,5,7] [--check] [--no-png]`: every panel of
// figures 2-21 of Gu et al. (2019) as CSV (+ gnuplot PNG) from the analysis tables a
// profile's index.json lists (figures/panels/README.md). With --check, the figure-tolerance
// checks go to DIR/checks.csv and a failed check makes the exit status 1; with
// --expect-deviations FILE, the checks FILE lists as known deviations of this data from the
// paper (figure,name,group,reason; group: one group of a collapse check, empty: the whole
// check) fail without failing the run, and a listed check or group that passes fails it
// (strict: the list stays current). The logic is figures/panels/deviations.hpp.

#include <map>
#include <string>
#include <vector>

#include "figures/panels/deviations.hpp"
#include "figures/panels/figure.hpp"

namespace CLI {
class App;
}

namespace cgcm::app {

// The text summary printed by the command (checks, skipped figures, notes).
[[nodiscard]] std::string figures_summary_text(const figures::Summary& s, bool check);

// FILE: CSV figure,name,group,reason ('#' comments; the older figure,name,reason is read too).
[[nodiscard]] std::vector<figures::Deviation> read_expected_deviations(const std::string& file);

using figures::DeviationVerdict;
[[nodiscard]] DeviationVerdict judge_deviations(const figures::Summary& s, const std::vector<figures::Deviation>& expected);

void register_figures_command(CLI::App& app);

}  // namespace cgcm::app
