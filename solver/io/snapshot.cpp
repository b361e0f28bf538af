#include "solver/io/snapshot.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "solver/dem/shear.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/error.hpp"
#include "solver/io/hdf5_handles.hpp"
#include "solver/io/hdf5_identity.hpp"
#include "solver/io/hdf5_layout.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;
using cgcm::Vec3;

ContactList make_contact_list(const dem::Particles& p, std::span<const dem::PairForce> pairs) {
  ContactList c;
  const std::size_t m = pairs.size();
  c.id_i.reserve(m); c.id_j.reserve(m); c.branch.reserve(m); c.force_normal.reserve(m);
  c.force_tangential.reserve(m); c.overlap.reserve(m); c.in_contact.reserve(m);
  for (const dem::PairForce& pf : pairs) {
    // the partner through its entry: a ghost carries its owner's id and radius, also a copy
    // of another process's particle (a domain decomposition), which has no owner entry here
    if (pf.i >= p.n_owned || pf.j_entry >= p.size())
      throw std::out_of_range("make_contact_list: pair (" + std::to_string(pf.i) + ", entry " +
                              std::to_string(pf.j_entry) + ") refers past the particles");
    const double dist = cgcm::norm(pf.r_ij);
    const Vec3 n = dist > 0.0 ? (1.0 / dist) * pf.r_ij : Vec3{};
    const Vec3 fn = cgcm::dot(pf.f_ij, n) * n;
    c.id_i.push_back(p.id[pf.i]);
    c.id_j.push_back(p.id[pf.j_entry]);
    c.branch.push_back(pf.r_ij);
    c.force_normal.push_back(fn);
    c.force_tangential.push_back(pf.f_ij - fn);
    c.overlap.push_back(p.radius[pf.i] + p.radius[pf.j_entry] - dist);
    c.in_contact.push_back(pf.in_contact ? 1 : 0);
  }
  return c;
}

ShearRecord make_shear_record(const dem::System& system, std::span<const dem::PairForce> pairs) {
  const dem::Particles& p = system.particles();
  ShearRecord r;
  r.rate = system.box().shear_rate;
  r.offset = p.shear.offset;
  r.temperature = dem::peculiar_temperature(p, system.box());
  const dem::StressTensor st = dem::stress_tensor(p, pairs, system.box());
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b) {
      r.stress_contact[3 * a + b] = st.contact[a][b];
      r.stress_kinetic[3 * a + b] = st.kinetic[a][b];
    }
  r.pressure = st.pressure();
  r.shear_stress = st.shear_stress();
  double d_max = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) d_max = std::max(d_max, 2.0 * p.radius[i]);
  // layers about 2 d thick (one layer where there is no particle: a process of a decomposition may hold none)
  const auto layers =
      d_max > 0.0 ? static_cast<std::size_t>(std::max(1.0, std::floor(system.box().length.z / (2.0 * d_max)))) : 1;
  const dem::LayerProfile lp = dem::layer_profile(p, system.box(), layers);
  for (const cgcm::Vec3& c : lp.mean_c) r.layer_mean_cx.push_back(c.x);
  r.temperature_local = lp.temperature_local;
  return r;
}

Snapshot make_snapshot(const dem::System& system, std::span<const dem::PairForce> pairs, RunInfo run) {
  const dem::Particles& p = system.particles();
  Snapshot s;
  s.run = std::move(run);
  s.cgcm_version = cgcm_version();
  s.time = system.time();
  s.dt = system.dt();
  s.step = system.steps();
  s.box_length = system.box().length;
  const std::size_t n = p.n_owned;
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  s.id.reserve(n); s.material.reserve(n); s.radius.reserve(n); s.mass.reserve(n);
  s.position.reserve(n); s.velocity.reserve(n); s.angular_velocity.reserve(n); s.force.reserve(n);
  for (const std::uint32_t k : order) {
    s.id.push_back(p.id[k]);
    s.material.push_back(p.material[k]);
    s.radius.push_back(p.radius[k]);
    s.mass.push_back(p.mass[k]);
    cgcm::Vec3 x = p.x[k], v = p.v[k];
    if (p.shear.active()) system.box().wrap_sheared_z(x, v, p.shear);  // across a sliding face: x, u_x too
    s.position.push_back(system.box().wrap(x));
    s.velocity.push_back(v);
    s.angular_velocity.push_back(p.omega[k]);
    s.force.push_back(p.force[k]);
  }
  s.contacts = make_contact_list(p, pairs);
  if (system.box().shear_rate != 0.0 || p.shear.active()) s.shear = make_shear_record(system, pairs);
  return s;
}

fs::path snapshot_path(const fs::path& dir, std::uint64_t step) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "snapshot_%012llu.h5", static_cast<unsigned long long>(step));
  return dir / buf;
}

namespace {

bool unique_ascending(const std::vector<std::uint32_t>& id) {
  return std::is_sorted(id.begin(), id.end()) && std::adjacent_find(id.begin(), id.end()) == id.end();
}

}  // namespace

void layout::check(const Snapshot& s) {
  const std::size_t n = s.id.size();
  const auto same = [&](std::size_t k, const char* what) {
    if (k != n)
      throw std::invalid_argument(std::string("write_snapshot: ") + what + " has " + std::to_string(k) +
                                  " entries, id has " + std::to_string(n));
  };
  same(s.material.size(), "material"); same(s.radius.size(), "radius"); same(s.mass.size(), "mass");
  same(s.position.size(), "position"); same(s.velocity.size(), "velocity");
  same(s.angular_velocity.size(), "angular_velocity"); same(s.force.size(), "force");
  if (!unique_ascending(s.id))
    throw std::invalid_argument("write_snapshot: particle ids must be unique and ascending (make_snapshot sorts them)");
  const ContactList& c = s.contacts;
  const std::size_t m = c.id_i.size();
  for (const std::size_t k : {c.id_j.size(), c.branch.size(), c.force_normal.size(), c.force_tangential.size(),
                              c.overlap.size(), c.in_contact.size()})
    if (k != m) throw std::invalid_argument("write_snapshot: contact list arrays differ in length");
}

namespace {


void read_particles(const h5::Node& root, Snapshot& s) {
  h5::Node g = h5::open_group(root, "particles");
  std::vector<hsize_t> dims;
  s.id = h5::read_dataset<std::uint32_t>(g, "id", {-1}, &dims);
  const auto n = static_cast<long long>(dims[0]);
  s.material = h5::read_dataset<std::uint32_t>(g, "material", {n});
  s.radius = h5::read_dataset<double>(g, "radius", {n});
  s.mass = h5::read_dataset<double>(g, "mass", {n});
  s.position = h5::read_vec3(g, "position", n);
  s.velocity = h5::read_vec3(g, "velocity", n);
  s.angular_velocity = h5::read_vec3(g, "angular_velocity", n);
  s.force = h5::read_vec3(g, "force", n);
  if (h5::read_attr_u64(g, "count") != dims[0])
    throw IoError(root.file, "/particles attribute 'count'", "does not match the " + std::to_string(dims[0]) + " particles");
  if (!unique_ascending(s.id)) throw IoError(root.file, "/particles/id", "ids are not unique and ascending");
}

// After read_particles: every contact must name a particle of the file.
void read_contacts(const h5::Node& root, Snapshot& s) {
  h5::Node g = h5::open_group(root, "contacts");
  ContactList& c = s.contacts;
  std::vector<hsize_t> dims;
  c.id_i = h5::read_dataset<std::uint32_t>(g, "id_i", {-1}, &dims);
  const auto m = static_cast<long long>(dims[0]);
  c.id_j = h5::read_dataset<std::uint32_t>(g, "id_j", {m});
  c.branch = h5::read_vec3(g, "branch", m);
  c.force_normal = h5::read_vec3(g, "force_normal", m);
  c.force_tangential = h5::read_vec3(g, "force_tangential", m);
  c.overlap = h5::read_dataset<double>(g, "overlap", {m});
  c.in_contact = h5::read_dataset<std::uint8_t>(g, "in_contact", {m});
  if (h5::read_attr_u64(g, "count") != dims[0])
    throw IoError(root.file, "/contacts attribute 'count'", "does not match the " + std::to_string(dims[0]) + " contacts");
  for (std::size_t k = 0; k < c.size(); ++k)
    for (const std::uint32_t pid : {c.id_i[k], c.id_j[k]})
      if (!std::binary_search(s.id.begin(), s.id.end(), pid))
        throw IoError(root.file, "/contacts/id_i, id_j", "contact " + std::to_string(k) + " names particle id " +
                                                             std::to_string(pid) + ", which is not in /particles/id");
}

// One cell field of /gas; the rank decides: scalar (nz, ny, nx) or vector (nz, ny, nx, 3).
CellField read_cell_field(const h5::Node& g, const CellGrid& grid, const std::string& name) {
  const auto nz = static_cast<long long>(grid.n[2]), ny = static_cast<long long>(grid.n[1]),
             nx = static_cast<long long>(grid.n[0]);
  CellField f;
  f.name = name;
  f.components = h5::dataset_shape(g, name).size() == 4 ? 3 : 1;
  f.values = f.components == 3 ? h5::read_dataset<double>(g, name, {nz, ny, nx, 3})
                               : h5::read_dataset<double>(g, name, {nz, ny, nx});
  const h5::Node dn = h5::open_dataset(g, name);
  if (h5::has_attr(dn, "units")) f.units = h5::read_attr_string(dn, "units");
  return f;
}

GasFields read_gas(const h5::Node& root) {
  h5::Node g = h5::open_group(root, "gas");
  GasFields gas;
  const auto cells = h5::read_attr_u64s(g, "cells", 3);
  const auto origin = h5::read_attr_doubles(g, "origin", 3);
  const auto spacing = h5::read_attr_doubles(g, "spacing", 3);
  for (std::size_t d = 0; d < 3; ++d) {
    gas.grid.n[d] = cells[d];
    gas.grid.origin[d] = origin[d];
    gas.grid.spacing[d] = spacing[d];
  }
  // every dataset in the group is a field, in creation (= name) order
  for (const std::string& name : h5::link_names(g, "the gas fields")) gas.fields.push_back(read_cell_field(g, gas.grid, name));
  return gas;
}

ShearRecord read_shear(const h5::Node& root) {
  h5::Node g = h5::open_group(root, "shear");
  ShearRecord r;
  r.rate = h5::read_attr_double(g, "rate");
  r.offset = h5::read_attr_double(g, "offset");
  r.temperature = h5::read_attr_double(g, "temperature");
  const auto sc = h5::read_attr_doubles(g, "stress_contact", 9);
  const auto sk = h5::read_attr_doubles(g, "stress_kinetic", 9);
  std::copy(sc.begin(), sc.end(), r.stress_contact.begin());
  std::copy(sk.begin(), sk.end(), r.stress_kinetic.begin());
  r.pressure = h5::read_attr_double(g, "pressure");
  r.shear_stress = h5::read_attr_double(g, "shear_stress");
  r.layer_mean_cx = h5::read_attr_doubles(g, "layer_mean_cx", h5::read_attr_u64(g, "layers"));
  r.temperature_local = h5::read_attr_double(g, "temperature_local");
  return r;
}

}  // namespace

namespace layout {

void write_shear(const h5::Node& root, const ShearRecord& r) {
  h5::Node g = h5::create_group(root, "shear");
  h5::write_attr(g, "rate", r.rate);
  h5::write_attr(g, "offset", r.offset);
  h5::write_attr(g, "temperature", r.temperature);
  h5::write_attr(g, "stress_contact", std::span<const double>(r.stress_contact));
  h5::write_attr(g, "stress_kinetic", std::span<const double>(r.stress_kinetic));
  h5::write_attr(g, "pressure", r.pressure);
  h5::write_attr(g, "shear_stress", r.shear_stress);
  h5::write_attr(g, "layers", std::uint64_t{r.layer_mean_cx.size()});
  h5::write_attr(g, "layer_mean_cx", std::span<const double>(r.layer_mean_cx));
  h5::write_attr(g, "temperature_local", r.temperature_local);
}

// The writers below create groups and attributes in the order of the format's first
// version: creation order is part of the byte layout (README, "HDF5 snapshots").

void write_snapshot_root(const h5::Node& root, const Snapshot& s) {
  write_identity(root, snapshot_format, snapshot_format_version, s.run);
  h5::write_attr(root, "time", s.time);
  h5::write_attr(root, "dt", s.dt);
  h5::write_attr(root, "step", s.step);
  write_box_length(root, s.box_length);
}

void write_snapshot_particles(const h5::Node& root, const Snapshot& s, const Rows& rows) {
  h5::Node g = h5::create_group(root, "particles");
  h5::write_attr(g, "count", std::uint64_t{rows.total});
  h5::write_dataset<std::uint32_t>(g, "id", s.id, rows.part());
  h5::write_dataset<std::uint32_t>(g, "material", s.material, rows.part());
  h5::write_dataset<double>(g, "radius", s.radius, rows.part(), "m");
  h5::write_dataset<double>(g, "mass", s.mass, rows.part(), "kg");
  h5::write_vec3(g, "position", s.position, "m", rows);
  h5::write_vec3(g, "velocity", s.velocity, "m/s", rows);
  h5::write_vec3(g, "angular_velocity", s.angular_velocity, "1/s", rows);
  h5::write_vec3(g, "force", s.force, "N", rows);
}

void write_contacts(const h5::Node& root, const ContactList& c, const Rows& rows) {
  h5::Node g = h5::create_group(root, "contacts");
  h5::write_attr(g, "count", std::uint64_t{rows.total});
  h5::write_dataset<std::uint32_t>(g, "id_i", c.id_i, rows.part());
  h5::write_dataset<std::uint32_t>(g, "id_j", c.id_j, rows.part());
  h5::write_vec3(g, "branch", c.branch, "m", rows);
  h5::write_vec3(g, "force_normal", c.force_normal, "N", rows);
  h5::write_vec3(g, "force_tangential", c.force_tangential, "N", rows);
  h5::write_dataset<double>(g, "overlap", c.overlap, rows.part(), "m");
  h5::write_dataset<std::uint8_t>(g, "in_contact", c.in_contact, rows.part());
}

void write_gas_fields(const h5::Node& root, const CellGrid& grid, std::span<const FieldView> fields,
                      const CellPart& cells) {
  h5::Node g = h5::create_group(root, "gas");
  const std::uint64_t n[3] = {grid.n[0], grid.n[1], grid.n[2]};
  h5::write_attr(g, "cells", std::span<const std::uint64_t>(n));
  h5::write_attr(g, "origin", std::span<const double>(grid.origin));
  h5::write_attr(g, "spacing", std::span<const double>(grid.spacing));
  for (const FieldView& f : fields) h5::write_dataset<double>(g, f.name, f.values, cells.field(f.components), f.units);
}

h5::Part CellPart::field(int components) const {
  std::vector<hsize_t> dims{cells[2], cells[1], cells[0]};
  if (components == 3) dims.push_back(3);
  if (whole()) return h5::Part::all(std::move(dims));
  h5::Part p;
  p.dims = dims;
  h5::Part::Slab s;
  s.start = {lo[2], lo[1], lo[0]};
  s.count = {n[2], n[1], n[0]};
  if (components == 3) s.start.push_back(0), s.count.push_back(3);
  s.stride.assign(dims.size(), 1);
  s.block.assign(dims.size(), 1);
  p.slabs.push_back(std::move(s));
  return p;
}

h5::Part CellPart::flat(std::size_t rows) const {
  const hsize_t total = cells[0] * cells[1] * cells[2];
  const bool one = rows == 1;
  std::vector<hsize_t> dims = one ? std::vector<hsize_t>{total} : std::vector<hsize_t>{rows, total};
  if (whole()) return h5::Part::all(std::move(dims));
  h5::Part p;
  p.dims = dims;
  // one regular hyperslab per z layer of the block: n_y runs of n_x cells, nx apart (and
  // every row)
  for (std::size_t k = lo[2]; k < lo[2] + n[2]; ++k) {
    const hsize_t first = lo[0] + cells[0] * (lo[1] + cells[1] * k);
    h5::Part::Slab s;
    if (one) s = {{first}, {cells[0]}, {n[1]}, {n[0]}};
    else s = {{0, first}, {1, cells[0]}, {rows, n[1]}, {1, n[0]}};
    p.slabs.push_back(std::move(s));
  }
  return p;
}

}  // namespace layout

void write_snapshot(const fs::path& file, const Snapshot& s, const WriteOptions& options) {
  layout::check(s);
  if (s.gas) {
    std::vector<FieldView> views;
    for (const CellField& f : s.gas->fields) views.push_back(f.view());
    validate_fields(s.gas->grid, views);
  }
  h5::QuietErrors quiet;
  check_may_overwrite(file, s.run.run_id, options.overwrite_foreign);
  write_atomically(file, [&](const fs::path& tmp) {
    h5::Node root = h5::create_file(tmp);
    root.file = file;  // errors name the file the user asked for
    layout::write_snapshot_root(root, s);
    layout::write_snapshot_particles(root, s, h5::Rows::all(s.id.size()));
    layout::write_contacts(root, s.contacts, h5::Rows::all(s.contacts.size()));
    if (s.gas) {
      std::vector<FieldView> views;
      for (const CellField& f : s.gas->fields) views.push_back(f.view());
      layout::write_gas_fields(root, s.gas->grid, views, layout::CellPart::all(s.gas->grid.n));
    }
    if (s.shear) layout::write_shear(root, *s.shear);
    h5::close_file(root);
  }, options.durable);
}

Snapshot read_snapshot(const fs::path& file) {
  h5::QuietErrors quiet;
  h5::Node root = h5::open_file(file);
  Snapshot s;
  const FileHeader header = read_header(root, snapshot_format, snapshot_format_version);
  s.run = header.identity.run;
  s.cgcm_version = header.identity.cgcm_version;
  s.time = header.time;
  s.dt = header.dt;
  s.step = header.step;
  s.box_length = header.box_length;
  read_particles(root, s);
  read_contacts(root, s);
  if (h5::has_link(root, "gas")) s.gas = read_gas(root);
  if (h5::has_link(root, "shear")) s.shear = read_shear(root);
  return s;
}

}  // namespace cgcm::io
