#pragma once
// The DEM halo of a domain decomposition (dem::Halo over MPI), in LAMMPS' comm-brick
// pattern: six swaps, x low/high, then y, then z. A swap sends the entries within ghost_cut
// of one face (owned ones and the ghosts of the axes before, which makes the edge and corner
// ghosts) to the neighbour across it, shifted by a box length where the face is the
// periodic one; a process that is its own neighbour along an axis makes its periodic images
// the same way, without a message. Forward copies go through the swaps in order (a relayed
// ghost is fresh before it is sent on), reverse force sums in reverse order.
//
// Migration (at a rebuild): along each axis an owned particle outside the process's slab
// goes to the neighbour whose slab holds it (particles move less than skin/2 between
// rebuilds, and a slab is at least ghost_cut > skin wide, so one hop per axis suffices;
// more is an error). Contact histories: the rank that lists a pair next is the new owner of
// one of its two particles, within one hop of every process that could have listed it, so
// the stashed entries of pairs with a ghost or a departing particle are sent to every
// neighbour, in the same three-axis sweep (which reaches the diagonal neighbours too).
//
// Lees-Edwards shear (simple shear u_x = gamma_dot (z - L_z/2), periodic_box.hpp): the grid
// leaves x uncut (Decomposition, sheared), so every process spans [0, L_x) and its z
// neighbours never change. The swaps then run z first, as PeriodicBox does for a sliding
// box: an entry sent across the periodic z face becomes the image of the layer above (+1) or
// below (-1), at x +- delta (delta = gamma_dot L_z t, Particles::shear) put back into
// [0, L_x) by whole box lengths fixed at the build, moving at u_x +- gamma_dot L_z; the
// delta part is added at every forward copy from the current offset, which every process
// advances alike. x follows (a process's own images, also of those z images), then y. A
// particle leaving through a sliding face is wrapped (x by -+delta, u_x by -+gamma_dot L_z,
// PeriodicBox::wrap_owned) before it goes to its new owner; its contact histories are keyed
// by ids and travel like any other.
#include <cstdint>
#include <memory>
#include <vector>

#include "solver/dem/halo.hpp"
#include "solver/dem/periodic_box.hpp"
#include "solver/parallel/decomposition.hpp"

namespace cgcm::parallel {

// What one process sent since the last reset (the inputs of the scaling model).
struct HaloTraffic {
  std::uint64_t messages = 0;      // point-to-point messages sent (counts included)
  std::uint64_t bytes = 0;         // payload bytes sent
  std::uint64_t migrated = 0;      // particles sent to another process
  std::uint64_t history_sent = 0;  // history entries sent
  std::uint64_t ghosts = 0;        // ghost entries of the last build (remote and periodic)
  std::uint64_t remote_ghosts = 0; // of which copies of another process's entries
  // Counts of a later period added (a run over several halos); the ghost counts are the later's.
  HaloTraffic& operator+=(const HaloTraffic& b) noexcept {
    messages += b.messages;
    bytes += b.bytes;
    migrated += b.migrated;
    history_sent += b.history_sent;
    ghosts = b.ghosts;
    remote_ghosts = b.remote_ghosts;
    return *this;
  }
};

// The swap lists of a halo's last build (make_ghosts), in swap order: everything refresh()
// and fold() use besides the decomposition, for a bit-exact restart on the same processes
// (parallel_io.hpp, the checkpoint's /process_state). A swap's neighbours and box shift
// follow from the decomposition, its axis and direction.
struct HaloSwaps {
  struct Swap {
    int axis = 0, dir = 0;  // dir 0: sent across the low face, 1: across the high face
    // Across a sliding z face (Lees-Edwards): +1 into the layer above, -1 below, else 0.
    int layer = 0;
    std::vector<std::uint32_t> send;  // entries sent, in order
    std::vector<double> shift_x;      // per entry sent across a sliding face: whole box lengths along x
    std::size_t recv_first = 0, recv_count = 0;  // the ghost entries received
  };
  std::vector<Swap> swaps;
};

class MpiHalo final : public dem::Halo {
 public:
  // box.shear_rate != 0 (Lees-Edwards): std::invalid_argument when the grid cuts x.
  MpiHalo(std::shared_ptr<const Decomposition> decomposition, const dem::PeriodicBox& box);

  [[nodiscard]] dem::Subdomain subdomain() const override { return dec_->subdomain(); }
  void check_range(double ghost_cut) const override;
  void migrate(dem::Particles& p, dem::HistoryStore& history) override;
  void make_ghosts(dem::Particles& p, double ghost_cut) override;
  void refresh(dem::Particles& p) override;
  void fold(dem::Particles& p) override;
  [[nodiscard]] double max_over_ranks(double v) const override;
  [[nodiscard]] double min_over_ranks(double v) const override;
  [[nodiscard]] double sum_over_ranks(double v) const override;

  [[nodiscard]] const Decomposition& decomposition() const noexcept { return *dec_; }
  [[nodiscard]] const HaloTraffic& traffic() const noexcept { return traffic_; }
  void reset_traffic() noexcept { traffic_ = HaloTraffic{}; }

  // The swap lists of the last build (empty before the first).
  [[nodiscard]] HaloSwaps swaps() const;
  // A saved build continued (collective): `p` holds a process's owned entries as they were
  // saved (no ghosts), `saved` the swaps() of the halo that built their ghosts, on a
  // decomposition with this one's grid and planes. The swaps are checked against p and the
  // decomposition (the axis order of a build, owned or earlier entries sent, the received
  // entries following each other from n_owned, the counts each neighbour sends), then p's
  // ghost entries are made through them as make_ghosts made them: every per-entry field
  // forwarded, positions and velocities those of the images of the current owners, force and
  // torque zero. Positions so equal the saved ghosts' bit for bit (a step ends with them
  // refreshed from the same owner positions); the ghost velocities and spins are the images
  // of the current ones (a saved state's are the step's half-kick ones, which the caller
  // puts back). std::invalid_argument on every process when a process's lists do not fit.
  void restore(HaloSwaps saved, dem::Particles& p);

 private:
  struct Swap {
    int axis = 0, dir = 0;           // dir 0: send across the low face, 1: across the high face
    int send_to = 0, recv_from = 0;  // ranks
    bool self = false;               // this process is its own neighbour along the axis
    Vec3 shift{};                    // added to the positions sent (a box length across the periodic face)
    // Across a sliding z face (Lees-Edwards): +1 into the layer above, -1 below, else 0; then
    // entry k sent is placed at x + shift + (shift_x[k] + layer delta) e_x, with velocity
    // v + layer gamma_dot L_z e_x (shift_x: whole box lengths along x, fixed at the build).
    double layer = 0.0;
    std::vector<double> shift_x;
    std::vector<std::uint32_t> send;  // entries sent
    std::size_t recv_first = 0, recv_count = 0;  // ghost entries received
  };
  // One message each way: send `out` to `to`, receive from `from` into `in` (counts first).
  void exchange(const std::vector<double>& out, int to, std::vector<double>& in, int from);
  void migrate_axis(dem::Particles& p, int d);
  // Send s's entries (the images of its send list) and append the ones received as ghosts;
  // s joins swaps_. After the last one, count_ghosts.
  void run_swap(dem::Particles& p, Swap s);
  void count_ghosts(const dem::Particles& p);
  // The swap of axis d, direction dir as make_ghosts sets it up (neighbours, shift, layer).
  [[nodiscard]] Swap make_swap(int d, int dir, bool sheared) const;
  // The per-entry fields of the entries s sends, x and v the images' (make_ghosts' message).
  void pack_entries(dem::Particles& p, const Swap& s);
  void share_history(std::vector<double> outgoing, dem::HistoryStore& history);
  // Position and velocity of the image entry i sends through swap s (k: its place in s.send).
  [[nodiscard]] Vec3 image_position(const dem::Particles& p, const Swap& s, std::size_t k, std::uint32_t i) const noexcept;
  [[nodiscard]] Vec3 image_velocity(const dem::Particles& p, const Swap& s, std::uint32_t i) const noexcept;

  std::shared_ptr<const Decomposition> dec_;
  dem::PeriodicBox box_;
  std::vector<Swap> swaps_;
  std::vector<double> out_, in_;
  HaloTraffic traffic_;
};

// Keep, of a list of particles every process holds (a scene's initial state), those this
// process owns (positions wrapped into the box first). The System then migrates them.
void keep_owned(dem::Particles& p, const Decomposition& dec, const dem::PeriodicBox& box);

}  // namespace cgcm::parallel
