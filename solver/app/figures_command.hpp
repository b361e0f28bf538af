#pragma once
// `cgcm figures INDEX_JSON --out DIR [--only 3,5,7] [--check] [--no-png]`: every panel of
// figures 2-21 of Gu et al. (2019) as CSV (+ gnuplot PNG) from the analysis tables a
// profile's index.json lists (figures/panels/README.md). With --check, the figure-tolerance
// checks go to DIR/checks.csv and a failed check makes the exit status 1.

#include <string>

#include "figures/panels/figure.hpp"

namespace CLI {
class App;
}

namespace cgcm::app {

// The text summary printed by the command (checks, skipped figures, notes).
[[nodiscard]] std::string figures_summary_text(const figures::Summary& s, bool check);

void register_figures_command(CLI::App& app);

}  // namespace cgcm::app
