#include "solver/physics/characteristic_scales.hpp"

#include <numbers>
#include <stdexcept>

namespace cgcm::physics {

double stokes_relaxation_time(double d, double rho_p, double mu_g) noexcept {
  return rho_p * d * d / (18.0 * mu_g);
}

double max_cohesive_force(double hamaker, double d, double s_min) noexcept {
  return hamaker * d / (24.0 * s_min * s_min);  // eq. (3.25), errata #1
}

CharacteristicScales characteristic_scales(const ScaleInputs& in) {
  if (!(in.g > 0.0)) throw std::invalid_argument("characteristic_scales: g must be > 0");
  if (!(in.s_min > 0.0) || !(in.hamaker >= 0.0)) {
    throw std::invalid_argument("characteristic_scales: need s_min > 0 and A >= 0");
  }
  CharacteristicScales c;
  c.particle_mass = in.rho_p * std::numbers::pi * in.d * in.d * in.d / 6.0;
  c.tau_st = stokes_relaxation_time(in.d, in.rho_p, in.mu_g);
  c.v_t = terminal_velocity(SettlingParticle{in.d, in.rho_p, in.g, in.rho_g, in.mu_g}, in.drag, in.buoyancy);
  c.froude = c.v_t * c.v_t / (in.g * in.d);
  c.reynolds = in.rho_g * c.v_t * in.d / in.mu_g;
  c.stokes = in.rho_p / in.rho_g * c.reynolds / 18.0;
  c.f_coh_max = max_cohesive_force(in.hamaker, in.d, in.s_min);
  c.bond = c.f_coh_max / (c.particle_mass * in.g);
  return c;
}

namespace {

constexpr std::string_view kNoBuoyancyDigit =
    "last digit not reproduced by Wen & Yu with buoyancy (cgcm default); agrees within 0.3 %";

ScaleInputs inputs(double d, double g, double hamaker) {
  ScaleInputs in;
  in.d = d;
  in.g = g;
  in.hamaker = hamaker;
  return in;
}

PrintedValue pv(double value, double resolution, int erratum = 0, std::string_view note = {}) {
  return PrintedValue{value, resolution, erratum, note};
}

std::vector<Table1Case> make_table1() {
  std::vector<Table1Case> t;
  {
    Table1Case c{"d75_g9.81", "d = 75 um, g = 9.81 m/s^2, non-cohesive", inputs(75e-6, 9.81, 0.0), {}, {}, {}, {}, {}, {}};
    c.tau_st = pv(0.026, 0.001);
    c.v_t = pv(0.219, 0.001, 15, kNoBuoyancyDigit);
    c.froude = pv(65, 1);
    c.reynolds = pv(1.18, 0.01);
    c.stokes = pv(76, 1);
    t.push_back(c);
  }
  {
    Table1Case c{"d150_g9.81", "d = 150 um, g = 9.81 m/s^2, non-cohesive", inputs(150e-6, 9.81, 0.0), {}, {}, {}, {}, {}, {}};
    c.tau_st = pv(0.104, 0.001);
    c.v_t = pv(0.649, 0.001);
    c.froude = pv(286, 1);
    c.reynolds = pv(7.03, 0.01);
    c.stokes = pv(451, 1);
    t.push_back(c);
  }
  {
    Table1Case c{"d300_g9.81", "d = 300 um, g = 9.81 m/s^2, non-cohesive", inputs(300e-6, 9.81, 0.0), {}, {}, {}, {}, {}, {}};
    c.tau_st = pv(0.417, 0.001);
    c.v_t = pv(1.533, 0.001);
    c.froude = pv(799, 1, 15, kNoBuoyancyDigit);
    c.reynolds = pv(33.23, 0.01, 15, kNoBuoyancyDigit);
    c.stokes = pv(2130, 10);
    t.push_back(c);
  }
  {
    Table1Case c{"d75_g2.45", "d = 75 um, g = 2.45 m/s^2, non-cohesive", inputs(75e-6, 2.45, 0.0), {}, {}, {}, {}, {}, {}};
    c.tau_st = pv(0.026, 0.001);
    c.v_t = pv(0.0597, 0.0001, 15, kNoBuoyancyDigit);
    c.froude = pv(19, 1);
    c.reynolds = pv(0.32, 0.01);
    c.stokes = pv(20, 1, 14, "printed 20; Table 1's own v_t gives 20.7, read as 21");
    t.push_back(c);
  }
  {
    Table1Case c{"d75_A1e-19", "d = 75 um, g = 9.81 m/s^2, A^R = 1e-19 J", inputs(75e-6, 9.81, 1e-19), {}, {}, {}, {}, {}, {}};
    c.bond = pv(96, 1);
    t.push_back(c);
  }
  {
    Table1Case c{"d75_A1e-18", "d = 75 um, g = 9.81 m/s^2, A^R = 1e-18 J", inputs(75e-6, 9.81, 1e-18), {}, {}, {}, {}, {}, {}};
    c.bond = pv(960, 10, 18, "the paper scales the rounded 96; computed 961.4, compare at 0.5 %");
    t.push_back(c);
  }
  {
    Table1Case c{"d75_A4e-18", "d = 75 um, g = 9.81 m/s^2, A^R = 4e-18 J (Table 1 only, errata #16)",
                 inputs(75e-6, 9.81, 4e-18), {}, {}, {}, {}, {}, {}};
    c.bond = pv(3840, 10, 18, "the paper scales the rounded 96; computed 3845.6, compare at 0.5 %");
    t.push_back(c);
  }
  return t;
}

}  // namespace

const std::vector<Table1Case>& table1_cases() {
  static const std::vector<Table1Case> cases = make_table1();
  return cases;
}

const Table1Case* find_table1_case(std::string_view name) noexcept {
  for (const auto& c : table1_cases()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const Table1Cohesion& table1_modified_cohesion() {
  static const Table1Cohesion t{ModifiedCohesionInputs{7.0e10, 1.0e6, 1.0e-9, 37.5e-6, 37.5e-6},
                                PrintedValue{1.641e-7, 1e-10, 0, {}}, PrintedValue{1.548e-7, 1e-10, 0, {}}};
  return t;
}

}  // namespace cgcm::physics
