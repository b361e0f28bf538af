// CsvTable: what write() produces, read_csv_table() reads back (names, units, title, meta,
// nan/inf), and a malformed file is an error naming the file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "figures/analysis/csv_table.hpp"

namespace fs = std::filesystem;
using cgcm::analysis::CsvTable;
using cgcm::analysis::read_csv_table;

TEST(CsvTable, WriteReadRoundTrip) {
  CsvTable t;
  t.title = "a title";
  t.meta = {"runs: x (2 snapshots)", "mesh: 3 d"};
  t.columns = {{"phi", "1"}, {"p", "Pa"}, {"T", "m^2/s^2"}};
  t.rows = {{0.1, 2.5e-3, std::numeric_limits<double>::quiet_NaN()},
            {0.3, -1.0, std::numeric_limits<double>::infinity()}};
  const fs::path f = fs::path(CGCM_TEST_OUT) / "csv_roundtrip.csv";
  t.write(f);
  const CsvTable r = read_csv_table(f);
  EXPECT_EQ(r.title, t.title);
  EXPECT_EQ(r.meta, t.meta);
  ASSERT_EQ(r.columns.size(), 3u);
  EXPECT_EQ(r.columns[1].name, "p");
  EXPECT_EQ(r.columns[2].unit, "m^2/s^2");
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(r.rows[0][1], 2.5e-3);
  EXPECT_TRUE(std::isnan(r.rows[0][2]));
  EXPECT_TRUE(std::isinf(r.rows[1][2]));
  EXPECT_EQ(r.column("T"), 2u);
  EXPECT_TRUE(r.has_column("phi"));
  EXPECT_FALSE(r.has_column("mu_s"));
  EXPECT_THROW((void)r.column("mu_s"), std::out_of_range);
  EXPECT_EQ(r.values("phi"), (std::vector<double>{0.1, 0.3}));
}

TEST(CsvTable, MalformedFilesNameFileAndLine) {
  const fs::path f = fs::path(CGCM_TEST_OUT) / "csv_bad.csv";
  {
    std::ofstream os(f);
    os << "# t\n# units: 1,1\na,b\n1,2\n3,x\n";
  }
  try {
    (void)read_csv_table(f);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("csv_bad.csv:5"), std::string::npos) << e.what();
  }
  {
    std::ofstream os(f);
    os << "a,b\n1,2,3\n";
  }
  EXPECT_THROW((void)read_csv_table(f), std::runtime_error);
  EXPECT_THROW((void)read_csv_table(fs::path(CGCM_TEST_OUT) / "no_such.csv"), std::runtime_error);
}
