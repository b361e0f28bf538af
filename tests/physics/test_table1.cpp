// Table 1's characteristic quantities (solver/physics/characteristic_scales.hpp) against
// the paper's printed numbers, transcribed here independently of the library's table.
// "At printed precision" = |computed - printed| <= half a unit of the last printed digit.
// Where errata.md says the paper is off, the test names the erratum and uses the
// corrected value:
//   #14  St_p at g = 2.45 is printed 20; it is 21 (20.7).
//   #15  v_t is Wen & Yu WITH buoyancy (cgcm default); four printed last digits
//        (v_t at d75_g9.81 and d75_g2.45, Fr_p and Re_p at d300) are only within 0.3 %.
//        (Dropping buoyancy fixes those four but breaks v_t at d150 and d300, so no
//        single reading reproduces every printed digit.)
//   #18  Bo* 960 and 3840 are 961.4 and 3845.6; compared at 0.5 %.
//   #1   F_coh^max = A d / (24 s_min^2).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "solver/physics/characteristic_scales.hpp"

namespace cp = cgcm::physics;

namespace {

struct Printed {
  double value;
  double resolution;
};
struct Row {
  double d, g, A;
  Printed tau, vt, fr, re, st;  // resolution 0: not printed for this case
  Printed bo;
};
constexpr Printed kNone{0.0, 0.0};

// Table 1 of Gu et al. (2019), transcribed from paper.md.
const std::map<std::string, Row>& paper() {
  static const std::map<std::string, Row> t{
      {"d75_g9.81", {75e-6, 9.81, 0.0, {0.026, 0.001}, {0.219, 0.001}, {65, 1}, {1.18, 0.01}, {76, 1}, kNone}},
      {"d150_g9.81", {150e-6, 9.81, 0.0, {0.104, 0.001}, {0.649, 0.001}, {286, 1}, {7.03, 0.01}, {451, 1}, kNone}},
      {"d300_g9.81", {300e-6, 9.81, 0.0, {0.417, 0.001}, {1.533, 0.001}, {799, 1}, {33.23, 0.01}, {2130, 10}, kNone}},
      {"d75_g2.45", {75e-6, 2.45, 0.0, {0.026, 0.001}, {0.0597, 0.0001}, {19, 1}, {0.32, 0.01}, {20, 1}, kNone}},
      {"d75_A1e-19", {75e-6, 9.81, 1e-19, kNone, kNone, kNone, kNone, kNone, {96, 1}}},
      {"d75_A1e-18", {75e-6, 9.81, 1e-18, kNone, kNone, kNone, kNone, kNone, {960, 10}}},
      {"d75_A4e-18", {75e-6, 9.81, 4e-18, kNone, kNone, kNone, kNone, kNone, {3840, 10}}},
  };
  return t;
}

cp::CharacteristicScales compute(const std::string& name, cp::Buoyancy b = cp::Buoyancy::included) {
  const auto* c = cp::find_table1_case(name);
  EXPECT_NE(c, nullptr) << name;
  if (c == nullptr) return {};
  auto in = c->inputs;
  in.buoyancy = b;
  return cp::characteristic_scales(in);
}

#define EXPECT_PRINTED(computed, printed, what)                                                  \
  EXPECT_LE(std::abs((computed) - (printed).value), 0.5 * (printed).resolution)                  \
      << what << ": computed " << (computed) << ", printed " << (printed).value << " (+-"        \
      << 0.5 * (printed).resolution << ")"

}  // namespace

TEST(Table1, LibraryTableMatchesPaperTranscription) {
  const auto& cases = cp::table1_cases();
  ASSERT_EQ(cases.size(), paper().size());
  const auto same = [](const std::optional<cp::PrintedValue>& lib, const Printed& ref, const std::string& what) {
    if (ref.resolution == 0.0) {
      EXPECT_FALSE(lib.has_value()) << what;
      return;
    }
    ASSERT_TRUE(lib.has_value()) << what;
    EXPECT_EQ(lib->value, ref.value) << what;
    EXPECT_EQ(lib->resolution, ref.resolution) << what;
  };
  for (const auto& c : cases) {
    const std::string n(c.name);
    ASSERT_EQ(paper().count(n), 1u) << n;
    const Row& r = paper().at(n);
    EXPECT_EQ(c.inputs.d, r.d);
    EXPECT_EQ(c.inputs.g, r.g);
    EXPECT_EQ(c.inputs.hamaker, r.A);
    EXPECT_EQ(c.inputs.rho_p, 1500.0);
    EXPECT_EQ(c.inputs.rho_g, 1.3);
    EXPECT_EQ(c.inputs.mu_g, 1.8e-5);
    EXPECT_EQ(c.inputs.s_min, 1e-9);
    EXPECT_EQ(c.inputs.drag.model, cp::DragModel::wen_yu);
    EXPECT_EQ(c.inputs.buoyancy, cp::Buoyancy::included);
    same(c.tau_st, r.tau, n + " tau");
    same(c.v_t, r.vt, n + " v_t");
    same(c.froude, r.fr, n + " Fr");
    same(c.reynolds, r.re, n + " Re");
    same(c.stokes, r.st, n + " St");
    same(c.bond, r.bo, n + " Bo");
  }
  // the errata the library flags
  EXPECT_EQ(cp::find_table1_case("d75_g2.45")->stokes->erratum, 14);
  EXPECT_EQ(cp::find_table1_case("d75_g9.81")->v_t->erratum, 15);
  EXPECT_EQ(cp::find_table1_case("d75_g2.45")->v_t->erratum, 15);
  EXPECT_EQ(cp::find_table1_case("d300_g9.81")->froude->erratum, 15);
  EXPECT_EQ(cp::find_table1_case("d300_g9.81")->reynolds->erratum, 15);
  EXPECT_EQ(cp::find_table1_case("d75_A1e-18")->bond->erratum, 18);
  EXPECT_EQ(cp::find_table1_case("d75_A4e-18")->bond->erratum, 18);
  EXPECT_EQ(cp::find_table1_case("d75_A1e-19")->bond->erratum, 0);
  EXPECT_EQ(cp::find_table1_case("nonexistent"), nullptr);
}

TEST(Table1, StokesRelaxationTimeAtPrintedPrecision) {
  for (const auto& [name, r] : paper()) {
    if (r.tau.resolution == 0.0) continue;
    const auto c = compute(name);
    EXPECT_PRINTED(c.tau_st, r.tau, name + " tau_p^St");
    // tau = rho_p d^2 / (18 mu): 1500 (75e-6)^2 / (18 1.8e-5) = 0.0260417 s
    EXPECT_NEAR(c.tau_st, 1500.0 * r.d * r.d / (18.0 * 1.8e-5), 1e-15);
  }
  EXPECT_NEAR(compute("d75_g9.81").tau_st, 0.02604166666666667, 1e-15);
}

// v_t, Fr_p, Re_p, St_p with the cgcm default (Wen & Yu with buoyancy) at printed precision,
// except the values errata #14 and #15 single out (tested below).
TEST(Table1, WenYuWithBuoyancyAtPrintedPrecision) {
  const std::map<std::string, std::vector<std::string>> errata15{{"d75_g9.81", {"vt"}},
                                                                 {"d75_g2.45", {"vt"}},
                                                                 {"d300_g9.81", {"fr", "re"}}};
  const auto excluded = [&](const std::string& n, const std::string& q) {
    const auto it = errata15.find(n);
    if (it == errata15.end()) return false;
    for (const auto& e : it->second) {
      if (e == q) return true;
    }
    return false;
  };
  int checked = 0;
  for (const auto& [name, r] : paper()) {
    if (r.vt.resolution == 0.0) continue;
    const auto c = compute(name);
    if (!excluded(name, "vt")) { EXPECT_PRINTED(c.v_t, r.vt, name + " v_t"); ++checked; }
    if (!excluded(name, "fr")) { EXPECT_PRINTED(c.froude, r.fr, name + " Fr_p"); ++checked; }
    if (!excluded(name, "re")) { EXPECT_PRINTED(c.reynolds, r.re, name + " Re_p"); ++checked; }
    if (name != "d75_g2.45") { EXPECT_PRINTED(c.stokes, r.st, name + " St_p"); ++checked; }
  }
  EXPECT_EQ(checked, 16 - 4 - 1);
}

TEST(Table1, Errata15_WithBuoyancyFourLastDigitsOffButWithin0p3Percent) {
  const auto rel = [](double a, double b) { return std::abs(a / b - 1.0); };
  const auto a = compute("d75_g9.81");
  const auto b = compute("d75_g2.45");
  const auto c = compute("d300_g9.81");
  EXPECT_LE(rel(a.v_t, 0.219), 0.003) << a.v_t;
  EXPECT_LE(rel(b.v_t, 0.0597), 0.003) << b.v_t;
  EXPECT_LE(rel(c.froude, 799.0), 0.003) << c.froude;
  EXPECT_LE(rel(c.reynolds, 33.23), 0.003) << c.reynolds;
  // and they really are off in the last digit (so the erratum is needed)
  EXPECT_GT(std::abs(a.v_t - 0.219), 0.0005);
  EXPECT_GT(std::abs(b.v_t - 0.0597), 0.00005);
}

TEST(Table1, Errata14_StokesNumberAtG2p45Is21NotPrinted20) {
  const auto c = compute("d75_g2.45");
  EXPECT_PRINTED(c.stokes, (Printed{21, 1}), "St_p d75_g2.45");
  EXPECT_GT(std::abs(c.stokes - 20.0), 0.5);
  // from Table 1's own v_t = 0.0597: St = rho_p v_t d / (18 mu) = 20.73
  EXPECT_NEAR(1500.0 * 0.0597 * 75e-6 / (18.0 * 1.8e-5), 20.73, 0.005);
}

TEST(Table1, DimensionlessGroupsAreConsistent) {
  for (const auto& c : cp::table1_cases()) {
    const auto s = cp::characteristic_scales(c.inputs);
    const auto& in = c.inputs;
    EXPECT_NEAR(s.froude, s.v_t * s.v_t / (in.g * in.d), 1e-12 * s.froude);
    EXPECT_NEAR(s.reynolds, in.rho_g * s.v_t * in.d / in.mu_g, 1e-12 * s.reynolds);
    EXPECT_NEAR(s.stokes, s.tau_st * s.v_t / in.d, 1e-12 * s.stokes);  // St_p = tau_p^St v_t / d
    EXPECT_NEAR(s.particle_mass, in.rho_p * std::numbers::pi / 6.0 * std::pow(in.d, 3), 1e-27);
  }
}

TEST(Table1, BondNumber96AtPrintedPrecisionAndFcohMaxEq3p25) {
  // F_coh^max = A d / (24 s^2) = 1e-19 75e-6 / (24 1e-18) = 3.125e-7 N (errata #1)
  const auto c = compute("d75_A1e-19");
  EXPECT_NEAR(c.f_coh_max, 3.125e-7, 1e-21);
  EXPECT_PRINTED(c.bond, (Printed{96, 1}), "Bo* A=1e-19");
  EXPECT_EQ(compute("d75_g9.81").bond, 0.0);  // non-cohesive
}

TEST(Table1, Errata18_Bond960And3840AreComputed961p4And3845p6) {
  // Bo* = A d/(24 s^2) / (rho_p pi d^3 g / 6) = A / (4 pi rho_p d^2 g s^2);
  // for A = 1e-19: 1e-19 / (4 pi 1500 5.625e-9 9.81 1e-18) = 96.1407.
  const double bo1 = 1e-19 / (4.0 * std::numbers::pi * 1500.0 * 5.625e-9 * 9.81 * 1e-18);
  EXPECT_NEAR(bo1, 96.1407, 5e-5);
  const auto b18 = compute("d75_A1e-18");
  const auto b4 = compute("d75_A4e-18");
  EXPECT_PRINTED(b18.bond, (Printed{961.4, 0.1}), "Bo* A=1e-18 (corrected)");
  EXPECT_PRINTED(b4.bond, (Printed{3845.6, 0.1}), "Bo* A=4e-18 (corrected)");
  EXPECT_NEAR(b18.bond / 960.0, 1.0, 0.005);
  EXPECT_NEAR(b4.bond / 3840.0, 1.0, 0.005);
  EXPECT_NEAR(b18.bond, 10.0 * bo1, 1e-10);
  EXPECT_NEAR(b4.bond, 40.0 * bo1, 1e-9);
}

TEST(Table1, ModifiedCohesionParametersAtPrintedPrecision) {
  const auto& t = cp::table1_modified_cohesion();
  EXPECT_EQ(t.s_min_soft.value, 1.641e-7);
  EXPECT_EQ(t.s_o.value, 1.548e-7);
  EXPECT_EQ(t.inputs.young_real, 7e10);
  EXPECT_EQ(t.inputs.young_soft, 1e6);
  EXPECT_EQ(t.inputs.s_min_real, 1e-9);
  EXPECT_EQ(t.inputs.r_i, 37.5e-6);
  const auto m = cp::solve_modified_cohesion(t.inputs);
  EXPECT_LE(std::abs(m.s_min_soft - 1.641e-7), 0.5 * t.s_min_soft.resolution);
  EXPECT_LE(std::abs(m.s_o - 1.548e-7), 0.5 * t.s_o.resolution);
}

TEST(CharacteristicScales, RejectsUnphysicalInputs) {
  cp::ScaleInputs in;
  in.g = 0.0;
  EXPECT_THROW((void)cp::characteristic_scales(in), std::invalid_argument);
  in = {};
  in.mu_g = -1.0;
  EXPECT_THROW((void)cp::characteristic_scales(in), std::invalid_argument);
}
