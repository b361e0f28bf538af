#include "solver/io/checkpoint.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "solver/io/atomic_file.hpp"
#include "solver/io/error.hpp"
#include "solver/io/hdf5_handles.hpp"
#include "solver/io/hdf5_identity.hpp"
#include "solver/io/hdf5_layout.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;
using cgcm::Vec3;

namespace {
bool is_zero(const Vec3& h) { return h.x == 0.0 && h.y == 0.0 && h.z == 0.0; }
}  // namespace

CheckpointData checkpoint_data(const dem::System& system, const RunInfo& run, const Checkpoint::Gas* gas) {
  const dem::Particles& p = system.particles();
  const std::size_t n = p.n_owned;
  CheckpointData d;
  d.run = &run;
  d.time = system.time();
  d.dt = system.dt();
  d.skin = system.skin();
  d.step = system.steps();
  d.rebuilds = system.rebuilds();
  d.displacement_bound = system.displacement_bound();
  d.box_length = system.box().length;
  d.shear = p.shear;
  d.n_owned = n;
  d.x = std::span(p.x.data(), n), d.v = std::span(p.v.data(), n), d.omega = std::span(p.omega.data(), n);
  d.force = std::span(p.force.data(), n), d.torque = std::span(p.torque.data(), n);
  d.external_force = std::span(p.external_force.data(), n);
  d.radius = std::span(p.radius.data(), n), d.mass = std::span(p.mass.data(), n);
  d.inv_mass = std::span(p.inv_mass.data(), n), d.inv_inertia = std::span(p.inv_inertia.data(), n);
  d.id = std::span(p.id.data(), n), d.material = std::span(p.material.data(), n);
  d.ghost_owner = p.ghost_owner;
  d.ghost_shift = p.ghost_shift;
  d.nl_first = system.neighbours().first();
  d.nl_partner = system.neighbours().partner();
  d.history_values = system.history().values;
  d.history_active = system.history().active;
  d.gas = gas;
  const bool flags = d.history_active.size() == d.history_values.size();
  if (flags) {  // one allocation each (they were a twentieth of a checkpoint's peak memory, grown by doubling)
    const auto active = static_cast<std::size_t>(std::count_if(d.history_active.begin(), d.history_active.end(), [](std::uint8_t a) { return a != 0; }));
    d.history_id_a.reserve(active);
    d.history_id_b.reserve(active);
    d.history_displacement.reserve(active);
  }
  if (d.history_values.size() == d.nl_partner.size())  // empty when friction is off
    for (std::size_t i = 0; i + 1 < d.nl_first.size(); ++i)
      for (std::uint32_t k = d.nl_first[i]; k < d.nl_first[i + 1]; ++k) {
        const Vec3& h = d.history_values[k];
        // the DEM stashes the entries flagged active (a new contact may be active with a zero value)
        if (flags ? d.history_active[k] == 0 : is_zero(h)) continue;
        const std::uint32_t a = p.id[i], b = p.id[d.nl_partner[k]];
        d.history_id_a.push_back(a < b ? a : b);
        d.history_id_b.push_back(a < b ? b : a);
        d.history_displacement.push_back(a < b ? h : -h);
      }
  return d;
}

Checkpoint make_checkpoint(const dem::System& system, RunInfo run) {
  const CheckpointData d = checkpoint_data(system, run);
  const auto vec = [](auto span) { return std::vector<typename decltype(span)::value_type>(span.begin(), span.end()); };
  Checkpoint c;
  c.run = std::move(run);
  c.cgcm_version = cgcm_version();
  c.time = d.time;
  c.dt = d.dt;
  c.skin = d.skin;
  c.step = d.step;
  c.rebuilds = d.rebuilds;
  c.displacement_bound = d.displacement_bound;
  c.box_length = d.box_length;
  dem::Particles& q = c.particles;
  q.x = vec(d.x); q.v = vec(d.v); q.omega = vec(d.omega); q.force = vec(d.force); q.torque = vec(d.torque);
  q.radius = vec(d.radius); q.mass = vec(d.mass); q.inv_mass = vec(d.inv_mass); q.inv_inertia = vec(d.inv_inertia);
  q.id = vec(d.id); q.material = vec(d.material); q.external_force = vec(d.external_force);
  q.n_owned = d.n_owned;
  q.shear = d.shear;
  c.ghost_owner = vec(d.ghost_owner);
  c.ghost_shift = vec(d.ghost_shift);
  c.nl_first = vec(d.nl_first);
  c.nl_partner = vec(d.nl_partner);
  c.history_values = vec(d.history_values);
  c.history_active = vec(d.history_active);
  c.history_id_a = d.history_id_a;
  c.history_id_b = d.history_id_b;
  c.history_displacement = d.history_displacement;
  return c;
}

namespace {
// A Checkpoint's arrays as the writer's view.
CheckpointData data_of(const Checkpoint& c) {
  const dem::Particles& p = c.particles;
  CheckpointData d;
  d.run = &c.run;
  d.time = c.time, d.dt = c.dt, d.skin = c.skin, d.step = c.step, d.rebuilds = c.rebuilds;
  d.box_length = c.box_length;
  d.displacement_bound = c.displacement_bound;
  d.shear = p.shear;
  d.n_owned = p.n_owned;
  d.x = p.x, d.v = p.v, d.omega = p.omega, d.force = p.force, d.torque = p.torque, d.external_force = p.external_force;
  d.radius = p.radius, d.mass = p.mass, d.inv_mass = p.inv_mass, d.inv_inertia = p.inv_inertia;
  d.id = p.id, d.material = p.material;
  d.ghost_owner = c.ghost_owner, d.ghost_shift = c.ghost_shift;
  d.nl_first = c.nl_first, d.nl_partner = c.nl_partner;
  d.history_values = c.history_values, d.history_active = c.history_active;
  d.history_id_a = c.history_id_a, d.history_id_b = c.history_id_b, d.history_displacement = c.history_displacement;
  d.gas = c.gas ? &*c.gas : nullptr;
  return d;
}
}  // namespace

dem::Particles particles_with_ghosts(const Checkpoint& c) {
  dem::Particles p = c.particles;
  p.clear_ghosts();
  for (std::size_t g = 0; g < c.ghost_owner.size(); ++g) {
    if (c.ghost_owner[g] >= p.n_owned)
      throw std::out_of_range("particles_with_ghosts: ghost " + std::to_string(g) + " has owner " +
                              std::to_string(c.ghost_owner[g]) + " past the owned particles");
    p.add_ghost(c.ghost_owner[g], c.ghost_shift[g]);
  }
  return p;
}

dem::SystemState system_state(const Checkpoint& c) {
  if (c.processes)
    throw IoError(fs::path{}, checkpoint_processes,
                  "checkpoint written by " + std::to_string(*c.processes) +
                      " processes of a domain decomposition: it holds no neighbour list or ghosts to restore bit for "
                      "bit; its particles and keyed contact histories restart through a rebuild "
                      "(parallel::read_checkpoint, parallel::restore_system)");
  if (!c.displacement_bound)
    throw IoError(fs::path{}, "displacement_bound",
                  "checkpoint has no displacement_bound (written before bit-exact restart existed): cannot restore "
                  "bit for bit");
  dem::SystemState st;
  st.particles = particles_with_ghosts(c);
  st.nl_first = c.nl_first;
  st.nl_partner = c.nl_partner;
  st.history_values = c.history_values;
  st.history_active = c.history_active;
  set_state_scalars(st, c);
  return st;
}

void set_state_scalars(dem::SystemState& st, const Checkpoint& c) {
  st.time = c.time;
  st.displacement_bound = c.displacement_bound.value();
  st.steps = c.step;
  st.rebuilds = c.rebuilds;
  st.dt = c.dt;
  st.skin = c.skin;
}

std::vector<Vec3> history_values_from_keyed(const fs::path& file, std::span<const std::uint32_t> first,
                                            std::span<const std::uint32_t> partner,
                                            std::span<const std::uint32_t> entry_id, std::span<const std::uint8_t> active,
                                            std::span<const std::uint32_t> id_a, std::span<const std::uint32_t> id_b,
                                            std::span<const Vec3> displacement) {
  std::vector<Vec3> values(active.size(), Vec3{});
  std::size_t e = 0;
  for (std::size_t i = 0; !active.empty() && i + 1 < first.size(); ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      if (!active[k]) continue;
      const std::uint32_t a = entry_id[i], b = entry_id[partner[k]];
      if (e >= id_a.size() || id_a[e] != std::min(a, b) || id_b[e] != std::max(a, b))
        throw IoError(file, "/contact_history/id_a, id_b", "the keyed histories are not the active contacts in list order");
      values[k] = a < b ? displacement[e] : -displacement[e];
      ++e;
    }
  if (e != id_a.size())
    throw IoError(file, "/contact_history/id_a, id_b",
                  std::to_string(id_a.size()) + " keyed histories for " + std::to_string(e) + " active contacts");
  return values;
}

fs::path checkpoint_path(const fs::path& dir) { return dir / "checkpoint.h5"; }

namespace layout {

// The writer's preconditions, all checked before anything is written.
void check(const CheckpointData& c) {
  const std::size_t n = c.n_owned;
  for (const std::size_t k : {c.x.size(), c.v.size(), c.omega.size(), c.force.size(), c.torque.size(), c.radius.size(),
                              c.mass.size(), c.inv_mass.size(), c.inv_inertia.size(), c.id.size(), c.material.size(),
                              c.external_force.size()})
    if (k != n) throw std::invalid_argument("write_checkpoint: particle arrays must hold exactly n_owned entries");
  if (c.ghost_owner.size() != c.ghost_shift.size()) throw std::invalid_argument("write_checkpoint: ghost arrays differ");
  if (c.history_active.size() != c.history_values.size())
    throw std::invalid_argument("write_checkpoint: history values and active flags differ in length");
  if (c.history_id_a.size() != c.history_id_b.size() || c.history_id_a.size() != c.history_displacement.size())
    throw std::invalid_argument("write_checkpoint: keyed history arrays differ in length");
  if (!c.gas) return;
  const Checkpoint::Gas& gs = *c.gas;
  for (const std::size_t k : {gs.u.size(), gs.eps_face.size(), gs.h_prev.size()})
    if (k != 3 * gs.n_cells) throw std::invalid_argument("write_checkpoint: gas face fields must hold 3 n_cells values");
  if (gs.p.size() != gs.n_cells || gs.eps_cell.size() != gs.n_cells)
    throw std::invalid_argument("write_checkpoint: gas cell fields must hold n_cells values");
}

// The writers below create attributes and groups in the order of the format's first
// version: creation order is part of the byte layout (README, "HDF5 checkpoints"), which
// is why the root attributes are not written through a header shared with snapshots.

void write_checkpoint_root(const h5::Node& root, const CheckpointData& c, const std::uint64_t* processes) {
  write_identity(root, checkpoint_format, checkpoint_format_version, *c.run);
  h5::write_attr(root, "time", c.time);
  h5::write_attr(root, "dt", c.dt);
  h5::write_attr(root, "skin", c.skin);
  h5::write_attr(root, "step", c.step);
  h5::write_attr(root, "rebuilds", c.rebuilds);
  if (c.displacement_bound) h5::write_attr(root, "displacement_bound", *c.displacement_bound);
  if (c.shear.active()) {  // Lees-Edwards images: offset delta and streaming speed gamma_dot L_z
    h5::write_attr(root, "shear_offset", c.shear.offset);
    h5::write_attr(root, "shear_velocity", c.shear.velocity);
  }
  write_box_length(root, c.box_length);
  if (processes) h5::write_attr(root, checkpoint_processes, *processes);
}

void write_checkpoint_particles(const h5::Node& root, const CheckpointData& p, const Rows& rows) {
  h5::Node g = h5::create_group(root, "particles");
  h5::write_attr(g, "count", std::uint64_t{rows.total});
  h5::write_vec3(g, "x", p.x, "m", rows);
  h5::write_vec3(g, "v", p.v, "m/s", rows);
  h5::write_vec3(g, "omega", p.omega, "1/s", rows);
  h5::write_vec3(g, "force", p.force, "N", rows);
  h5::write_vec3(g, "torque", p.torque, "N m", rows);
  h5::write_vec3(g, "external_force", p.external_force, "N", rows);
  h5::write_dataset<double>(g, "radius", p.radius, rows.part(), "m");
  h5::write_dataset<double>(g, "mass", p.mass, rows.part(), "kg");
  h5::write_dataset<double>(g, "inv_mass", p.inv_mass, rows.part(), "1/kg");
  h5::write_dataset<double>(g, "inv_inertia", p.inv_inertia, rows.part(), "1/(kg m^2)");
  h5::write_dataset<std::uint32_t>(g, "id", p.id, rows.part());
  h5::write_dataset<std::uint32_t>(g, "material", p.material, rows.part());
}

PairStateRows PairStateRows::all(const CheckpointData& c) noexcept {
  return {Rows::all(c.ghost_owner.size()), Rows::all(c.nl_first.size()), Rows::all(c.nl_partner.size()),
          Rows::all(c.history_values.size()), Rows::all(c.history_id_a.size())};
}

// /ghosts, /neighbour_list and /contact_history: the DEM's state of its last rebuild.
void write_pair_state(const h5::Node& root, const CheckpointData& c, const PairStateRows& rows) {
  {
    h5::Node g = h5::create_group(root, "ghosts");
    h5::write_dataset<std::uint32_t>(g, "owner", c.ghost_owner, rows.ghosts.part());
    h5::write_vec3(g, "shift", c.ghost_shift, "m", rows.ghosts);
  }
  {
    h5::Node g = h5::create_group(root, "neighbour_list");
    h5::write_dataset<std::uint32_t>(g, "first", c.nl_first, rows.first.part());
    h5::write_dataset<std::uint32_t>(g, "partner", c.nl_partner, rows.partner.part());
  }
  // Per list entry only the flag: the values of the active entries are the keyed
  // displacements in list order (read_contact_history), and most listed pairs are not in
  // contact (the values were a third of a dense packing's checkpoint).
  h5::Node g = h5::create_group(root, "contact_history");
  h5::write_dataset<std::uint8_t>(g, "active", c.history_active, rows.history.part());
  h5::write_dataset<std::uint32_t>(g, "id_a", c.history_id_a, rows.keyed.part());
  h5::write_dataset<std::uint32_t>(g, "id_b", c.history_id_b, rows.keyed.part());
  h5::write_vec3(g, "displacement", c.history_displacement, "m", rows.keyed);
}

void write_checkpoint_gas(const h5::Node& root, const Checkpoint::Gas& gs, const CellPart& cells) {
  const std::uint64_t nc = cells.cells[0] * cells.cells[1] * cells.cells[2];
  h5::Node g = h5::create_group(root, "gas");
  h5::write_attr(g, "n_cells", nc);
  h5::write_attr(g, "rho_bar", gs.rho_bar);
  h5::write_attr(g, "dt_prev", gs.dt_prev);
  h5::write_attr(g, "time", gs.time);
  h5::write_attr(g, "steps", gs.steps);
  h5::write_dataset<double>(g, "u", gs.u, cells.flat(3), "m/s");
  h5::write_dataset<double>(g, "eps_face", gs.eps_face, cells.flat(3), "1");
  h5::write_dataset<double>(g, "h_prev", gs.h_prev, cells.flat(3), "N/m^3");
  h5::write_dataset<double>(g, "p", gs.p, cells.flat(1), "Pa");
  h5::write_dataset<double>(g, "eps_cell", gs.eps_cell, cells.flat(1), "1");
}

}  // namespace layout

namespace {

// /particles; returns N, the number of owned particles.
long long read_particles(const h5::Node& root, dem::Particles& p) {
  const std::uint64_t n = layout::checkpoint_particle_count(root);
  layout::read_checkpoint_particles(root, p, h5::Rows::all(n));
  return static_cast<long long>(n);
}

// /ghosts, owners < n; returns G, the number of ghost images.
long long read_ghosts(const h5::Node& root, Checkpoint& c, long long n) {
  h5::Node g = h5::open_group(root, "ghosts");
  std::vector<hsize_t> dims;
  c.ghost_owner = h5::read_dataset<std::uint32_t>(g, "owner", {-1}, &dims);
  const auto ng = static_cast<long long>(dims[0]);
  c.ghost_shift = h5::read_vec3(g, "shift", ng);
  for (const std::uint32_t o : c.ghost_owner)
    if (o >= static_cast<std::uint64_t>(n))
      throw IoError(root.file, "/ghosts/owner", "owner index " + std::to_string(o) + " past the " + std::to_string(n) + " particles");
  return ng;
}

// /neighbour_list, a CSR over the n owned entries with partners < n + ng; returns P, the
// number of list entries.
long long read_neighbour_list(const h5::Node& root, Checkpoint& c, long long n, long long ng) {
  const fs::path& file = root.file;
  h5::Node g = h5::open_group(root, "neighbour_list");
  std::vector<hsize_t> dims;
  c.nl_first = h5::read_dataset<std::uint32_t>(g, "first", {n + 1});
  c.nl_partner = h5::read_dataset<std::uint32_t>(g, "partner", {-1}, &dims);
  const auto np = static_cast<long long>(dims[0]);
  if (c.nl_first.front() != 0 || c.nl_first.back() != static_cast<std::uint64_t>(np))
    throw IoError(file, "/neighbour_list/first", "does not span the " + std::to_string(np) + " partners");
  for (std::size_t i = 0; i + 1 < c.nl_first.size(); ++i)
    if (c.nl_first[i] > c.nl_first[i + 1]) throw IoError(file, "/neighbour_list/first", "is not non-decreasing");
  for (const std::uint32_t j : c.nl_partner)
    if (j >= static_cast<std::uint64_t>(n + ng))
      throw IoError(file, "/neighbour_list/partner", "entry " + std::to_string(j) + " past the " +
                                                         std::to_string(n + ng) + " owned + ghost entries");
  return np;
}

// /contact_history: a flag per list entry (np of them, or none without friction) and the
// keyed histories; the per-entry values from those, or as stored (files written before
// 2026-12-18 hold /contact_history/values).
void read_contact_history(const h5::Node& root, Checkpoint& c, long long np) {
  h5::Node g = h5::open_group(root, "contact_history");
  const bool stored = h5::has_link(g, "values");
  if (stored) {
    c.history_values = h5::read_vec3(g, "values", -1);
    if (!c.history_values.empty() && static_cast<long long>(c.history_values.size()) != np)
      throw IoError(root.file, "/contact_history/values", std::to_string(c.history_values.size()) + " entries for " +
                                                              std::to_string(np) + " neighbour-list pairs");
  }
  c.history_active =
      h5::read_dataset<std::uint8_t>(g, "active", {stored ? static_cast<long long>(c.history_values.size()) : -1});
  if (!c.history_active.empty() && static_cast<long long>(c.history_active.size()) != np)
    throw IoError(root.file, "/contact_history/active", std::to_string(c.history_active.size()) + " flags for " +
                                                            std::to_string(np) + " neighbour-list pairs");
  layout::read_keyed_history(root, c, h5::Rows::all(layout::checkpoint_keyed_count(root)));
  // a decomposition's checkpoint keeps its per-process lists in /process_state (P = 0 here)
  if (stored || c.processes) return;
  const dem::Particles& p = c.particles;
  std::vector<std::uint32_t> entry_id(p.id.begin(), p.id.begin() + static_cast<std::ptrdiff_t>(p.n_owned));
  for (const std::uint32_t o : c.ghost_owner) entry_id.push_back(p.id[o]);  // a ghost carries its owner's id
  c.history_values = history_values_from_keyed(root.file, c.nl_first, c.nl_partner, entry_id, c.history_active,
                                               c.history_id_a, c.history_id_b, c.history_displacement);
}

}  // namespace

namespace layout {

void read_checkpoint_root(const h5::Node& root, Checkpoint& c) {
  c.skin = h5::read_attr_double(root, "skin");
  c.rebuilds = h5::read_attr_u64(root, "rebuilds");
  if (h5::has_attr(root, "displacement_bound")) c.displacement_bound = h5::read_attr_double(root, "displacement_bound");
  if (h5::has_attr(root, "shear_offset")) {
    c.particles.shear.offset = h5::read_attr_double(root, "shear_offset");
    c.particles.shear.velocity = h5::read_attr_double(root, "shear_velocity");
  }
  if (h5::has_attr(root, checkpoint_processes)) c.processes = h5::read_attr_u64(root, checkpoint_processes);
}

std::uint64_t checkpoint_particle_count(const h5::Node& root) {
  h5::Node g = h5::open_group(root, "particles");
  const std::vector<hsize_t> dims = h5::dataset_shape(g, "id");
  if (dims.size() != 1) throw IoError(root.file, "/particles/id", "is not one-dimensional");
  return dims[0];
}

std::uint64_t checkpoint_keyed_count(const h5::Node& root) {
  h5::Node g = h5::open_group(root, "contact_history");
  const std::vector<hsize_t> dims = h5::dataset_shape(g, "id_a");
  if (dims.size() != 1) throw IoError(root.file, "/contact_history/id_a", "is not one-dimensional");
  return dims[0];
}

void read_checkpoint_particles(const h5::Node& root, dem::Particles& p, const Rows& rows) {
  h5::Node g = h5::open_group(root, "particles");
  const auto n = static_cast<long long>(rows.total);
  const h5::Part part = rows.part();
  p.id = h5::read_dataset<std::uint32_t>(g, "id", {n}, nullptr, &part);
  p.material = h5::read_dataset<std::uint32_t>(g, "material", {n}, nullptr, &part);
  p.radius = h5::read_dataset<double>(g, "radius", {n}, nullptr, &part);
  p.mass = h5::read_dataset<double>(g, "mass", {n}, nullptr, &part);
  p.inv_mass = h5::read_dataset<double>(g, "inv_mass", {n}, nullptr, &part);
  p.inv_inertia = h5::read_dataset<double>(g, "inv_inertia", {n}, nullptr, &part);
  p.x = h5::read_vec3(g, "x", rows);
  p.v = h5::read_vec3(g, "v", rows);
  p.omega = h5::read_vec3(g, "omega", rows);
  p.force = h5::read_vec3(g, "force", rows);
  p.torque = h5::read_vec3(g, "torque", rows);
  p.external_force = h5::read_vec3(g, "external_force", rows);
  p.n_owned = static_cast<std::size_t>(rows.count);
}

void read_keyed_history(const h5::Node& root, Checkpoint& c, const Rows& rows) {
  h5::Node g = h5::open_group(root, "contact_history");
  const auto k = static_cast<long long>(rows.total);
  const h5::Part part = rows.part();
  c.history_id_a = h5::read_dataset<std::uint32_t>(g, "id_a", {k}, nullptr, &part);
  c.history_id_b = h5::read_dataset<std::uint32_t>(g, "id_b", {k}, nullptr, &part);
  c.history_displacement = h5::read_vec3(g, "displacement", rows);
}

Checkpoint::Gas read_checkpoint_gas(const h5::Node& root, const CellPart* cells) {
  h5::Node g = h5::open_group(root, "gas");
  Checkpoint::Gas gs;
  gs.n_cells = h5::read_attr_u64(g, "n_cells");
  const auto nc = static_cast<long long>(gs.n_cells);
  if (cells && cells->cells[0] * cells->cells[1] * cells->cells[2] != gs.n_cells)
    throw IoError(root.file, "/gas attribute 'n_cells'",
                  std::to_string(gs.n_cells) + " cells, the grid read into has " +
                      std::to_string(cells->cells[0]) + " x " + std::to_string(cells->cells[1]) + " x " +
                      std::to_string(cells->cells[2]));
  gs.rho_bar = h5::read_attr_double(g, "rho_bar");
  gs.dt_prev = h5::read_attr_double(g, "dt_prev");
  gs.time = h5::read_attr_double(g, "time");
  gs.steps = h5::read_attr_u64(g, "steps");
  const h5::Part faces = cells ? cells->flat(3) : h5::Part::all({3, gs.n_cells});
  const h5::Part scalars = cells ? cells->flat(1) : h5::Part::all({gs.n_cells});
  gs.u = h5::read_dataset<double>(g, "u", {3, nc}, nullptr, &faces);
  gs.eps_face = h5::read_dataset<double>(g, "eps_face", {3, nc}, nullptr, &faces);
  gs.h_prev = h5::read_dataset<double>(g, "h_prev", {3, nc}, nullptr, &faces);
  gs.p = h5::read_dataset<double>(g, "p", {nc}, nullptr, &scalars);
  gs.eps_cell = h5::read_dataset<double>(g, "eps_cell", {nc}, nullptr, &scalars);
  if (cells) gs.n_cells = cells->block_cells();
  return gs;
}

}  // namespace layout

void write_checkpoint(const fs::path& file, const CheckpointData& c, const WriteOptions& options) {
  if (c.run == nullptr) throw std::invalid_argument("write_checkpoint: no run identity");
  layout::check(c);
  h5::QuietErrors quiet;
  check_may_overwrite(file, c.run->run_id, options.overwrite_foreign);
  write_atomically(file, [&](const fs::path& tmp) {
    h5::Node root = h5::create_file(tmp);
    root.file = file;  // errors name the file the user asked for
    layout::write_checkpoint_root(root, c);
    layout::write_checkpoint_particles(root, c, h5::Rows::all(c.n_owned));
    layout::write_pair_state(root, c, layout::PairStateRows::all(c));
    if (c.gas) layout::write_checkpoint_gas(root, *c.gas, layout::CellPart::all({c.gas->n_cells, 1, 1}));
    h5::close_file(root);
  }, options.durable);
}

void write_checkpoint(const fs::path& file, const Checkpoint& c, const WriteOptions& options) {
  write_checkpoint(file, data_of(c), options);
}

Checkpoint read_checkpoint(const fs::path& file) {
  h5::QuietErrors quiet;
  h5::Node root = h5::open_file(file);
  Checkpoint c;
  const FileHeader header = read_header(root, checkpoint_format, checkpoint_format_version);
  c.run = header.identity.run;
  c.cgcm_version = header.identity.cgcm_version;
  c.time = header.time;
  c.dt = header.dt;
  c.step = header.step;
  c.box_length = header.box_length;
  layout::read_checkpoint_root(root, c);
  const long long n = read_particles(root, c.particles);
  const long long ng = read_ghosts(root, c, n);
  const long long np = read_neighbour_list(root, c, n, ng);
  read_contact_history(root, c, np);
  if (h5::has_link(root, "gas")) c.gas = layout::read_checkpoint_gas(root, nullptr);
  return c;
}

}  // namespace cgcm::io
