#pragma once
// A small cohesive granular gas (Table 1 particles: d = 75 um, e_p = 0.9, mu_p = 0.5,
// with friction and rotation) cooling and aggregating in a periodic cube: coordination
// number and cluster sizes (connected components of the contact graph, delta > 0) after a
// fixed number of initial mean free times, with the plain (2.8) or the modified (2.10)
// cohesion model.
#include <cstddef>
#include <vector>

#include "solver/dem/system.hpp"

namespace cgcm::accuracy {

struct ClusterGasSpec {
  std::size_t n_side = 8;   // n_side^3 particles
  double phi = 0.1;
  double youngs = 1e6;
  cgcm::dem::CohesionModel model = cgcm::dem::CohesionModel::modified;
  double hamaker = 1e-18;   // A^R [J]
  double v_rms = 0.02;      // initial 3D rms speed [m/s]
  double k = 25.0;          // dt = t_c(max(3 v_rms, 2 v_c)) / k
  double free_times = 10.0; // run length in initial kinetic-theory mean free times
  unsigned seed = 42;
};

struct ClusterResult {
  double coordination = 0.0;       // mean contacts per particle, averaged over the last 20 % of the run
  double mean_cluster = 0.0;       // number-mean cluster size (singlets included), same window
  double weight_mean_cluster = 0.0;  // sum s^2 / sum s
  double largest_cluster = 0.0;
  double singlet_fraction = 0.0;   // particles without contacts
  double t_over_t0 = 0.0;          // granular temperature at the end / at the start
  std::vector<double> size_histogram;  // particles in clusters of size s (index s), end of run
  double dt = 0.0, sim_time = 0.0, wall_s = 0.0, steps = 0.0;
};

[[nodiscard]] ClusterResult cohesive_gas(const ClusterGasSpec& spec);

}  // namespace cgcm::accuracy
