#include "solver/coupling/cfd_dem_step.hpp"

#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "solver/dem/diverged.hpp"

namespace cgcm::coupling {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
}  // namespace

CfdDemStep::CfdDemStep(dem::System& dem, GasSolver& gas, TwoWayCoupling& coupling, int dem_steps_per_gas_step)
    : dem_(&dem), gas_(&gas), coupling_(&coupling), n_sub_(dem_steps_per_gas_step) {
  if (n_sub_ < 1) throw std::invalid_argument("CfdDemStep: dem_steps_per_gas_step must be >= 1");
  const Grid& g = gas.grid();
  for (int d = 0; d < 3; ++d) {
    const double lg = g.length(d), ld = dem.box().length[d];
    if (std::abs(lg - ld) > 1e-12 * ld) throw std::invalid_argument("CfdDemStep: gas grid and DEM box lengths differ");
    if (gas.params().gravity[static_cast<std::size_t>(d)] != dem.config().gravity[d])
      throw std::invalid_argument("CfdDemStep: gas and DEM gravity differ");
  }
  if (coupling.grid().dims() != g.dims() || coupling.grid().h() != g.h())
    throw std::invalid_argument("CfdDemStep: coupling and gas grids differ");
  coupling_->initialize(view(), *gas_);
}

ParticleView CfdDemStep::view() const {
  const dem::Particles& p = dem_->particles();
  const std::size_t n = p.n_owned;  // the owned particles lead every array; ghosts follow
  return ParticleView{std::span(p.x.data(), n), std::span(p.v.data(), n), std::span(p.radius.data(), n),
                      std::span(p.mass.data(), n)};
}

GasStepStats CfdDemStep::step(std::vector<dem::PairForce>* record_last) {
  const auto t0 = Clock::now();
  const ParticleView pv = view();
  coupling_->map(pv, *gas_);
  const auto t1 = Clock::now();
  const GasStepStats st = gas_->step(gas_dt(), &coupling_->fields());
  const auto t2 = Clock::now();
  const double cfl = gas_->cfl(gas_dt()).convective;
  if (!(cfl <= max_cfl_))
    throw dem::DivergedError("CfdDemStep: gas CFL " + std::to_string(cfl) + " exceeds " + std::to_string(max_cfl_) +
                             " at t = " + std::to_string(gas_->time()) + " s (the gas velocity is exploding); use fewer DEM steps per gas step");
  f_.resize(pv.size());
  coupling_->particle_forces(*gas_, f_);
  dem_->set_external_forces(f_);
  const auto t3 = Clock::now();
  if (record_last == nullptr) {
    dem_->run(static_cast<std::size_t>(n_sub_));
  } else {
    dem_->run(static_cast<std::size_t>(n_sub_ - 1));
    dem_->step_and_record(*record_last);
  }
  const auto t4 = Clock::now();
  cost_.mapping += seconds(t0, t1);
  cost_.gas += seconds(t1, t2);
  cost_.interpolation += seconds(t2, t3);
  cost_.dem += seconds(t3, t4);
  cost_.pressure_iterations += static_cast<std::size_t>(st.pressure.iterations);
  ++cost_.gas_steps;
  return st;
}

Vec3 CfdDemStep::total_momentum() const {
  const dem::Particles& p = dem_->particles();
  const gas::Distribution* dist = gas_->distribution();
  Vec3 m = dist ? Vec3{} : gas_->momentum();
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (int d = 0; d < 3; ++d) m[static_cast<std::size_t>(d)] += p.mass[i] * p.v[i][d];
  if (dist) {
    const Vec3 gas = gas_->momentum();
    for (std::size_t d = 0; d < 3; ++d) m[d] = gas[d] + dist->sum(m[d]);
  }
  return m;
}

}  // namespace cgcm::coupling
