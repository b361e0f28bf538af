// Per-cell fields on hand-built snapshots with answers derived by hand (README formulas).
#include "figures/analysis/cell_fields.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "test_helpers.hpp"

using namespace cgcm::analysis;
using cgcm::analysis::testing::add_pair;
using cgcm::analysis::testing::add_particle;
using cgcm::Vec3;

namespace {

constexpr double d = 1e-4;  // particle diameter [m]

// Simple cubic lattice of spacing 1.5 d in a box of (3 n) d: 2 x 2 x 2 particles per 3 d
// cell, each 0.75 d from the cell faces (so even the divided mapping puts every part of a
// particle, at most 0.909 d/2 from its centre, in the particle's own cell).
// Lattice site (a, b, c), a in [0, 2n): x = (a + 1/2) 1.5 d.
struct Lattice {
  int n_cells_per_dir;
  int sites() const { return 2 * n_cells_per_dir; }
  std::uint32_t id(int a, int b, int c) const {
    const int s = sites();
    auto w = [s](int k) { return ((k % s) + s) % s; };
    return static_cast<std::uint32_t>(w(a) + s * (w(b) + s * w(c)));
  }
  Vec3 x(int a, int b, int c) const { return {(a + 0.5) * 1.5 * d, (b + 0.5) * 1.5 * d, (c + 0.5) * 1.5 * d}; }
  double box() const { return 3.0 * d * n_cells_per_dir; }
};

cgcm::io::Snapshot lattice_snapshot(const Lattice& L) {
  cgcm::io::Snapshot s;
  s.box_length = {L.box(), L.box(), L.box()};
  for (int c = 0; c < L.sites(); ++c) {
    for (int b = 0; b < L.sites(); ++b) {
      for (int a = 0; a < L.sites(); ++a) add_particle(s, L.x(a, b, c), 0.5 * d);
    }
  }
  return s;
}

}  // namespace

TEST(CellFields, LatticeAtRestWithPrescribedPairForces) {
  const Lattice L{3};  // 27 cells, 216 particles
  cgcm::io::Snapshot s = lattice_snapshot(L);
  // Every x-neighbour pair (a, a+1) pushes apart with F along x: branch x_i - x_j = +1.5 d x
  // for i = (a+1), j = a, force on i from j = +F x. Plus a tangential force G y (on i from j).
  const double F = 1e-3, G = 2e-4;
  for (int c = 0; c < L.sites(); ++c) {
    for (int b = 0; b < L.sites(); ++b) {
      for (int a = 0; a < L.sites(); ++a) add_pair(s, L.id(a + 1, b, c), L.id(a, b, c), {1.5 * d, 0, 0}, {F, 0, 0}, {0, G, 0});
    }
  }
  const MappingMesh mesh(s.box_length, 3 * d);
  ASSERT_EQ(mesh.n_cells(), 27u);
  const double Vc = 27 * d * d * d;
  for (Mapping mapping : {Mapping::centre, Mapping::divided}) {
    const CellFields f = compute_cell_fields(s, mesh, {mapping, PairSplit::half_half});
    for (std::size_t c = 0; c < 27; ++c) {
      EXPECT_NEAR(f.count[c], 8.0, 1e-12);
      EXPECT_NEAR(f.phi[c], 8.0 * std::numbers::pi / 6.0 / 27.0, 1e-12);
      EXPECT_NEAR(f.rho_s[c], 1500.0, 1e-9);
      EXPECT_DOUBLE_EQ(f.T[c], 0.0);
      EXPECT_TRUE(f.sigma_kin[c].isZero(0.0));
      // Hand value: 8 particles x 2 x-pairs x 1/2 x (1.5 d) x F (xx) and x G (xy) per cell.
      EXPECT_NEAR(f.sigma_col[c](0, 0), 8 * 2 * 0.5 * 1.5 * d * F / Vc, 1e-9);
      EXPECT_NEAR(f.sigma_col[c](0, 1), 8 * 2 * 0.5 * 1.5 * d * G / Vc, 1e-9);
      EXPECT_NEAR(f.sigma_col[c](1, 0), 0.0, 1e-12);
      EXPECT_NEAR(f.sigma[c](1, 1), 0.0, 1e-12);
      EXPECT_NEAR(f.sigma[c](2, 2), 0.0, 1e-12);
      EXPECT_NEAR(f.Z[c], 2.0, 1e-12);
      ASSERT_EQ(f.gradient_valid[c], 1);
      EXPECT_TRUE(f.grad_u[c].isZero(0.0));
      EXPECT_DOUBLE_EQ(f.production[c], 0.0);
      EXPECT_DOUBLE_EQ(f.gamma_dot[c], 0.0);
    }
  }
  // The literal eq. (2.15): only the 4 pairs inside each cell (2 per x-row, ... 1 internal
  // pair per row of 2, 4 rows) count, the 216 - 27 * 4 = 108 straddling pairs are dropped.
  const CellFields lit = compute_cell_fields(s, mesh, {Mapping::centre, PairSplit::same_cell_only});
  EXPECT_EQ(lit.pairs_dropped, 108u);
  EXPECT_EQ(lit.pairs_used, 108u);
  for (std::size_t c = 0; c < 27; ++c) EXPECT_NEAR(lit.sigma_col[c](0, 0), 4 * 1.5 * d * F / Vc, 1e-9);
}

TEST(CellFields, GapPairsAreTheCohesivePartOfTheVirial) {
  // The lattice's x-pairs pull together (F < 0, cohesion) and are flagged in contact on every
  // other plane c: sigma_gap holds the virial of the pairs not in contact alone, Z counts only
  // the contacts.
  const Lattice L{3};
  cgcm::io::Snapshot s = lattice_snapshot(L);
  const double F = -1e-3;
  for (int c = 0; c < L.sites(); ++c) {
    for (int b = 0; b < L.sites(); ++b) {
      for (int a = 0; a < L.sites(); ++a)
        add_pair(s, L.id(a + 1, b, c), L.id(a, b, c), {1.5 * d, 0, 0}, {F, 0, 0}, {}, c % 2 == 0);
    }
  }
  const MappingMesh mesh(s.box_length, 3 * d);
  const CellFields f = compute_cell_fields(s, mesh, {Mapping::centre, PairSplit::half_half});
  const double Vc = 27 * d * d * d;
  for (std::size_t c = 0; c < 27; ++c) {
    // each cell holds two planes of the lattice, one of them in contact
    EXPECT_NEAR(f.sigma_col[c](0, 0), 8 * 2 * 0.5 * 1.5 * d * F / Vc, 1e-9);
    EXPECT_NEAR(f.sigma_gap[c](0, 0), 0.5 * f.sigma_col[c](0, 0), 1e-9);
    EXPECT_NEAR(f.Z[c], 1.0, 1e-12);
  }
}

TEST(CellFields, GasWorkOnTheFluctuationsByHand) {
  // The lattice with velocities +-delta along x alternating with a (zero mean in every cell,
  // so u_s = 0 and c_i = v_i), the pairs (a + 1, a) inside each cell (a even) pushing apart
  // with F along x. Besides its pair force each particle feels m g and a drag -gamma v_i:
  // the pair forces and gravity do no gas work, the drag -gamma sum |v|^2 = -8 gamma delta^2
  // per cell. A snapshot without gas fields has none (0, not the round-off of force less
  // pair forces).
  const Lattice L{3};
  cgcm::io::Snapshot s = lattice_snapshot(L);
  const double F = 2e-3, delta = 0.05, gamma = 3e-6;
  const Vec3 g{0.0, 0.0, -9.81};
  for (int c = 0; c < L.sites(); ++c) {
    for (int b = 0; b < L.sites(); ++b) {
      for (int a = 0; a < L.sites(); ++a) {
        const std::uint32_t k = L.id(a, b, c);
        s.velocity[k] = {a % 2 == 0 ? delta : -delta, 0.0, 0.0};
        s.force[k] = s.mass[k] * g - gamma * s.velocity[k] + Vec3{a % 2 == 0 ? -F : F, 0.0, 0.0};
        if (a % 2 == 0) add_pair(s, L.id(a + 1, b, c), k, {1.5 * d, 0, 0}, {F, 0, 0});
      }
    }
  }
  const MappingMesh mesh(s.box_length, 3 * d);
  const double Vc = 27 * d * d * d;
  for (std::size_t c = 0; c < 27; ++c) EXPECT_EQ(compute_cell_fields(s, mesh).gas_work[c], 0.0);
  s.gas.emplace();
  for (Mapping mapping : {Mapping::centre, Mapping::divided}) {
    const CellFields f = compute_cell_fields(s, mesh, {mapping, PairSplit::half_half});
    for (std::size_t c = 0; c < 27; ++c) {
      EXPECT_NEAR(f.u_s[c].x, 0.0, 1e-15);
      EXPECT_NEAR(f.gas_work[c] * Vc / (-8 * gamma * delta * delta), 1.0, 1e-9);
    }
  }
}

TEST(CellFields, VolumeIsConserved) {
  // Random polydisperse spheres, some across the periodic faces: sum_c phi_c V_c = sum V_p
  // for both mappings, and the cell mass equals the particle mass.
  std::mt19937_64 rng(11);
  const double Lb = 12 * d;
  std::uniform_real_distribution<double> pos(0.0, Lb), rad(0.3 * d, 0.6 * d);
  cgcm::io::Snapshot s;
  s.box_length = {Lb, Lb, 1.5 * Lb};
  double vp = 0.0, mp = 0.0;
  for (int i = 0; i < 500; ++i) {
    const double r = rad(rng);
    add_particle(s, {pos(rng), pos(rng), 1.5 * pos(rng)}, r, {0.1, 0.0, 0.0});
    vp += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    mp += s.mass.back();
  }
  const MappingMesh mesh(s.box_length, 3 * d);
  for (Mapping mapping : {Mapping::centre, Mapping::divided}) {
    const CellFields f = compute_cell_fields(s, mesh, {mapping, PairSplit::half_half});
    double v = 0.0, m = 0.0, n = 0.0;
    for (std::size_t c = 0; c < f.n_cells; ++c) {
      v += f.phi[c] * f.cell_volume;
      m += f.mass[c];
      n += f.count[c];
    }
    EXPECT_NEAR(v / vp, 1.0, 1e-13);
    EXPECT_NEAR(m / mp, 1.0, 1e-13);
    EXPECT_NEAR(n, 500.0, 1e-10);
  }
}

TEST(CellFields, LinearVelocityFieldWithKnownFluctuations) {
  // u = A x on the lattice plus fluctuations delta that cancel in point-mirror pairs within
  // every cell: the mass-weighted cell velocity is exactly A x_c, trilinear interpolation of
  // a linear field is exact, so in interior cells (not touching the periodic seam of the
  // non-periodic field A x) grad u_s = A^T ((grad u)_ab = d u_b/d x_a = A_ba), c_i = delta_i,
  // T = sum |delta|^2 / (3 * 8), sigma_kin = sum m delta (x) delta / V_c.
  const Lattice L{5};  // 125 cells of 3 d, interior cells i, j, k in [1, 3]
  cgcm::io::Snapshot s = lattice_snapshot(L);
  Eigen::Matrix3d A;
  A << 30.0, -20.0, 10.0, 5.0, -12.0, 40.0, -8.0, 25.0, 7.0;  // [1/s]
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.01);
  std::vector<Vec3> delta(s.n_particles());
  const int n = L.sites();
  for (int c = 0; c < n; ++c) {
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        // within a cell the sites are (2I + {0,1}, ...); the mirror of offset o is 1 - o
        if (a % 2 == 1) continue;  // assign the a-even site and its mirror
        const Vec3 dv{g(rng), g(rng), g(rng)};
        const int ma = a + 1, mb = (b % 2 == 0) ? b + 1 : b - 1, mc = (c % 2 == 0) ? c + 1 : c - 1;
        delta[L.id(a, b, c)] = dv;
        delta[L.id(ma, mb, mc)] = -dv;
      }
    }
  }
  for (std::size_t i = 0; i < s.n_particles(); ++i) {
    const Vec3 x = s.position[i];
    const Eigen::Vector3d u = A * Eigen::Vector3d(x.x, x.y, x.z);
    s.velocity[i] = Vec3{u(0), u(1), u(2)} + delta[i];
  }
  const MappingMesh mesh(s.box_length, 3 * d);
  const CellFields f = compute_cell_fields(s, mesh);
  const double Vc = 27 * d * d * d;
  const double m = s.mass[0];
  const double divA = A.trace();
  const Eigen::Matrix3d S = 0.5 * (A + A.transpose()) - divA / 3.0 * Eigen::Matrix3d::Identity();
  int checked = 0;
  for (std::size_t c = 0; c < mesh.n_cells(); ++c) {
    const auto ijk = mesh.ijk(c);
    if (ijk[0] < 1 || ijk[0] > 3 || ijk[1] < 1 || ijk[1] > 3 || ijk[2] < 1 || ijk[2] > 3) continue;
    ++checked;
    // hand sums over the 8 particles of the cell
    double sum2 = 0.0;
    Eigen::Matrix3d kin = Eigen::Matrix3d::Zero();
    for (int dc = 0; dc < 2; ++dc) {
      for (int db = 0; db < 2; ++db) {
        for (int da = 0; da < 2; ++da) {
          const Vec3 dv = delta[L.id(2 * static_cast<int>(ijk[0]) + da, 2 * static_cast<int>(ijk[1]) + db,
                                     2 * static_cast<int>(ijk[2]) + dc)];
          const Eigen::Vector3d e(dv.x, dv.y, dv.z);
          sum2 += e.squaredNorm();
          kin += m * e * e.transpose();
        }
      }
    }
    kin /= Vc;
    const Vec3 xc = mesh.cell_centre(c);
    const Eigen::Vector3d uc = A * Eigen::Vector3d(xc.x, xc.y, xc.z);
    EXPECT_NEAR(f.u_s[c].x, uc(0), 1e-12);
    EXPECT_NEAR(f.u_s[c].z, uc(2), 1e-12);
    ASSERT_EQ(f.gradient_valid[c], 1);
    EXPECT_TRUE(f.grad_u[c].isApprox(A.transpose(), 1e-10)) << f.grad_u[c];
    EXPECT_NEAR(f.div_u[c], divA, 1e-9);
    EXPECT_TRUE(f.S[c].isApprox(S, 1e-10));
    EXPECT_NEAR(f.gamma_dot[c], std::sqrt(2.0 * (S.array() * S.array()).sum()), 1e-9);
    EXPECT_NEAR(f.T[c] / (sum2 / 24.0), 1.0, 1e-10);
    EXPECT_TRUE(f.sigma_kin[c].isApprox(kin, 1e-10));
    EXPECT_NEAR(f.production[c] / (-(kin.array() * A.transpose().array()).sum()), 1.0, 1e-10);
    // tau = -sigma + tr/3; mu_s = tau:2S / 2S:2S (3.9), sigma = sigma_kin here
    const Eigen::Matrix3d tau = -kin + kin.trace() / 3.0 * Eigen::Matrix3d::Identity();
    EXPECT_NEAR(f.mu_s[c] / ((tau.array() * 2.0 * S.array()).sum() / (4.0 * (S.array() * S.array()).sum())), 1.0,
                1e-10);
    // the cell's shear stress: mu_s,c gamma_dot_c
    EXPECT_NEAR(f.tau_s[c] / (f.mu_s[c] * f.gamma_dot[c]), 1.0, 1e-12);
    EXPECT_NEAR(f.tau_s_kin[c] / f.tau_s[c], 1.0, 1e-12);  // no pairs: all kinetic
    EXPECT_EQ(f.tau_s_gap[c], 0.0);
    // kinetic identity: rho_s phi T = (1/3) tr sigma_kin
    EXPECT_NEAR(f.rho_s[c] * f.phi[c] * f.T[c] / third_trace(f.sigma_kin[c]), 1.0, 1e-12);
  }
  EXPECT_EQ(checked, 27);
}

TEST(CellFields, RandomFluctuationsGiveTemperatureToSamplingError) {
  // Uniform flow u_0 plus Gaussian fluctuations of variance s^2 per component, 27 particles
  // per cell on a jittered lattice: T_c estimates s^2 (1 - bias), the bias of subtracting
  // the cell's own mean is O(1/N_c); averaged over 1000 cells x 27 particles, the mean of T
  // must be s^2 (1 - 1/27)-ish: we check s^2 within the hand bound below.
  // Hand bound: with c_i = delta_i - mean(delta) (cell mean, exact for a uniform u_s when the
  // 8-cell interpolation stencil is replaced by the cell itself), E[T] = s^2 (N - 1)/N. The
  // trilinear stencil mixes neighbour means, E[T] lies between s^2 (N-1)/N and s^2 (1 + 1/N).
  const double s2 = 1e-4;  // (0.01 m/s)^2
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g(0.0, std::sqrt(s2));
  std::uniform_real_distribution<double> jit(-0.3 * d, 0.3 * d);
  cgcm::io::Snapshot s;
  const int sites = 30;  // spacing d, box 30 d: 10^3 cells of 3 d, 27 particles each
  s.box_length = {sites * d, sites * d, sites * d};
  for (int c = 0; c < sites; ++c) {
    for (int b = 0; b < sites; ++b) {
      for (int a = 0; a < sites; ++a) {
        add_particle(s, {(a + 0.5) * d + jit(rng), (b + 0.5) * d + jit(rng), (c + 0.5) * d + jit(rng)}, 0.2 * d,
                     {0.5 + g(rng), -0.2 + g(rng), g(rng)});
      }
    }
  }
  const MappingMesh mesh(s.box_length, 3 * d);
  const CellFields f = compute_cell_fields(s, mesh, {Mapping::centre, PairSplit::half_half});
  double T = 0.0;
  for (std::size_t c = 0; c < f.n_cells; ++c) T += f.T[c];
  T /= static_cast<double>(f.n_cells);
  // Sampling error of the mean of 27000 * 3 squared Gaussians: s^2 sqrt(2 / 81000) = 0.005 s^2.
  const double N = 27.0, se = s2 * std::sqrt(2.0 / 81000.0);
  EXPECT_GT(T, s2 * (N - 1.0) / N - 4.0 * se);
  EXPECT_LT(T, s2 * (1.0 + 1.0 / N) + 4.0 * se);
}

TEST(CellFields, PairStraddlingAPeriodicFace) {
  // Two overlapping particles across the face x = 0 of a 9 d box: i at 0.2 d, j at
  // L - 0.3 d, branch (minimum image) x_i - x_j = +0.5 d, repulsive force F on i.
  const double Lb = 9 * d, F = 3e-3;
  cgcm::io::Snapshot s;
  s.box_length = {Lb, Lb, Lb};
  add_particle(s, {0.2 * d, 4.5 * d, 4.5 * d}, 0.3 * d);
  add_particle(s, {Lb - 0.3 * d, 4.5 * d, 4.5 * d}, 0.3 * d);
  add_pair(s, 0, 1, {0.5 * d, 0, 0}, {F, 0, 0});
  const MappingMesh mesh(s.box_length, 3 * d);
  const double Vc = 27 * d * d * d;
  const std::size_t c0 = mesh.index(0, 1, 1), c2 = mesh.index(2, 1, 1);
  {  // centre mapping, half to each particle's cell
    const CellFields f = compute_cell_fields(s, mesh, {Mapping::centre, PairSplit::half_half});
    EXPECT_NEAR(f.sigma_col[c0](0, 0), 0.5 * 0.5 * d * F / Vc, 1e-9);
    EXPECT_NEAR(f.sigma_col[c2](0, 0), 0.5 * 0.5 * d * F / Vc, 1e-9);
    EXPECT_NEAR(f.Z[c0], 1.0, 1e-15);
    EXPECT_EQ(f.pairs_dropped, 0u);
  }
  {  // divided mapping: the parts spill over the face, the total is still r (x) f
    const CellFields f = compute_cell_fields(s, mesh, {Mapping::divided, PairSplit::half_half});
    double total = 0.0;
    for (std::size_t c = 0; c < f.n_cells; ++c) total += f.sigma_col[c](0, 0) * Vc;
    EXPECT_NEAR(total / (0.5 * d * F), 1.0, 1e-13);
    EXPECT_GT(f.sigma_col[c0](0, 0), 0.0);
    EXPECT_GT(f.sigma_col[c2](0, 0), 0.0);
  }
  {  // literal eq. (2.15): the pair is in two cells and is dropped
    const CellFields f = compute_cell_fields(s, mesh, {Mapping::centre, PairSplit::same_cell_only});
    EXPECT_EQ(f.pairs_dropped, 1u);
    for (std::size_t c = 0; c < f.n_cells; ++c) EXPECT_DOUBLE_EQ(f.sigma_col[c](0, 0), 0.0);
  }
  // an unknown id is an error
  add_pair(s, 0, 7, {0.5 * d, 0, 0}, {F, 0, 0});
  EXPECT_THROW((void)compute_cell_fields(s, mesh), std::invalid_argument);
}

TEST(CellFields, SlipVelocityFromAGasField) {
  const Lattice L{3};
  cgcm::io::Snapshot s = lattice_snapshot(L);
  for (auto& v : s.velocity) v = {0.1, 0.0, 0.0};
  const MappingMesh mesh(s.box_length, 3 * d);
  std::vector<Vec3> ug(mesh.n_cells(), Vec3{0.1, 0.3, -0.4});
  const CellFields f = compute_cell_fields(s, mesh, {}, ug);
  for (std::size_t c = 0; c < f.n_cells; ++c) EXPECT_NEAR(f.u_slip[c], 0.5, 1e-14);
  const CellFields none = compute_cell_fields(s, mesh);
  EXPECT_TRUE(std::isnan(none.u_slip[0]));
  ug.pop_back();
  EXPECT_THROW((void)compute_cell_fields(s, mesh, {}, ug), std::invalid_argument);
}
