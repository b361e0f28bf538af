#pragma once
// The three sweeps of issue 8, each writing CSV tables into `out`:
//   timestep:  dt = t_c / k (binary collisions, elastic-gas energy drift, Haff cooling)
//   softening: Y^S from 1e5 Pa towards Y^R = 7e10 Pa (gas cooling/pressure; cohesive
//              capture speed and e_coh(v), plain eq. 2.8 vs modified eq. 2.10, Bo* = 96,
//              960, 3840)
//   clusters:  a small cohesive gas (Bo* = 960): coordination number and cluster sizes
//              vs Y^S, plain vs modified
//   skin:      Verlet skin vs missed contacts (brute force) and wall time
// `quick` runs reduced sizes (minutes -> seconds) with the same columns.
#include <filesystem>

namespace cgcm::accuracy {

void sweep_timestep(const std::filesystem::path& out, bool quick);
void sweep_softening(const std::filesystem::path& out, bool quick);
void sweep_clusters(const std::filesystem::path& out, bool quick);
void sweep_skin(const std::filesystem::path& out, bool quick);

}  // namespace cgcm::accuracy
