#pragma once
// Documented deviations of the data at hand from the paper (`cgcm figures --check
// --expect-deviations FILE`), judged strictly: a listed deviation that no longer fails, or
// that names no check or group, fails the run, so that the list cannot go stale.
//
// FILE is CSV with '#' comments and the header `figure,name,group,reason`:
//   fig03b,H_eq3.5,Fr65_phi0.3 phi 0.593,"the dense-slug cell ..."
//   fig21,used_bins_have_100_samples,,"by construction ..."
// `group` names one group of a collapse check exactly as the check's detail prints it
// (Check::groups); empty, the deviation covers the whole check. A check with listed groups
// is judged group by group: a listed group must fail, every other group must not, so the
// part of the check that agrees with the paper stays guarded. A group's label carries its
// phi, the mean phi of its bins ("Fr65_phi0.3 phi 0.593 sigma_zz"), which moves in the third
// digit from one realisation of a run to the next: a listed "<run> phi <x>[ <rest>]" also
// names the group of the same run and rest whose phi is within group_phi_tolerance of x
// (the nearest not named exactly by another row; the verdict says "(now <label>)"). One row
// per group; a check is listed either whole or by groups. The older header `figure,name,reason` (no group
// column, every row a whole check) is still read.
#include <filesystem>
#include <string>
#include <vector>

#include "figures/panels/figure.hpp"

namespace cgcm::figures {

// A third of a phi bin of the analysis (21 bins over 0-0.63: 0.03 wide), so that no listed
// group can be taken for its neighbour.
inline constexpr double group_phi_tolerance = 0.01;

struct Deviation {
  std::string figure, name, group, reason;
  std::size_t line = 0;
  [[nodiscard]] std::string key() const;  // "fig03b/H_eq3.5" or "fig03b/H_eq3.5 [Fr65_phi0.3 phi 0.593]"
};
// Throws std::runtime_error naming the file and line for a malformed or duplicated row.
[[nodiscard]] std::vector<Deviation> read_deviations(const std::filesystem::path& file);

struct DeviationVerdict {
  std::vector<std::string> expected_fail;    // listed and failing, with the reason
  std::vector<std::string> untestable;       // listed, but not enough data / not applicable / uninformative here
  std::vector<std::string> unexpected_fail;  // a check or group that fails and is not listed
  std::vector<std::string> unexpected_pass;  // listed but passing: the list is stale
  std::vector<std::string> unknown;          // listed, but no such check or group
  [[nodiscard]] bool ok() const noexcept { return unexpected_fail.empty() && unexpected_pass.empty() && unknown.empty(); }
};
[[nodiscard]] DeviationVerdict judge_deviations(const Summary& s, const std::vector<Deviation>& expected);

// The text `cgcm figures` prints: files written, skipped figures, notes and, with check,
// every check and the counts per status.
[[nodiscard]] std::string summary_text(const Summary& s, bool check);

}  // namespace cgcm::figures
