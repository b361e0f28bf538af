#include "solver/parallel/hypre_pressure.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace cgcm::parallel {

namespace {

// Stencil entry e: 0 the cell itself, 1 + 2 d its lower neighbour along d, 2 + 2 d its upper.
constexpr int kEntries = 7;
constexpr int kHaloTag = 7150;  // distinct from the DEM halo's tags on the same communicator

// PFMG as a CG preconditioner: one V-cycle from a zero guess, one pre- and one post-sweep
// of weighted Jacobi with Galerkin coarse operators. Jacobi keeps the cycle symmetric and
// positive for any extents; symmetric red/black Gauss-Seidel (type 2, which hypre pairs
// with non-Galerkin coarse operators) saved a few iterations on 12 x 10 x 16 and
// 80 x 80 x 320 but took 397 instead of 13 on the workstation grid 8 x 8 x 32.
constexpr int kRelaxType = 1;

void check(HYPRE_Int err, const char* what) {
  if (err != 0) {
    HYPRE_ClearAllErrors();
    throw std::runtime_error(std::string("HyprePressureSolver: ") + what + " failed (hypre error " +
                             std::to_string(err) + ")");
  }
}

void init_hypre_once() {
  static const bool initialised = [] {
    HYPRE_Init();
    return true;
  }();
  (void)initialised;
}

double dot(std::span<const double> a, std::span<const double> b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

// Local cell coordinates of linear index c.
std::array<int, 3> coords_of(const LocalBlock& blk, std::size_t c) {
  const auto nx = static_cast<std::size_t>(blk.n[0]), ny = static_cast<std::size_t>(blk.n[1]);
  return {static_cast<int>(c % nx), static_cast<int>((c / nx) % ny), static_cast<int>(c / (nx * ny))};
}

// c[d] on the UPPER d-face of every local cell. That face is the lower d-face of the next
// cell along d; for the block's last layer the next cell is the first layer of the
// neighbour above, so each rank sends its first layer down and receives the one above
// (MPI_Sendrecv; with one process along d the neighbour is the rank itself). The two
// ranks share their extents across d (a tensor-product block decomposition), so the
// plane is packed in the same order on both.
std::vector<double> upper_faces(const Decomposition& dec, const LocalBlock& blk, int d, const std::vector<double>& cd) {
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  const auto n1 = static_cast<std::size_t>(blk.n[e1]), n2 = static_cast<std::size_t>(blk.n[e2]);
  std::vector<double> send(n1 * n2), recv(n1 * n2);
  std::array<int, 3> ijk{0, 0, 0};
  for (std::size_t a = 0; a < n2; ++a)
    for (std::size_t b = 0; b < n1; ++b) {
      ijk[static_cast<std::size_t>(e1)] = static_cast<int>(b);
      ijk[static_cast<std::size_t>(e2)] = static_cast<int>(a);
      send[a * n1 + b] = cd[blk.index(ijk[0], ijk[1], ijk[2])];
    }
  MPI_Sendrecv(send.data(), static_cast<int>(send.size()), MPI_DOUBLE, dec.neighbour(d, 0), kHaloTag + d, recv.data(),
               static_cast<int>(recv.size()), MPI_DOUBLE, dec.neighbour(d, 1), kHaloTag + d, dec.comm(),
               MPI_STATUS_IGNORE);
  const std::size_t stride = d == 0 ? 1 : (d == 1 ? static_cast<std::size_t>(blk.n[0]) : static_cast<std::size_t>(blk.n[0]) * static_cast<std::size_t>(blk.n[1]));
  std::vector<double> up(cd.size());
  for (std::size_t c = 0; c < cd.size(); ++c) {
    const auto q = coords_of(blk, c);
    if (q[static_cast<std::size_t>(d)] + 1 < blk.n[static_cast<std::size_t>(d)])
      up[c] = cd[c + stride];
    else
      up[c] = recv[static_cast<std::size_t>(q[static_cast<std::size_t>(e2)]) * n1 + static_cast<std::size_t>(q[static_cast<std::size_t>(e1)])];
  }
  return up;
}

}  // namespace

LocalBlock LocalBlock::of(const Decomposition& dec) noexcept {
  LocalBlock b;
  for (int d = 0; d < 3; ++d) {
    const auto r = dec.cell_range(d);
    b.lo[static_cast<std::size_t>(d)] = r[0];
    b.n[static_cast<std::size_t>(d)] = r[1] - r[0];
  }
  return b;
}

HyprePressureSolver::HyprePressureSolver(const Decomposition& dec, const gas::Grid& global_grid,
                                         gas::PressureSolverParams params)
    : dec_(&dec), params_(params), block_(LocalBlock::of(dec)), inv_h2_(1.0 / (global_grid.h() * global_grid.h())),
      global_cells_(global_grid.cells()) {
  if (dec.cells() != global_grid.dims())
    throw std::invalid_argument("HyprePressureSolver: the decomposition's gas cells (" + std::to_string(dec.cells()[0]) +
                                " x " + std::to_string(dec.cells()[1]) + " x " + std::to_string(dec.cells()[2]) +
                                ") must be the grid's (" + std::to_string(global_grid.n(0)) + " x " +
                                std::to_string(global_grid.n(1)) + " x " + std::to_string(global_grid.n(2)) + ")");
  init_hypre_once();
  for (std::size_t d = 0; d < 3; ++d) {
    ilower_[d] = block_.lo[d];
    iupper_[d] = block_.lo[d] + block_.n[d] - 1;  // hypre boxes are inclusive
  }
  const MPI_Comm comm = dec.comm();
  check(HYPRE_StructGridCreate(comm, 3, &grid_), "StructGridCreate");
  check(HYPRE_StructGridSetExtents(grid_, ilower_.data(), iupper_.data()), "StructGridSetExtents");
  std::array<HYPRE_Int, 3> period{global_grid.n(0), global_grid.n(1), global_grid.n(2)};
  check(HYPRE_StructGridSetPeriodic(grid_, period.data()), "StructGridSetPeriodic");
  check(HYPRE_StructGridAssemble(grid_), "StructGridAssemble");

  check(HYPRE_StructStencilCreate(3, kEntries, &stencil_), "StructStencilCreate");
  for (int e = 0; e < kEntries; ++e) {
    std::array<HYPRE_Int, 3> off{0, 0, 0};
    if (e > 0) off[static_cast<std::size_t>((e - 1) / 2)] = (e % 2 == 1) ? -1 : 1;
    check(HYPRE_StructStencilSetElement(stencil_, e, off.data()), "StructStencilSetElement");
  }
  // Symmetric storage: hypre keeps one entry of each transpose pair (the lower neighbour,
  // listed first) and takes the upper coupling of a cell from the lower one of the next.
  check(HYPRE_StructMatrixCreate(comm, grid_, stencil_, &A_), "StructMatrixCreate");
  check(HYPRE_StructMatrixSetSymmetric(A_, 1), "StructMatrixSetSymmetric");
  check(HYPRE_StructMatrixInitialize(A_), "StructMatrixInitialize");

  for (HYPRE_StructVector* v : {&b_, &x_, &y_}) {
    check(HYPRE_StructVectorCreate(comm, grid_, v), "StructVectorCreate");
    check(HYPRE_StructVectorInitialize(*v), "StructVectorInitialize");
    check(HYPRE_StructVectorSetConstantValues(*v, 0.0), "StructVectorSetConstantValues");
    check(HYPRE_StructVectorAssemble(*v), "StructVectorAssemble");
  }
}

HyprePressureSolver::~HyprePressureSolver() {
  destroy_solver();
  for (HYPRE_StructVector v : {b_, x_, y_})
    if (v) HYPRE_StructVectorDestroy(v);
  if (A_) HYPRE_StructMatrixDestroy(A_);
  if (stencil_) HYPRE_StructStencilDestroy(stencil_);
  if (grid_) HYPRE_StructGridDestroy(grid_);
}

double HyprePressureSolver::sum(double local) const {
  double s = 0.0;
  MPI_Allreduce(&local, &s, 1, MPI_DOUBLE, MPI_SUM, dec_->comm());
  return s;
}

// Every rank learns whether any rank's input is bad before any rank starts a collective,
// so that all throw together.
void HyprePressureSolver::validate(const gas::FaceField& c, std::span<const double> x, std::span<const double> y) const {
  const std::size_t n = block_.cells();
  int size_bad = (x.size() != n || y.size() != n) ? 1 : 0;
  int coef_bad = 0;
  for (const auto& cd : c) {
    if (cd.size() != n) size_bad = 1;
    for (double v : cd)
      if (!(v > 0.0)) coef_bad = 1;
  }
  int local[2] = {size_bad, coef_bad}, any[2] = {0, 0};
  MPI_Allreduce(local, any, 2, MPI_INT, MPI_MAX, dec_->comm());
  if (any[0])
    throw std::invalid_argument("HyprePressureSolver: every field must have one value per cell of the rank's block (" +
                                std::to_string(n) + " here); some rank passed another size");
  if (any[1])
    throw std::invalid_argument("HyprePressureSolver: face coefficients c must be > 0 (and finite) on every face; "
                                "some rank has c <= 0 or NaN");
}

bool HyprePressureSolver::assemble(const gas::FaceField& c) {
  int changed = (c_cached_ != c) ? 1 : 0, any = 0;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_LOR, dec_->comm());
  if (!any) return false;
  // A new c updates A's values in place; PCG then runs on the new matrix with the PFMG
  // hierarchy (interpolation, Galerkin coarse operators) of the c it was built for: still a
  // fixed symmetric positive preconditioner, so PCG stays exact on the current matrix, and
  // the projection's coefficients change little from one gas step to the next. The
  // hierarchy is rebuilt when the iterations have grown (refresh_, set in solve()).
  const bool keep = solver_ready_ && !refresh_;
  if (!keep) destroy_solver();
  const std::size_t n = block_.cells();
  std::array<std::vector<double>, 3> up;
  for (int d = 0; d < 3; ++d) up[static_cast<std::size_t>(d)] = upper_faces(*dec_, block_, d, c[static_cast<std::size_t>(d)]);
  // Row of cell i (eq. of pressure_solver.hpp): (L p)_i = sum_d [ c_lo (p_i - p_{i-e_d})
  // + c_hi (p_i - p_{i+e_d}) ] / h^2, c_lo on the cell's lower d-face and c_hi on its upper.
  std::vector<double> values(kEntries * n);
  for (std::size_t i = 0; i < n; ++i) {
    double* row = &values[kEntries * i];
    row[0] = 0.0;
    for (std::size_t d = 0; d < 3; ++d) {
      const double lo = c[d][i] * inv_h2_, hi = up[d][i] * inv_h2_;
      row[0] += lo + hi;
      row[1 + 2 * d] = -lo;
      row[2 + 2 * d] = -hi;
    }
  }
  std::array<HYPRE_Int, kEntries> entries{0, 1, 2, 3, 4, 5, 6};
  check(HYPRE_StructMatrixSetBoxValues(A_, ilower_.data(), iupper_.data(), kEntries, entries.data(), values.data()),
        "StructMatrixSetBoxValues");
  check(HYPRE_StructMatrixAssemble(A_), "StructMatrixAssemble");
  c_cached_ = c;
  ++setups_;
  return true;
}

// After a solve: a hierarchy whose solves take more than half again (and at least 4 more)
// iterations than its first is rebuilt at the next change of c.
void HyprePressureSolver::judge_hierarchy(int iterations) {
  if (fresh_iterations_ < 0) {
    fresh_iterations_ = iterations;
    return;
  }
  if (iterations > fresh_iterations_ + std::max(4, fresh_iterations_ / 2)) refresh_ = true;
}

void HyprePressureSolver::setup_solver() {
  const MPI_Comm comm = dec_->comm();
  check(HYPRE_StructPFMGCreate(comm, &pfmg_), "StructPFMGCreate");
  HYPRE_StructPFMGSetMaxIter(pfmg_, 1);
  HYPRE_StructPFMGSetTol(pfmg_, 0.0);
  HYPRE_StructPFMGSetZeroGuess(pfmg_);
  HYPRE_StructPFMGSetRelaxType(pfmg_, kRelaxType);
  HYPRE_StructPFMGSetNumPreRelax(pfmg_, 1);
  HYPRE_StructPFMGSetNumPostRelax(pfmg_, 1);
  HYPRE_StructPFMGSetLogging(pfmg_, 0);
  HYPRE_StructPFMGSetPrintLevel(pfmg_, 0);

  check(HYPRE_StructPCGCreate(comm, &pcg_), "StructPCGCreate");
  HYPRE_StructPCGSetTwoNorm(pcg_, 1);  // Euclidean norms, as the serial stopping rule
  HYPRE_StructPCGSetRelChange(pcg_, 0);
  HYPRE_StructPCGSetLogging(pcg_, 0);
  HYPRE_StructPCGSetPrintLevel(pcg_, 0);
  check(HYPRE_StructPCGSetPrecond(pcg_, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pfmg_), "StructPCGSetPrecond");
  check(HYPRE_StructPCGSetup(pcg_, A_, b_, x_), "StructPCGSetup");
  c_hierarchy_ = c_cached_;
  solver_ready_ = true;
  refresh_ = false;
  fresh_iterations_ = -1;
  ++hierarchies_;
}

std::vector<double> HyprePressureSolver::saved_state() const {
  const bool own_matrix = !c_cached_[0].empty() && (!solver_ready_ || c_cached_ != c_hierarchy_);
  std::vector<double> s{solver_ready_ ? 1.0 : 0.0, refresh_ ? 1.0 : 0.0, static_cast<double>(fresh_iterations_),
                        own_matrix ? 2.0 : (solver_ready_ ? 1.0 : 0.0)};
  const auto put = [&s](const gas::FaceField& c) {
    for (const auto& cd : c) s.insert(s.end(), cd.begin(), cd.end());
  };
  if (solver_ready_) put(c_hierarchy_);
  if (own_matrix) put(c_cached_);
  return s;
}

void HyprePressureSolver::restore_state(std::span<const double> saved) {
  const std::size_t n = block_.cells();
  const auto flag = [](double v) { return v == 0.0 || v == 1.0; };
  bool ok = saved.size() >= 4 && flag(saved[0]) && flag(saved[1]) && saved[2] >= -1.0 && saved[2] == std::floor(saved[2]) &&
            (saved[3] == 0.0 || saved[3] == 1.0 || saved[3] == 2.0) && (saved[3] == 1.0) == (saved[0] == 1.0 && saved[3] != 2.0);
  const bool kept = ok && saved[0] == 1.0, own = ok && saved[3] == 2.0;
  ok = ok && saved.size() == 4 + 3 * n * ((kept ? 1 : 0) + (own ? 1 : 0));
  // The hierarchy, the rebuild rule and whether a matrix exists are every rank's alike (the
  // solves that made them were collective); only whether the matrix holds other coefficients
  // than the hierarchy's is a rank's own (its block's coefficients may have stayed the same).
  double header[4] = {ok ? 0.0 : 1.0, kept ? 1.0 : 0.0, ok ? saved[1] : 0.0, ok ? saved[2] : 0.0};
  double hi[4], lo[4];
  MPI_Allreduce(header, hi, 4, MPI_DOUBLE, MPI_MAX, dec_->comm());
  MPI_Allreduce(header, lo, 4, MPI_DOUBLE, MPI_MIN, dec_->comm());
  if (hi[0] != 0.0 || hi[1] != lo[1] || hi[2] != lo[2] || hi[3] != lo[3])
    throw std::invalid_argument("HyprePressureSolver::restore_state: the saved states do not fit the blocks of " +
                                std::to_string(n) + " cells here (" + std::to_string(saved.size()) +
                                " values) or differ between ranks in what every rank shares");
  int mine = own ? 1 : 0, any_own = 0, matrix = (kept || own) ? 1 : 0, any_matrix = 0;
  MPI_Allreduce(&mine, &any_own, 1, MPI_INT, MPI_MAX, dec_->comm());
  MPI_Allreduce(&matrix, &any_matrix, 1, MPI_INT, MPI_MAX, dec_->comm());
  if (!kept && any_matrix && !own)
    throw std::invalid_argument("HyprePressureSolver::restore_state: this rank saved no matrix, another did");
  const auto field = [&](std::size_t at) {
    gas::FaceField c;
    for (std::size_t d = 0; d < 3; ++d)
      c[d].assign(saved.begin() + static_cast<std::ptrdiff_t>(at + d * n), saved.begin() + static_cast<std::ptrdiff_t>(at + (d + 1) * n));
    return c;
  };
  destroy_solver();
  c_cached_ = {};
  c_hierarchy_ = {};
  refresh_ = false;
  if (kept) {
    assemble(field(4));
    setup_solver();
  }
  // then the matrix's own coefficients, in place (refresh_ is off, so the hierarchy stays),
  // on every rank together: a rank whose matrix holds the hierarchy's gives those again
  if (any_own) assemble(field(own ? 4 + (kept ? 3 * n : 0) : 4));
  refresh_ = saved[1] == 1.0;
  fresh_iterations_ = static_cast<int>(saved[2]);
}

void HyprePressureSolver::destroy_solver() noexcept {
  if (pcg_) HYPRE_StructPCGDestroy(pcg_);
  if (pfmg_) HYPRE_StructPFMGDestroy(pfmg_);
  pcg_ = pfmg_ = nullptr;
  solver_ready_ = false;
}

void HyprePressureSolver::matvec(std::span<const double> x, std::span<double> y) {
  // hypre takes a non-const pointer but only reads the values
  check(HYPRE_StructVectorSetBoxValues(x_, ilower_.data(), iupper_.data(), const_cast<double*>(x.data())),
        "StructVectorSetBoxValues");
  check(HYPRE_StructVectorAssemble(x_), "StructVectorAssemble");
  check(HYPRE_StructMatrixMatvec(1.0, A_, x_, 0.0, y_), "StructMatrixMatvec");
  check(HYPRE_StructVectorGetBoxValues(y_, ilower_.data(), iupper_.data(), y.data()), "StructVectorGetBoxValues");
}

void HyprePressureSolver::apply(const gas::FaceField& c, std::span<const double> x, std::span<double> y) {
  validate(c, x, y);
  const double t0 = MPI_Wtime();
  assemble(c);
  const double t1 = MPI_Wtime();
  matvec(x, y);
  timing_ = {t1 - t0, MPI_Wtime() - t1};
}

gas::PressureSolveStats HyprePressureSolver::solve(const gas::FaceField& c, std::span<const double> b_in,
                                                   std::span<double> p) {
  validate(c, b_in, p);
  const double t0 = MPI_Wtime();
  assemble(c);
  if (!solver_ready_) setup_solver();
  const double t1 = MPI_Wtime();

  const std::size_t n = block_.cells();
  const auto N = static_cast<double>(global_cells_);
  std::vector<double> b(b_in.begin(), b_in.end()), r(n), lp(n);
  const double bm = sum(std::accumulate(b.begin(), b.end(), 0.0)) / N;
  for (double& v : b) v -= bm;
  const double pm = sum(std::accumulate(p.begin(), p.end(), 0.0)) / N;
  for (double& v : p) v -= pm;

  gas::PressureSolveStats st;
  st.rhs_norm = std::sqrt(sum(dot(b, b)));
  const double target = std::max(params_.rtol * st.rhs_norm, params_.atol);
  auto true_residual = [&] {
    matvec(p, lp);
    for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - lp[i];
    return std::sqrt(sum(dot(r, r)));
  };
  double rnorm = true_residual();
  st.initial_residual = rnorm;

  if (rnorm > target) {
    check(HYPRE_StructVectorSetBoxValues(b_, ilower_.data(), iupper_.data(), b.data()), "StructVectorSetBoxValues");
    check(HYPRE_StructVectorAssemble(b_), "StructVectorAssemble");
    // hypre's PCG stops on its recursive residual, <r,r> < max(rtol^2 <b,b>, atol^2); a
    // restart from the current p (x_ holds it after true_residual) repairs a drift of the
    // true residual above the target.
    HYPRE_StructPCGSetTol(pcg_, params_.rtol);
    HYPRE_StructPCGSetAbsoluteTol(pcg_, params_.atol);
    while (rnorm > target && st.iterations < params_.max_iterations) {
      HYPRE_StructPCGSetMaxIter(pcg_, params_.max_iterations - st.iterations);
      const HYPRE_Int err = HYPRE_StructPCGSolve(pcg_, A_, b_, x_);
      if (err != 0 && err != HYPRE_ERROR_CONV) check(err, "StructPCGSolve");
      HYPRE_ClearAllErrors();  // non-convergence is judged below on the true residual
      HYPRE_Int it = 0;
      HYPRE_StructPCGGetNumIterations(pcg_, &it);
      check(HYPRE_StructVectorGetBoxValues(x_, ilower_.data(), iupper_.data(), p.data()), "StructVectorGetBoxValues");
      st.iterations += it;
      rnorm = true_residual();
      if (it == 0) break;  // no progress possible (breakdown)
    }
  }
  st.residual = rnorm;
  if (st.iterations > 0) judge_hierarchy(st.iterations);
  // L annihilates constants: the zero-mean projection leaves the residual unchanged.
  const double pm2 = sum(std::accumulate(p.begin(), p.end(), 0.0)) / N;
  for (double& v : p) v -= pm2;

  double local_t[2] = {t1 - t0, MPI_Wtime() - t1}, t[2] = {0.0, 0.0};
  MPI_Allreduce(local_t, t, 2, MPI_DOUBLE, MPI_MAX, dec_->comm());
  timing_ = {t[0], t[1]};
  if (rnorm > target)
    throw std::runtime_error("HyprePressureSolver: no convergence in " + std::to_string(params_.max_iterations) +
                             " iterations (residual " + std::to_string(rnorm) + ", target " + std::to_string(target) +
                             ")");
  return st;
}

}  // namespace cgcm::parallel
