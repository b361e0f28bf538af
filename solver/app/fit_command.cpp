#include "solver/app/fit_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "figures/fit/fit_input.hpp"
#include "figures/fit/report.hpp"
#include "figures/fit/table2_fits.hpp"

namespace cgcm::app {

std::string run_fit_command(const FitCommandOptions& o) {
  const fit::FitInput in = fit::read_index(o.index, o.mesh_d);
  const fit::FitReport rep = fit::fit_table2(in);
  const auto rows = fit::select(rep, o.only);
  const std::filesystem::path out = o.out.empty() ? in.index_file.parent_path() / "fit" : o.out;
  fit::write_report_csv(rep, rows, out / "coefficients.csv");
  if (o.json) return fit::report_json(rep, rows).dump(2) + "\n";
  return fit::report_text(rep, rows) + "\ncsv: " + (out / "coefficients.csv").string() + "\n";
}

void register_fit_command(CLI::App& app) {
  auto opts = std::make_shared<FitCommandOptions>();
  auto* cmd = app.add_subcommand(
      "fit", "Re-derive the Table 2 coefficients from binned simulation data (index.json of a reproduce profile), "
             "with 95 % confidence intervals, beside the published values");
  cmd->add_option("index", opts->index, "index.json (reproduce/profiles/README.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "output directory for coefficients.csv (default: fit/ beside index.json)");
  cmd->add_flag("--json", opts->json, "print one JSON object instead of the text table");
  cmd->add_option("--only", opts->only, "fits or coefficients to report (g0, mu_b, mu_s, J, coh_pressure, yield, "
                                        "e_coh, or names such as phi_c, alpha_Jg)")
      ->delimiter(',');
  cmd->add_option("--mesh", opts->mesh_d, "mapping mesh size in d of the tables to use")->capture_default_str();
  cmd->callback([opts] { std::cout << run_fit_command(*opts); });
}

}  // namespace cgcm::app
