#include "solver/parallel/mpi_halo.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_set>

namespace cgcm::parallel {

namespace {

// Particle fields travel as doubles (ids and material indices are exact below 2^53).
template <class T>
constexpr std::size_t doubles_of = std::is_same_v<T, Vec3> ? 3 : 1;

void put(std::vector<double>& b, const Vec3& v) { b.insert(b.end(), {v.x, v.y, v.z}); }
void put(std::vector<double>& b, double v) { b.push_back(v); }
void put(std::vector<double>& b, std::uint32_t v) { b.push_back(static_cast<double>(v)); }
void get(const double*& q, Vec3& v) {
  v = {q[0], q[1], q[2]};
  q += 3;
}
void get(const double*& q, double& v) { v = *q++; }
void get(const double*& q, std::uint32_t& v) { v = static_cast<std::uint32_t>(*q++); }

// Doubles per particle of the arrays a visitor walks (visit_entry_arrays / visit_owned_arrays).
template <class Visit>
std::size_t record_width(Visit&& visit) {
  std::size_t w = 0;
  visit([&w](auto& a) { w += doubles_of<typename std::decay_t<decltype(a)>::value_type>; });
  return w;
}

const char* axis_name(int d) { return d == 0 ? "x" : (d == 1 ? "y" : "z"); }

constexpr int kTagCount = 7301, kTagData = 7302;

}  // namespace

MpiHalo::MpiHalo(std::shared_ptr<const Decomposition> decomposition, const dem::PeriodicBox& box)
    : dec_(std::move(decomposition)), box_(box) {
  if (!dec_) throw std::invalid_argument("MpiHalo: no decomposition");
  for (int d = 0; d < 3; ++d)
    if (dec_->box()[d] != box_.length[d])
      throw std::invalid_argument("MpiHalo: the decomposition's box differs from the system's");
  if (box_.shear_rate != 0.0 && dec_->grid()[0] != 1)
    throw std::invalid_argument("MpiHalo: " + sheared_grid_error(dec_->grid()));
}

Vec3 MpiHalo::image_position(const dem::Particles& p, const Swap& s, std::size_t k, std::uint32_t i) const noexcept {
  if (s.layer == 0.0) return p.x[i] + s.shift;
  // the sum in Particles::add_ghost's order: (x + whole box lengths) + layer delta
  Vec3 x = p.x[i] + Vec3{s.shift_x[k], s.shift.y, s.shift.z};
  x.x += s.layer * p.shear.offset;
  return x;
}

Vec3 MpiHalo::image_velocity(const dem::Particles& p, const Swap& s, std::uint32_t i) const noexcept {
  if (s.layer == 0.0) return p.v[i];
  return p.v[i] + Vec3{s.layer * p.shear.velocity, 0.0, 0.0};
}

void MpiHalo::check_range(double ghost_cut) const {
  try {
    check_subdomains(dec_->planes(), box_.length, ghost_cut);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("MpiHalo: ") + e.what());
  }
}

void MpiHalo::exchange(const std::vector<double>& out, int to, std::vector<double>& in, int from) {
  long long n_out = static_cast<long long>(out.size()), n_in = 0;
  MPI_Sendrecv(&n_out, 1, MPI_LONG_LONG, to, kTagCount, &n_in, 1, MPI_LONG_LONG, from, kTagCount, dec_->comm(),
               MPI_STATUS_IGNORE);
  in.resize(static_cast<std::size_t>(n_in));
  MPI_Sendrecv(out.data(), static_cast<int>(n_out), MPI_DOUBLE, to, kTagData, in.data(), static_cast<int>(n_in),
               MPI_DOUBLE, from, kTagData, dec_->comm(), MPI_STATUS_IGNORE);
  traffic_.messages += 2;
  traffic_.bytes += sizeof(long long) + out.size() * sizeof(double);
}

void MpiHalo::migrate(dem::Particles& p, dem::HistoryStore& history) {
  // ids whose pairs may be listed by another process next: the ghosts of the last build
  // and the particles about to leave
  std::unordered_set<std::uint32_t> boundary(p.id.begin() + static_cast<std::ptrdiff_t>(p.n_owned), p.id.end());
  p.clear_ghosts();
  box_.wrap_owned(p);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    if (!dec_->owns(p.x[i])) boundary.insert(p.id[i]);
  std::vector<double> outgoing;  // (id_a, id_b, displacement) of the pairs another process may list
  history.for_each([&](std::uint64_t key, const Vec3& h) {
    const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key & 0xffffffffu);
    if (!boundary.count(a) && !boundary.count(b)) return;
    put(outgoing, a);
    put(outgoing, b);
    put(outgoing, h);
  });
  share_history(std::move(outgoing), history);
  for (int d = 0; d < 3; ++d) migrate_axis(p, d);
}

void MpiHalo::share_history(std::vector<double> outgoing, dem::HistoryStore& history) {
  // every process takes part, with or without entries: the sweep's messages pair up
  std::vector<double> all = std::move(outgoing), in;
  const std::size_t own = all.size();
  for (int d = 0; d < 3; ++d) {
    if (dec_->grid()[d] == 1) continue;
    const int lo = dec_->neighbour(d, 0), hi = dec_->neighbour(d, 1);
    const std::vector<double> sending = all;  // what this process knows before this axis
    exchange(sending, lo, in, hi);
    all.insert(all.end(), in.begin(), in.end());
    if (hi != lo) {
      exchange(sending, hi, in, lo);
      all.insert(all.end(), in.begin(), in.end());
    }
    traffic_.history_sent += sending.size() / 5 * (hi != lo ? 2 : 1);
  }
  for (std::size_t k = own; k + 5 <= all.size(); k += 5) {
    const auto a = static_cast<std::uint32_t>(all[k]), b = static_cast<std::uint32_t>(all[k + 1]);
    history.emplace(dem::pair_key(a, b), Vec3{all[k + 2], all[k + 3], all[k + 4]});
  }
}

void MpiHalo::migrate_axis(dem::Particles& p, int d) {
  const int n = dec_->grid()[d];
  if (n == 1) return;
  const int c = dec_->coords()[d];
  const int c_lo = (c + n - 1) % n, c_hi = (c + 1) % n;
  std::vector<std::uint32_t> to_lo, to_hi;
  std::vector<std::uint8_t> keep(p.n_owned, 1);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const int oc = dec_->owner_coord(d, p.x[i][d]);
    if (oc == c) continue;
    keep[i] = 0;
    if (oc == c_lo) to_lo.push_back(static_cast<std::uint32_t>(i));
    else if (oc == c_hi) to_hi.push_back(static_cast<std::uint32_t>(i));
    else
      throw std::runtime_error("MpiHalo: particle id " + std::to_string(p.id[i]) + " moved across more than one " +
                               "subdomain along " + axis_name(d) + " since the last rebuild (from grid coordinate " +
                               std::to_string(c) + " to " + std::to_string(oc) + ")");
  }
  const auto pack = [&p](const std::vector<std::uint32_t>& list, std::vector<double>& out) {
    out.clear();
    p.visit_owned_arrays([&](auto& a) {
      for (const std::uint32_t i : list) put(out, a[i]);
    });
  };
  const std::size_t width = record_width([&p](auto&& f) { p.visit_owned_arrays(f); });
  std::vector<std::vector<double>> received;
  const int lo = dec_->neighbour(d, 0), hi = dec_->neighbour(d, 1);
  if (lo == hi) {  // two processes along d: one neighbour on both sides
    pack(to_lo, out_);
    received.emplace_back();
    exchange(out_, lo, received.back(), lo);
  } else {
    pack(to_lo, out_);
    received.emplace_back();
    exchange(out_, lo, received.back(), hi);
    pack(to_hi, out_);
    received.emplace_back();
    exchange(out_, hi, received.back(), lo);
  }
  traffic_.migrated += to_lo.size() + to_hi.size();
  p.keep_owned(keep);
  for (const std::vector<double>& in : received) {
    const std::size_t m = in.size() / width;
    const double* q = in.data();
    p.append_owned(m, [&q](auto& a, std::size_t k) { get(q, a[k]); });
  }
}

MpiHalo::Swap MpiHalo::make_swap(int d, int dir, bool sheared) const {
  const int n = dec_->grid()[d], c = dec_->coords()[d];
  Swap s;
  s.axis = d;
  s.dir = dir;
  s.send_to = dec_->neighbour(d, dir);
  s.recv_from = dec_->neighbour(d, 1 - dir);
  s.self = n == 1;
  if (dir == 0 && c == 0) s.shift[d] = box_.length[d];       // across the periodic low face
  if (dir == 1 && c == n - 1) s.shift[d] = -box_.length[d];  // across the periodic high face
  if (sheared && d == 2 && s.shift[d] != 0.0) s.layer = s.shift[d] > 0.0 ? 1.0 : -1.0;
  return s;
}

void MpiHalo::pack_entries(dem::Particles& p, const Swap& s) {
  out_.clear();
  p.visit_entry_arrays([&](auto& a) {
    for (const std::uint32_t i : s.send) put(out_, a[i]);
  });
  const std::size_t m = s.send.size();
  for (std::size_t k = 0; k < m; ++k) {  // x and v are the first two arrays: the image's
    const Vec3 x = image_position(p, s, k, s.send[k]), v = image_velocity(p, s, s.send[k]);
    for (int e = 0; e < 3; ++e) {
      out_[3 * k + static_cast<std::size_t>(e)] = x[e];
      out_[3 * m + 3 * k + static_cast<std::size_t>(e)] = v[e];
    }
  }
}

namespace {
// A sliding box goes z first (PeriodicBox::make_ghosts): its z images land anywhere along x
// and are put back into [0, L_x), then the x swaps (this process's own images: x is uncut)
// and the y swaps complete the sheared shell around them.
std::array<int, 3> swap_axes(bool sheared) { return sheared ? std::array<int, 3>{2, 0, 1} : std::array<int, 3>{0, 1, 2}; }
}  // namespace

void MpiHalo::make_ghosts(dem::Particles& p, double ghost_cut) {
  if (p.n_ghost() != 0) throw std::logic_error("MpiHalo::make_ghosts: remove ghosts first");
  const dem::Subdomain sub = dec_->subdomain();
  swaps_.clear();
  const bool sheared = p.shear.active();
  for (const int d : swap_axes(sheared)) {
    const std::size_t n_src = p.size();  // owned + ghosts of the axes before (edges, corners)
    for (int dir = 0; dir < 2; ++dir) {
      Swap s = make_swap(d, dir, sheared);
      for (std::size_t i = 0; i < n_src; ++i) {
        const double xd = p.x[i][d];
        if (dir == 0 ? xd < sub.lo[d] + ghost_cut : xd >= sub.hi[d] - ghost_cut) {
          s.send.push_back(static_cast<std::uint32_t>(i));
          // the image at x + layer delta, put into [0, L_x) (PeriodicBox::add_sheared_z_ghosts)
          if (s.layer != 0.0)
            s.shift_x.push_back(-box_.length.x * std::floor((p.x[i].x + s.layer * p.shear.offset) / box_.length.x));
        }
      }
      run_swap(p, std::move(s));
    }
  }
  count_ghosts(p);
}

void MpiHalo::run_swap(dem::Particles& p, Swap s) {
  const std::size_t width = record_width([&p](auto&& f) { p.visit_entry_arrays(f); });
  pack_entries(p, s);
  if (s.self) in_.swap(out_);
  else exchange(out_, s.send_to, in_, s.recv_from);
  s.recv_first = p.size();
  s.recv_count = in_.size() / width;
  const double* q = in_.data();
  p.append_ghosts(s.recv_count, dem::Particles::kNoLocalOwner, [&q](auto& a, std::size_t k) { get(q, a[k]); });
  swaps_.push_back(std::move(s));
}

void MpiHalo::count_ghosts(const dem::Particles& p) {
  traffic_.ghosts = p.n_ghost();
  traffic_.remote_ghosts = 0;
  for (const Swap& s : swaps_)
    if (!s.self) traffic_.remote_ghosts += s.recv_count;
}

HaloSwaps MpiHalo::swaps() const {
  HaloSwaps h;
  for (const Swap& s : swaps_)
    h.swaps.push_back({s.axis, s.dir, static_cast<int>(s.layer), s.send, s.shift_x, s.recv_first, s.recv_count});
  return h;
}

void MpiHalo::restore(HaloSwaps saved, dem::Particles& p) {
  const MPI_Comm comm = dec_->comm();
  // The lowest failing process's message, thrown on every process (a process alone in error
  // would leave the others waiting in the ghosts' messages).
  const auto agree = [&](const std::string& mine) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    int failed = mine.empty() ? size : rank, first = size;
    MPI_Allreduce(&failed, &first, 1, MPI_INT, MPI_MIN, comm);
    if (first == size) return;
    std::string what = mine;
    unsigned long n = what.size();
    MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, first, comm);
    what.resize(n);
    MPI_Bcast(what.data(), static_cast<int>(n), MPI_CHAR, first, comm);
    throw std::invalid_argument("MpiHalo::restore: " + what + " (process " + std::to_string(first) + ")");
  };
  const bool sheared = p.shear.active();
  const std::array<int, 3> axes = swap_axes(sheared);
  std::vector<Swap> swaps;
  std::string error;
  if (p.n_ghost() != 0) error = "the particles hold ghost entries already";
  else if (saved.swaps.size() != 6) error = std::to_string(saved.swaps.size()) + " swaps saved, a build makes 6";
  std::size_t entries = p.n_owned, n_src = p.n_owned;
  for (std::size_t k = 0; error.empty() && k < saved.swaps.size(); ++k) {
    const HaloSwaps::Swap& v = saved.swaps[k];
    const std::string which = "swap " + std::to_string(k);
    const int d = axes[k / 2], dir = static_cast<int>(k % 2);
    if (v.axis != d || v.dir != dir) {
      error = which + " runs along axis " + std::to_string(v.axis) + " direction " + std::to_string(v.dir) +
              "; a build " + (sheared ? "of a sheared box " : "") + "runs it along axis " + std::to_string(d) +
              " direction " + std::to_string(dir);
      break;
    }
    Swap s = make_swap(d, dir, sheared);
    if (static_cast<double>(v.layer) != s.layer) {
      error = which + " crosses a sliding face into layer " + std::to_string(v.layer) + "; this decomposition's " +
              std::to_string(static_cast<int>(s.layer));
      break;
    }
    if (dir == 0) n_src = entries;  // both swaps of an axis send from the entries before it
    for (const std::uint32_t i : v.send)
      if (i >= n_src) {
        error = which + " sends entry " + std::to_string(i) + ", past the " + std::to_string(n_src) + " entries before it";
        break;
      }
    if (!error.empty()) break;
    if (v.shift_x.size() != (s.layer != 0.0 ? v.send.size() : 0)) {
      error = which + " has " + std::to_string(v.shift_x.size()) + " sliding shifts for " + std::to_string(v.send.size()) +
              " entries sent";
      break;
    }
    if (v.recv_first != entries) {
      error = which + " receives from entry " + std::to_string(v.recv_first) + ", not from " + std::to_string(entries);
      break;
    }
    if (s.self && v.recv_count != v.send.size()) {
      error = which + " makes " + std::to_string(v.send.size()) + " images of its own but receives " +
              std::to_string(v.recv_count);
      break;
    }
    entries += v.recv_count;
    swaps.push_back(std::move(s));
  }
  agree(error);
  // every swap's count against what its neighbour sends
  for (std::size_t k = 0; k < swaps.size(); ++k) {
    const Swap& s = swaps[k];
    if (s.self) continue;
    unsigned long long out = saved.swaps[k].send.size(), in = 0;
    MPI_Sendrecv(&out, 1, MPI_UNSIGNED_LONG_LONG, s.send_to, kTagCount, &in, 1, MPI_UNSIGNED_LONG_LONG, s.recv_from,
                 kTagCount, comm, MPI_STATUS_IGNORE);
    if (error.empty() && in != saved.swaps[k].recv_count)
      error = "swap " + std::to_string(k) + " receives " + std::to_string(saved.swaps[k].recv_count) +
              " entries, its neighbour sends " + std::to_string(in);
  }
  agree(error);

  swaps_.clear();
  for (std::size_t k = 0; k < swaps.size(); ++k) {
    Swap& s = swaps[k];
    s.send = std::move(saved.swaps[k].send);
    s.shift_x = std::move(saved.swaps[k].shift_x);
    run_swap(p, std::move(s));
  }
  count_ghosts(p);
}

void MpiHalo::refresh(dem::Particles& p) {
  for (const Swap& s : swaps_) {
    const std::size_t n = s.send.size();
    if (s.self) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t i = s.send[k];
        const std::size_t g = s.recv_first + k;
        p.x[g] = image_position(p, s, k, i);
        p.v[g] = image_velocity(p, s, i);
        p.omega[g] = p.omega[i];
      }
      continue;
    }
    out_.resize(9 * n);
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = s.send[k];
      const Vec3 xs = image_position(p, s, k, i), vs = image_velocity(p, s, i);
      double* o = out_.data() + 9 * k;
      o[0] = xs.x, o[1] = xs.y, o[2] = xs.z;
      o[3] = vs.x, o[4] = vs.y, o[5] = vs.z;
      o[6] = p.omega[i].x, o[7] = p.omega[i].y, o[8] = p.omega[i].z;
    }
    in_.resize(9 * s.recv_count);
    MPI_Sendrecv(out_.data(), static_cast<int>(out_.size()), MPI_DOUBLE, s.send_to, kTagData, in_.data(),
                 static_cast<int>(in_.size()), MPI_DOUBLE, s.recv_from, kTagData, dec_->comm(), MPI_STATUS_IGNORE);
    ++traffic_.messages;
    traffic_.bytes += out_.size() * sizeof(double);
    for (std::size_t k = 0; k < s.recv_count; ++k) {
      const double* q = in_.data() + 9 * k;
      const std::size_t g = s.recv_first + k;
      p.x[g] = {q[0], q[1], q[2]};
      p.v[g] = {q[3], q[4], q[5]};
      p.omega[g] = {q[6], q[7], q[8]};
    }
  }
}

void MpiHalo::fold(dem::Particles& p) {
  for (auto it = swaps_.rbegin(); it != swaps_.rend(); ++it) {
    const Swap& s = *it;
    if (s.self) {
      for (std::size_t k = 0; k < s.send.size(); ++k) {
        const std::size_t g = s.recv_first + k;
        p.force[s.send[k]] += p.force[g];
        p.torque[s.send[k]] += p.torque[g];
        p.force[g] = p.torque[g] = {};
      }
      continue;
    }
    out_.resize(6 * s.recv_count);
    for (std::size_t k = 0; k < s.recv_count; ++k) {
      const std::size_t g = s.recv_first + k;
      double* o = out_.data() + 6 * k;
      o[0] = p.force[g].x, o[1] = p.force[g].y, o[2] = p.force[g].z;
      o[3] = p.torque[g].x, o[4] = p.torque[g].y, o[5] = p.torque[g].z;
      p.force[g] = p.torque[g] = {};
    }
    in_.resize(6 * s.send.size());
    MPI_Sendrecv(out_.data(), static_cast<int>(out_.size()), MPI_DOUBLE, s.recv_from, kTagData, in_.data(),
                 static_cast<int>(in_.size()), MPI_DOUBLE, s.send_to, kTagData, dec_->comm(), MPI_STATUS_IGNORE);
    ++traffic_.messages;
    traffic_.bytes += out_.size() * sizeof(double);
    for (std::size_t k = 0; k < s.send.size(); ++k) {
      const double* q = in_.data() + 6 * k;
      p.force[s.send[k]] += Vec3{q[0], q[1], q[2]};
      p.torque[s.send[k]] += Vec3{q[3], q[4], q[5]};
    }
  }
}

double MpiHalo::max_over_ranks(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MAX, dec_->comm());
  return r;
}

double MpiHalo::min_over_ranks(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_MIN, dec_->comm());
  return r;
}

double MpiHalo::sum_over_ranks(double v) const {
  double r = v;
  MPI_Allreduce(&v, &r, 1, MPI_DOUBLE, MPI_SUM, dec_->comm());
  return r;
}

void keep_owned(dem::Particles& p, const Decomposition& dec, const dem::PeriodicBox& box) {
  p.clear_ghosts();
  box.wrap_owned(p);
  std::vector<std::uint8_t> keep(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) keep[i] = dec.owns(p.x[i]) ? 1 : 0;
  p.keep_owned(keep);
}

}  // namespace cgcm::parallel
