#include "solver/simulation/initial_particles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "solver/scene/scene_error.hpp"

namespace cgcm::simulation {

using scene::InitialKind;
using scene::Scene;
using scene::SceneError;

namespace {

using cgcm::Vec3;

double sphere_volume(double d) { return std::numbers::pi * d * d * d / 6.0; }

// Diameters filling phi V: monodisperse, or uniform in [d_min, d_max] until the volume is reached.
std::vector<double> draw_diameters(const Scene& s, std::mt19937_64& rng) {
  const auto& m = s.material;
  const double volume = s.domain.size[0] * s.domain.size[1] * s.domain.size[2];
  const double target = s.initial.phi * volume;
  std::vector<double> d;
  if (m.d_min <= 0.0) {
    const auto n = static_cast<std::size_t>(std::llround(target / sphere_volume(m.d)));
    d.assign(std::max<std::size_t>(n, 1), m.d);
    return d;
  }
  std::uniform_real_distribution<double> u(m.d_min, m.d_max);
  double v = 0.0;
  while (v < target) {
    d.push_back(u(rng));
    v += sphere_volume(d.back());
  }
  std::sort(d.begin(), d.end(), std::greater<>());  // big first: easier random insertion
  return d;
}

// Random sequential addition with a cell grid; each particle gets `attempts` tries.
std::vector<Vec3> random_sequential(const Scene& s, const std::vector<double>& d, std::mt19937_64& rng) {
  const auto& L = s.domain.size;
  const double dmax = *std::max_element(d.begin(), d.end());
  int nc[3];
  for (int k = 0; k < 3; ++k) nc[k] = std::max(1, static_cast<int>(L[static_cast<std::size_t>(k)] / dmax));
  auto cell_of = [&](const Vec3& p, int k) {
    return std::min(nc[k] - 1, static_cast<int>(p[k] / L[static_cast<std::size_t>(k)] * nc[k]));
  };
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2]);
  std::vector<Vec3> x;
  x.reserve(d.size());
  std::uniform_real_distribution<double> ux(0.0, L[0]), uy(0.0, L[1]), uz(0.0, L[2]);
  const int attempts = 5000;
  for (std::size_t i = 0; i < d.size(); ++i) {
    bool placed = false;
    for (int a = 0; a < attempts && !placed; ++a) {
      const Vec3 p{ux(rng), uy(rng), uz(rng)};
      const int c[3] = {cell_of(p, 0), cell_of(p, 1), cell_of(p, 2)};
      bool ok = true;
      for (int dx = -1; dx <= 1 && ok; ++dx)
        for (int dy = -1; dy <= 1 && ok; ++dy)
          for (int dz = -1; dz <= 1 && ok; ++dz) {
            const int cx = (c[0] + dx + nc[0]) % nc[0], cy = (c[1] + dy + nc[1]) % nc[1],
                      cz = (c[2] + dz + nc[2]) % nc[2];
            for (std::uint32_t j : cells[(static_cast<std::size_t>(cx) * nc[1] + cy) * nc[2] + cz]) {
              Vec3 r{p[0] - x[j][0], p[1] - x[j][1], p[2] - x[j][2]};
              for (int k = 0; k < 3; ++k)
                r[k] -= L[static_cast<std::size_t>(k)] * std::nearbyint(r[k] / L[static_cast<std::size_t>(k)]);
              const double contact = 0.5 * (d[i] + d[j]);
              if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < contact * contact) {
                ok = false;
                break;
              }
            }
          }
      if (ok) {
        cells[(static_cast<std::size_t>(c[0]) * nc[1] + c[1]) * nc[2] + c[2]].push_back(
            static_cast<std::uint32_t>(x.size()));
        x.push_back(p);
        placed = true;
      }
    }
    if (!placed)
      throw SceneError(
          fmt::format("{}: [initial] impossible insertion: random sequential addition placed {} of {} particles "
                      "(phi = {:.3f} of the target {:g}); use kind = \"random_dense\"",
                      s.file.string(), x.size(), d.size(),
                      s.initial.phi * static_cast<double>(x.size()) / static_cast<double>(d.size()), s.initial.phi));
  }
  return x;
}

std::vector<Vec3> lattice(const Scene& s, const std::vector<double>& d, std::mt19937_64& rng) {
  const auto& L = s.domain.size;
  const double n_needed = static_cast<double>(d.size());
  const double dmax = *std::max_element(d.begin(), d.end());
  // Largest spacing a such that prod_k floor(L_k / a) >= N: the candidates are L_k / n.
  double a = 0.0;
  std::size_t n[3]{};
  for (std::size_t k = 0; k < 3; ++k) {
    for (std::size_t m = 1; static_cast<double>(m) <= L[k] / dmax + 1.0; ++m) {
      const double cand = L[k] / static_cast<double>(m);
      std::size_t c[3];
      for (std::size_t q = 0; q < 3; ++q) c[q] = static_cast<std::size_t>(std::floor(L[q] / cand * (1.0 + 1e-12)));
      if (static_cast<double>(c[0] * c[1] * c[2]) >= n_needed && cand > a) {
        a = cand;
        for (std::size_t q = 0; q < 3; ++q) n[q] = c[q];
      }
    }
  }
  if (a < dmax * (1.0 - 1e-12))
    throw SceneError(
        fmt::format("{}: [initial] impossible insertion: a simple cubic lattice for {} particles needs a "
                    "spacing {:g} below the diameter {:g}; use kind = \"random_dense\"",
                    s.file.string(), d.size(), a, dmax));
  std::vector<Vec3> sites;
  sites.reserve(n[0] * n[1] * n[2]);
  const double h[3] = {L[0] / static_cast<double>(n[0]), L[1] / static_cast<double>(n[1]),
                       L[2] / static_cast<double>(n[2])};
  for (std::size_t i = 0; i < n[0]; ++i)
    for (std::size_t j = 0; j < n[1]; ++j)
      for (std::size_t k = 0; k < n[2]; ++k)
        sites.push_back({(static_cast<double>(i) + 0.5) * h[0], (static_cast<double>(j) + 0.5) * h[1],
                         (static_cast<double>(k) + 0.5) * h[2]});
  std::shuffle(sites.begin(), sites.end(), rng);
  sites.resize(d.size());
  // Jitter within the free gap so the lattice has no exact symmetry.
  const double gap = 0.5 * (std::min({h[0], h[1], h[2]}) - dmax);
  std::uniform_real_distribution<double> j(-0.5 * gap, 0.5 * gap);
  for (auto& p : sites)
    for (int k = 0; k < 3; ++k) p[k] += j(rng);
  return sites;
}

}  // namespace

dem::Particles read_particle_file(const Scene& s) {
  dem::Particles p;
  std::ifstream in(s.initial.file);
  if (!in) throw SceneError(s.initial.file.string() + ": cannot open the particle list");
  // One pass to count the lines, so that the particle arrays are allocated once at their
  // size rather than grown by doubling (up to twice the memory, kept for the whole run).
  const auto lines = static_cast<std::size_t>(
      std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n') + 1);
  in.clear();
  in.seekg(0);
  p.reserve_owned(lines);
  std::string line;
  std::size_t lineno = 0;
  std::vector<std::size_t> line_of;  // per particle, for the coincidence check
  line_of.reserve(lines);
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#' || (lineno == 1 && std::isalpha(static_cast<unsigned char>(line[0])))) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      while (*end == ' ' || *end == '\t' || *end == '\r') ++end;  // "1e-4 " and CRLF line ends
      if (end == cell.c_str() || *end != '\0' || !std::isfinite(x))  // "1.5e-5x" is not 1.5e-5
        throw SceneError(fmt::format("{}:{}: '{}' is not a number (columns x,y,z,r[,vx,vy,vz] in SI units)",
                                     s.initial.file.string(), lineno, cell));
      v.push_back(x);
    }
    if (v.size() != 4 && v.size() != 7)
      throw SceneError(fmt::format("{}:{}: expected 4 or 7 columns (x,y,z,r[,vx,vy,vz]), got {}",
                                   s.initial.file.string(), lineno, v.size()));
    if (!(v[3] > 0.0))
      throw SceneError(fmt::format("{}:{}: radius must be > 0 (got {:g} m)", s.initial.file.string(), lineno, v[3]));
    for (std::size_t k = 0; k < 3; ++k)
      if (!(v[k] >= 0.0 && v[k] < s.domain.size[k]))
        throw SceneError(fmt::format(
            "{}:{}: the centre {} = {:g} m is outside the box [0, {:g}) m of the scene's [domain] (size in m: "
            "{:g} x {:g} x {:g}); shift or wrap the positions into the box",
            s.initial.file.string(), lineno, "xyz"[k], v[k], s.domain.size[k], s.domain.size[0], s.domain.size[1],
            s.domain.size[2]));
    const Vec3 vel = v.size() == 7 ? Vec3{v[4], v[5], v[6]} : Vec3{};
    p.add({v[0], v[1], v[2]}, vel, v[3], s.material.rho_p, 0, static_cast<std::uint32_t>(p.n_owned));
    line_of.push_back(lineno);
  }
  if (p.n_owned == 0) throw SceneError(s.initial.file.string() + ": the particle list is empty");
  // Two particles at one centre have no contact normal (their first force would be NaN).
  std::vector<std::size_t> order(p.n_owned);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::size_t i) { return std::array<double, 3>{p.x[i][0], p.x[i][1], p.x[i][2]}; };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1]))
      throw SceneError(fmt::format("{}:{}: the particle has the same centre as the one on line {}",
                                   s.initial.file.string(), std::max(line_of[order[k]], line_of[order[k - 1]]),
                                   std::min(line_of[order[k]], line_of[order[k - 1]])));
  return p;
}

void draw_velocities(const Scene& s, dem::Particles& p, std::uint64_t seed) {
  if (s.initial.speed_rms <= 0.0 || p.n_owned == 0) return;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, s.initial.speed_rms / std::sqrt(3.0));
  Vec3 momentum{};
  double mass = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    p.v[i] = {g(rng), g(rng), g(rng)};
    for (int k = 0; k < 3; ++k) momentum[k] += p.mass[i] * p.v[i][k];
    mass += p.mass[i];
  }
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (int k = 0; k < 3; ++k) p.v[i][k] -= momentum[k] / mass;  // zero total momentum
}

dem::Particles make_initial_particles(const Scene& s) {
  std::mt19937_64 rng(s.seed);
  dem::Particles p;
  if (s.initial.kind == InitialKind::file) {
    p = read_particle_file(s);
  } else {
    const std::vector<double> d = draw_diameters(s, rng);
    std::vector<Vec3> x;
    switch (s.initial.kind) {
      case InitialKind::random:
        x = random_sequential(s, d, rng);
        break;
      case InitialKind::lattice:
        x = lattice(s, d, rng);
        break;
      default: {
        // random_dense: non-overlapping positions for diameters shrunk to phi = kDenseStartPhi;
        // build_system grows them back (scene_system.cpp).
        std::vector<double> shrunk = d;
        const double lambda = std::cbrt(std::min(1.0, kDenseStartPhi / s.initial.phi));
        for (double& x_ : shrunk) x_ *= lambda;
        x = random_sequential(s, shrunk, rng);
        break;
      }
    }
    p.reserve_owned(d.size());  // allocated once at its size, not grown by doubling
    for (std::size_t i = 0; i < d.size(); ++i)
      p.add(x[i], {}, 0.5 * d[i], s.material.rho_p, 0, static_cast<std::uint32_t>(i));
  }
  draw_velocities(s, p, s.seed + 1);
  return p;
}

}  // namespace cgcm::simulation
