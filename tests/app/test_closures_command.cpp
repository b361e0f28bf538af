// `cgcm closures`: key=value parsing, clear errors, and the JSON it prints.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "closures/evaluate.hpp"
#include "solver/app/closures_command.hpp"
#include "solver/scene/did_you_mean.hpp"

namespace {

using cgcm::app::closures_json;

std::string error_of(const std::vector<std::string>& args) {
  try {
    (void)closures_json(args);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ClosuresCommand, PrintsEveryQuantityWithUnits) {
  const auto j = closures_json({"phi=0.3", "T=1e-4", "divu=-50", "gammadot=100", "A=1e-18"});
  cgcm::closures::Parameters p;
  p.hamaker = 1e-18;
  const auto expected = cgcm::closures::evaluate_all({0.3, 1e-4, -50, 100}, p);
  for (const auto& q : expected) {
    const std::string name(q.name);
    ASSERT_TRUE(j["quantities"].contains(name)) << name;
    EXPECT_DOUBLE_EQ(j["quantities"][name].get<double>(), q.value) << name;
    EXPECT_EQ(j["units"][name].get<std::string>(), q.unit);
  }
  EXPECT_EQ(j["state"]["phi"].get<double>(), 0.3);
  EXPECT_EQ(j["parameters"]["A"].get<double>(), 1e-18);
  EXPECT_EQ(j["parameters"]["pte_form"].get<std::string>(), "table2");
}

TEST(ClosuresCommand, InfinityIsNull) {
  const auto j = closures_json({"phi=0.4", "T=1e-4", "gammadot=0", "A=1e-18"});
  EXPECT_TRUE(j["quantities"]["mu_s_coh"].is_null());
  EXPECT_TRUE(j["quantities"]["shear_stress_coh"].is_number());
}

TEST(ClosuresCommand, UnknownKeyGetsASuggestion) {
  const std::string e = error_of({"phi=0.3", "gamadot=3"});
  EXPECT_NE(e.find("unknown key 'gamadot'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'gammadot'"), std::string::npos) << e;
}

TEST(ClosuresCommand, BadValuesNameTheKey) {
  EXPECT_NE(error_of({"phi=abc"}).find("phi=abc"), std::string::npos);
  EXPECT_NE(error_of({"phi"}).find("not key=value"), std::string::npos);
  EXPECT_NE(error_of({"phi=0.3", "phi=0.2"}).find("twice"), std::string::npos);
  EXPECT_NE(error_of({"jamming=maybe"}).find("cap, reject"), std::string::npos);
  EXPECT_NE(error_of({"phi=0.7", "jamming=reject"}).find("phi_c"), std::string::npos);
  EXPECT_NE(error_of({"e_p=2"}).find("e_p"), std::string::npos);
}

TEST(DidYouMean, EditDistance) {
  EXPECT_EQ(cgcm::scene::edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(cgcm::scene::edit_distance("", "abc"), 3u);
  EXPECT_EQ(cgcm::scene::closest_match("rho_z", {"phi", "rho_s"}), "rho_s");
  EXPECT_EQ(cgcm::scene::closest_match("zzzzzzzz", {"phi", "T"}), "");
}

}  // namespace
