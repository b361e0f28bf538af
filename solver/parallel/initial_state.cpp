#include "solver/parallel/initial_state.hpp"

#include <mpi.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "solver/scene/scene_error.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::parallel {

namespace {

// The doubles of one owned particle, in visit_owned_arrays' order (ids and materials are
// 32-bit integers, exact in a double).
void pack(std::vector<double>& out, dem::Particles& p, std::size_t i) {
  p.visit_owned_arrays([&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    if constexpr (std::is_same_v<T, Vec3>) {
      out.push_back(a[i].x), out.push_back(a[i].y), out.push_back(a[i].z);
    } else {
      out.push_back(static_cast<double>(a[i]));
    }
  });
}

// The doubles per particle of pack.
std::size_t row_size() {
  dem::Particles one;
  one.add({}, {}, 1.0, 1.0, 0, 0);
  std::vector<double> row;
  pack(row, one, 0);
  return row.size();
}

void unpack(dem::Particles& p, const double* r) {
  p.visit_owned_arrays([&](auto& a) {
    using T = typename std::decay_t<decltype(a)>::value_type;
    if constexpr (std::is_same_v<T, Vec3>) {
      a.push_back({r[0], r[1], r[2]});
      r += 3;
    } else {
      a.push_back(static_cast<T>(*r++));
    }
  });
  ++p.n_owned;
}

int owner_rank(const Decomposition& dec, const Vec3& x) {
  int coords[3];
  for (int d = 0; d < 3; ++d) coords[d] = dec.owner_coord(d, x[d]);
  int rank = 0;
  MPI_Cart_rank(dec.comm(), coords, &rank);
  return rank;
}

// Rank 0's error message (empty: none) on every process.
std::string broadcast(std::string s, MPI_Comm comm) {
  unsigned long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, 0, comm);
  s.resize(n);
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  return s;
}

}  // namespace

dem::Particles scatter_owned(const dem::Particles& all, const Decomposition& dec, const dem::PeriodicBox& box) {
  const MPI_Comm comm = dec.comm();
  const std::size_t row = row_size();
  std::vector<double> send;
  std::vector<int> counts(static_cast<std::size_t>(dec.size()), 0), displs(counts.size(), 0);
  std::string error;
  if (dec.rank() == 0) try {
      dem::Particles p = all;
      p.clear_ghosts();
      box.wrap_owned(p);
      std::vector<std::vector<std::size_t>> by_rank(counts.size());
      for (std::size_t i = 0; i < p.n_owned; ++i)
        by_rank[static_cast<std::size_t>(owner_rank(dec, p.x[i]))].push_back(i);
      if (p.n_owned * row > static_cast<std::size_t>(std::numeric_limits<int>::max()))  // MPI counts are int
        throw std::length_error("parallel::scatter_owned: " + std::to_string(p.n_owned) +
                                " particles exceed one scatter's 2^31 doubles");
      send.reserve(p.n_owned * row);
      for (std::size_t r = 0; r < by_rank.size(); ++r) {
        displs[r] = static_cast<int>(send.size());
        counts[r] = static_cast<int>(by_rank[r].size() * row);
        for (std::size_t i : by_rank[r]) pack(send, p, i);
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
  error = broadcast(error, comm);
  if (!error.empty()) throw std::runtime_error(error);
  int mine = 0;
  MPI_Scatter(counts.data(), 1, MPI_INT, &mine, 1, MPI_INT, 0, comm);
  std::vector<double> recv(static_cast<std::size_t>(mine));
  MPI_Scatterv(send.data(), counts.data(), displs.data(), MPI_DOUBLE, recv.data(), mine, MPI_DOUBLE, 0, comm);
  dem::Particles owned;
  double shear[2] = {all.shear.offset, all.shear.velocity};  // rank 0's image offset and speed
  MPI_Bcast(shear, 2, MPI_DOUBLE, 0, comm);
  owned.shear = {shear[0], shear[1]};
  for (std::size_t k = 0; k + row <= recv.size(); k += row) unpack(owned, recv.data() + k);
  return owned;
}

dem::Particles initial_particles(const scene::Scene& scene, const Decomposition& dec) {
  const MPI_Comm comm = dec.comm();
  dem::Particles all;
  std::string error;
  if (dec.rank() == 0) try {
      all = simulation::build_system(scene).particles();
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "the initial state could not be built";
    }
  error = broadcast(error, comm);
  if (!error.empty()) throw scene::SceneError(error);
  return scatter_owned(all, dec, simulation::make_system_config(scene).box);
}

}  // namespace cgcm::parallel
