// Sweep 3: Verlet skin against a brute-force contact reference.
#include <cmath>
#include <cstdio>
#include <vector>

#include "reproduce/accuracy/csv.hpp"
#include "reproduce/accuracy/skin.hpp"
#include "reproduce/accuracy/sweeps.hpp"

namespace cgcm::accuracy {

void sweep_skin(const std::filesystem::path& out, bool quick) {
  GasSpec g;
  g.n_side = quick ? 8 : 10;
  g.phi = 0.3;
  g.v_rms = 0.2;
  g.k = 25;
  g.restitution = 1.0;  // elastic: a stationary gas, the same rebuild rate throughout
  const std::size_t steps = quick ? 400 : 2000, timed_steps = quick ? 4000 : 20000;
  CsvTable t(out / "skin.csv",
             {"Frictionless elastic gas, phi = 0.3, Y = 1e6 Pa, e_p = 1, v_rms0 = 0.2 m/s, dt = t_c(0.6 m/s)/25; skin = fraction * d",
              "missed = (pair, step) with centre distance < r_i + r_k (brute force, O(N^2)) absent from the engine's list;",
              "frozen_steps: steps until a list built once with this skin misses a contact (min / mean over 3 starts);",
              "wall: best of 5 unchecked runs of timed_steps steps, in interleaved rounds over the skins"},
             {"skin_fraction [-]", "N [-]", "steps [-]", "timed_steps [-]", "missed [-]", "contact_pair_steps [-]", "rebuilds [-]",
              "steps_per_rebuild [-]", "frozen_steps_min [-]", "frozen_steps_mean [-]", "listed_pairs_per_particle [-]",
              "wall [s]", "wall_ratio_to_0.3 [-]"});
  const std::vector<double> fractions = quick ? std::vector<double>{0.0, 0.05, 0.1, 0.3, 0.5}
                                              : std::vector<double>{0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5, 0.8};
  std::vector<SkinResult> rs;
  double wall_default = 0;
  for (double f : fractions) rs.push_back(skin_check(g, f, steps, timed_steps, 0));
  // timing in interleaved rounds (best of 5 per skin), so that a load change on the
  // shared machine hits every skin alike
  for (int round = 0; round < 5; ++round)
    for (SkinResult& r : rs) {
      const double w = skin_wall(g, r.skin_fraction, timed_steps);
      r.wall_s = round == 0 ? w : std::min(r.wall_s, w);
    }
  for (const SkinResult& r : rs)
    if (r.skin_fraction == 0.3) wall_default = r.wall_s;
  for (const SkinResult& r : rs) {
    t.row({r.skin_fraction, std::pow(static_cast<double>(g.n_side), 3), static_cast<double>(steps), static_cast<double>(timed_steps), r.missed_pair_steps,
           r.contact_pair_steps, r.rebuilds, r.steps_per_rebuild, r.frozen_steps_min, r.frozen_steps_mean,
           r.listed_pairs_per_particle, r.wall_s, r.wall_s / wall_default});
    std::printf("skin %.2f: missed %g of %g, %g rebuilds (every %.1f steps), frozen list lasts >= %g steps, wall %.3f s (%.2f x)\n",
                r.skin_fraction, r.missed_pair_steps, r.contact_pair_steps, r.rebuilds, r.steps_per_rebuild,
                r.frozen_steps_min, r.wall_s, r.wall_s / wall_default);
  }
}

}  // namespace cgcm::accuracy
