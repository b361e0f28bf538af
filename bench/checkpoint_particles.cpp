// A cgcm checkpoint's particles as the start state of another code, so that two codes step
// the same state (bench/dense_packing.sh runs cgcm and LIGGGHTS from it):
//   checkpoint_particles CHECKPOINT.h5 OUT.csv OUT.data
// OUT.csv: cgcm's particle list (scene [initial] kind = "file": x,y,z,r,vx,vy,vz in SI, in
// storage order, every value to 17 digits so that it reads back bit for bit).
// OUT.data: the same particles as a LIGGGHTS/LAMMPS `read_data` file for atom_style granular
// (Atoms: id type diameter density x y z; Velocities: id vx vy vz wx wy wz with zero spins,
// as the cgcm file start has), box [0, L) in each direction; positions wrapped into it.
// Spins and the tangential history are not carried: both codes start without them.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <exception>

#include "solver/io/checkpoint.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s CHECKPOINT.h5 OUT.csv OUT.data\n", argv[0]);
    return 2;
  }
  try {
    const cgcm::io::Checkpoint ck = cgcm::io::read_checkpoint(argv[1]);
    const auto& p = ck.particles;
    std::FILE* csv = std::fopen(argv[2], "w");
    std::FILE* data = std::fopen(argv[3], "w");
    if (!csv || !data) {
      std::fprintf(stderr, "checkpoint_particles: cannot write %s or %s\n", argv[2], argv[3]);
      return 1;
    }
    std::fprintf(csv, "x,y,z,r,vx,vy,vz\n");
    std::fprintf(data, "cgcm checkpoint %s, step %llu\n\n%zu atoms\n1 atom types\n\n", argv[1],
                 static_cast<unsigned long long>(ck.step), p.n_owned);
    const char* axis[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) std::fprintf(data, "0 %.17g %slo %shi\n", ck.box_length[k], axis[k], axis[k]);
    std::fprintf(data, "\nAtoms\n\n");
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      cgcm::Vec3 x = p.x[i];  // stored positions may lie just outside [0, L) until the next rebuild wraps them
      for (int k = 0; k < 3; ++k) {
        x[k] -= ck.box_length[k] * std::floor(x[k] / ck.box_length[k]);
        if (x[k] >= ck.box_length[k]) x[k] = 0.0;  // -1e-30 wraps to L in floating point
      }
      const cgcm::Vec3& v = p.v[i];
      std::fprintf(csv, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", x.x, x.y, x.z, p.radius[i], v.x, v.y, v.z);
      const double volume = 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
      std::fprintf(data, "%zu 1 %.17g %.17g %.17g %.17g %.17g\n", i + 1, 2.0 * p.radius[i], p.mass[i] / volume, x.x,
                   x.y, x.z);
    }
    std::fprintf(data, "\nVelocities\n\n");
    for (std::size_t i = 0; i < p.n_owned; ++i)
      std::fprintf(data, "%zu %.17g %.17g %.17g 0 0 0\n", i + 1, p.v[i].x, p.v[i].y, p.v[i].z);
    std::fclose(csv);
    std::fclose(data);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "checkpoint_particles: %s\n", e.what());
    return 1;
  }
  return 0;
}
