#include "solver/parallel/decomposition.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cgcm::parallel {

std::string sheared_grid_error(const std::array<int, 3>& grid) {
  return "processor grid " + std::to_string(grid[0]) + " x " + std::to_string(grid[1]) + " x " +
         std::to_string(grid[2]) + " cuts x, the flow direction of a Lees-Edwards (sheared) scene: the images " +
         "across its sliding z faces move along x by gamma_dot L_z t, so their owners would change during the run; " +
         "use a grid with one process along x (1 x n_y x n_z)";
}

std::array<int, 3> choose_grid(int processes, const Vec3& box, std::array<int, 3> cells, bool sheared) {
  if (processes < 1) throw std::invalid_argument("choose_grid: need at least one process");
  std::array<int, 3> best{processes, 1, 1};
  double best_area = std::numeric_limits<double>::infinity();
  for (int nx = 1; nx <= (sheared ? 1 : processes); ++nx) {
    if (processes % nx) continue;
    for (int ny = 1; ny <= processes / nx; ++ny) {
      if ((processes / nx) % ny) continue;
      const int nz = processes / nx / ny;
      if ((cells[0] > 0 && nx > cells[0]) || (cells[1] > 0 && ny > cells[1]) || (cells[2] > 0 && nz > cells[2]))
        continue;
      const double a = box.x / nx, b = box.y / ny, c = box.z / nz;
      const double area = a * b + b * c + c * a;
      if (area < best_area * (1.0 - 1e-12)) {
        best_area = area;
        best = {nx, ny, nz};
      }
    }
  }
  if (best_area == std::numeric_limits<double>::infinity())
    throw std::invalid_argument("choose_grid: " + std::to_string(processes) + " processes do not fit a grid of " +
                                std::to_string(cells[0]) + " x " + std::to_string(cells[1]) + " x " +
                                std::to_string(cells[2]) + " cells (at most one process per cell along each axis" +
                                (sheared ? ", one along x for a Lees-Edwards scene)" : ")"));
  return best;
}

Decomposition::Decomposition(MPI_Comm comm, const Vec3& box, std::array<int, 3> grid, std::array<int, 3> cells,
                             const Planes* planes, bool sheared)
    : box_(box), cells_(cells) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  if (grid == std::array<int, 3>{0, 0, 0}) grid = choose_grid(n, box, cells, sheared);
  if (sheared && grid[0] != 1) throw std::invalid_argument("Decomposition: " + sheared_grid_error(grid));
  for (int d = 0; d < 3; ++d)
    if (cells[d] < 0 || (cells[d] > 0 && grid[d] > cells[d]))
      throw std::invalid_argument("Decomposition: " + std::to_string(grid[d]) + " processes along axis " +
                                  std::to_string(d) + " but only " + std::to_string(cells[d]) + " gas cells");
  if (grid[0] < 1 || grid[1] < 1 || grid[2] < 1 || grid[0] * grid[1] * grid[2] != n)
    throw std::invalid_argument("Decomposition: processor grid " + std::to_string(grid[0]) + " x " +
                                std::to_string(grid[1]) + " x " + std::to_string(grid[2]) + " does not hold the " +
                                std::to_string(n) + " processes");
  grid_ = grid;
  planes_ = planes ? *planes : even_planes(grid_, box_, cells_);
  validate_planes();
  const int periodic[3] = {1, 1, 1};
  // reorder = 0: rank r of comm stays rank r, so the ranks a user sees stay the ranks of comm
  MPI_Cart_create(comm, 3, grid_.data(), periodic, 0, &cart_);
  MPI_Comm_rank(cart_, &rank_);
  MPI_Comm_size(cart_, &size_);
  MPI_Cart_coords(cart_, rank_, 3, coords_.data());
  for (int d = 0; d < 3; ++d) MPI_Cart_shift(cart_, d, 1, &neighbour_[d][0], &neighbour_[d][1]);
  for (int d = 0; d < 3; ++d) {
    sub_.lo[d] = plane(d, coords_[d]);
    sub_.hi[d] = plane(d, coords_[d] + 1);
  }
}

Decomposition::~Decomposition() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && cart_ != MPI_COMM_NULL) MPI_Comm_free(&cart_);
}

void Decomposition::validate_planes() const {
  for (int d = 0; d < 3; ++d) {
    const auto& a = planes_.at[static_cast<std::size_t>(d)];
    bool ok = a.size() == static_cast<std::size_t>(grid_[d]) + 1 && a.front() == 0.0 && a.back() == box_[d];
    for (std::size_t k = 0; ok && k + 1 < a.size(); ++k) ok = a[k] < a[k + 1];
    for (std::size_t k = 0; ok && cells_[d] > 0 && k < a.size(); ++k) {
      const double c = a[k] / box_[d] * cells_[d];
      ok = std::abs(c - std::round(c)) < 1e-9;
    }
    if (!ok)
      throw std::invalid_argument("Decomposition: the cut planes along axis " + std::to_string(d) + " must rise from 0 to " +
                                  std::to_string(box_[d]) + " m in " + std::to_string(grid_[d]) + " slabs" +
                                  (cells_[d] > 0 ? ", on gas cell faces" : ""));
  }
}

int Decomposition::cell_plane(int d, int k) const noexcept {
  return static_cast<int>(std::lround(plane(d, k) / box_[d] * cells_[d]));
}

void check_subdomains(const Planes& planes, const Vec3& box, double ghost_cut) {
  static const char* const axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    const auto& at = planes.at[static_cast<std::size_t>(d)];
    const int n = static_cast<int>(at.size()) - 1;
    if (n == 1) {
      if (box[d] < 2.0 * ghost_cut)
        throw std::invalid_argument("box length " + std::to_string(box[d]) + " m along " + axis[d] +
                                    " is below twice the ghost range " + std::to_string(ghost_cut) + " m");
      continue;
    }
    for (int k = 0; k < n; ++k) {
      const double width = at[static_cast<std::size_t>(k) + 1] - at[static_cast<std::size_t>(k)];
      if (width < ghost_cut)
        throw std::invalid_argument(std::to_string(n) + " processes along " + axis[d] + " make subdomains " +
                                    std::to_string(width) + " m wide, below the ghost range " +
                                    std::to_string(ghost_cut) +
                                    " m (one halo exchange per face needs subdomains at least that wide): use at most " +
                                    std::to_string(static_cast<long long>(box[d] / ghost_cut)) + " processes along " +
                                    axis[d]);
    }
  }
}

int Decomposition::owner_coord(int d, double x_d) const noexcept { return planes_.owner(d, x_d); }

bool Decomposition::owns(const Vec3& x) const noexcept {
  for (int d = 0; d < 3; ++d)
    if (owner_coord(d, x[d]) != coords_[d]) return false;
  return true;
}

}  // namespace cgcm::parallel
