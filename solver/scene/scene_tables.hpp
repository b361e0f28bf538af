#pragma once
// parse_scene's steps (scene_reader.cpp): one reader per TOML table of a scene, each
// validating what lies in its own table and what it can check against the tables read
// before it. parse_scene calls them in this order, which is the order of the checks
// (tests/scene and the fuzzer pin the messages):
//   [material] first (lengths elsewhere may be given in units of d), [gas] (rho_g for the
//   settling check), [domain], [gravity], [effects], [initial], [time_step], [shear],
//   [neighbour], [run].

#include <string>
#include <vector>

#include "solver/scene/scene.hpp"
#include "solver/scene/table_reader.hpp"

namespace cgcm::scene::detail {

// [material] (required). Returns the table, kept for check_denser_than_gas's message.
[[nodiscard]] TableReader read_material(TableReader& top, Scene& s);
// [gas] (optional; cell_size in d, default GasSpec::default_cell_size_d). Returns where the
// cell size is (or would be) given, for the gas-grid messages of gas_cells.
[[nodiscard]] std::string read_gas(TableReader& top, Scene& s);
// rho_p > rho_g: Table 1's v_t, Fr_p and St_p (cgcm info, also gas-free scenes) need
// settling particles.
void check_denser_than_gas(const TableReader& material, const Scene& s);
void read_domain(TableReader& top, Scene& s);
void read_gravity(TableReader& top, Scene& s);
void read_effects(TableReader& top, Scene& s);
void read_initial(TableReader& top, Scene& s);
void read_time_step(TableReader& top, Scene& s);
// tau = tau_p^St (stokes_time), the unit "1/tau_st" of the rate and "tau_st" of the run.
void read_shear(TableReader& top, Scene& s, double tau);
// [neighbour] skin, after [domain] and [effects] (the box bounds it).
void read_neighbour(TableReader& top, Scene& s);
void read_run(TableReader& top, Scene& s, double tau);

}  // namespace cgcm::scene::detail
