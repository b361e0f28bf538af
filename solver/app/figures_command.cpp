#include "solver/app/figures_command.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace cgcm::app {

std::string figures_summary_text(const figures::Summary& s, bool check) { return figures::summary_text(s, check); }

std::vector<figures::Deviation> read_expected_deviations(const std::string& file) { return figures::read_deviations(file); }

DeviationVerdict judge_deviations(const figures::Summary& s, const std::vector<figures::Deviation>& expected) {
  return figures::judge_deviations(s, expected);
}

void register_figures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "figures", "Figures 2-21 of Gu et al. (2019) as CSV + PNG from a profile's index.json, with --check the "
                 "figure-tolerance checks (exit status 1 when one fails)");
  struct Args {
    std::string index, out;
    std::vector<int> only;
    bool check = false, no_png = false;
    std::string expected;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("index", a->index, "index.json of a profile (reproduce/profiles/README.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "output folder")->required();
  cmd->add_option("--only", a->only, "figure numbers, e.g. 3,5,7")->delimiter(',')->check(CLI::Range(2, 21));
  cmd->add_flag("--check", a->check, "run the figure-tolerance checks, write checks.csv, exit 1 on a failure");
  cmd->add_option("--expect-deviations", a->expected,
                  "CSV figure,name,group,reason: checks (or, with group, single groups of a check) known to fail on "
                  "this data (a finding, documented); with --check they do not fail the run, but a listed check or "
                  "group that passes (or is unknown) does, and so does an unlisted group of a listed check")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-png", a->no_png, "CSV only: no gnuplot scripts, PNGs or renderings");
  cmd->callback([a] {
    figures::Options opt;
    opt.only = a->only;
    opt.check = a->check;
    opt.png = !a->no_png;
    const figures::Summary s = figures::run_figures(a->index, a->out, opt);
    std::cout << figures_summary_text(s, a->check);
    if (!a->check) return;
    if (a->expected.empty()) {
      if (s.n_fail > 0) throw CLI::RuntimeError(1);
      return;
    }
    const DeviationVerdict v = app::judge_deviations(s, app::read_expected_deviations(a->expected));
    const auto list = [](const char* head, const std::vector<std::string>& items) {
      if (items.empty()) return;
      std::cout << head << "\n";
      for (const auto& i : items) std::cout << "    " << i << "\n";
    };
    list("  expected deviations (fail, documented in the --expect-deviations file):", v.expected_fail);
    list("  expected deviations not testable here (not enough data, not applicable, uninformative):", v.untestable);
    list("  UNEXPECTED FAIL:", v.unexpected_fail);
    list("  UNEXPECTED PASS (remove it from the --expect-deviations file):", v.unexpected_pass);
    list("  UNKNOWN CHECK in the --expect-deviations file:", v.unknown);
    if (!v.ok()) throw CLI::RuntimeError(1);
  });
}

}  // namespace cgcm::app
