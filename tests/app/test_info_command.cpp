// `cgcm info`: every Table 1 case with computed and printed values.
#include <gtest/gtest.h>

#include <cmath>

#include "solver/app/info_command.hpp"

namespace {

TEST(InfoCommand, JsonHasEveryTable1CaseWithComputedBesidePrinted) {
  const auto j = cgcm::app::table1_json();
  ASSERT_EQ(j["table1"].size(), 7u);
  for (const auto& c : j["table1"]) {
    ASSERT_TRUE(c.contains("printed")) << c["name"];
    for (const auto& [key, printed] : c["printed"].items()) {
      const double computed = c["computed"][key].get<double>();
      // the paper's numbers are rounded; the unit test of characteristic_scales checks the
      // printed precision case by case: here only that the right quantity sits beside it
      EXPECT_NEAR(computed / printed.get<double>(), 1.0, 0.06) << c["name"] << " " << key;
    }
  }
  EXPECT_NEAR(j["modified_cohesion"]["computed"]["s_min_S"].get<double>(), 1.641e-7, 0.0005e-7);
  EXPECT_NEAR(j["modified_cohesion"]["computed"]["s_o"].get<double>(), 1.548e-7, 0.0005e-7);
}

TEST(InfoCommand, TextNamesTheErrata) {
  const std::string t = cgcm::app::table1_text();
  EXPECT_NE(t.find("d75_g2.45"), std::string::npos);
  EXPECT_NE(t.find("errata #14"), std::string::npos);
  EXPECT_NE(t.find("s_min^S"), std::string::npos);
}

}  // namespace
