#pragma once
// Triply periodic box [0, L_x) x [0, L_y) x [0, L_z) and the LAMMPS-style ghost images
// that realise it: every particle within `ghost_cut` of a face gets an image on the
// other side; the sweep x, then y over owned + x-ghosts, then z, also makes the edge and
// corner images. The same ghost entries are what an MPI halo exchange would append.
//
// Lees-Edwards (sliding periodic) boundary for simple shear u_x = gamma_dot (z - L_z/2)
// (Lees & Edwards 1972; LAMMPS fix deform remap v in spirit, without SLLOD): velocities
// are lab-frame velocities, the shear is imposed by the images alone. The layer of boxes
// above slides by +delta = gamma_dot L_z t and streams at +gamma_dot L_z in x
// (Particles::shear). The sweep then starts with z, and each z image is put back into
// [0, L_x) by whole box lengths, so that the x and y sweeps that follow complete the
// sheared shell. A particle leaving through a z face re-enters through the other with x
// shifted by -+delta and u_x changed by -+gamma_dot L_z (wrap_owned).
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/dem/particles.hpp"

namespace cgcm::dem {

struct PeriodicBox {
  Vec3 length{1.0, 1.0, 1.0};
  double shear_rate = 0.0;  // gamma_dot [1/s] of the Lees-Edwards boundary (0: plain periodic)
  // The rate follows a stress controller (shear_control.hpp, System::set_shear_velocity):
  // it is a state, not a setting, so a System given particles whose images already slide
  // (a restart) takes the rate from their speed; shear_rate is then the start's only.
  bool shear_controlled = false;

  // The rate of images sliding at u = gamma_dot L_z (the one formula from speed to rate).
  [[nodiscard]] double rate_of_image_speed(double u) const noexcept { return u / length.z; }

  // Streaming velocity of the imposed simple shear at height z (any z, also outside the
  // box: the profile continues across the sliding faces).
  [[nodiscard]] Vec3 streaming_velocity(double z) const noexcept {
    return {shear_rate * (z - 0.5 * length.z), 0.0, 0.0};
  }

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
    wrap_owned(p);
    {  // ghost count estimate: volume of the shell of thickness ghost_cut around the box
      double inner = 1.0, outer = 1.0;
      for (int d = 0; d < 3; ++d) outer *= (length[d] + 2.0 * ghost_cut) / length[d];
      p.reserve(static_cast<std::size_t>(static_cast<double>(p.n_owned) * (outer - inner) * 1.1) + p.n_owned + 64);
    }
    const bool sheared = p.shear.active();
    if (sheared) add_sheared_z_ghosts(p, ghost_cut);
    for (int d = 0; d < 3; ++d) {
      if (sheared && d == 2) break;  // z went first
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

  // Wrap the owned particles into the box; across a sliding z face also x by -+delta and
  // u_x by -+gamma_dot L_z (the particle re-enters as the image of the layer it moved into).
  void wrap_owned(Particles& p) const noexcept {
    if (p.shear.active())
      for (std::size_t i = 0; i < p.n_owned; ++i) wrap_sheared_z(p.x[i], p.v[i], p.shear);
    for (std::size_t i = 0; i < p.n_owned; ++i) p.x[i] = wrap(p.x[i]);
  }

  // The z part of the sliding wrap of one particle (x and y are then wrapped by wrap()).
  void wrap_sheared_z(Vec3& x, Vec3& v, const ShearImages& shear) const noexcept {
    double layers = std::floor(x.z / length.z);
    if (layers == 0.0) return;
    x.z -= layers * length.z;
    if (x.z >= length.z) {  // round-off at exactly L_z: one layer more (wrap() would map it to 0)
      x.z -= length.z;
      layers += 1.0;
    }
    x.x -= layers * shear.offset;
    v.x -= layers * shear.velocity;
  }

 private:
  // The z images of a sliding box: above at x + delta, below at x - delta, each put into
  // [0, L_x) by a whole number of box lengths (kept in ghost_shift; the delta part is added
  // by Particles from the shift's z layer).
  void add_sheared_z_ghosts(Particles& p, double ghost_cut) const {
    const std::size_t n_src = p.size();
    for (std::size_t i = 0; i < n_src; ++i) {
      const double z = p.x[i].z, x = p.x[i].x;
      if (z < ghost_cut)
        p.add_ghost(i, {-length.x * std::floor((x + p.shear.offset) / length.x), 0.0, length.z});
      if (z >= length.z - ghost_cut)
        p.add_ghost(i, {-length.x * std::floor((x - p.shear.offset) / length.x), 0.0, -length.z});
    }
  }
};

}  // namespace cgcm::dem
