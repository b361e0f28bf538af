#pragma once
// A DEM system: particles in a periodic box, the contact law chosen by `Effects`, and a
// velocity-Verlet integrator. The effect set is dispatched once, at construction, to a
// force kernel instantiated for exactly that set.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "solver/dem/cohesion.hpp"
#include "solver/dem/contact_history.hpp"
#include "solver/dem/halo.hpp"
#include "solver/dem/hertz_mindlin.hpp"
#include "solver/dem/material.hpp"
#include "solver/dem/neighbour_list.hpp"
#include "solver/dem/pair_force.hpp"
#include "solver/dem/particles.hpp"
#include "solver/dem/periodic_box.hpp"
#include "solver/dem/time_step.hpp"
#include "solver/dem/uniform_particles.hpp"

namespace cgcm::dem {

enum class CohesionModel { none, plain, modified };

struct Effects {
  bool friction = true;   // Mindlin tangential with history (false: frictionless, no history)
  bool rotation = true;   // integrate omega and apply R x f_t torques
  CohesionModel cohesion = CohesionModel::none;
};

struct SystemConfig {
  PeriodicBox box;
  std::vector<Material> materials = std::vector<Material>(1);  // one default Material
  Effects effects;
  MindlinTangential::Params tangential;
  PlainVdw::Params plain_vdw;
  ModifiedVdw::Params modified_vdw;
  Vec3 gravity{};
  // Time step: dt > 0 sets it explicitly, dt = 0 takes time_step_limit(...).recommended.
  double dt = 0.0;
  double max_impact_speed = 1.0;  // [m/s] for the Hertz contact time
  double safety = default_safety;  // recommended dt = safety * limit (time_step.hpp)
  bool allow_dt_above_limit = false;  // accept an explicit dt above the stability limit
  double skin_fraction = 0.3;     // Verlet skin = skin_fraction * largest diameter (0.3: see README)
  bool check_finite = true;       // throw DivergedError on a non-finite or exploding state
};

// Everything a System needs to continue a run bit for bit (checkpoint / restart): the
// particles with their ghost images in storage order, the neighbour list and tangential
// history of the last rebuild, the rebuild trigger and the counters. dt and skin are
// kept to check that the restoring configuration is the saving one.
struct SystemState {
  Particles particles;  // owned + ghost entries exactly as stored (positions not re-wrapped)
  std::vector<std::uint32_t> nl_first, nl_partner;
  std::vector<Vec3> history_values;          // one per list entry
  std::vector<std::uint8_t> history_active;  // one per list entry
  double time = 0.0;
  double displacement_bound = 0.0;  // sum of dt max|v| since the last rebuild
  std::uint64_t steps = 0, rebuilds = 0;
  double dt = 0.0, skin = 0.0;
};

class System {
 public:
  // Without a halo the System owns the whole box and makes its periodic images itself.
  // With one (a domain decomposition, halo.hpp) it owns the particles of its subdomain
  // (possibly none) and every collective decision (time step, rebuilds, overlap relaxation)
  // is reduced over the processes. Lees-Edwards shear works either way: every process then
  // holds the same image offset (particles.shear.offset, checked), advances it by
  // dt gamma_dot L_z per step and wraps it into [0, L_x) at the same rebuilds.
  System(SystemConfig config, Particles particles, std::shared_ptr<Halo> halo = nullptr);

  // The state to save for a bit-exact restart, and a System continuing from it: N steps,
  // save_state, restore, M steps equals N + M steps, bit for bit (tests/dem/restart_test).
  // restore validates `config` as the constructor does and throws std::invalid_argument
  // when the dt or skin it derives differ from the saved ones (a different scene) or the
  // saved arrays are inconsistent; it performs no rebuild and no force evaluation.
  [[nodiscard]] SystemState save_state() const;

  // The Verlet skin and the ghost range (neighbour range of the largest pair + skin) a
  // System of this configuration uses with particles of radius up to r_max [m]: what a
  // domain decomposition must cover with one exchange per face.
  [[nodiscard]] static double skin_for(const SystemConfig& c, double r_max) noexcept {
    return c.skin_fraction * 2.0 * r_max;
  }
  [[nodiscard]] static double ghost_range(const SystemConfig& c, double r_max) noexcept;
  [[nodiscard]] static System restore(SystemConfig config, SystemState state);
  // The same for one process of a domain decomposition (a same-N restart,
  // parallel::read_exact): state.particles holds its owned and ghost entries as saved, and
  // `halo` already holds the swaps that made those ghosts (MpiHalo::restore). No rebuild,
  // no force evaluation: the System continues bit for bit as the saving one would. Collective
  // (the constructor's reductions); a state that does not fit (array sizes, neighbour list,
  // history, material indices, dt, skin, shear speed) is a std::invalid_argument on every
  // process. A null halo is the serial restore above.
  [[nodiscard]] static System restore(SystemConfig config, SystemState state, std::shared_ptr<Halo> halo);

  // The one radius, 1/m and material of every particle (on every process), or null when
  // they differ: then the pair kernel gathers them per pair (uniform_particles.hpp).
  [[nodiscard]] const UniformParticles* uniform_particles() const noexcept { return is_uniform_ ? &uniform_ : nullptr; }

  // One velocity-Verlet step.
  void step();
  // n_steps steps, bit for bit n_steps x step() (equal particles without shear: each step's
  // second half kick and the next one's first run as one pass over the arrays).
  void run(std::size_t n_steps);
  // One step that also records every interacting pair (force at the end of the step).
  void step_and_record(std::vector<PairForce>& pairs);

  // Relaxation phase for a start with heavy overlaps: steps with every particle speed
  // (and r |omega|) clipped to v_cap until the largest overlap is below
  // overlap_tolerance * (r_i + r_j) or max_steps is reached; velocities are zeroed at the
  // end. Returns the number of steps taken.
  std::size_t relax_overlaps(double v_cap, std::size_t max_steps, double overlap_tolerance = 0.01);

  [[nodiscard]] Particles& particles() noexcept { return p_; }
  [[nodiscard]] const Particles& particles() const noexcept { return p_; }
  [[nodiscard]] const PeriodicBox& box() const noexcept { return config_.box; }
  [[nodiscard]] const SystemConfig& config() const noexcept { return config_; }
  [[nodiscard]] const MaterialTable& materials() const noexcept { return materials_; }
  [[nodiscard]] const NeighbourList& neighbours() const noexcept { return nl_; }
  [[nodiscard]] const ContactHistory& history() const noexcept { return history_; }
  [[nodiscard]] const TimeStepLimit& time_step_limits() const noexcept { return limits_; }
  [[nodiscard]] double dt() const noexcept { return dt_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] std::uint64_t steps() const noexcept { return steps_; }
  [[nodiscard]] std::uint64_t rebuilds() const noexcept { return rebuilds_; }
  [[nodiscard]] double skin() const noexcept { return skin_; }
  [[nodiscard]] double ghost_cut() const noexcept { return ghost_cut_; }
  [[nodiscard]] const Halo* halo() const noexcept { return halo_.get(); }
  [[nodiscard]] double displacement_bound() const noexcept { return displacement_bound_; }
  // Largest overlap / (r_i + r_j) over the listed pairs (of every process).
  [[nodiscard]] double max_overlap_fraction() const;

  // Start with the tangential histories of another run (id pairs, displacement from id_a
  // to id_b, as io::Checkpoint stores them): pairs in the current list get theirs, the
  // rest start at zero; forces are recomputed. Nothing happens without friction.
  void seed_history(std::span<const std::uint32_t> id_a, std::span<const std::uint32_t> id_b,
                    std::span<const Vec3> displacement);

  // Continue the clock of the run a state comes from (a restart that rebuilds instead of
  // restoring the neighbour list: parallel::restore_system, on any number of processes).
  void resume_clock(double time, std::uint64_t steps) noexcept {
    time_ = time;
    steps_ = steps;
  }

  // Recompute forces at the current state (e.g. after editing velocities or
  // external_force outside step()); step() keeps them up to date otherwise. Does not
  // advance the tangential displacements.
  void refresh_forces();

  // Replace the external force on every owned particle (f.size() == n_owned), e.g. the gas
  // force of a coupling interval. The current force is updated by the difference, so the
  // next step's first half-kick already uses it (force = external + m g + contacts, as
  // compute_forces sums it), without recomputing the contacts.
  void set_external_forces(std::span<const Vec3> f);

  // Stress-controlled shear (config().box.shear_controlled, shear_control.hpp): the images
  // slide at u = gamma_dot L_z from the next step on (the next ghost refresh); the rate is
  // box().rate_of_image_speed(u). With a halo every process must set the same u.
  void set_shear_velocity(double u);

 private:
  // The constructor's checks and set-up (time step, ranges, kernels) without the first
  // rebuild and force evaluation, which the public constructor adds and a restore with a
  // halo leaves out.
  struct Unbuilt {};
  System(Unbuilt, SystemConfig config, Particles particles, std::shared_ptr<Halo> halo);

  using Kernel = void (*)(System&, std::vector<PairForce>*);
  template <class Law, bool Rotation, bool Record, bool Uniform>
  static void kernel(System& s, std::vector<PairForce>* rec);
  template <bool Record>
  static Kernel select_kernel(const Effects& e, bool uniform);
  // Whether every particle, on every process, has one radius, mass and material
  // (uniform_particles.hpp); sets uniform_ and is_uniform_.
  [[nodiscard]] bool find_uniform_particles();

  void rebuild();
  void refresh_ghosts();  // forward copy into the ghosts (the halo's, or the periodic images')
  void compute_forces(std::vector<PairForce>* rec);  // external + gravity + pairs
  void pair_forces(std::vector<PairForce>* rec);     // adds pair forces, folds ghosts
  void advance(std::vector<PairForce>* rec);  // one step: the four below
  [[nodiscard]] double first_half();
  void forces_of_step(double local_max_v2, std::vector<PairForce>* rec);
  [[nodiscard]] double second_half();
  void end_step(double sum, double local_max_v2);
  void check_finite() const;       // throws DivergedError naming the first non-finite particle
  void adopt(SystemState&& state);  // restore's last step: the saved arrays, list, history and counters
  void report_exploding() const;   // throws DivergedError naming the fastest particle
  // With a halo: every process stops at the same step when one diverged (check_finite or
  // report_exploding there, DivergedElsewhereError on the others).
  void diverged_together(bool nonfinite, bool exploding) const;

  SystemConfig config_;
  Particles p_;
  std::shared_ptr<Halo> halo_;  // null: serial, the PeriodicBox makes the ghosts
  MaterialTable materials_;
  NeighbourList nl_;
  ContactHistory history_;
  TimeStepLimit limits_;
  Kernel kernel_ = nullptr;
  Kernel record_kernel_ = nullptr;
  UniformParticles uniform_;  // the particles' one radius, 1/m and material, when is_uniform_
  bool is_uniform_ = false;
  double range_factor_ = 1.0;
  double skin_ = 0.0;
  double ghost_cut_ = 0.0;
  double cell_ = 0.0;
  double dt_ = 0.0;
  double max_step_ = 0.0;    // displacement per step beyond which the state explodes: r_min
  double history_dt_ = 0.0;  // increment of the tangential displacements per force evaluation
  double time_ = 0.0;
  std::uint64_t steps_ = 0, rebuilds_ = 0;
  double displacement_bound_ = 0.0;  // upper bound of any displacement since the last build
};

}  // namespace cgcm::dem
