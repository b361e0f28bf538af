// Particle <-> grid mapping (kernel.hpp, coupling.hpp): conservation, periodic faces,
// hand-derived weights, the transpose property behind momentum conservation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "solver/coupling/two_way_coupling.hpp"
#include "solver/coupling/kernel.hpp"
#include "tests/coupling/helpers.hpp"

namespace cgcm::coupling {
namespace {

using namespace cgcm::gas;  // the gas solver the coupling drives

using test::Cloud;

double sum(const std::vector<double>& a) { return std::accumulate(a.begin(), a.end(), 0.0); }

// Hand values: quadratic B-spline at t = x/h - nearest node = 0.25 -> (1/32, 11/16, 9/32);
// linear at t = 0.25 -> (3/4, 1/4).
TEST(GasKernel, HandDerivedWeights) {
  const double h = 2.0;
  const Stencil1D t = stencil_1d((5 + 0.25) * h, h, 0.0, 10, MappingKernel::tsc);
  EXPECT_EQ(t.idx[0], 4);
  EXPECT_EQ(t.idx[1], 5);
  EXPECT_EQ(t.idx[2], 6);
  EXPECT_DOUBLE_EQ(t.w[0], 1.0 / 32.0);
  EXPECT_DOUBLE_EQ(t.w[1], 11.0 / 16.0);
  EXPECT_DOUBLE_EQ(t.w[2], 9.0 / 32.0);
  const Stencil1D c = stencil_1d((5 + 0.25) * h, h, 0.0, 10, MappingKernel::cic);
  EXPECT_EQ(c.idx[0], 5);
  EXPECT_EQ(c.idx[1], 6);
  EXPECT_DOUBLE_EQ(c.w[0], 0.75);
  EXPECT_DOUBLE_EQ(c.w[1], 0.25);
}

// A particle exactly on the periodic face x = 0 puts half of its volume into the first and
// half into the last cell (cell centres at (i + 1/2) h), for both kernels.
TEST(GasKernel, ParticleOnPeriodicFaceSplitsEvenly) {
  for (MappingKernel k : {MappingKernel::cic, MappingKernel::tsc}) {
    const Stencil1D s = stencil_1d(0.0, 1.0, 0.5, 6, k);
    double w_first = 0, w_last = 0, w_other = 0;
    for (int a = 0; a < s.count; ++a) {
      const double w = s.w[static_cast<std::size_t>(a)];
      if (s.idx[static_cast<std::size_t>(a)] == 0) w_first += w;
      else if (s.idx[static_cast<std::size_t>(a)] == 5) w_last += w;
      else w_other += w;
    }
    EXPECT_DOUBLE_EQ(w_first, 0.5) << to_string(k);
    EXPECT_DOUBLE_EQ(w_last, 0.5) << to_string(k);
    EXPECT_DOUBLE_EQ(w_other, 0.0) << to_string(k);
  }
}

class GasMapping : public ::testing::TestWithParam<MappingKernel> {};

// sum_cells phi V_c = sum_i V_p on every MAC location, to round-off, for particles inside,
// on and beyond the periodic faces.
TEST_P(GasMapping, ConservesSolidVolumeOnEveryLocation) {
  const Grid g(7, 5, 6, 3 * test::kD);
  const Vec3 box{g.length(0), g.length(1), g.length(2)};
  Cloud c = test::random_cloud(400, box, 0.1, 7);
  c.add({0.0, 0.0, 0.0}, {});                       // on a corner
  c.add({box[0], 0.5 * box[1], 1e-20}, {});        // on the upper face
  c.add({-0.3 * box[0], 2.7 * box[1], -5.1 * box[2]}, {});  // far outside: wrapped
  GasSolver gas(g, GasParams{});
  TwoWayCoupling cp(g, CouplingParams{{}, GetParam()});
  cp.map(c.view(), gas);
  const double vp = cp.particle_volume();
  double expected = 0.0;
  for (double r : c.r) expected += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(vp, expected, 1e-14 * expected);
  const double vc = g.cell_volume();
  EXPECT_NEAR(sum(cp.solid_fraction()) * vc, vp, 1e-13 * vp);
  // eps = 1 - phi: int eps + int phi = box volume
  EXPECT_NEAR(sum(cp.fields().eps_cell) * vc + vp, g.volume(), 1e-13 * g.volume());
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(sum(cp.fields().eps_face[static_cast<std::size_t>(d)]) * vc + vp, g.volume(), 1e-13 * g.volume());
  // mixture density = (rho_g int eps + sum m) / V
  const double msum = std::accumulate(c.m.begin(), c.m.end(), 0.0);
  EXPECT_NEAR(cp.fields().mixture_density, (test::kRhoG * (g.volume() - vp) + msum) / g.volume(), 1e-13);
}

// Shifting a particle by whole box lengths leaves every mapped field unchanged.
TEST_P(GasMapping, PeriodicImagesMapIdentically) {
  const Grid g(6, 6, 6, 1.0);
  GasSolver gas(g, GasParams{});
  TwoWayCoupling a(g, CouplingParams{{}, GetParam()}), b(g, CouplingParams{{}, GetParam()});
  Cloud c1, c2;
  c1.add({0.2, 5.9, 3.1}, {}, 0.5);
  c2.add({0.2 + 6.0, 5.9 - 12.0, 3.1 + 18.0}, {}, 0.5);
  a.map(c1.view(), gas);
  b.map(c2.view(), gas);
  for (std::size_t i = 0; i < g.cells(); ++i) {
    EXPECT_NEAR(a.solid_fraction()[i], b.solid_fraction()[i], 1e-13);
    for (std::size_t d = 0; d < 3; ++d)
      EXPECT_NEAR(a.fields().eps_face[d][i], b.fields().eps_face[d][i], 1e-13);
  }
}

// Interpolation is the transpose of the mapping: sum_nodes f (sum_i W q_i) = sum_i q_i f(x_i).
TEST_P(GasMapping, InterpolationIsTransposeOfMapping) {
  const Grid g(5, 4, 6, 0.5);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 4.0);
  for (int loc = 0; loc < 4; ++loc) {
    std::vector<double> f(g.cells()), field(g.cells(), 0.0);
    for (double& v : f) v = u(rng);
    double lhs = 0.0, rhs = 0.0;
    for (int i = 0; i < 50; ++i) {
      const Vec3 x{u(rng), u(rng), u(rng)};
      const double q = u(rng);
      const Stencil3D s = stencil(g, loc, x, GetParam());
      s.scatter(field, q);
      rhs += q * s.gather(f);
    }
    for (std::size_t c = 0; c < g.cells(); ++c) lhs += f[c] * field[c];
    EXPECT_NEAR(lhs, rhs, 1e-12 * std::abs(rhs)) << "location " << loc;
  }
}

// Constants are interpolated exactly everywhere, linear functions exactly away from the
// periodic wrap (both kernels reproduce linear functions).
TEST_P(GasMapping, InterpolatesConstantsAndLinearFunctions) {
  const Grid g(12, 12, 12, 0.1);
  std::vector<double> one(g.cells(), 1.0), lin(g.cells());
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i) {
        const Vec3 x = g.node(kFaceY, i, j, k);
        lin[g.index(i, j, k)] = 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2];
      }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> any(-2.0, 3.0), inner(0.35, 0.85);
  for (int s = 0; s < 100; ++s) {
    const Vec3 xa{any(rng), any(rng), any(rng)};
    EXPECT_NEAR(stencil(g, kFaceY, xa, GetParam()).gather(one), 1.0, 1e-14);
    const Vec3 xi{inner(rng), inner(rng), inner(rng)};
    EXPECT_NEAR(stencil(g, kFaceY, xi, GetParam()).gather(lin), 2.0 * xi[0] - 3.0 * xi[1] + 0.5 * xi[2], 1e-13);
  }
}

// The mapped field is continuous in the particle position (no jump as a particle crosses
// a cell boundary or a periodic face): moving it by 1e-9 h changes phi by O(1e-9).
TEST_P(GasMapping, ContinuousAcrossCellAndPeriodicBoundaries) {
  const Grid g(4, 4, 4, 1.0);
  GasSolver gas(g, GasParams{});
  for (double x0 : {1.0, 1.5, 2.0, 0.0, 4.0}) {  // faces, centres, the periodic face
    TwoWayCoupling a(g, CouplingParams{{}, GetParam()}), b(g, CouplingParams{{}, GetParam()});
    Cloud c1, c2;
    c1.add({x0 - 1e-9, 2.3, 1.7}, {}, 0.4);
    c2.add({x0 + 1e-9, 2.3, 1.7}, {}, 0.4);
    a.map(c1.view(), gas);
    b.map(c2.view(), gas);
    double diff = 0.0;
    for (std::size_t i = 0; i < g.cells(); ++i) diff = std::max(diff, std::abs(a.solid_fraction()[i] - b.solid_fraction()[i]));
    EXPECT_LT(diff, 1e-8) << "x0 = " << x0;
  }
}

// The coupling's sweeps (one weight evaluation per particle, padded lattices, factored sums;
// issue 14) against the direct per-location form of coupling.hpp, written out here with
// Stencil3D (the code before issue 14): phi, eps, K, S, gamma_i, eps_i and f_{g->p,i} agree to
// round-off (different summation order), on grids with 1, 2 and more cells per direction
// (stencils wrapping onto themselves) and for particles on and beyond the periodic faces.
struct Reference {
  std::vector<double> phi_c, gamma, eps;
  FaceField phi_f, K, S;
  std::vector<Vec3> force;
};

Reference reference_coupling(const Grid& g, const Cloud& c, const FaceField& u_before, const GasSolver& after, MappingKernel k) {
  const std::size_t n = g.cells();
  const double inv_vc = 1.0 / g.cell_volume();
  Reference r{std::vector<double>(n, 0.0), {}, {}, make_face_field(g), make_face_field(g), make_face_field(g), {}};
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto st = stencils_all(g, c.x[i], k);
    const double q = 4.0 / 3.0 * std::numbers::pi * c.r[i] * c.r[i] * c.r[i] * inv_vc;
    st[kCellCentre].scatter(r.phi_c, q);
    for (std::size_t d = 0; d < 3; ++d) st[d].scatter(r.phi_f[d], q);
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto st = stencils_all(g, c.x[i], k);
    Vec3 uo{};
    double slip2 = 0.0;
    for (std::size_t d = 0; d < 3; ++d) {
      uo[d] = st[d].gather(u_before[d]);
      slip2 += (uo[d] - c.v[i][d]) * (uo[d] - c.v[i][d]);
    }
    const double eps = 1.0 - st[kCellCentre].gather(r.phi_c);
    const double gam = physics::DragLaw{}.coefficient({2.0 * c.r[i], eps, std::sqrt(slip2), test::kRhoG, test::kMuG});
    r.gamma.push_back(gam);
    r.eps.push_back(eps);
    for (std::size_t d = 0; d < 3; ++d) {
      st[d].scatter(r.K[d], gam * inv_vc);
      st[d].scatter(r.S[d], gam * (c.v[i][d] - uo[d]) * inv_vc);
    }
  }
  for (std::size_t d = 0; d < 3; ++d)
    for (std::size_t cell = 0; cell < n; ++cell) r.S[d][cell] += r.K[d][cell] * u_before[d][cell];
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto st = stencils_all(g, c.x[i], k);
    Vec3 f{};
    for (std::size_t d = 0; d < 3; ++d) {
      double gp = 0.0;
      st[d].for_each([&](std::size_t cell, double w) { gp += w * after.pressure_gradient(static_cast<int>(d), cell); });
      gp += after.mixture_density() * after.params().gravity[d];
      const double vol = 4.0 / 3.0 * std::numbers::pi * c.r[i] * c.r[i] * c.r[i];
      f[d] = -vol * gp + r.gamma[i] * (st[d].gather(after.velocity()[d]) - c.v[i][d]);
    }
    r.force.push_back(f);
  }
  return r;
}

// max |a - b| / max |b|
double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return scale > 0.0 ? diff / scale : diff;
}

TEST_P(GasMapping, SweepsMatchDirectStencilForm) {
  for (const std::array<int, 3> dims : {std::array<int, 3>{7, 5, 6}, std::array<int, 3>{1, 2, 8}, std::array<int, 3>{3, 3, 3}}) {
    const Grid g(dims[0], dims[1], dims[2], 3 * test::kD);
    const Vec3 box{g.length(0), g.length(1), g.length(2)};
    Cloud c = test::random_cloud(60 * g.cells(), box, 0.2, 11);
    c.add({0.0, 0.0, 0.0}, {0.1, 0.0, 0.0});
    c.add({box[0], 0.5 * box[1], 1e-20}, {});
    c.add({-0.3 * box[0], 2.7 * box[1], -5.1 * box[2]}, {0.0, 0.0, -0.2});
    GasParams gp;
    gp.gravity = {0.0, 0.0, -9.81};
    GasSolver gas(g, gp);
    TwoWayCoupling cp(g, CouplingParams{{}, GetParam()});
    cp.initialize(c.view(), gas);
    for (int s = 0; s < 3; ++s) {  // a gas state with u_g and p_g'' nonzero
      cp.step(c.view(), gas, 2e-5, c.f);
      c.advance(2e-5, gp.gravity);
    }
    const FaceField u_before = gas.velocity();
    cp.step(c.view(), gas, 2e-5, c.f);
    const Reference r = reference_coupling(g, c, u_before, gas, GetParam());
    std::vector<double> f_new, f_ref;
    for (std::size_t i = 0; i < c.size(); ++i)
      for (std::size_t d = 0; d < 3; ++d) {
        f_new.push_back(c.f[i][d]);
        f_ref.push_back(r.force[i][d]);
      }
    double worst = relative_difference(cp.solid_fraction(), r.phi_c);
    for (std::size_t d = 0; d < 3; ++d) {
      std::vector<double> phi(g.cells());
      for (std::size_t cell = 0; cell < g.cells(); ++cell) phi[cell] = 1.0 - cp.fields().eps_face[d][cell];
      worst = std::max({worst, relative_difference(phi, r.phi_f[d]), relative_difference(cp.fields().drag_coefficient[d], r.K[d]),
                        relative_difference(cp.fields().drag_source[d], r.S[d])});
    }
    const std::vector<double> gam(cp.drag_coefficients().begin(), cp.drag_coefficients().end());
    const std::vector<double> eps(cp.particle_void_fractions().begin(), cp.particle_void_fractions().end());
    worst = std::max({worst, relative_difference(gam, r.gamma), relative_difference(eps, r.eps), relative_difference(f_new, f_ref)});
    EXPECT_LT(worst, 1e-13) << dims[0] << "x" << dims[1] << "x" << dims[2];
    std::printf("%s %dx%dx%d: max relative difference to the direct form %.2e\n", std::string(to_string(GetParam())).c_str(), dims[0],
                dims[1], dims[2], worst);
  }
}

INSTANTIATE_TEST_SUITE_P(Kernels, GasMapping, ::testing::Values(MappingKernel::cic, MappingKernel::tsc),
                         [](const auto& p) { return std::string(to_string(p.param)); });

}  // namespace
}  // namespace cgcm::coupling
