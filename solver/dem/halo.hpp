#pragma once
// Where a System's ghost entries come from when the box is split over processes. Without a
// Halo (a serial run) the PeriodicBox appends the periodic images itself
// (periodic_box.hpp). A domain decomposition (solver/parallel/mpi_halo.hpp) implements this
// interface: at a rebuild it moves the owned particles, and the stashed contact histories
// of the pairs near its faces, to the processes that own them, then appends the halo
// ghosts (the periodic images where a process is its own neighbour); every step it copies
// the owners' state into the ghosts (forward) and adds the ghost forces back onto their
// owners (reverse). The ghost entries are the same kind of entry either way, so the
// neighbour list's id rule, the force kernels and the history need nothing else.
#include "solver/dem/contact_history.hpp"
#include "solver/dem/particles.hpp"

namespace cgcm::dem {

// The part of the box one process owns: lo <= x < hi on every axis.
struct Subdomain {
  Vec3 lo, hi;
};

class Halo {
 public:
  virtual ~Halo() = default;

  [[nodiscard]] virtual Subdomain subdomain() const = 0;
  // Throws std::invalid_argument (naming the axis and the sizes) when the decomposition
  // cannot serve an interaction range ghost_cut with one exchange per face.
  virtual void check_range(double ghost_cut) const = 0;
  // At a rebuild, while the ghosts of the last build are still present: wrap the owned
  // particles into the box, send each to the process that owns its position, and give
  // every process the stashed histories (pair_key -> displacement) of the pairs it may
  // list next. Leaves only owned entries (no ghosts).
  virtual void migrate(Particles& p, HistoryStore& history) = 0;
  // After migrate and the cell sort: append the ghosts within ghost_cut of the subdomain.
  virtual void make_ghosts(Particles& p, double ghost_cut) = 0;
  // Copy x, v, omega of the owners into their ghosts (every step).
  virtual void refresh(Particles& p) = 0;
  // Add the ghosts' forces and torques onto their owners and zero them (every step).
  virtual void fold(Particles& p) = 0;
  // Reductions over all processes: every process must take the same rebuild decisions and
  // the same time step.
  [[nodiscard]] virtual double max_over_ranks(double v) const = 0;
  [[nodiscard]] virtual double min_over_ranks(double v) const = 0;
  [[nodiscard]] virtual double sum_over_ranks(double v) const = 0;
};

}  // namespace cgcm::dem
