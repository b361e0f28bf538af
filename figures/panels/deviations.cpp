#include "figures/panels/deviations.hpp"

#include <fmt/format.h>
#include <fstream>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace cgcm::figures {

std::string Deviation::key() const { return figure + "/" + name + (group.empty() ? "" : " [" + group + "]"); }

namespace {

// The first `n` comma-separated fields of line (a field may be "quoted", "" an escaped
// quote) and the rest of the line after them (the reason, unquoted the same way).
bool split_fields(const std::string& line, std::size_t n, std::vector<std::string>& fields, std::string& rest) {
  fields.clear();
  std::size_t i = 0;
  auto unquote = [&](std::size_t& j, bool to_end) {
    std::string out;
    if (j < line.size() && line[j] == '"') {
      ++j;
      while (j < line.size()) {
        if (line[j] == '"') {
          if (j + 1 < line.size() && line[j + 1] == '"') {
            out += '"', j += 2;
            continue;
          }
          ++j;
          break;
        }
        out += line[j++];
      }
      if (to_end) out += line.substr(j), j = line.size();  // trailing text after the quotes
      return out;
    }
    const std::size_t e = to_end ? line.size() : line.find(',', j);
    out = line.substr(j, e == std::string::npos ? std::string::npos : e - j);
    j = e == std::string::npos ? line.size() : e;
    return out;
  };
  for (std::size_t k = 0; k < n; ++k) {
    fields.push_back(unquote(i, false));
    if (i >= line.size() || line[i] != ',') return false;
    ++i;
  }
  rest = unquote(i, true);
  return true;
}

// "<run> phi <x>[ <rest>]": the run, the rest and the group's phi; nullopt for a label
// without a phi value ("phi bin 4", "3-4 d").
struct PhiLabel {
  std::string head, tail;
  double phi = 0.0;
};
std::optional<PhiLabel> parse_phi_label(const std::string& label) {
  static const std::regex re(R"(^(|.* )phi ([0-9]*\.?[0-9]+)((?: .*)?)$)");
  std::smatch m;
  if (!std::regex_match(label, m, re)) return std::nullopt;
  return PhiLabel{m[1].str(), m[3].str(), std::stod(m[2].str())};
}

// The group of c with exactly this label, unless already claimed.
const GroupResult* exact_group(const Check& c, const std::string& label, const std::set<std::string>& claimed) {
  for (const GroupResult& r : c.groups)
    if (r.label == label && !claimed.count(r.label)) return &r;
  return nullptr;
}

// For a phi label: the unclaimed group of c with the same run and rest whose phi is nearest,
// within group_phi_tolerance; null for none or for a label without a phi.
const GroupResult* nearest_phi_group(const Check& c, const std::string& label, const std::set<std::string>& claimed) {
  const auto want = parse_phi_label(label);
  if (!want) return nullptr;
  const GroupResult* best = nullptr;
  double best_d = group_phi_tolerance;
  for (const GroupResult& r : c.groups) {
    const auto got = parse_phi_label(r.label);
    if (!got || got->head != want->head || got->tail != want->tail || claimed.count(r.label)) continue;
    const double d = std::abs(got->phi - want->phi);
    if (best == nullptr ? d <= best_d : d < best_d) best = &r, best_d = d;
  }
  return best;
}

}  // namespace

std::vector<Deviation> read_deviations(const std::filesystem::path& file) {
  std::ifstream is(file);
  if (!is) throw std::runtime_error("--expect-deviations: cannot read " + file.string());
  std::vector<Deviation> out;
  std::map<std::string, std::size_t> seen;        // key -> line
  std::map<std::string, bool> whole, by_group;    // figure/name listed whole / by groups
  bool with_group = false;                        // header figure,name,group,reason seen
  std::string line;
  std::size_t n = 0;
  while (std::getline(is, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("figure,name,group,reason", 0) == 0) {
      with_group = true;
      continue;
    }
    if (line.rfind("figure,name,", 0) == 0) {
      with_group = false;
      continue;
    }
    std::vector<std::string> f;
    std::string rest;
    if (!split_fields(line, with_group ? 3 : 2, f, rest) || f[0].empty() || f[1].empty()) {
      throw std::runtime_error(fmt::format("{}:{}: expected '{}', got '{}'", file.string(), n,
                                           with_group ? "figure,name,group,reason" : "figure,name,reason", line));
    }
    Deviation d{f[0], f[1], with_group ? f[2] : "", rest, n};
    const std::string check = d.figure + "/" + d.name;
    if (seen.count(d.key()))
      throw std::runtime_error(fmt::format("{}:{}: {} is listed twice (line {})", file.string(), n, d.key(), seen[d.key()]));
    if ((d.group.empty() && by_group.count(check)) || (!d.group.empty() && whole.count(check)))
      throw std::runtime_error(fmt::format("{}:{}: {} is listed both whole and by groups", file.string(), n, check));
    seen[d.key()] = n;
    (d.group.empty() ? whole : by_group)[check] = true;
    out.push_back(std::move(d));
  }
  return out;
}

DeviationVerdict judge_deviations(const Summary& s, const std::vector<Deviation>& expected) {
  DeviationVerdict v;
  std::map<std::string, std::vector<const Deviation*>> by_check;
  for (const Deviation& d : expected) by_check[d.figure + "/" + d.name].push_back(&d);
  std::set<const Deviation*> matched;
  for (const Check& c : s.checks) {
    const std::string key = c.figure + "/" + c.name;
    const auto it = by_check.find(key);
    if (it == by_check.end()) {
      if (c.status == Status::fail) v.unexpected_fail.push_back(key + ": " + c.detail);
      continue;
    }
    const auto& list = it->second;
    for (const Deviation* d : list) matched.insert(d);
    if (list.front()->group.empty()) {  // the whole check
      const Deviation& d = *list.front();
      if (c.status == Status::fail) v.expected_fail.push_back(key + ": " + c.detail + "  [" + d.reason + "]");
      else if (c.status == Status::pass) v.unexpected_pass.push_back(key + ": " + c.detail);
      else v.untestable.push_back(key + " (" + status_name(c.status) + "): " + c.detail);
      continue;
    }
    // Listed by groups: each listed group must fail, every other group must not. Exact
    // labels first, then the phi labels that moved within group_phi_tolerance.
    std::set<std::string> listed;  // the labels of the check's groups the list names
    std::map<const Deviation*, const GroupResult*> group_of;
    using Find = const GroupResult* (*)(const Check&, const std::string&, const std::set<std::string>&);
    for (Find find : {Find{&exact_group}, Find{&nearest_phi_group}})
      for (const Deviation* d : list)
        if (!group_of.count(d))
          if (const GroupResult* g = find(c, d->group, listed)) {
            group_of[d] = g;
            listed.insert(g->label);
          }
    for (const Deviation* d : list) {
      const auto found = group_of.find(d);
      const GroupResult* g = found == group_of.end() ? nullptr : found->second;
      const std::string gkey = d->key() + (g && g->label != d->group ? " (now " + g->label + ")" : "");
      if (!g) {
        // A check without groups here (not enough data, not applicable) cannot say; a check
        // whose groups do not include it names a group that does not exist.
        if (c.groups.empty() && c.status != Status::pass && c.status != Status::fail)
          v.untestable.push_back(gkey + " (" + status_name(c.status) + "): " + c.detail);
        else
          v.unknown.push_back(gkey + ": the check has no such group");
        continue;
      }
      const std::string val = fmt::format("{:.3f} +- {:.3f}", g->value, g->se);
      switch (g->outcome) {
        case GroupResult::Outcome::fail: v.expected_fail.push_back(gkey + ": " + val + "  [" + d->reason + "]"); break;
        case GroupResult::Outcome::pass: v.unexpected_pass.push_back(gkey + ": " + val + " passes"); break;
        default: v.untestable.push_back(gkey + " (" + outcome_name(g->outcome) + "): " + val);
      }
    }
    bool group_failed = false;
    for (const GroupResult& r : c.groups) {
      if (r.outcome != GroupResult::Outcome::fail) continue;
      group_failed = true;
      if (!listed.count(r.label))
        v.unexpected_fail.push_back(fmt::format("{} [{}]: {:.3f} +- {:.3f} (not listed)", key, r.label, r.value, r.se));
    }
    // A failure that is not a group's (none of this check's groups failed) is not covered.
    if (c.status == Status::fail && !group_failed) v.unexpected_fail.push_back(key + ": " + c.detail);
  }
  for (const Deviation& d : expected)
    if (!matched.count(&d)) v.unknown.push_back(d.key());
  return v;
}

std::string summary_text(const Summary& s, bool check) {
  std::ostringstream os;
  os << fmt::format("cgcm figures: {} files written\n", s.written.size());
  for (const auto& k : s.skipped) os << "  " << k << "\n";
  for (const auto& n : s.notes) os << "  note: " << n << "\n";
  if (check) {
    os << "checks:\n";
    for (const auto& c : s.checks) {
      os << fmt::format("  {:<16} {:<7} {:<34} {}\n", status_name(c.status), c.figure, c.name, c.detail);
    }
    os << fmt::format("checks: {} pass, {} fail, {} not enough data, {} not applicable\n", s.n_pass, s.n_fail,
                      s.n_not_enough, s.n_not_applicable);
  }
  return os.str();
}

}  // namespace cgcm::figures
