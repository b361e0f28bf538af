#include "solver/parallel/gas_distribution.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "solver/parallel/cell_halo.hpp"
#include "solver/parallel/hypre_pressure.hpp"

namespace cgcm::parallel {

namespace {

class CellHaloLattice final : public gas::LatticeHalo {
 public:
  CellHaloLattice(const Decomposition& dec, int layers, std::shared_ptr<CellHaloTraffic> traffic)
      : halo_(dec, {layers, layers, layers}, {layers, layers, layers}, std::move(traffic)) {}
  void fill_ghosts(std::span<double> padded, int components) override { halo_.fill_ghosts(padded, components); }
  void sum_into_owners(std::span<double> padded, int components) override { halo_.sum_into_owners(padded, components); }

 private:
  CellHalo halo_;
};

// HyprePressureSolver on the owned cells of a block CellLayout.
class HypreOnLayout final : public gas::PressureSolve {
 public:
  HypreOnLayout(const Decomposition& dec, const gas::Grid& grid, const gas::CellLayout& layout, gas::PressureSolverParams params,
                std::shared_ptr<HyprePressureSolver*> made)
      : layout_(&layout), solver_(dec, grid, params), made_(std::move(made)) {
    *made_ = &solver_;
  }
  ~HypreOnLayout() override {
    if (*made_ == &solver_) *made_ = nullptr;
  }
  HypreOnLayout(const HypreOnLayout&) = delete;
  HypreOnLayout& operator=(const HypreOnLayout&) = delete;
  gas::PressureSolveStats solve(const gas::FaceField& c, std::span<const double> b, std::span<double> p) override {
    c_ = {layout_->pack(c[0]), layout_->pack(c[1]), layout_->pack(c[2])};
    b_ = layout_->pack(b);
    p_ = layout_->pack(p);
    const gas::PressureSolveStats st = solver_.solve(c_, b_, p_);
    layout_->unpack(p_, p);
    return st;
  }
  void set_params(const gas::PressureSolverParams& p) override { solver_.set_params(p); }

 private:
  const gas::CellLayout* layout_;
  HyprePressureSolver solver_;
  std::shared_ptr<HyprePressureSolver*> made_;  // GasDistribution's pointer to the last solver made
  gas::FaceField c_;
  std::vector<double> b_, p_;
};

}  // namespace

GasDistribution::GasDistribution(const Decomposition& dec) : dec_(&dec) {
  for (int d = 0; d < 3; ++d)
    if (dec.cells()[d] <= 0) throw std::invalid_argument("GasDistribution: the decomposition has no gas grid");
}

std::array<int, 3> GasDistribution::block_first_cell() const {
  return {dec_->cell_range(0)[0], dec_->cell_range(1)[0], dec_->cell_range(2)[0]};
}

std::array<int, 3> GasDistribution::block_cells() const {
  std::array<int, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = dec_->cell_range(d)[1] - dec_->cell_range(d)[0];
  return n;
}

// Collective: a block thinner than the layers on any process is refused on every process.
std::unique_ptr<gas::LatticeHalo> GasDistribution::lattice_halo(int layers) const {
  const std::array<int, 3> n = block_cells();
  int thinnest = std::min({n[0], n[1], n[2]}), global = 0;
  MPI_Allreduce(&thinnest, &global, 1, MPI_INT, MPI_MIN, dec_->comm());
  if (global < layers)
    throw std::invalid_argument("GasDistribution: a process's block of gas cells is " + std::to_string(global) +
                                " cell(s) thick, thinner than the " + std::to_string(layers) +
                                " ghost layers of the gas-particle mapping: use fewer processes along that axis "
                                "(`cgcm info SCENE --ranks N` prints the blocks)");
  auto& counter = (*traffic_)[layers];
  if (!counter) counter = std::make_shared<CellHaloTraffic>();
  return std::make_unique<CellHaloLattice>(*dec_, layers, counter);
}

CellHaloTraffic GasDistribution::cell_traffic(int layers) const {
  const auto it = traffic_->find(layers);
  return it == traffic_->end() ? CellHaloTraffic{} : *it->second;
}

double GasDistribution::sum(double local) const {
  double g = 0.0;
  ++*reductions_;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_SUM, dec_->comm());
  return g;
}

double GasDistribution::max(double local) const {
  double g = 0.0;
  ++*reductions_;
  MPI_Allreduce(&local, &g, 1, MPI_DOUBLE, MPI_MAX, dec_->comm());
  return g;
}

std::unique_ptr<gas::PressureSolve> GasDistribution::pressure_solver(const gas::Grid& grid, const gas::CellLayout& layout,
                                                                     gas::PressureSolverParams params) const {
  if (!layout.is_block() || layout.cells() != block_cells() || layout.first_cell() != block_first_cell())
    throw std::invalid_argument("GasDistribution::pressure_solver: the layout is not this process's block");
  return std::make_unique<HypreOnLayout>(*dec_, grid, layout, params, pressure_);
}

std::vector<double> GasDistribution::pressure_state() const {
  return *pressure_ ? (*pressure_)->saved_state() : std::vector<double>{};
}

void GasDistribution::restore_pressure_state(std::span<const double> saved) const {
  if (!*pressure_) throw std::logic_error("GasDistribution::restore_pressure_state: no pressure solver made here lives");
  (*pressure_)->restore_state(saved);
}

}  // namespace cgcm::parallel
