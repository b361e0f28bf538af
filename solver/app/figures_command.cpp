#include "solver/app/figures_command.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <iostream>
#include <memory>
#include <sstream>

namespace cgcm::app {

std::string figures_summary_text(const figures::Summary& s, bool check) {
  std::ostringstream os;
  os << fmt::format("cgcm figures: {} files written\n", s.written.size());
  for (const auto& k : s.skipped) os << "  " << k << "\n";
  for (const auto& n : s.notes) os << "  note: " << n << "\n";
  if (check) {
    os << "checks:\n";
    for (const auto& c : s.checks) {
      os << fmt::format("  {:<16} {:<7} {:<34} {}\n", figures::status_name(c.status), c.figure, c.name, c.detail);
    }
    os << fmt::format("checks: {} pass, {} fail, {} not enough data\n", s.n_pass, s.n_fail, s.n_not_enough);
  }
  return os.str();
}

void register_figures_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "figures", "Figures 2-21 of Gu et al. (2019) as CSV + PNG from a profile's index.json, with --check the "
                 "figure-tolerance checks (exit status 1 when one fails)");
  struct Args {
    std::string index, out;
    std::vector<int> only;
    bool check = false, no_png = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("index", a->index, "index.json of a profile (reproduce/profiles/README.md)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", a->out, "output folder")->required();
  cmd->add_option("--only", a->only, "figure numbers, e.g. 3,5,7")->delimiter(',')->check(CLI::Range(2, 21));
  cmd->add_flag("--check", a->check, "run the figure-tolerance checks, write checks.csv, exit 1 on a failure");
  cmd->add_flag("--no-png", a->no_png, "CSV only: no gnuplot scripts, PNGs or renderings");
  cmd->callback([a] {
    figures::Options opt;
    opt.only = a->only;
    opt.check = a->check;
    opt.png = !a->no_png;
    const figures::Summary s = figures::run_figures(a->index, a->out, opt);
    std::cout << figures_summary_text(s, a->check);
    if (a->check && s.n_fail > 0) throw CLI::RuntimeError(1);
  });
}

}  // namespace cgcm::app
