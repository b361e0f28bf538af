#pragma once
// Triply periodic box [0, L_x) x [0, L_y) x [0, L_z) and the LAMMPS-style ghost images
// that realise it: every particle within `ghost_cut` of a face gets an image on the
// other side; the sweep x, then y over owned + x-ghosts, then z, also makes the edge and
// corner images. The same ghost entries are what an MPI halo exchange would append.
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/dem/particles.hpp"

namespace cgcm::dem {

struct PeriodicBox {
  Vec3 length{1.0, 1.0, 1.0};

  [[nodiscard]] double volume() const noexcept { return length.x * length.y * length.z; }

  // Map a position into [0, L).
  [[nodiscard]] Vec3 wrap(Vec3 p) const noexcept {
    for (int d = 0; d < 3; ++d) {
      p[d] -= length[d] * std::floor(p[d] / length[d]);
      if (p[d] >= length[d]) p[d] = 0.0;  // floor round-off at exactly L
    }
    return p;
  }

  // Minimum-image separation a - b.
  [[nodiscard]] Vec3 minimum_image(Vec3 a, const Vec3& b) const noexcept {
    a -= b;
    for (int d = 0; d < 3; ++d) a[d] -= length[d] * std::nearbyint(a[d] / length[d]);
    return a;
  }

  // Wrap the owned particles and append ghost images for an interaction range ghost_cut.
  // A particle must not meet two images of one partner: the box is required to be at
  // least 2 ghost_cut long in every direction.
  void make_ghosts(Particles& p, double ghost_cut) const {
    for (int d = 0; d < 3; ++d)
      if (length[d] < 2.0 * ghost_cut)
        throw std::invalid_argument("PeriodicBox: box length " + std::to_string(length[d]) +
                                    " m is below twice the ghost range " + std::to_string(ghost_cut) + " m");
    p.clear_ghosts();
    for (std::size_t i = 0; i < p.n_owned; ++i) p.x[i] = wrap(p.x[i]);
    {  // ghost count estimate: volume of the shell of thickness ghost_cut around the box
      double inner = 1.0, outer = 1.0;
      for (int d = 0; d < 3; ++d) outer *= (length[d] + 2.0 * ghost_cut) / length[d];
      p.reserve(static_cast<std::size_t>(static_cast<double>(p.n_owned) * (outer - inner) * 1.1) + p.n_owned + 64);
    }
    for (int d = 0; d < 3; ++d) {
      const std::size_t n_src = p.size();  // owned + ghosts of the previous directions
      Vec3 up{}, down{};
      up[d] = length[d];
      down[d] = -length[d];
      for (std::size_t i = 0; i < n_src; ++i) {
        const double xd = p.x[i][d];
        if (xd < ghost_cut) p.add_ghost(i, up);
        if (xd >= length[d] - ghost_cut) p.add_ghost(i, down);
      }
    }
  }
};

}  // namespace cgcm::dem
