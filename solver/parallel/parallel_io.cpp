#include "solver/parallel/parallel_io.hpp"

#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <initializer_list>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "solver/dem/periodic_box.hpp"
#include "solver/dem/shear.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/error.hpp"
#include "solver/io/hdf5_handles.hpp"
#include "solver/io/hdf5_identity.hpp"
#include "solver/io/hdf5_layout.hpp"
#include "solver/io/run_info.hpp"

namespace cgcm::parallel {

namespace fs = std::filesystem;
namespace h5 = io::h5;
namespace layout = io::layout;
using h5::Rows;

namespace {

// ---- failing together

enum class Kind : int { io = 0, argument = 1, other = 2 };

void bcast_string(MPI_Comm comm, std::string& s, int root) {
  unsigned long long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, root, comm);
  s.resize(n);
  if (n > 0) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, comm);
}

// Runs `step` on every process, then agrees on its outcome: if it threw on any process,
// it throws on every one, the lowest failing rank's exception (rethrown there, rebuilt with
// the same type and message elsewhere); a process that only saw another fail
// (h5::FailedElsewhere) yields to one that says why. `step` may throw on some processes only as long as
// it makes no collective call after the point where it may throw; HDF5 calls on a shared
// file qualify (their metadata is every process's, and data transfers agree among
// themselves through h5::Shared).
template <class Step>
void together(MPI_Comm comm, Step&& step) {
  std::exception_ptr error;
  Kind kind = Kind::other;
  bool elsewhere = false;
  std::string file, object, message;
  try {
    step();
  } catch (const h5::FailedElsewhere& e) {
    error = std::current_exception();
    kind = Kind::io;
    elsewhere = true;
    file = e.file().string();
    object = e.object();
    message = e.what();
  } catch (const io::IoError& e) {
    error = std::current_exception();
    kind = Kind::io;
    file = e.file().string();
    object = e.object();
    message = e.what();
  } catch (const std::invalid_argument& e) {
    error = std::current_exception();
    kind = Kind::argument;
    message = e.what();
  } catch (const std::exception& e) {
    error = std::current_exception();
    message = e.what();
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // the lowest rank that failed itself, else the lowest that saw another fail
  int failed = error ? (elsewhere ? size + rank : rank) : INT_MAX, lowest = INT_MAX;
  MPI_Allreduce(&failed, &lowest, 1, MPI_INT, MPI_MIN, comm);
  if (lowest == INT_MAX) return;
  if (lowest >= size) lowest -= size;
  int k = static_cast<int>(kind);
  MPI_Bcast(&k, 1, MPI_INT, lowest, comm);
  bcast_string(comm, file, lowest);
  bcast_string(comm, object, lowest);
  bcast_string(comm, message, lowest);
  if (rank == lowest) std::rethrow_exception(error);
  switch (static_cast<Kind>(k)) {
    case Kind::io: {  // IoError composes "file: object: what"; rebuild the same one from its parts
      std::string prefix = file;
      if (!object.empty()) prefix += ": " + object;
      prefix += ": ";
      throw io::IoError(file, object, message.starts_with(prefix) ? message.substr(prefix.size()) : message);
    }
    case Kind::argument: throw std::invalid_argument(message);
    case Kind::other: break;
  }
  throw std::runtime_error(message);
}

// Every process's `mine` must be rank 0's; the processes whose text differs throw
// std::invalid_argument naming `what` (so every process does, through together).
void check_same(MPI_Comm comm, const std::string& mine, const std::string& what) {
  std::string zero = mine;
  bcast_string(comm, zero, 0);
  together(comm, [&] {
    if (zero != mine) {
      int rank = 0;
      MPI_Comm_rank(comm, &rank);
      throw std::invalid_argument(what + " on rank " + std::to_string(rank) + " differ from rank 0's");
    }
  });
}

std::string bits(double v) { return std::to_string(std::bit_cast<std::uint64_t>(v)); }
std::string bits(const Vec3& v) {
  std::string t = bits(v.x);
  return t.append(",").append(bits(v.y)).append(",").append(bits(v.z));
}

// ---- moving rows between processes

struct Received {
  std::vector<double> rows;  // width doubles each, by source rank, each source's in the order sent
  std::vector<int> from;     // the source rank of each row
};

// Row k of `rows` (width doubles from k * width) goes to process dest[k].
Received exchange(MPI_Comm comm, const std::vector<int>& dest, const std::vector<double>& rows, std::size_t width) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const auto ns = static_cast<std::size_t>(size);
  std::vector<long long> send(ns, 0), recv(ns, 0);
  for (const int d : dest) send[static_cast<std::size_t>(d)] += static_cast<long long>(width);
  MPI_Alltoall(send.data(), 1, MPI_LONG_LONG, recv.data(), 1, MPI_LONG_LONG, comm);
  // MPI counts and displacements are int: refuse more than 2^31 - 1 values each way
  const long long out_total = std::accumulate(send.begin(), send.end(), 0LL);
  const long long in_total = std::accumulate(recv.begin(), recv.end(), 0LL);
  together(comm, [&] {
    if (out_total > INT_MAX || in_total > INT_MAX)
      throw std::invalid_argument("parallel I/O: more than 2^31 values to move between two processes at once");
  });
  std::vector<int> sc(ns), rc(ns), sd(ns, 0), rd(ns, 0);
  for (std::size_t r = 0; r < ns; ++r) {
    sc[r] = static_cast<int>(send[r]);
    rc[r] = static_cast<int>(recv[r]);
    if (r > 0) sd[r] = sd[r - 1] + sc[r - 1], rd[r] = rd[r - 1] + rc[r - 1];
  }
  std::vector<double> out(rows.size());
  std::vector<int> at = sd;
  for (std::size_t k = 0; k < dest.size(); ++k) {
    auto& a = at[static_cast<std::size_t>(dest[k])];
    std::copy_n(rows.begin() + static_cast<std::ptrdiff_t>(k * width), width, out.begin() + a);
    a += static_cast<int>(width);
  }
  Received got;
  got.rows.resize(static_cast<std::size_t>(in_total));
  MPI_Alltoallv(out.data(), sc.data(), sd.data(), MPI_DOUBLE, got.rows.data(), rc.data(), rd.data(), MPI_DOUBLE, comm);
  for (std::size_t r = 0; r < ns; ++r) got.from.insert(got.from.end(), static_cast<std::size_t>(rc[r]) / width, static_cast<int>(r));
  return got;
}

// The rows [first, first + count) of `total` this process writes when the processes write
// their counts one after the other in rank order.
Rows rows_in_rank_order(MPI_Comm comm, std::size_t count) {
  unsigned long long c = count, first = 0, total = 0;
  MPI_Exscan(&c, &first, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(&c, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) first = 0;  // MPI_Exscan leaves rank 0's undefined
  return {first, count, total};
}

// Particle ids split into equal ranges over the processes: the process that sorts and
// writes the rows of an id (so the rows of the processes in rank order are sorted by id).
struct IdRanges {
  std::uint64_t max_id = 0;
  int size = 1;
  [[nodiscard]] int of(std::uint32_t id) const noexcept {
    return static_cast<int>(static_cast<std::uint64_t>(id) * static_cast<std::uint64_t>(size) / (max_id + 1));
  }
};
IdRanges id_ranges(MPI_Comm comm, std::span<const std::uint32_t> ids) {
  unsigned long long mine = 0, max = 0;
  for (const std::uint32_t id : ids) mine = std::max<unsigned long long>(mine, id);
  MPI_Allreduce(&mine, &max, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, comm);
  IdRanges r;
  r.max_id = max;
  MPI_Comm_size(comm, &r.size);
  return r;
}

// The order that sorts `ids`; std::invalid_argument naming the first id met twice.
std::vector<std::size_t> sorted_unique(const std::vector<std::uint32_t>& ids, const char* what) {
  std::vector<std::size_t> order(ids.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (ids[order[k]] == ids[order[k - 1]])
      throw std::invalid_argument(std::string(what) + ": particle id " + std::to_string(ids[order[k]]) +
                                  " is held by two processes");
  return order;
}

// ---- a file shared by the processes

class Collective final : public h5::Shared {
 public:
  Collective(MPI_Comm comm, const fs::path& file) : comm_(comm), dxpl_(H5Pcreate(H5P_DATASET_XFER), H5Pclose) {
    if (!dxpl_.valid() || H5Pset_dxpl_mpio(dxpl_.get(), H5FD_MPIO_COLLECTIVE) < 0)
      throw io::IoError(file, "", "cannot set up collective transfers: " + h5::last_error());
  }
  [[nodiscard]] hid_t transfer() const noexcept override { return dxpl_.get(); }
  [[nodiscard]] bool all(bool ok) const override {
    int mine = ok ? 1 : 0, every = 0;
    MPI_Allreduce(&mine, &every, 1, MPI_INT, MPI_MIN, comm_);
    return every == 1;
  }

 private:
  MPI_Comm comm_;
  h5::Handle dxpl_;
};

// The cgcm file access properties (h5::file_access) on the MPI-IO driver; metadata read and
// written collectively (one process reads it and broadcasts it, instead of every one).
h5::Handle mpio_access(const fs::path& file, MPI_Comm comm) {
  h5::Handle fapl = h5::file_access(file);
  if (H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL) < 0 || H5Pset_all_coll_metadata_ops(fapl.get(), true) < 0 ||
      H5Pset_coll_metadata_write(fapl.get(), true) < 0)
    throw io::IoError(file, "", "cannot set up MPI-IO file access: " + h5::last_error());
  return fapl;
}

// Writes `file` from every process, atomically: NAME.tmp created together and filled by
// write(root), closed by every process, then renamed onto NAME by rank 0 (the agreement on
// the close is the barrier). The other-run check, the directory and the temporary's
// clean-up are rank 0's.
template <class Write>
void write_shared(MPI_Comm comm, const fs::path& file, const std::string& run_id, const io::WriteOptions& options,
                  Write&& write) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const fs::path tmp = io::temp_path(file);
  together(comm, [&] {
    if (rank != 0) return;
    io::check_may_overwrite(file, run_id, options.overwrite_foreign);
    std::error_code ec;
    if (file.has_parent_path()) {
      fs::create_directories(file.parent_path(), ec);
      if (ec) throw io::IoError(file, "", "cannot create directory " + file.parent_path().string() + ": " + ec.message());
    }
    fs::remove(tmp, ec);  // a stale temporary of an interrupted write
  });
  try {
    together(comm, [&] {
      const Collective shared(comm, file);
      h5::Node root = h5::create_file(tmp, mpio_access(file, comm));
      root.file = file;  // errors name the file the user asked for
      root.shared = &shared;
      write(static_cast<const h5::Node&>(root));
      h5::close_file(root);
    });
    together(comm, [&] {
      if (rank == 0) io::commit_file(tmp, file, options.durable);
    });
  } catch (...) {
    if (rank == 0) {
      std::error_code ec;
      fs::remove(tmp, ec);
    }
    throw;
  }
}

// This process's block of the gas cells (LocalBlock::of's), in the layout's terms.
layout::CellPart cell_part(const Decomposition& dec) {
  layout::CellPart c;
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    const auto r = dec.cell_range(d);
    c.cells[k] = static_cast<std::size_t>(dec.cells()[k]);
    c.lo[k] = static_cast<std::size_t>(r[0]);
    c.n[k] = static_cast<std::size_t>(r[1] - r[0]);
  }
  return c;
}

bool has_gas_grid(const Decomposition& dec) { return dec.cells()[0] > 0 && dec.cells()[1] > 0 && dec.cells()[2] > 0; }

// The words joined by spaces, one line (what every process's input must share).
std::string line(std::initializer_list<std::string> words) {
  std::string t;
  for (const std::string& w : words) t.append(w).append(" ");
  t.append("\n");
  return t;
}

std::string run_text(const io::RunInfo& run) {
  return line({run.run_id, run.scene_hash, io::hash_text(run.scene_text), run.started_from});
}

// ---- snapshots

constexpr std::size_t kSnapshotRow = 16;  // id, material, radius, mass, position, velocity, angular velocity, force

void check_fields(const Decomposition& dec, const LocalFields& gas) {
  for (std::size_t d = 0; d < 3; ++d)
    if (!has_gas_grid(dec) || gas.grid.n[d] != static_cast<std::size_t>(dec.cells()[d]))
      throw std::invalid_argument("parallel::write_snapshot: the gas grid (" + std::to_string(gas.grid.n[0]) + " x " +
                                  std::to_string(gas.grid.n[1]) + " x " + std::to_string(gas.grid.n[2]) +
                                  " cells) must be the decomposition's (" + std::to_string(dec.cells()[0]) + " x " +
                                  std::to_string(dec.cells()[1]) + " x " + std::to_string(dec.cells()[2]) + ")");
  io::CellGrid block = gas.grid;
  block.n = cell_part(dec).n;
  io::validate_fields(block, gas.fields);  // each field covers this process's block
}

std::string snapshot_text(const io::Snapshot& s, const LocalFields* gas) {
  std::string t = run_text(s.run) + line({bits(s.time), bits(s.dt), std::to_string(s.step), bits(s.box_length)});
  if (gas) {
    const io::CellGrid& g = gas->grid;
    for (std::size_t d = 0; d < 3; ++d) t += line({"gas", std::to_string(g.n[d]), bits(g.origin[d]), bits(g.spacing[d])});
    for (const io::FieldView& f : gas->fields) t += line({f.name, f.units, std::to_string(f.components)});
  }
  return t;
}

// ---- Lees-Edwards records

// The whole-box record (io::make_shear_record) of every process's part. `local` is this
// process's own record (its contact stress from the pairs it recorded, each pair recorded by
// one process; its kinetic stress from its particles: both are sums over V, so they add up);
// c and z the peculiar velocity and wrapped height of each of its particles, r_max its largest
// radius. T (eq. 2.16) and the layer means need the global means first: two reductions, as the
// serial code takes two passes, so the result differs from the serial one by the order of the
// sums only.
io::ShearRecord combine_shear(MPI_Comm comm, const io::ShearRecord& local, const std::vector<Vec3>& c,
                              const std::vector<double>& z, double r_max, double lz) {
  io::ShearRecord r;
  r.rate = local.rate;
  r.offset = local.offset;
  MPI_Allreduce(local.stress_contact.data(), r.stress_contact.data(), 9, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Allreduce(local.stress_kinetic.data(), r.stress_kinetic.data(), 9, MPI_DOUBLE, MPI_SUM, comm);
  dem::StressTensor st;
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b) {
      st.contact[a][b] = r.stress_contact[3 * a + b];
      st.kinetic[a][b] = r.stress_kinetic[3 * a + b];
    }
  r.pressure = st.pressure();
  r.shear_stress = st.shear_stress();
  double d_max = 0.0;
  MPI_Allreduce(&r_max, &d_max, 1, MPI_DOUBLE, MPI_MAX, comm);
  d_max *= 2.0;
  // the layers of dem::layer_profile, about 2 d thick, as make_shear_record chooses them
  const auto layers = static_cast<std::size_t>(std::max(1.0, std::floor(lz / (2.0 * d_max))));
  const std::size_t n = c.size();
  std::vector<std::size_t> layer(n);
  std::vector<double> sums(4 * layers + 4, 0.0), all(sums.size());  // per layer c (3) and count; then the box's
  for (std::size_t i = 0; i < n; ++i) {
    layer[i] = std::min(layers - 1, static_cast<std::size_t>(z[i] / lz * static_cast<double>(layers)));
    for (std::size_t e = 0; e < 3; ++e) sums[4 * layer[i] + e] += c[i][e], sums[4 * layers + e] += c[i][e];
    sums[4 * layer[i] + 3] += 1.0;
  }
  sums[4 * layers + 3] = static_cast<double>(n);
  MPI_Allreduce(sums.data(), all.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM, comm);
  const double count = all[4 * layers + 3];
  const Vec3 mean = (1.0 / count) * Vec3{all[4 * layers], all[4 * layers + 1], all[4 * layers + 2]};
  std::vector<Vec3> layer_mean(layers);
  for (std::size_t k = 0; k < layers; ++k)
    if (all[4 * k + 3] > 0.0) layer_mean[k] = (1.0 / all[4 * k + 3]) * Vec3{all[4 * k], all[4 * k + 1], all[4 * k + 2]};
  double squares[2] = {0.0, 0.0}, total[2] = {0.0, 0.0};  // about the box's mean, about the layer means
  for (std::size_t i = 0; i < n; ++i) {
    squares[0] += norm2(c[i] - mean);
    squares[1] += norm2(c[i] - layer_mean[layer[i]]);
  }
  MPI_Allreduce(squares, total, 2, MPI_DOUBLE, MPI_SUM, comm);
  r.temperature = total[0] / (3.0 * count);
  r.temperature_local = total[1] / (3.0 * count);
  for (const Vec3& m : layer_mean) r.layer_mean_cx.push_back(m.x);
  return r;
}

// ---- checkpoints

constexpr std::size_t kCheckpointRow = 24;  // id, material, radius, mass, 1/m, 1/I, x, v, omega, force, torque, external force

void pack_vec(double* r, const Vec3& v) { r[0] = v.x, r[1] = v.y, r[2] = v.z; }
Vec3 unpack_vec(const double* r) { return {r[0], r[1], r[2]}; }

// One owned particle of a checkpoint as a row, and back (the checkpoint's fields: io's list).
template <class Src>
void pack_checkpoint_row(double* r, const Src& p, std::size_t i) {
  r[0] = p.id[i], r[1] = p.material[i], r[2] = p.radius[i], r[3] = p.mass[i], r[4] = p.inv_mass[i],
  r[5] = p.inv_inertia[i];
  pack_vec(r + 6, p.x[i]), pack_vec(r + 9, p.v[i]), pack_vec(r + 12, p.omega[i]);
  pack_vec(r + 15, p.force[i]), pack_vec(r + 18, p.torque[i]), pack_vec(r + 21, p.external_force[i]);
}

// The rows received, sorted by id, as owned particles.
dem::Particles checkpoint_particles(const std::vector<double>& rows, const char* what) {
  const std::size_t n = rows.size() / kCheckpointRow;
  std::vector<std::uint32_t> ids(n);
  for (std::size_t k = 0; k < n; ++k) ids[k] = static_cast<std::uint32_t>(rows[k * kCheckpointRow]);
  const std::vector<std::size_t> order = sorted_unique(ids, what);
  dem::Particles p;
  for (std::size_t k = 0; k < n; ++k) {
    const double* r = rows.data() + order[k] * kCheckpointRow;
    p.id.push_back(static_cast<std::uint32_t>(r[0]));
    p.material.push_back(static_cast<std::uint32_t>(r[1]));
    p.radius.push_back(r[2]), p.mass.push_back(r[3]), p.inv_mass.push_back(r[4]), p.inv_inertia.push_back(r[5]);
    p.x.push_back(unpack_vec(r + 6)), p.v.push_back(unpack_vec(r + 9)), p.omega.push_back(unpack_vec(r + 12));
    p.force.push_back(unpack_vec(r + 15)), p.torque.push_back(unpack_vec(r + 18));
    p.external_force.push_back(unpack_vec(r + 21));
  }
  p.n_owned = n;
  return p;
}

std::string checkpoint_text(const io::CheckpointData& c) {
  std::string t = run_text(*c.run) + line({bits(c.time), bits(c.dt), bits(c.skin), std::to_string(c.step),
                                          std::to_string(c.rebuilds), bits(c.box_length),
                                          c.displacement_bound ? bits(*c.displacement_bound) : std::string("-")});
  if (c.gas)
    t += line({"gas", bits(c.gas->rho_bar), bits(c.gas->dt_prev), bits(c.gas->time), std::to_string(c.gas->steps)});
  return t;
}

// The rank of the process whose subdomain holds position x (wrapped into the box).
int owner_rank(const Decomposition& dec, const dem::PeriodicBox& box, const Vec3& x) {
  const Vec3 w = box.wrap(x);
  int coords[3];
  for (int d = 0; d < 3; ++d) coords[d] = dec.owner_coord(d, w[d]);
  int rank = 0;
  MPI_Cart_rank(dec.comm(), coords, &rank);
  return rank;
}

// ---- the exact part of a checkpoint (/process_state)

// Columns of /process_state/offsets: row r is process r's first row of each dataset of the
// group (and of /contact_history's keyed datasets, kKeyed), row P the totals.
enum Column : std::size_t {
  kOwned,     // owned_row
  kFirst,     // nl_first (n_owned + 1 per process)
  kPairs,     // nl_partner
  kHistory,   // history_active (one per pair with friction, none without)
  kKeyed,     // /contact_history/id_a, id_b, displacement: the active entries in list order
  kGhosts,    // ghost_v, ghost_omega
  kSwaps,     // swaps (6 rows per process)
  kSend,      // send
  kShiftX,    // shift_x
  kPressure,  // pressure
  kColumns
};
constexpr std::size_t kSwapColumns = 5;  // axis, dir, layer + 1, entries sent, entries received
constexpr std::uint64_t kProcessStateVersion = 1;
constexpr const char* kPlaneAttrs[3] = {"planes_x", "planes_y", "planes_z"};

using Counts = std::array<unsigned long long, kColumns>;

// The rows of the datasets of `column` this process holds, from its counts.
struct StateRows {
  Counts first{}, count{}, total{};
  [[nodiscard]] Rows of(Column c) const noexcept { return {first[c], count[c], total[c]}; }
};
StateRows state_rows(MPI_Comm comm, const Counts& count) {
  StateRows r;
  r.count = count;
  MPI_Exscan(count.data(), r.first.data(), static_cast<int>(kColumns), MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(count.data(), r.total.data(), static_cast<int>(kColumns), MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) r.first.fill(0);  // MPI_Exscan leaves rank 0's undefined
  return r;
}

// What this process writes into /process_state (views of the System's arrays where it can).
struct StateData {
  std::vector<std::uint32_t> owned_row;
  std::span<const std::uint32_t> nl_first, nl_partner;
  std::span<const std::uint8_t> history_active;
  std::span<const Vec3> ghost_v, ghost_omega;
  std::vector<std::uint64_t> swaps;
  std::vector<std::uint32_t> send;
  std::vector<double> shift_x;
  std::span<const double> pressure;
};

void write_process_state(const h5::Node& root, int rank, int size, bool snapshot, const StateRows& rows,
                         const StateData& d) {
  h5::Node g = h5::create_group(root, "process_state");
  h5::write_attr(g, "version", kProcessStateVersion);
  h5::write_attr(g, "processes", static_cast<std::uint64_t>(size));
  h5::write_attr(g, "snapshot", std::uint64_t{snapshot ? 1u : 0u});
  std::vector<std::uint64_t> table(rows.first.begin(), rows.first.end());
  if (rank == size - 1) table.insert(table.end(), rows.total.begin(), rows.total.end());
  const Rows table_rows{static_cast<hsize_t>(rank), rank == size - 1 ? 2u : 1u, static_cast<hsize_t>(size) + 1};
  h5::write_dataset<std::uint64_t>(g, "offsets", table, table_rows.part({kColumns}));
  h5::write_dataset<std::uint32_t>(g, "owned_row", d.owned_row, rows.of(kOwned).part());
  h5::write_dataset<std::uint32_t>(g, "nl_first", d.nl_first, rows.of(kFirst).part());
  h5::write_dataset<std::uint32_t>(g, "nl_partner", d.nl_partner, rows.of(kPairs).part());
  h5::write_dataset<std::uint8_t>(g, "history_active", d.history_active, rows.of(kHistory).part());
  h5::write_vec3(g, "ghost_v", d.ghost_v, "m/s", rows.of(kGhosts));
  h5::write_vec3(g, "ghost_omega", d.ghost_omega, "1/s", rows.of(kGhosts));
  h5::write_dataset<std::uint64_t>(g, "swaps", d.swaps, rows.of(kSwaps).part({kSwapColumns}));
  h5::write_dataset<std::uint32_t>(g, "send", d.send, rows.of(kSend).part());
  h5::write_dataset<double>(g, "shift_x", d.shift_x, rows.of(kShiftX).part(), "m");
  h5::write_dataset<double>(g, "pressure", d.pressure, rows.of(kPressure).part());
}

// The checks of a ProcessState against the checkpoint data of the same System.
void check_state(const io::CheckpointData& local, const ProcessState& st) {
  const std::size_t ghosts = local.ghost_owner.size();
  const auto refuse = [](const std::string& what) {
    throw std::invalid_argument("parallel::write_checkpoint: the exact state " + what);
  };
  if (st.ghost_v.size() != ghosts || st.ghost_omega.size() != ghosts)
    refuse("has " + std::to_string(st.ghost_v.size()) + " ghost velocities and " + std::to_string(st.ghost_omega.size()) +
           " spins for " + std::to_string(ghosts) + " ghosts");
  if (local.nl_first.size() != local.n_owned + 1) refuse("needs the neighbour list of the owned particles");
  const std::size_t flags = local.history_active.size();
  if (flags != 0 && flags != local.nl_partner.size()) refuse("needs one history flag per neighbour-list pair");
  const auto active = static_cast<std::size_t>(std::count_if(local.history_active.begin(), local.history_active.end(),
                                                             [](std::uint8_t a) { return a != 0; }));
  if (active != local.history_id_a.size())
    refuse("flags " + std::to_string(active) + " active contacts, the keyed histories hold " +
           std::to_string(local.history_id_a.size()));
  std::size_t received = 0;
  for (const HaloSwaps::Swap& s : st.swaps.swaps) received += s.recv_count;
  if (received != ghosts) refuse("swaps receive " + std::to_string(received) + " ghosts, the System holds " + std::to_string(ghosts));
}

// Where the k-th value of `dest` (the process each of this process's values went to) came
// back: replies grouped by source rank (exchange's order), each source's in the order sent.
std::vector<double> in_sent_order(const Received& back, const std::vector<int>& dest, int size, std::size_t width) {
  std::vector<std::size_t> at(static_cast<std::size_t>(size) + 1, 0);
  for (const int r : back.from) ++at[static_cast<std::size_t>(r) + 1];
  for (std::size_t r = 1; r < at.size(); ++r) at[r] += at[r - 1];
  std::vector<double> out(dest.size() * width);
  for (std::size_t k = 0; k < dest.size(); ++k) {
    const std::size_t q = at[static_cast<std::size_t>(dest[k])]++;
    std::copy_n(back.rows.begin() + static_cast<std::ptrdiff_t>(q * width), width,
                out.begin() + static_cast<std::ptrdiff_t>(k * width));
  }
  return out;
}

}  // namespace

void all_or_none(MPI_Comm comm, const std::function<void()>& step) { together(comm, step); }

void write_snapshot(const Decomposition& dec, const fs::path& file, const io::Snapshot& local, const LocalFields* gas,
                    const io::WriteOptions& options) {
  const MPI_Comm comm = dec.comm();
  h5::QuietErrors quiet;
  together(comm, [&] {
    layout::check(local);
    if (gas) check_fields(dec, *gas);
  });
  check_same(comm, snapshot_text(local, gas), "the snapshot's run, time, step, box or gas fields");
  check_same(comm, local.shear ? line({"shear", bits(local.shear->rate), bits(local.shear->offset)}) : std::string("-"),
             "the snapshot's Lees-Edwards rate and image offset");
  std::optional<io::ShearRecord> shear;
  if (local.shear) {  // the whole box's, from every process's particles (wrapped: c is unchanged by the wrap)
    const std::size_t n = local.n_particles();
    std::vector<Vec3> c(n);
    std::vector<double> z(n);
    double r_max = 0.0;
    const double lz = local.box_length.z, z0 = 0.5 * lz;
    for (std::size_t i = 0; i < n; ++i) {
      z[i] = local.position[i].z;
      c[i] = local.velocity[i] - Vec3{local.shear->rate * (z[i] - z0), 0.0, 0.0};
      r_max = std::max(r_max, local.radius[i]);
    }
    shear = combine_shear(comm, *local.shear, c, z, r_max, lz);
  }

  // the particles to the process of their id range, sorted there: one block of rows each
  const std::size_t n = local.n_particles();
  const IdRanges ranges = id_ranges(comm, local.id);
  std::vector<int> dest(n);
  std::vector<double> rows(n * kSnapshotRow);
  for (std::size_t i = 0; i < n; ++i) {
    double* r = rows.data() + i * kSnapshotRow;
    dest[i] = ranges.of(local.id[i]);
    r[0] = local.id[i], r[1] = local.material[i], r[2] = local.radius[i], r[3] = local.mass[i];
    pack_vec(r + 4, local.position[i]), pack_vec(r + 7, local.velocity[i]);
    pack_vec(r + 10, local.angular_velocity[i]), pack_vec(r + 13, local.force[i]);
  }
  const Received got = exchange(comm, dest, rows, kSnapshotRow);
  const std::size_t m = got.from.size();
  std::vector<std::uint32_t> ids(m);
  for (std::size_t k = 0; k < m; ++k) ids[k] = static_cast<std::uint32_t>(got.rows[k * kSnapshotRow]);
  std::vector<std::size_t> order;
  together(comm, [&] { order = sorted_unique(ids, "parallel::write_snapshot"); });
  io::Snapshot mine;
  for (const std::size_t k : order) {
    const double* r = got.rows.data() + k * kSnapshotRow;
    mine.id.push_back(static_cast<std::uint32_t>(r[0]));
    mine.material.push_back(static_cast<std::uint32_t>(r[1]));
    mine.radius.push_back(r[2]);
    mine.mass.push_back(r[3]);
    mine.position.push_back(unpack_vec(r + 4));
    mine.velocity.push_back(unpack_vec(r + 7));
    mine.angular_velocity.push_back(unpack_vec(r + 10));
    mine.force.push_back(unpack_vec(r + 13));
  }
  const Rows particle_rows = rows_in_rank_order(comm, mine.id.size());
  const Rows contact_rows = rows_in_rank_order(comm, local.contacts.size());
  const layout::CellPart cells = gas ? cell_part(dec) : layout::CellPart{};
  write_shared(comm, file, local.run.run_id, options, [&](const h5::Node& root) {
    layout::write_snapshot_root(root, local);
    layout::write_snapshot_particles(root, mine, particle_rows);
    layout::write_contacts(root, local.contacts, contact_rows);
    if (gas) layout::write_gas_fields(root, gas->grid, gas->fields, cells);
    if (shear) layout::write_shear(root, *shear);
  });
}

io::ShearRecord shear_record(MPI_Comm comm, const dem::System& system, std::span<const dem::PairForce> pairs) {
  const dem::Particles& p = system.particles();
  const dem::PeriodicBox& box = system.box();
  const io::ShearRecord local = io::make_shear_record(system, pairs);
  std::vector<Vec3> c(p.n_owned);
  std::vector<double> z(p.n_owned);
  double r_max = 0.0;
  const double lz = box.length.z;
  for (std::size_t i = 0; i < p.n_owned; ++i) {  // as dem::peculiar_temperature and dem::layer_profile take them
    c[i] = dem::peculiar_velocity(p, box, i);
    z[i] = p.x[i].z - lz * std::floor(p.x[i].z / lz);
    r_max = std::max(r_max, p.radius[i]);
  }
  return combine_shear(comm, local, c, z, r_max, lz);
}

ProcessState process_state(const dem::System& system, const MpiHalo& halo) {
  const dem::Particles& p = system.particles();
  ProcessState st;
  st.ghost_v = std::span(p.v).subspan(p.n_owned);
  st.ghost_omega = std::span(p.omega).subspan(p.n_owned);
  st.swaps = halo.swaps();
  return st;
}

void write_checkpoint(const Decomposition& dec, const fs::path& file, const io::CheckpointData& local,
                      const io::WriteOptions& options, const ProcessState* exact) {
  const MPI_Comm comm = dec.comm();
  h5::QuietErrors quiet;
  together(comm, [&] {
    if (local.run == nullptr) throw std::invalid_argument("parallel::write_checkpoint: no run identity");
    layout::check(local);
    if (local.gas && (!has_gas_grid(dec) || local.gas->n_cells != cell_part(dec).block_cells()))
      throw std::invalid_argument("parallel::write_checkpoint: the gas state holds " + std::to_string(local.gas->n_cells) +
                                  " cells, this process's block of the decomposition's gas grid " +
                                  std::to_string(has_gas_grid(dec) ? cell_part(dec).block_cells() : 0));
  });
  check_same(comm, checkpoint_text(local), "the checkpoint's run, clock, box, displacement bound or gas scalars");
  check_same(comm, line({bits(local.shear.offset), bits(local.shear.velocity)}),
             "the checkpoint's Lees-Edwards image offset and speed");
  check_same(comm, exact ? line({"exact", exact->snapshot ? "snapshot" : "-"}) : std::string("-"),
             "whether the processes give their exact states (and with a snapshot)");
  if (exact) together(comm, [&] { check_state(local, *exact); });

  const std::size_t n = local.n_owned;
  const IdRanges ranges = id_ranges(comm, local.id);
  std::vector<int> dest(n);
  std::vector<double> rows(n * kCheckpointRow);
  for (std::size_t i = 0; i < n; ++i) {
    dest[i] = ranges.of(local.id[i]);
    pack_checkpoint_row(rows.data() + i * kCheckpointRow, local, i);
  }
  dem::Particles mine;
  const Received got = exchange(comm, dest, rows, kCheckpointRow);
  rows = {};
  together(comm, [&] { mine = checkpoint_particles(got.rows, "parallel::write_checkpoint"); });
  const Rows particle_rows = rows_in_rank_order(comm, mine.n_owned);
  const int rank = dec.rank(), size = dec.size();
  StateData state;
  StateRows state_rows_;
  if (exact) {
    // the row of /particles each owned entry lands in, sent back by the process that sorted it
    const std::size_t m = got.from.size();
    std::vector<std::uint32_t> ids(m);
    for (std::size_t k = 0; k < m; ++k) ids[k] = static_cast<std::uint32_t>(got.rows[k * kCheckpointRow]);
    const std::vector<std::size_t> order = sorted_unique(ids, "parallel::write_checkpoint");  // checked above
    std::vector<double> row(m);
    for (std::size_t k = 0; k < m; ++k) row[order[k]] = static_cast<double>(particle_rows.first + k);
    const std::vector<double> back = in_sent_order(exchange(comm, got.from, row, 1), dest, size, 1);
    state.owned_row.resize(n);
    for (std::size_t i = 0; i < n; ++i) state.owned_row[i] = static_cast<std::uint32_t>(back[i]);
    state.nl_first = local.nl_first;
    state.nl_partner = local.nl_partner;
    state.history_active = local.history_active;
    state.ghost_v = exact->ghost_v;
    state.ghost_omega = exact->ghost_omega;
    for (const HaloSwaps::Swap& sw : exact->swaps.swaps) {
      state.swaps.insert(state.swaps.end(), {static_cast<std::uint64_t>(sw.axis), static_cast<std::uint64_t>(sw.dir),
                                             static_cast<std::uint64_t>(sw.layer + 1), sw.send.size(), sw.recv_count});
      state.send.insert(state.send.end(), sw.send.begin(), sw.send.end());
      state.shift_x.insert(state.shift_x.end(), sw.shift_x.begin(), sw.shift_x.end());
    }
    state.pressure = exact->pressure;
    Counts count{};
    count[kOwned] = n;
    count[kFirst] = local.nl_first.size();
    count[kPairs] = local.nl_partner.size();
    count[kHistory] = local.history_active.size();
    count[kKeyed] = local.history_id_a.size();
    count[kGhosts] = exact->ghost_v.size();
    count[kSwaps] = exact->swaps.swaps.size();
    count[kSend] = state.send.size();
    count[kShiftX] = state.shift_x.size();
    count[kPressure] = exact->pressure.size();
    state_rows_ = state_rows(comm, count);
  }
  // The per-process state is left empty, with the neighbour list's row starts all zero (its
  // n + 1 rows: the last process writes the extra one), so the serial reader's checks hold.
  const std::vector<std::uint32_t> first(particle_rows.count + (rank == size - 1 ? 1 : 0), 0);
  io::CheckpointData part;
  part.run = local.run;
  part.time = local.time, part.dt = local.dt, part.skin = local.skin, part.step = local.step;
  part.rebuilds = local.rebuilds;
  part.box_length = local.box_length;
  part.displacement_bound = local.displacement_bound;
  part.shear = local.shear;  // root attributes shear_offset, shear_velocity (Lees-Edwards), as the serial writer's
  part.n_owned = mine.n_owned;
  part.x = mine.x, part.v = mine.v, part.omega = mine.omega, part.force = mine.force, part.torque = mine.torque;
  part.external_force = mine.external_force;
  part.radius = mine.radius, part.mass = mine.mass, part.inv_mass = mine.inv_mass, part.inv_inertia = mine.inv_inertia;
  part.id = mine.id, part.material = mine.material;
  part.nl_first = first;
  part.history_id_a = local.history_id_a, part.history_id_b = local.history_id_b;
  part.history_displacement = local.history_displacement;
  layout::PairStateRows pair_rows;
  pair_rows.first = {particle_rows.first, first.size(), particle_rows.total + 1};
  pair_rows.keyed = rows_in_rank_order(comm, local.history_id_a.size());
  const std::uint64_t processes = static_cast<std::uint64_t>(size);
  const layout::CellPart cells = local.gas ? cell_part(dec) : layout::CellPart{};
  write_shared(comm, file, local.run->run_id, options, [&](const h5::Node& root) {
    layout::write_checkpoint_root(root, part, &processes);
    const std::uint64_t grid[3] = {static_cast<std::uint64_t>(dec.grid()[0]), static_cast<std::uint64_t>(dec.grid()[1]),
                                   static_cast<std::uint64_t>(dec.grid()[2])};
    h5::write_attr(root, "grid", std::span<const std::uint64_t>(grid));
    for (std::size_t d = 0; d < 3; ++d) h5::write_attr(root, kPlaneAttrs[d], std::span<const double>(dec.planes().at[d]));
    layout::write_checkpoint_particles(root, part, particle_rows);
    layout::write_pair_state(root, part, pair_rows);
    if (local.gas) layout::write_checkpoint_gas(root, *local.gas, cells);
    if (exact) write_process_state(root, rank, size, exact->snapshot, state_rows_, state);
  });
}

namespace {
// A checkpoint's root attributes into c: the header, then the checkpoint-only ones; IoError for
// another box than the decomposition's.
void read_root(const h5::Node& root, io::Checkpoint& c, const Decomposition& dec, const fs::path& file) {
  const io::FileHeader h = io::read_header(root, io::checkpoint_format, io::checkpoint_format_version);
  c.run = h.identity.run;
  c.cgcm_version = h.identity.cgcm_version;
  c.time = h.time, c.dt = h.dt, c.step = h.step, c.box_length = h.box_length;
  layout::read_checkpoint_root(root, c);
  if (c.box_length != dec.box())
    throw io::IoError(file, "/ attribute 'box_length'", "the box is " + std::to_string(c.box_length.x) + " x " +
                                                            std::to_string(c.box_length.y) + " x " +
                                                            std::to_string(c.box_length.z) + " m, not the decomposition's");
}
}  // namespace

io::Checkpoint read_checkpoint(const Decomposition& dec, const fs::path& file, bool with_gas) {
  const MPI_Comm comm = dec.comm();
  const int rank = dec.rank(), size = dec.size();
  h5::QuietErrors quiet;
  io::Checkpoint c;
  std::vector<double> particle_rows, history_rows;  // this process's share of the file's rows
  {
    const Collective shared(comm, file);
    h5::Node root;
    std::uint64_t n = 0, k = 0;
    bool gas = false;
    together(comm, [&] {
      root = h5::open_file(file, mpio_access(file, comm).get());
      root.shared = &shared;
      read_root(root, c, dec, file);
      n = layout::checkpoint_particle_count(root);
      k = layout::checkpoint_keyed_count(root);
      gas = with_gas && h5::has_link(root, "gas");
      if (gas && !has_gas_grid(dec))
        throw io::IoError(file, "/gas", "holds a gas state: read it with a decomposition on its gas grid");
    });
    together(comm, [&] {
      dem::Particles p;
      layout::read_checkpoint_particles(root, p, Rows::share(n, rank, size));
      particle_rows.resize(p.n_owned * kCheckpointRow);
      for (std::size_t i = 0; i < p.n_owned; ++i) pack_checkpoint_row(particle_rows.data() + i * kCheckpointRow, p, i);
      io::Checkpoint keyed;
      layout::read_keyed_history(root, keyed, Rows::share(k, rank, size));
      history_rows.resize(5 * keyed.history_id_a.size());
      for (std::size_t e = 0; e < keyed.history_id_a.size(); ++e) {
        double* r = history_rows.data() + 5 * e;
        r[0] = keyed.history_id_a[e], r[1] = keyed.history_id_b[e];
        pack_vec(r + 2, keyed.history_displacement[e]);
      }
      if (gas) {
        const layout::CellPart cells = cell_part(dec);
        c.gas = layout::read_checkpoint_gas(root, &cells);
      }
      h5::close_file(root);
    });
  }

  // the particles to the processes whose subdomain holds them
  dem::PeriodicBox box;
  box.length = dec.box();
  const std::size_t share = particle_rows.size() / kCheckpointRow;
  std::vector<int> dest(share);
  together(comm, [&] {
    for (std::size_t i = 0; i < share; ++i) {
      const double* r = particle_rows.data() + i * kCheckpointRow;
      const Vec3 x = unpack_vec(r + 6);
      if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
        throw io::IoError(file, "/particles/x", "particle id " + std::to_string(static_cast<std::uint32_t>(r[0])) +
                                                    " has a non-finite position");
      dest[i] = owner_rank(dec, box, x);
    }
  });
  {
    const Received got = exchange(comm, dest, particle_rows, kCheckpointRow);
    particle_rows = {};
    const dem::ShearImages shear = c.particles.shear;  // the Lees-Edwards offset and speed of the root attributes
    together(comm, [&] { c.particles = checkpoint_particles(got.rows, "parallel::read_checkpoint"); });
    c.particles.shear = shear;
  }

  // Where each particle now is: a directory of (id -> rank), spread over the processes by
  // id, asked for the two particles of each history entry this process read.
  const auto dir_of = [size](std::uint32_t id) { return static_cast<int>(id % static_cast<std::uint32_t>(size)); };
  std::unordered_map<std::uint32_t, int> directory;
  {
    std::vector<int> to(c.particles.n_owned);
    std::vector<double> entries(2 * c.particles.n_owned);
    for (std::size_t i = 0; i < c.particles.n_owned; ++i) {
      to[i] = dir_of(c.particles.id[i]);
      entries[2 * i] = c.particles.id[i], entries[2 * i + 1] = rank;
    }
    const Received got = exchange(comm, to, entries, 2);
    together(comm, [&] {
      directory.reserve(got.from.size());
      for (std::size_t e = 0; e < got.from.size(); ++e)
        if (!directory.emplace(static_cast<std::uint32_t>(got.rows[2 * e]), static_cast<int>(got.rows[2 * e + 1])).second)
          throw io::IoError(file, "/particles/id", "particle id " + std::to_string(static_cast<std::uint32_t>(got.rows[2 * e])) +
                                                       " appears twice");
    });
  }
  const std::size_t entries = history_rows.size() / 5;
  std::vector<int> owner(2 * entries, -1);  // of id_a and id_b of each entry read
  {
    std::vector<int> to(2 * entries);
    std::vector<double> ask(4 * entries);  // (id, slot)
    for (std::size_t e = 0; e < entries; ++e)
      for (std::size_t s = 0; s < 2; ++s) {
        const auto id = static_cast<std::uint32_t>(history_rows[5 * e + s]);
        to[2 * e + s] = dir_of(id);
        ask[2 * (2 * e + s)] = id, ask[2 * (2 * e + s) + 1] = static_cast<double>(2 * e + s);
      }
    const Received asked = exchange(comm, to, ask, 2);
    std::vector<double> answer(asked.rows.size());
    for (std::size_t q = 0; q < asked.from.size(); ++q) {
      const auto it = directory.find(static_cast<std::uint32_t>(asked.rows[2 * q]));
      answer[2 * q] = asked.rows[2 * q + 1];
      answer[2 * q + 1] = it == directory.end() ? -1.0 : it->second;
    }
    const Received answered = exchange(comm, asked.from, answer, 2);
    for (std::size_t q = 0; q < answered.from.size(); ++q)
      owner[static_cast<std::size_t>(answered.rows[2 * q])] = static_cast<int>(answered.rows[2 * q + 1]);
  }
  directory = {};
  // each entry to the owners of its two particles (once where they are the same process)
  std::vector<int> to;
  std::vector<double> send;
  together(comm, [&] {
    for (std::size_t e = 0; e < entries; ++e) {
      for (std::size_t s = 0; s < 2; ++s)
        if (owner[2 * e + s] < 0)
          throw io::IoError(file, "/contact_history/id_a, id_b",
                            "a history entry names particle id " +
                                std::to_string(static_cast<std::uint32_t>(history_rows[5 * e + s])) +
                                ", which is not in /particles/id");
      for (std::size_t s = 0; s < 2; ++s) {
        if (s == 1 && owner[2 * e + 1] == owner[2 * e]) break;
        to.push_back(owner[2 * e + s]);
        send.insert(send.end(), history_rows.begin() + static_cast<std::ptrdiff_t>(5 * e),
                    history_rows.begin() + static_cast<std::ptrdiff_t>(5 * e + 5));
      }
    }
  });
  const Received got = exchange(comm, to, send, 5);
  std::vector<std::size_t> order(got.from.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto key = [&](std::size_t e) { return std::pair(got.rows[5 * e], got.rows[5 * e + 1]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  for (const std::size_t e : order) {
    const double* r = got.rows.data() + 5 * e;
    c.history_id_a.push_back(static_cast<std::uint32_t>(r[0]));
    c.history_id_b.push_back(static_cast<std::uint32_t>(r[1]));
    c.history_displacement.push_back(unpack_vec(r + 2));
  }
  return c;
}

dem::System restore_system(dem::SystemConfig config, const io::Checkpoint& local, std::shared_ptr<MpiHalo> halo) {
  if (!halo) throw std::invalid_argument("parallel::restore_system: no halo (a serial checkpoint restores with System::restore)");
  const MPI_Comm halo_comm = halo->decomposition().comm();
  dem::System system(std::move(config), local.particles, std::move(halo));
  if (system.dt() != local.dt || system.skin() != local.skin)
    throw std::invalid_argument("parallel::restore_system: the checkpoint has dt = " + std::to_string(local.dt) +
                                " s, skin = " + std::to_string(local.skin) + " m; this configuration gives dt = " +
                                std::to_string(system.dt()) + " s, skin = " + std::to_string(system.skin()) +
                                " m (not the run that wrote it)");
  system.seed_history(local.history_id_a, local.history_id_b, local.history_displacement);
  // The forces the constructor recomputed damp with this step's velocities; the writing run's
  // next half-kick uses those of its last force evaluation, which the checkpoint holds.
  dem::Particles& p = system.particles();
  const std::vector<std::uint32_t>& ids = local.particles.id;  // sorted (read_checkpoint)
  together(halo_comm, [&] {
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const auto it = std::lower_bound(ids.begin(), ids.end(), p.id[i]);
      if (it == ids.end() || *it != p.id[i])  // each particle was given to the process that owns it
        throw std::logic_error("parallel::restore_system: particle id " + std::to_string(p.id[i]) +
                               " moved to another process at the rebuild");
      const auto k = static_cast<std::size_t>(it - ids.begin());
      p.force[i] = local.particles.force[k];
      p.torque[i] = local.particles.torque[k];
    }
  });
  system.resume_clock(local.time, local.step);
  return system;
}

CheckpointLayout read_checkpoint_layout(MPI_Comm comm, const fs::path& file) {
  h5::QuietErrors quiet;
  CheckpointLayout l;
  const Collective shared(comm, file);
  together(comm, [&] {
    h5::Node root = h5::open_file(file, mpio_access(file, comm).get());
    root.shared = &shared;
    (void)io::read_header(root, io::checkpoint_format, io::checkpoint_format_version);
    if (h5::has_attr(root, io::checkpoint_processes)) l.processes = h5::read_attr_u64(root, io::checkpoint_processes);
    if (h5::has_attr(root, "grid")) {
      const std::vector<std::uint64_t> g = h5::read_attr_u64s(root, "grid", 3);
      for (std::size_t d = 0; d < 3; ++d) {
        if (g[d] < 1 || g[d] > 1u << 20) throw io::IoError(file, "/ attribute 'grid'", "is not a processor grid");
        l.grid[d] = static_cast<int>(g[d]);
        l.planes.at[d] = h5::read_attr_doubles(root, kPlaneAttrs[d], g[d] + 1);
      }
    }
    if (h5::has_link(root, "process_state")) {
      const h5::Node g = h5::open_group(root, "process_state");
      if (!l.processes || h5::read_attr_u64(g, "processes") != *l.processes || l.grid[0] == 0 ||
          static_cast<std::uint64_t>(l.grid[0]) * static_cast<std::uint64_t>(l.grid[1]) * static_cast<std::uint64_t>(l.grid[2]) !=
              *l.processes)
        throw io::IoError(file, "/process_state attribute 'processes'",
                          "does not match the file's processes and processor grid");
      l.exact = true;
      l.snapshot = h5::read_attr_u64(g, "snapshot") != 0;
    }
    h5::close_file(root);
  });
  return l;
}

ExactPart read_exact(const Decomposition& dec, const fs::path& file, MpiHalo& halo) {
  const MPI_Comm comm = dec.comm();
  const int rank = dec.rank(), size = dec.size();
  h5::QuietErrors quiet;
  ExactPart out;
  io::Checkpoint& c = out.checkpoint;
  std::vector<double> share;  // this process's share of /particles, as rows
  std::uint64_t n = 0;        // particles in the file
  StateRows rows;             // this process's rows of /process_state
  std::vector<std::uint32_t> owned_row, nl_first, nl_partner, send;
  std::vector<std::uint8_t> active;
  std::vector<Vec3> ghost_v, ghost_omega;
  std::vector<std::uint64_t> swap_rows;
  std::vector<double> shift_x;
  io::Checkpoint keyed;
  {
    const Collective shared(comm, file);
    h5::Node root, g;
    bool gas = false;
    together(comm, [&] {
      root = h5::open_file(file, mpio_access(file, comm).get());
      root.shared = &shared;
      read_root(root, c, dec, file);
      if (!c.displacement_bound) throw io::IoError(file, "/ attribute 'displacement_bound'", "missing");
      if (!h5::has_link(root, "process_state"))
        throw io::IoError(file, "/process_state", "missing: the file holds no process's exact state");
      g = h5::open_group(root, "process_state");
      if (h5::read_attr_u64(g, "version") != kProcessStateVersion)
        throw io::IoError(file, "/process_state attribute 'version'", "not version " + std::to_string(kProcessStateVersion));
      const std::uint64_t p = h5::read_attr_u64(g, "processes");
      if (p != static_cast<std::uint64_t>(size))
        throw io::IoError(file, "/process_state", "holds the exact states of " + std::to_string(p) + " processes, not " +
                                                      std::to_string(size));
      const std::vector<std::uint64_t> grid = h5::read_attr_u64s(root, "grid", 3);
      for (std::size_t d = 0; d < 3; ++d) {
        if (grid[d] != static_cast<std::uint64_t>(dec.grid()[d]))
          throw io::IoError(file, "/ attribute 'grid'", "the processor grid is not the decomposition's");
        const std::vector<double> planes = h5::read_attr_doubles(root, kPlaneAttrs[d], grid[d] + 1);
        for (std::size_t k = 0; k < planes.size(); ++k)
          if (std::bit_cast<std::uint64_t>(planes[k]) != std::bit_cast<std::uint64_t>(dec.planes().at[d][k]))
            throw io::IoError(file, std::string("/ attribute '") + kPlaneAttrs[d] + "'",
                              "the cut planes are not the decomposition's");
      }
      out.snapshot = h5::read_attr_u64(g, "snapshot") != 0;
      n = layout::checkpoint_particle_count(root);
      gas = h5::has_link(root, "gas");
      if (gas && !has_gas_grid(dec))
        throw io::IoError(file, "/gas", "holds a gas state: read it with a decomposition on its gas grid");
    });
    // The table, which every process reads whole and checks alike, before any process reads
    // its rows: the parts of the later reads follow from it.
    together(comm, [&] {
      const auto P = static_cast<std::size_t>(size);
      const std::vector<std::uint64_t> table =
          h5::read_dataset<std::uint64_t>(g, "offsets", {static_cast<long long>(P + 1), static_cast<long long>(kColumns)});
      for (std::size_t col = 0; col < kColumns; ++col)
        for (std::size_t r = 0; r < P; ++r)
          if (table[r * kColumns + col] > table[(r + 1) * kColumns + col])
            throw io::IoError(file, "/process_state/offsets", "its rows do not increase");
      const std::uint64_t keyed_total = layout::checkpoint_keyed_count(root);
      const auto r = static_cast<std::size_t>(rank);
      for (std::size_t col = 0; col < kColumns; ++col) {
        rows.first[col] = table[r * kColumns + col];
        rows.count[col] = table[(r + 1) * kColumns + col] - rows.first[col];
        rows.total[col] = table[P * kColumns + col];
      }
      if (rows.total[kOwned] != n || rows.total[kKeyed] != keyed_total || rows.total[kSwaps] != 6 * P ||
          rows.total[kFirst] != n + P || table[0] != 0)
        throw io::IoError(file, "/process_state/offsets", "does not match the file's particles, histories or processes");
    });
    together(comm, [&] {
      const auto part = [&](Column col) { return rows.of(col).part(); };
      const auto total = [&](Column col) { return static_cast<long long>(rows.total[col]); };
      const h5::Part owned_part = part(kOwned), first_part = part(kFirst), pair_part = part(kPairs),
                     history_part = part(kHistory), send_part = part(kSend), shift_part = part(kShiftX),
                     pressure_part = part(kPressure), swap_part = rows.of(kSwaps).part({kSwapColumns});
      owned_row = h5::read_dataset<std::uint32_t>(g, "owned_row", {total(kOwned)}, nullptr, &owned_part);
      nl_first = h5::read_dataset<std::uint32_t>(g, "nl_first", {total(kFirst)}, nullptr, &first_part);
      nl_partner = h5::read_dataset<std::uint32_t>(g, "nl_partner", {total(kPairs)}, nullptr, &pair_part);
      active = h5::read_dataset<std::uint8_t>(g, "history_active", {total(kHistory)}, nullptr, &history_part);
      ghost_v = h5::read_vec3(g, "ghost_v", rows.of(kGhosts));
      ghost_omega = h5::read_vec3(g, "ghost_omega", rows.of(kGhosts));
      swap_rows = h5::read_dataset<std::uint64_t>(g, "swaps", {total(kSwaps), static_cast<long long>(kSwapColumns)},
                                                  nullptr, &swap_part);
      send = h5::read_dataset<std::uint32_t>(g, "send", {total(kSend)}, nullptr, &send_part);
      shift_x = h5::read_dataset<double>(g, "shift_x", {total(kShiftX)}, nullptr, &shift_part);
      out.pressure = h5::read_dataset<double>(g, "pressure", {total(kPressure)}, nullptr, &pressure_part);
      layout::read_keyed_history(root, keyed, rows.of(kKeyed));
      dem::Particles p;
      layout::read_checkpoint_particles(root, p, Rows::share(n, rank, size));
      share.resize(p.n_owned * kCheckpointRow);
      for (std::size_t i = 0; i < p.n_owned; ++i) pack_checkpoint_row(share.data() + i * kCheckpointRow, p, i);
      if (gas) {
        const layout::CellPart cells = cell_part(dec);
        c.gas = layout::read_checkpoint_gas(root, &cells);
      }
      g = h5::Node{};
      h5::close_file(root);
    });
  }

  // The owned particles in storage order: each asks the process whose share holds its row.
  const std::size_t owned = owned_row.size();
  std::vector<hsize_t> share_first(static_cast<std::size_t>(size) + 1);
  for (int r = 0; r < size; ++r) share_first[static_cast<std::size_t>(r)] = Rows::share(n, r, size).first;
  share_first.back() = n;
  std::vector<int> holder(owned);
  std::vector<double> ask(owned);
  together(comm, [&] {
    for (std::size_t k = 0; k < owned; ++k) {
      if (owned_row[k] >= n)
        throw io::IoError(file, "/process_state/owned_row", "row " + std::to_string(owned_row[k]) + " past the " +
                                                                std::to_string(n) + " particles");
      holder[k] = static_cast<int>(std::upper_bound(share_first.begin(), share_first.end(), owned_row[k]) -
                                   share_first.begin()) - 1;
      ask[k] = owned_row[k];
    }
  });
  const Received asked = exchange(comm, holder, ask, 1);
  std::vector<double> answer(asked.from.size() * kCheckpointRow);
  together(comm, [&] {
    const hsize_t mine = share_first[static_cast<std::size_t>(rank)];
    std::vector<std::uint8_t> taken(share.size() / kCheckpointRow, 0);
    for (std::size_t q = 0; q < asked.from.size(); ++q) {
      const auto local = static_cast<std::size_t>(static_cast<hsize_t>(asked.rows[q]) - mine);
      if (taken[local]++)
        throw io::IoError(file, "/process_state/owned_row", "particle row " + std::to_string(mine + local) +
                                                                " is owned by two processes");
      std::copy_n(share.begin() + static_cast<std::ptrdiff_t>(local * kCheckpointRow), kCheckpointRow,
                  answer.begin() + static_cast<std::ptrdiff_t>(q * kCheckpointRow));
    }
    if (std::find(taken.begin(), taken.end(), std::uint8_t{0}) != taken.end())
      throw io::IoError(file, "/process_state/owned_row", "a particle is owned by no process");
  });
  share = {};
  const std::vector<double> owned_rows = in_sent_order(exchange(comm, asked.from, answer, kCheckpointRow), holder, size,
                                                       kCheckpointRow);
  answer = {};

  dem::SystemState& st = out.state;
  dem::Particles& p = st.particles;
  for (std::size_t k = 0; k < owned; ++k) {
    const double* r = owned_rows.data() + k * kCheckpointRow;
    p.id.push_back(static_cast<std::uint32_t>(r[0]));
    p.material.push_back(static_cast<std::uint32_t>(r[1]));
    p.radius.push_back(r[2]), p.mass.push_back(r[3]), p.inv_mass.push_back(r[4]), p.inv_inertia.push_back(r[5]);
    p.x.push_back(unpack_vec(r + 6)), p.v.push_back(unpack_vec(r + 9)), p.omega.push_back(unpack_vec(r + 12));
    p.force.push_back(unpack_vec(r + 15)), p.torque.push_back(unpack_vec(r + 18));
    p.external_force.push_back(unpack_vec(r + 21));
  }
  p.n_owned = owned;
  p.shear = c.particles.shear;  // the Lees-Edwards offset and speed of the root attributes

  // the halo's swaps, and the ghosts they make
  HaloSwaps swaps;
  together(comm, [&] {
    std::size_t at_send = 0, at_shift = 0, entries = owned;
    for (std::size_t k = 0; k < swap_rows.size() / kSwapColumns; ++k) {
      const std::uint64_t* r = swap_rows.data() + k * kSwapColumns;
      HaloSwaps::Swap s;
      s.axis = static_cast<int>(r[0]);
      s.dir = static_cast<int>(r[1]);
      s.layer = static_cast<int>(r[2]) - 1;
      if (r[0] > 2 || r[1] > 1 || r[2] > 2 || r[3] > send.size() - at_send)
        throw io::IoError(file, "/process_state/swaps", "swap " + std::to_string(k) + " of this process does not fit");
      s.send.assign(send.begin() + static_cast<std::ptrdiff_t>(at_send), send.begin() + static_cast<std::ptrdiff_t>(at_send + r[3]));
      at_send += r[3];
      if (s.layer != 0) {
        if (r[3] > shift_x.size() - at_shift)
          throw io::IoError(file, "/process_state/shift_x", "fewer sliding shifts than swap " + std::to_string(k) + " sends");
        s.shift_x.assign(shift_x.begin() + static_cast<std::ptrdiff_t>(at_shift),
                         shift_x.begin() + static_cast<std::ptrdiff_t>(at_shift + r[3]));
        at_shift += r[3];
      }
      s.recv_first = entries;
      s.recv_count = r[4];
      entries += r[4];
      swaps.swaps.push_back(std::move(s));
    }
    if (at_send != send.size() || at_shift != shift_x.size() || entries - owned != ghost_v.size())
      throw io::IoError(file, "/process_state", "the swap lists of this process do not fit its ghosts");
  });
  halo.restore(std::move(swaps), p);
  for (std::size_t g = 0; g < ghost_v.size(); ++g) {  // the step's half-kick ones
    p.v[owned + g] = ghost_v[g];
    p.omega[owned + g] = ghost_omega[g];
  }

  // the per-entry histories: the keyed rows of this process are its active entries in list order
  together(comm, [&] {
    if (nl_first.size() != owned + 1 || nl_first.back() != nl_partner.size())
      throw io::IoError(file, "/process_state/nl_first", "not a list over this process's owned particles");
    if (!active.empty() && active.size() != nl_partner.size())
      throw io::IoError(file, "/process_state/history_active", "not one flag per neighbour-list pair");
    for (const std::uint32_t j : nl_partner)
      if (j >= p.size()) throw io::IoError(file, "/process_state/nl_partner", "an entry past this process's particles");
    st.history_values = io::history_values_from_keyed(file, nl_first, nl_partner, p.id, active, keyed.history_id_a,
                                                      keyed.history_id_b, keyed.history_displacement);
  });
  st.history_active = std::move(active);
  st.nl_first = std::move(nl_first);
  st.nl_partner = std::move(nl_partner);
  io::set_state_scalars(st, c);
  return out;
}

}  // namespace cgcm::parallel
