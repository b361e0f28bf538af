// cgcm-accuracy-cost --sweep timestep|softening|clusters|skin|all --out DIR [--quick]
// What accuracy costs in time (issue 8): see reproduce/accuracy/README.md.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "reproduce/accuracy/sweeps.hpp"

int main(int argc, char** argv) {
  CLI::App app{"DEM accuracy against cost: time step, softening (plain vs modified cohesion), neighbour skin"};
  std::string sweep = "all", out = "accuracy";
  bool quick = false;
  app.add_option("--sweep", sweep, "timestep, softening, clusters, skin or all")
      ->check(CLI::IsMember({"timestep", "softening", "clusters", "skin", "all"}));
  app.add_option("--out", out, "output directory for the CSV tables")->required();
  app.add_flag("--quick", quick, "reduced sizes (seconds instead of minutes)");
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines appear as they are written
  try {
    std::filesystem::create_directories(out);
    if (sweep == "timestep" || sweep == "all") cgcm::accuracy::sweep_timestep(out, quick);
    if (sweep == "skin" || sweep == "all") cgcm::accuracy::sweep_skin(out, quick);
    if (sweep == "softening" || sweep == "all") cgcm::accuracy::sweep_softening(out, quick);
    if (sweep == "clusters" || sweep == "all") cgcm::accuracy::sweep_clusters(out, quick);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cgcm-accuracy-cost: %s\n", e.what());
    return 1;
  }
  return 0;
}
