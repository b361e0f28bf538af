// cgcm-ode-checks --out DIR [--quick]: the data tables (CSV) and plots (PNG, gnuplot) of
// issue 7: SUNDIALS integrations of the closed PTE and two-fluid ODEs. See README.md.
// The sections: checks_cooling_shear.cpp, checks_compaction_two_fluid.cpp, checks_cost.cpp.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <exception>
#include <filesystem>
#include <string>

#include "reproduce/ode/check_output.hpp"
#include "reproduce/ode/checks.hpp"

namespace fs = std::filesystem;
using namespace cgcm::ode_checks;

int main(int argc, char** argv) {
  CLI::App app{"cgcm-ode-checks: SUNDIALS checks of the closed PTE and two-fluid ODEs (issue 7)"};
  std::string out = "ode-checks";
  bool quick = false;
  app.add_option("--out", out, "output directory (CSV tables, PNG plots)");
  app.add_flag("--quick", quick, "coarser sweeps (for CI)");
  CLI11_PARSE(app, argc, argv);
  const fs::path dir(out);
  fs::create_directories(dir);
  const bool plots = have_gnuplot();
  if (!plots) fmt::print("gnuplot not found: writing CSV only\n");
  try {
    cooling(dir, plots);
    shear(dir, plots, quick);
    compaction(dir, plots);
    two_fluid(dir, plots);
    tolerance_tables(dir);
    stiff(dir, quick);
  } catch (const std::exception& e) {
    fmt::print(stderr, "cgcm-ode-checks: {}\n", e.what());
    return 1;
  }
  return 0;
}
