#pragma once
// A scene: everything one run needs, in SI units, after parsing and validation
// (scene_reader.hpp). The TOML format is documented in reproduce/scenes/README.md.
//
// A default here that is also an engine's default is that engine's value, named (the DEM's
// Material, Effects and SystemConfig, the Table 1 inputs of solver/physics, the coupling's
// interval), so that a scene that leaves a key out runs what the engine would run.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solver/coupling/defaults.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/system.hpp"
#include "solver/physics/characteristic_scales.hpp"
#include "solver/physics/modified_cohesion.hpp"

namespace cgcm::scene {

// dem::CohesionModel's values, in its order; the scene file spells `none` as "off"
// ([effects] cohesion = "off" | "plain" | "modified").
enum class Cohesion { none, plain, modified };
enum class DragLawName { wen_yu, beetstra };
enum class InitialKind {
  random,        // random sequential addition, non-overlapping (phi up to ~0.35)
  random_dense,  // random with overlaps, relaxed by the DEM's overlap relaxation (phi up to 0.62)
  lattice,       // simple cubic lattice with a small random jitter (phi up to pi/6)
  file,          // explicit list: CSV x,y,z,r[,vx,vy,vz] in metres, m/s
};
enum class TimeStepRule { automatic, explicit_dt };

// |g| [m/s^2] of Table 1: [gravity] g when left out, and the g of cgcm info's Table 1
// quantities for a scene without gravity.
inline constexpr double kStandardGravity = physics::ScaleInputs{}.g;

struct Domain {
  std::array<double, 3> size{};  // box lengths [m]
  std::array<bool, 3> periodic{true, true, true};
  bool operator==(const Domain&) const = default;
};

struct MaterialSpec {
  double d = physics::ScaleInputs{}.d;  // mean diameter [m] (Table 1: 75 um)
  double d_min = 0.0;  // polydisperse: diameters uniform in [d_min, d_max]; 0 = monodisperse
  double d_max = 0.0;
  double rho_p = dem::Material{}.density;                     // [kg/m^3] (1500)
  double Y_real = physics::ModifiedCohesionInputs{}.young_real;  // Y^R [Pa] (7e10)
  double Y_soft = dem::Material{}.youngs;                      // Y^S [Pa]: the modulus the simulation uses (1e6)
  double nu = dem::Material{}.poisson;                         // (0.42)
  double e_p = dem::Material{}.restitution;                    // (0.9)
  double mu_p = dem::Material{}.friction;                      // (0.5)
  double A_real = 0.0;                                         // A^R [J]; 0 = no cohesion
  double s_min_real = physics::ModifiedCohesionInputs{}.s_min_real;  // s_min^R [m] (1e-9)
  bool operator==(const MaterialSpec&) const = default;
};

struct GasSpec {
  // the gas cell size when [gas] cell_size is left out, in particle diameters (paper: 3 d)
  static constexpr double default_cell_size_d = 3.0;
  double rho_g = physics::ScaleInputs{}.rho_g;  // [kg/m^3] (Table 1: 1.3)
  double mu_g = physics::ScaleInputs{}.mu_g;    // [Pa s] (Table 1: 1.8e-5)
  double cell_size = 0.0;                       // [m]; the reader sets default_cell_size_d * d
  DragLawName drag = DragLawName::wen_yu;       // physics::DragLaw's default, the paper's law
  // DEM steps per gas step, one name in C++ (CfdDemStep, summary.json
  // "dem_steps_per_gas_step"); the default is the coupling's measured one (solver/coupling/defaults.hpp)
  int dem_steps_per_gas_step = coupling::kDefaultDemStepsPerGasStep;  // scene key [gas] coupling_interval
  bool operator==(const GasSpec&) const = default;
};

struct Effects {
  bool gravity = false;
  bool friction = dem::Effects{}.friction;
  bool rotation = dem::Effects{}.rotation;
  Cohesion cohesion = Cohesion::none;
  bool gas = false;                     // two-way gas coupling (needs [gas])
  bool pressure_gradient_force = true;  // -V_p grad p_g on the particles (with gas)
  bool operator==(const Effects&) const = default;
};

struct InitialSpec {
  InitialKind kind = InitialKind::random;
  double phi = 0.1;            // target solid fraction
  double speed_rms = 0.0;      // random initial velocities, rms per particle [m/s]
  std::filesystem::path file;  // for InitialKind::file (absolute; given relative to the scene file)
  bool relax = false;          // InitialKind::file: relax the file's overlaps before the run
  bool operator==(const InitialSpec&) const = default;
};

struct TimeStepSpec {
  TimeStepRule rule = TimeStepRule::automatic;
  double dt = 0.0;                // [s] for explicit_dt
  // the DEM's defaults (dem::SystemConfig), which make_system_config passes on
  double safety = dem::SystemConfig{}.safety;                      // automatic: dt = safety * stability limit (1)
  double max_impact_speed = dem::SystemConfig{}.max_impact_speed;  // [m/s] for the Hertz contact time (1)
  bool allow_dt_above_limit = dem::SystemConfig{}.allow_dt_above_limit;  // accept an explicit dt above the limit
  bool operator==(const TimeStepSpec&) const = default;
};

// Homogeneous simple shear through the Lees-Edwards boundary (solver/dem/periodic_box.hpp):
// u_x = rate (z - L_z/2), gradient along z. 0 = no shear (the key left out). With `stress`
// the rate is the start's only: the images are then driven by the applied shear stress
// (solver/dem/shear_control.hpp) and the rate follows the material.
struct ShearSpec {
  double rate = 0.0;                  // gamma_dot [1/s] (imposed, or the stress-controlled start's)
  std::optional<double> stress;       // tau_a [Pa]: stress-controlled
  double plate_mass = 1.0;            // M, in the particles' mass per unit area of the sliding face
  std::uint64_t control_interval = 10;  // steps between measurements of tau
  [[nodiscard]] bool controlled() const noexcept { return stress.has_value(); }
  bool operator==(const ShearSpec&) const = default;
};

// The Verlet skin of the neighbour list, in particle diameters (largest): pairs within the
// interaction range plus the skin are listed, and the list is rebuilt once some particle
// may have moved half a skin. A cost knob only: results differ by round-off (another order
// of the force sums). A thinner skin lists fewer pairs and rebuilds more often; the best
// value depends on the state (solver/dem/README.md, "Skin").
struct NeighbourSpec {
  double skin = dem::SystemConfig{}.skin_fraction;  // [d_max] (0.3)
  bool operator==(const NeighbourSpec&) const = default;
};

struct RunSpec {
  double duration = 0.0;           // [s]
  double snapshot_interval = 0.0;  // [s]; 0 (the key left out) = only the final state
  bool vtk = true;
  bool hdf5 = true;
  bool operator==(const RunSpec&) const = default;
};

struct Scene {
  std::string name;
  std::filesystem::path file;  // where it was read from
  // The effective scene: canonical TOML with the --set overrides applied, the name and seed
  // explicit and a particle file as an absolute path (scene_writer.hpp). It is what outputs
  // record and what `cgcm run` writes as DIR/scene.toml; it runs the same simulation.
  std::string text;
  std::uint64_t hash = 0;              // FNV-1a of `text`: the same for every way to write this scene
  std::string original_text;           // the file as given
  std::vector<std::string> overrides;  // the --set assignments, in order
  // Keys read under an old name (cgcm info and cgcm run print each): "[time_step] i_know is
  // the old name of allow_dt_above_limit".
  std::vector<std::string> deprecations;
  std::uint64_t seed = 1;
  Domain domain;
  MaterialSpec material;
  GasSpec gas;
  std::array<double, 3> gravity{0.0, 0.0, -kStandardGravity};  // [m/s^2], used when effects.gravity
  Effects effects;
  InitialSpec initial;
  TimeStepSpec time_step;
  ShearSpec shear;
  NeighbourSpec neighbour;
  RunSpec run;
};

// The largest |shear rate| the time step resolves: neighbours pass each other at
// ~ gamma_dot d, which must stay within [time_step] max_impact_speed.
[[nodiscard]] inline double resolved_shear_rate(const Scene& s) noexcept {
  return s.time_step.max_impact_speed / s.material.d;
}

// True when two scenes simulate the same physics from the same start (everything but the
// name, the file, the run length and the output cadence): a run may be resumed with a
// scene that differs only in those.
[[nodiscard]] inline bool same_physics(const Scene& a, const Scene& b) {
  return a.seed == b.seed && a.domain == b.domain && a.material == b.material && a.gas == b.gas &&
         a.gravity == b.gravity && a.effects == b.effects && a.initial == b.initial && a.time_step == b.time_step &&
         a.shear == b.shear && a.neighbour == b.neighbour;
}

// Random close packing: the largest target phi a scene may ask for.
inline constexpr double random_close_packing = 0.64;

}  // namespace cgcm::scene
