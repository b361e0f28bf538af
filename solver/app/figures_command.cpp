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

std::map<std::string, std::string> read_expected_deviations(const std::string& file) {
  std::ifstream is(file);
  if (!is) throw std::runtime_error("--expect-deviations: cannot read " + file);
  std::map<std::string, std::string> out;
  std::string line;
  std::size_t n = 0;
  while (std::getline(is, line)) {
    ++n;
    if (line.empty() || line[0] == '#' || line.rfind("figure,name,", 0) == 0) continue;
    const auto a = line.find(','), b = a == std::string::npos ? a : line.find(',', a + 1);
    if (b == std::string::npos)
      throw std::runtime_error(fmt::format("{}:{}: expected 'figure,name,reason', got '{}'", file, n, line));
    out[line.substr(0, a) + "/" + line.substr(a + 1, b - a - 1)] = line.substr(b + 1);
  }
  return out;
}

DeviationVerdict judge_deviations(const figures::Summary& s, const std::map<std::string, std::string>& expected) {
  DeviationVerdict v;
  std::map<std::string, bool> seen;
  for (const auto& c : s.checks) {
    const std::string key = c.figure + "/" + c.name;
    const auto it = expected.find(key);
    if (it == expected.end()) {
      if (c.status == figures::Status::fail) v.unexpected_fail.push_back(key + ": " + c.detail);
      continue;
    }
    seen[key] = true;
    if (c.status == figures::Status::fail) v.expected_fail.push_back(key + ": " + c.detail + "  [" + it->second + "]");
    else if (c.status == figures::Status::pass) v.unexpected_pass.push_back(key + ": " + c.detail);
    else v.untestable.push_back(key + ": " + c.detail);
  }
  for (const auto& [key, reason] : expected)
    if (!seen.count(key)) v.unknown.push_back(key);
  return v;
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
                  "CSV figure,name,reason: checks known to fail on this data (a finding, documented); with --check "
                  "they do not fail the run, but a listed check that passes (or is unknown) does")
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
    const DeviationVerdict v = judge_deviations(s, read_expected_deviations(a->expected));
    const auto list = [](const char* head, const std::vector<std::string>& items) {
      if (items.empty()) return;
      std::cout << head << "\n";
      for (const auto& i : items) std::cout << "    " << i << "\n";
    };
    list("  expected deviations (fail, documented in the --expect-deviations file):", v.expected_fail);
    list("  expected deviations without enough data here:", v.untestable);
    list("  UNEXPECTED FAIL:", v.unexpected_fail);
    list("  UNEXPECTED PASS (remove it from the --expect-deviations file):", v.unexpected_pass);
    list("  UNKNOWN CHECK in the --expect-deviations file:", v.unknown);
    if (!v.ok()) throw CLI::RuntimeError(1);
  });
}

}  // namespace cgcm::app
