#include "solver/gas/pressure_solver.hpp"

#include <fftw3.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace cgcm::gas {

namespace {
double dot(std::span<const double> a, std::span<const double> b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
double mean(std::span<const double> a) {
  return std::accumulate(a.begin(), a.end(), 0.0) / static_cast<double>(a.size());
}
}  // namespace

// FFTW plans and buffers for the constant-coefficient inverse.
struct PressureSolver::Fft {
  std::size_t n_real = 0, n_complex = 0;
  double* real = nullptr;
  fftw_complex* spec = nullptr;
  fftw_plan forward = nullptr, backward = nullptr;
  std::vector<double> inv_eig;  // 1 / (eigenvalue N) per spectral entry, 0 for the mean mode

  explicit Fft(const Grid& g) {
    const int nx = g.n(0), ny = g.n(1), nz = g.n(2);
    const int nxc = nx / 2 + 1;
    n_real = g.cells();
    n_complex = static_cast<std::size_t>(nz) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nxc);
    real = fftw_alloc_real(n_real);
    spec = fftw_alloc_complex(n_complex);
    if (real == nullptr || spec == nullptr) throw std::bad_alloc();
    // Row-major (nz, ny, nx): x is the fastest index, as in Grid::index.
    forward = fftw_plan_dft_r2c_3d(nz, ny, nx, real, spec, FFTW_ESTIMATE);
    backward = fftw_plan_dft_c2r_3d(nz, ny, nx, spec, real, FFTW_ESTIMATE);
    if (forward == nullptr || backward == nullptr) throw std::runtime_error("PressureSolver: FFTW planning failed");
    inv_eig.resize(n_complex);
    const double h2 = g.h() * g.h();
    auto lam = [h2](int k, int n) { return (2.0 - 2.0 * std::cos(2.0 * std::numbers::pi * k / n)) / h2; };
    const double norm = static_cast<double>(n_real);  // FFTW transforms are unnormalised
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nxc; ++i) {
          const std::size_t s = static_cast<std::size_t>(i) + static_cast<std::size_t>(nxc) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * static_cast<std::size_t>(k));
          const double e = lam(i, nx) + lam(j, ny) + lam(k, nz);
          inv_eig[s] = (i == 0 && j == 0 && k == 0) ? 0.0 : 1.0 / (e * norm);
        }
  }
  ~Fft() {
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
    fftw_free(real);
    fftw_free(spec);
  }
  Fft(const Fft&) = delete;
  Fft& operator=(const Fft&) = delete;
};

PressureSolver::PressureSolver(const Grid& grid, PressureSolverParams params)
    : grid_(&grid), params_(params), fft_(std::make_unique<Fft>(grid)) {}
PressureSolver::~PressureSolver() = default;
PressureSolver::PressureSolver(PressureSolver&&) noexcept = default;
PressureSolver& PressureSolver::operator=(PressureSolver&&) noexcept = default;

void PressureSolver::apply(const FaceField& c, std::span<const double> x, std::span<double> y) const {
  const Grid& g = *grid_;
  const double inv_h2 = 1.0 / (g.h() * g.h());
  const std::size_t nc = g.cells();
  for (std::size_t i = 0; i < nc; ++i) {
    double s = 0.0;
    for (int d = 0; d < 3; ++d) {
      const std::size_t lo = g.lower(i, d), hi = g.upper(i, d);
      const auto& cd = c[static_cast<std::size_t>(d)];
      // flux c grad p on the lower face (i) and the upper face (= lower face of hi)
      s += cd[hi] * (x[hi] - x[i]) - cd[i] * (x[i] - x[lo]);
    }
    y[i] = -s * inv_h2;
  }
}

void PressureSolver::precondition(double c_mean, std::span<const double> r, std::span<double> z) {
  Fft& f = *fft_;
  std::copy(r.begin(), r.end(), f.real);
  fftw_execute(f.forward);
  const double s = 1.0 / c_mean;
  for (std::size_t k = 0; k < f.n_complex; ++k) {
    const double w = f.inv_eig[k] * s;
    f.spec[k][0] *= w;
    f.spec[k][1] *= w;
  }
  fftw_execute(f.backward);
  std::copy(f.real, f.real + f.n_real, z.begin());
}

PressureSolveStats PressureSolver::solve(const FaceField& c, std::span<const double> b_in, std::span<double> p) {
  const std::size_t n = grid_->cells();
  if (b_in.size() != n || p.size() != n) throw std::invalid_argument("PressureSolver::solve: field size mismatch");
  double c_sum = 0.0;
  for (const auto& cd : c)
    for (double v : cd) {
      if (!(v > 0.0)) throw std::invalid_argument("PressureSolver::solve: face coefficients must be > 0");
      c_sum += v;
    }
  const double c_mean = c_sum / static_cast<double>(3 * n);

  std::vector<double> b(b_in.begin(), b_in.end());
  const double bm = mean(b);
  for (double& v : b) v -= bm;
  const double pm = mean(p);
  for (double& v : p) v -= pm;

  PressureSolveStats st;
  st.rhs_norm = std::sqrt(dot(b, b));
  std::vector<double> r(n), z(n), q(n), Aq(n);
  apply(c, p, Aq);
  for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - Aq[i];
  double rnorm = std::sqrt(dot(r, r));
  st.initial_residual = rnorm;
  const double target = std::max(params_.rtol * st.rhs_norm, params_.atol);
  if (rnorm <= target) {
    st.residual = rnorm;
    return st;
  }
  precondition(c_mean, r, z);
  q = z;
  double rz = dot(r, z);
  for (int it = 1; it <= params_.max_iterations; ++it) {
    apply(c, q, Aq);
    const double alpha = rz / dot(q, Aq);
    for (std::size_t i = 0; i < n; ++i) {
      p[i] += alpha * q[i];
      r[i] -= alpha * Aq[i];
    }
    rnorm = std::sqrt(dot(r, r));
    st.iterations = it;
    if (rnorm <= target) break;
    precondition(c_mean, r, z);
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    for (std::size_t i = 0; i < n; ++i) q[i] = z[i] + beta * q[i];
  }
  st.residual = rnorm;
  if (rnorm > target)
    throw std::runtime_error("PressureSolver: no convergence in " + std::to_string(params_.max_iterations) +
                             " iterations (residual " + std::to_string(rnorm) + ", target " + std::to_string(target) + ")");
  const double pm2 = mean(p);
  for (double& v : p) v -= pm2;
  return st;
}

}  // namespace cgcm::gas
