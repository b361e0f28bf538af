#pragma once
// `cgcm fit INDEX_JSON [--out DIR] [--json] [--only name,...] [--mesh 3]`: the Table 2
// coefficients re-derived from the binned tables of the runs in a profile's index.json
// (reproduce/profiles/README.md), with confidence intervals, beside the published values.
// Writes DIR/coefficients.csv (default DIR: fit/ beside index.json) and prints the text
// table, or with --json one JSON object. Library: figures/fit (README there).
#include <filesystem>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cgcm::app {

struct FitCommandOptions {
  std::filesystem::path index;
  std::filesystem::path out;  // empty: <index dir>/fit
  bool json = false;
  std::vector<std::string> only;
  double mesh_d = 3.0;
};

// Runs the fits, writes the CSV, returns what is printed (text table or JSON).
[[nodiscard]] std::string run_fit_command(const FitCommandOptions& options);

void register_fit_command(CLI::App& app);

}  // namespace cgcm::app
