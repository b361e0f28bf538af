// The LIGGGHTS comparison scene (bench/liggghts/gas.in) run by cgcm, as a plain program so
// that bench/liggghts/compare.py can alternate the two codes run by run.
//   [mpiexec -n N] dem_gas_scene <n_side> <phi> <dt> <skin [m]> <blocks of 250 steps> [halo]
// Simple-cubic start, velocities uniform per component with 3D rms 0.2 m/s, re-drawn
// before every timed block; prints the timed loop as "Loop time of <s> on N procs ..." like
// LIGGGHTS. Under mpiexec with N > 1 (or with `halo` at N = 1, to price the halo itself)
// the box is split by parallel::Decomposition and the System runs with an MpiHalo; then a
// last line `halo {json}` gives the halo traffic of the timed blocks (MpiHalo::traffic(),
// reset before them) per rank, mean and max over ranks, steps without a rebuild apart from
// rebuild steps (bench/mpi/dem_model.py reads it).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>

#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "solver/dem/system.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/mpi_halo.hpp"

using namespace cgcm::dem;

namespace {
void uniform_velocities(Particles& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (std::size_t i = 0; i < p.n_owned; ++i) p.v[i] = {u(rng), u(rng), u(rng)};
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (argc != 6 && !(argc == 7 && std::string(argv[6]) == "halo")) {
    if (rank == 0) std::fprintf(stderr, "usage: %s n_side phi dt skin blocks [halo]\n", argv[0]);
    MPI_Finalize();
    return 2;
  }
  const bool use_halo = ranks > 1 || argc == 7;
  const std::size_t ns = std::strtoul(argv[1], nullptr, 10);
  const double phi = std::atof(argv[2]), dt = std::atof(argv[3]), skin = std::atof(argv[4]);
  const int blocks = std::atoi(argv[5]);
  const double d = 75e-6, rho = 1500.0;
  const double a = d * std::cbrt(std::numbers::pi / (6 * phi));
  SystemConfig c;
  c.box.length = {a * static_cast<double>(ns), a * static_cast<double>(ns), a * static_cast<double>(ns)};
  c.materials = {Material{1e6, 0.42, 0.9, 0.5, rho}};
  c.effects = {true, true, CohesionModel::none};
  c.max_impact_speed = 1.0;
  c.dt = dt;
  c.skin_fraction = skin / d;
  Particles p;
  std::uint32_t id = 0;
  for (std::size_t z = 0; z < ns; ++z)
    for (std::size_t y = 0; y < ns; ++y)
      for (std::size_t x = 0; x < ns; ++x)
        p.add({(static_cast<double>(x) + 0.5) * a, (static_cast<double>(y) + 0.5) * a, (static_cast<double>(z) + 0.5) * a},
              {}, 0.5 * d, rho, 0, id++);
  std::mt19937_64 rng(2024 + static_cast<std::uint64_t>(rank));  // per rank: the same statistics
  uniform_velocities(p, rng);
  std::shared_ptr<cgcm::parallel::MpiHalo> halo;
  if (use_halo) {
    auto dec = std::make_shared<const cgcm::parallel::Decomposition>(MPI_COMM_WORLD, c.box.length);
    cgcm::parallel::keep_owned(p, *dec, c.box);
    halo = std::make_shared<cgcm::parallel::MpiHalo>(dec, c.box);
  }
  System s(c, std::move(p), halo);
  s.run(200);
  // Halo accounting of the timed blocks: the traffic of steps without a rebuild (the steady
  // forward copy and reverse sum) apart from that of rebuild steps (migration, history
  // sweep, ghost build, and the step's reverse sum), and the ghost counts of every build.
  struct Account {
    double plain_steps = 0, plain_messages = 0, plain_bytes = 0;
    double rebuild_steps = 0, rebuild_messages = 0, rebuild_bytes = 0;
    double ghosts = 0, remote_ghosts = 0, owned = 0;
  } acc;
  if (halo) halo->reset_traffic();
  const std::uint64_t rebuilds0 = s.rebuilds();
  double loop = 0.0;
  for (int b = 0; b < blocks; ++b) {
    uniform_velocities(s.particles(), rng);
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = std::chrono::steady_clock::now();
    if (!halo) {
      s.run(250);
    } else {
      for (int k = 0; k < 250; ++k) {
        const std::uint64_t r0 = s.rebuilds(), m0 = halo->traffic().messages, y0 = halo->traffic().bytes;
        s.step();
        const double dm = static_cast<double>(halo->traffic().messages - m0);
        const double dy = static_cast<double>(halo->traffic().bytes - y0);
        if (s.rebuilds() == r0) {
          acc.plain_steps += 1, acc.plain_messages += dm, acc.plain_bytes += dy;
        } else {
          acc.rebuild_steps += 1, acc.rebuild_messages += dm, acc.rebuild_bytes += dy;
          acc.ghosts += static_cast<double>(halo->traffic().ghosts);
          acc.remote_ghosts += static_cast<double>(halo->traffic().remote_ghosts);
          acc.owned += static_cast<double>(s.particles().n_owned);
        }
      }
    }
    MPI_Barrier(MPI_COMM_WORLD);
    loop += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double local[3] = {static_cast<double>(s.particles().n_owned), static_cast<double>(s.neighbours().n_pairs()),
                     static_cast<double>(s.particles().n_ghost())};
  double total[3] = {}, max_owned = 0.0;
  MPI_Reduce(local, total, 3, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Reduce(local, &max_owned, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const double n = total[0];
    std::printf("Loop time of %.6f on %d procs for %d steps with %.0f atoms\n", loop, ranks, 250 * blocks, n);
    std::printf("particle-steps/s %.4e  pairs/atom %.3f  rebuild every %.1f steps  ghosts/atom %.3f  "
                "max/mean owned %.3f%s\n",
                n * 250 * blocks / loop, total[1] / n,
                static_cast<double>(s.steps()) / static_cast<double>(s.rebuilds()), total[2] / n,
                max_owned / (n / ranks), use_halo ? "  (MpiHalo)" : "");
  }
  if (halo) {
    const cgcm::parallel::HaloTraffic& t = halo->traffic();
    const double steps = 250.0 * blocks, builds = std::max(acc.rebuild_steps, 1.0);
    // per rank; the ghost and owned counts are means over the builds of the timed blocks
    // (the *_last ones: the last build, when the lattice start has melted most)
    const std::array<std::pair<const char*, double>, 16> terms{{
        {"messages_per_step", static_cast<double>(t.messages) / steps},
        {"bytes_per_step", static_cast<double>(t.bytes) / steps},
        {"messages_per_plain_step", acc.plain_messages / std::max(acc.plain_steps, 1.0)},
        {"bytes_per_plain_step", acc.plain_bytes / std::max(acc.plain_steps, 1.0)},
        {"messages_per_rebuild_step", acc.rebuild_messages / builds},
        {"bytes_per_rebuild_step", acc.rebuild_bytes / builds},
        {"remote_ghosts", acc.remote_ghosts / builds},
        {"ghosts", acc.ghosts / builds},
        {"remote_ghosts_last", static_cast<double>(t.remote_ghosts)},
        {"ghosts_last", static_cast<double>(t.ghosts)},
        {"owned", acc.owned / builds},
        {"owned_end", static_cast<double>(s.particles().n_owned)},
        {"migrated_per_step", static_cast<double>(t.migrated) / steps},
        {"migrated_per_rebuild", static_cast<double>(t.migrated) / builds},
        {"history_sent_per_rebuild", static_cast<double>(t.history_sent) / builds},
        {"pairs", static_cast<double>(s.neighbours().n_pairs())},
    }};
    std::array<double, terms.size()> v{}, sum{}, max{};
    for (std::size_t k = 0; k < terms.size(); ++k) v[k] = terms[k].second;
    MPI_Reduce(v.data(), sum.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    MPI_Reduce(v.data(), max.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD);
    if (rank == 0) {
      const auto& g = halo->decomposition().grid();
      std::string j = "{\"ranks\": " + std::to_string(ranks) + ", \"grid\": [" + std::to_string(g[0]) + ", " +
                      std::to_string(g[1]) + ", " + std::to_string(g[2]) + "], \"steps\": " +
                      std::to_string(250 * blocks) + ", \"rebuilds\": " + std::to_string(s.rebuilds() - rebuilds0);
      char buf[96];
      std::snprintf(buf, sizeof buf, ", \"ghost_cut_m\": %.6g", s.ghost_cut());
      j += buf;
      for (const char* which : {"mean", "max"}) {
        j += std::string(", \"") + which + "\": {";
        for (std::size_t k = 0; k < terms.size(); ++k) {
          const double x = which[1] == 'e' ? sum[k] / ranks : max[k];
          std::snprintf(buf, sizeof buf, "%s\"%s\": %.6g", k ? ", " : "", terms[k].first, x);
          j += buf;
        }
        j += "}";
      }
      std::printf("halo %s}\n", j.c_str());
    }
  }
  MPI_Finalize();
  return 0;
}
