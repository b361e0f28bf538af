// `cgcm fit` end to end: the built binary on a synthetic index.json (tests/fit/synthetic.hpp),
// exit status, coefficients.csv (commented header, one row per coefficient), --json, --only,
// and the failures a user meets first.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fit/synthetic.hpp"

namespace fs = std::filesystem;

namespace {

int run(const std::string& args, const fs::path& stdout_file) {
  const std::string cmd = std::string(CGCM_EXE) + " fit " + args + " > " + stdout_file.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string slurp(const fs::path& f) {
  std::ifstream is(f);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

// Splits a CSV line with "..." quoting.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out{""};
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

fs::path synthetic_index(const std::string& name) {
  const fs::path dir = fs::path(CGCM_TEST_OUT) / "fit_cli" / name;
  fs::remove_all(dir);
  const auto runs = cgcm::fit::testing::standard_runs(true);
  cgcm::fit::testing::Generator gen(cgcm::fit::testing::Truth{}, 0.03, cgcm::fit::testing::kSeed);
  for (const auto& r : runs) gen.write_run(dir, r);
  cgcm::fit::testing::write_index(dir, runs);
  return dir;
}

}  // namespace

TEST(FitCli, WritesTheCoefficientCsvAndPrintsTheTable) {
  const fs::path dir = synthetic_index("table");
  const fs::path out = dir / "stdout.txt";
  ASSERT_EQ(run((dir / "index.json").string(), out), 0) << slurp(out);
  const std::string text = slurp(out);
  EXPECT_NE(text.find("coefficient"), std::string::npos);
  EXPECT_NE(text.find("alpha_mus_g"), std::string::npos);
  EXPECT_NE(text.find("published"), std::string::npos);

  const fs::path csv = dir / "fit" / "coefficients.csv";  // default: fit/ beside index.json
  ASSERT_TRUE(fs::exists(csv));
  std::ifstream is(csv);
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line.rfind("# cgcm fit", 0), 0u) << line;
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> rows;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) {
      header = split_csv(line);
      continue;
    }
    const auto cells = split_csv(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    rows[cells[0]] = cells;
  }
  ASSERT_EQ(header[0], "name");
  auto col = [&](const char* n) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin());
  };
  ASSERT_LT(col("ci_high"), header.size());
  EXPECT_EQ(rows.size(), 19u);
  const cgcm::fit::testing::Truth truth;
  for (const auto& [name, cells] : rows) {
    SCOPED_TRACE(name);
    EXPECT_EQ(cells[col("status")], "fitted");
    const double lo = std::stod(cells[col("ci_low")]), hi = std::stod(cells[col("ci_high")]);
    const double v = std::stod(cells[col("value")]);
    EXPECT_LT(lo, v);
    EXPECT_GT(hi, v);
    // family-wise 95 % over the 19 coefficients (Bonferroni, as in table2_fit_test.cpp)
    EXPECT_LE(std::abs(v - truth.value(name)), 3.01 / 1.96 * 0.5 * (hi - lo));
    EXPECT_GT(std::stoi(cells[col("bins")]), 10);
  }
  EXPECT_EQ(rows.at("phi_c")[col("published")], "0.61");
  EXPECT_EQ(rows.at("phi_c")[col("published_in_ci")], "0");
}

TEST(FitCli, JsonAndOnly) {
  const fs::path dir = synthetic_index("json");
  const fs::path out = dir / "stdout.json";
  ASSERT_EQ(run((dir / "index.json").string() + " --json --only mu_s,phi_c --out " + (dir / "myfit").string(), out), 0)
      << slurp(out);
  const auto j = nlohmann::json::parse(slurp(out));
  ASSERT_EQ(j["coefficients"].size(), 3u);
  EXPECT_EQ(j["coefficients"][0]["name"], "phi_c");
  EXPECT_EQ(j["coefficients"][1]["name"], "alpha_mus_g");
  EXPECT_EQ(j["coefficients"][2]["name"], "alpha_0");
  EXPECT_TRUE(j["coefficients"][1]["determined"].get<bool>());
  EXPECT_NEAR(j["coefficients"][1]["value"].get<double>(), 5.5, 0.3);
  EXPECT_EQ(j["runs"]["cohesive"], 2);
  EXPECT_TRUE(fs::exists(dir / "myfit" / "coefficients.csv"));
}

TEST(FitCli, FailuresExitNonZeroWithAMessage) {
  const fs::path dir = synthetic_index("fail");
  const fs::path out = dir / "stdout.txt";
  EXPECT_NE(run((dir / "missing.json").string(), out), 0);
  EXPECT_NE(run((dir / "index.json").string() + " --only alpha_nonsense", out), 0);
  EXPECT_NE(slurp(out).find("unknown fit or coefficient 'alpha_nonsense'"), std::string::npos) << slurp(out);
  std::ofstream(dir / "broken.json") << "{\"runs\": [{\"name\": \"x\", \"case\": {\"d\": 1}}]}";
  EXPECT_NE(run((dir / "broken.json").string(), out), 0);
  EXPECT_NE(slurp(out).find("'rho_p' missing"), std::string::npos) << slurp(out);
}
