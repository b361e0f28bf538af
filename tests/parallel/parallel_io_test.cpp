// Parallel HDF5 snapshots and checkpoints of a domain decomposition (issue 15), each body
// at 1, 2 and 3 ranks (tests/parallel/CMakeLists.txt). Checkpoints are written by the first
// N ranks and read by the first M, for every N, M up to the world size (so 2 -> 3, 3 -> 1
// and N -> N at 3 ranks).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <span>
#include <string>
#include <unistd.h>
#include <vector>

#include "solver/dem/granular_gas.hpp"
#include "solver/dem/system.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/checkpoint.hpp"
#include "solver/io/error.hpp"
#include "solver/io/hdf5_handles.hpp"
#include "solver/io/snapshot.hpp"
#include "solver/parallel/decomposition.hpp"
#include "solver/parallel/mpi_halo.hpp"
#include "solver/parallel/parallel_io.hpp"
#include "tests/parallel/mpi_test_util.hpp"

namespace cgcm::parallel {
namespace {

namespace fs = std::filesystem;
using test::allgather, test::broadcast, test::FirstRanks, test::SharedDir, test::world_rank, test::world_size;

// A frictional, rotating granular gas at phi = 0.3 (1000 particles, a box of 12 d) with a
// skin small enough that particles migrate every few tens of steps, on a 4 x 5 x 6 gas grid
// (the cut planes on its faces).
constexpr std::array<int, 3> kCells{4, 5, 6};
struct Scene {
  dem::SystemConfig config;
  dem::Particles particles;
};
Scene gas_scene() {
  Scene s;
  s.particles = dem::granular_gas(10, 1e-4, 0.3, 2500.0, 2.0, 11, s.config.box);
  s.config.materials[0].density = 2500.0;
  s.config.materials[0].restitution = 0.7;
  s.config.max_impact_speed = 6.0;
  s.config.skin_fraction = 0.1;
  for (std::size_t i = 0; i < s.particles.n_owned; ++i)
    s.particles.omega[i] = {1e4 * std::sin(static_cast<double>(i)), 1e4 * std::cos(2.0 * static_cast<double>(i)), 0.0};
  return s;
}

struct Decomposed {
  std::shared_ptr<const Decomposition> dec;
  std::shared_ptr<MpiHalo> halo;
  std::unique_ptr<dem::System> system;
};
Decomposed decompose(const Scene& scene, MPI_Comm comm) {
  Decomposed d;
  d.dec = std::make_shared<const Decomposition>(comm, scene.config.box.length, std::array<int, 3>{0, 0, 0}, kCells);
  d.halo = std::make_shared<MpiHalo>(d.dec, scene.config.box);
  dem::Particles mine = scene.particles;
  keep_owned(mine, *d.dec, scene.config.box);
  d.system = std::make_unique<dem::System>(scene.config, std::move(mine), d.halo);
  return d;
}

const io::RunInfo kRun{"run-parallel-io-test", "[scene]\nname = \"parallel io\"\n", "0123456789abcdef", ""};

// Distinct values per global cell (i, j, k) and slot s, for the gas fields and state.
double cell_value(int i, int j, int k, int s) { return 1.0 + i + 10.0 * j + 100.0 * k + 1000.0 * s + 0.125; }

// ---- the contents of an HDF5 file, object by object, for an exact comparison

struct Object {
  std::string kind;                           // "group" or "dataset"
  std::map<std::string, std::string> attrs;   // name -> type + raw bytes
  std::string type;                           // dataset: class, size, sign
  std::vector<hsize_t> dims, chunk;
  std::vector<int> filters;
  std::string bytes;                          // dataset: raw values in the file type
  bool operator==(const Object&) const = default;
};

std::string type_text(hid_t t) {
  return std::to_string(static_cast<int>(H5Tget_class(t))) + "/" + std::to_string(H5Tget_size(t)) + "/" +
         std::to_string(H5Tget_class(t) == H5T_INTEGER ? static_cast<int>(H5Tget_sign(t)) : -1) + "/" +
         std::to_string(static_cast<int>(H5Tget_order(t)));
}

herr_t attr_cb(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto* attrs = static_cast<std::map<std::string, std::string>*>(data);
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  const hid_t s = H5Aget_space(a);
  std::string raw(H5Tget_size(t) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)), '\0');
  H5Aread(a, t, raw.data());
  (*attrs)[name] = type_text(t) + ":" + raw;
  H5Sclose(s), H5Tclose(t), H5Aclose(a);
  return 0;
}

void visit(hid_t file, const std::string& path, std::map<std::string, Object>& out) {
  const hid_t o = H5Oopen(file, path.c_str(), H5P_DEFAULT);
  ASSERT_GE(o, 0) << path;
  Object obj;
  H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_INC, nullptr, attr_cb, &obj.attrs);
  if (H5Iget_type(o) == H5I_GROUP) {
    obj.kind = "group";
    H5G_info_t info{};
    H5Gget_info(o, &info);
    std::vector<std::string> children;
    for (hsize_t k = 0; k < info.nlinks; ++k) {
      char name[256] = {};
      H5Lget_name_by_idx(o, ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT);
      children.emplace_back(name);
    }
    for (const std::string& c : children) visit(file, (path == "/" ? "" : path) + "/" + c, out);
  } else {
    obj.kind = "dataset";
    const hid_t t = H5Dget_type(o), s = H5Dget_space(o), dcpl = H5Dget_create_plist(o);
    obj.type = type_text(t);
    obj.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, obj.dims.data(), nullptr);
    if (H5Pget_layout(dcpl) == H5D_CHUNKED) {
      obj.chunk.resize(obj.dims.size());
      H5Pget_chunk(dcpl, static_cast<int>(obj.chunk.size()), obj.chunk.data());
    }
    for (int f = 0; f < H5Pget_nfilters(dcpl); ++f) {
      unsigned flags = 0;
      std::size_t nelmts = 0;
      obj.filters.push_back(static_cast<int>(H5Pget_filter2(dcpl, static_cast<unsigned>(f), &flags, &nelmts, nullptr, 0,
                                                            nullptr, nullptr)));
    }
    obj.bytes.resize(H5Tget_size(t) * static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    if (!obj.bytes.empty()) H5Dread(o, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, obj.bytes.data());
    H5Pclose(dcpl), H5Sclose(s), H5Tclose(t);
  }
  H5Oclose(o);
  out[path] = std::move(obj);
}

std::map<std::string, Object> contents(const fs::path& file) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  std::map<std::string, Object> out;
  EXPECT_GE(f, 0) << file;
  if (f < 0) return out;
  visit(f, "/", out);
  H5Fclose(f);
  return out;
}

// Every object, attribute and value of two files equal; returns the number of datasets.
std::size_t expect_same_file(const fs::path& a, const fs::path& b) {
  const auto ca = contents(a), cb = contents(b);
  std::set<std::string> names;
  for (const auto& [k, v] : ca) names.insert(k);
  for (const auto& [k, v] : cb) names.insert(k);
  std::size_t datasets = 0;
  for (const std::string& n : names) {
    const auto ia = ca.find(n), ib = cb.find(n);
    if (ia == ca.end() || ib == cb.end()) {
      ADD_FAILURE() << n << " is in only one of the files";
      continue;
    }
    const Object &x = ia->second, &y = ib->second;
    EXPECT_EQ(x.kind, y.kind) << n;
    EXPECT_EQ(x.type, y.type) << n;
    EXPECT_EQ(x.dims, y.dims) << n;
    EXPECT_EQ(x.chunk, y.chunk) << n;
    EXPECT_EQ(x.filters, y.filters) << n;
    EXPECT_TRUE(x.bytes == y.bytes) << n << ": values differ";
    EXPECT_EQ(x.attrs.size(), y.attrs.size()) << n;
    for (const auto& [name, value] : x.attrs) {
      const auto it = y.attrs.find(name);
      EXPECT_TRUE(it != y.attrs.end() && it->second == value) << n << " attribute " << name << " differs";
    }
    datasets += x.kind == "dataset" ? 1 : 0;
  }
  return datasets;
}

// ---- snapshots

// The whole of every rank's local snapshot on rank 0, as the serial writer takes it:
// particles sorted by id, contacts in rank order.
io::Snapshot gather_snapshot(const io::Snapshot& local) {
  std::vector<double> p, c;
  for (std::size_t i = 0; i < local.n_particles(); ++i) {
    p.insert(p.end(), {static_cast<double>(local.id[i]), static_cast<double>(local.material[i]), local.radius[i], local.mass[i]});
    for (const Vec3& v : {local.position[i], local.velocity[i], local.angular_velocity[i], local.force[i]})
      p.insert(p.end(), {v.x, v.y, v.z});
  }
  const io::ContactList& l = local.contacts;
  for (std::size_t k = 0; k < l.size(); ++k) {
    c.insert(c.end(), {static_cast<double>(l.id_i[k]), static_cast<double>(l.id_j[k]), l.overlap[k],
                       static_cast<double>(l.in_contact[k])});
    for (const Vec3& v : {l.branch[k], l.force_normal[k], l.force_tangential[k]}) c.insert(c.end(), {v.x, v.y, v.z});
  }
  const std::vector<double> all_p = allgather(p), all_c = allgather(c);
  io::Snapshot s = local;
  s.id.clear(), s.material.clear(), s.radius.clear(), s.mass.clear();
  s.position.clear(), s.velocity.clear(), s.angular_velocity.clear(), s.force.clear();
  s.contacts = {};
  std::map<std::uint32_t, std::size_t> by_id;
  for (std::size_t k = 0; k < all_p.size(); k += 16) by_id[static_cast<std::uint32_t>(all_p[k])] = k;
  const auto vec = [](const double* r) { return Vec3{r[0], r[1], r[2]}; };
  for (const auto& [id, k] : by_id) {
    const double* r = all_p.data() + k;
    s.id.push_back(id), s.material.push_back(static_cast<std::uint32_t>(r[1])), s.radius.push_back(r[2]);
    s.mass.push_back(r[3]), s.position.push_back(vec(r + 4)), s.velocity.push_back(vec(r + 7));
    s.angular_velocity.push_back(vec(r + 10)), s.force.push_back(vec(r + 13));
  }
  for (std::size_t k = 0; k < all_c.size(); k += 13) {
    const double* r = all_c.data() + k;
    s.contacts.id_i.push_back(static_cast<std::uint32_t>(r[0])), s.contacts.id_j.push_back(static_cast<std::uint32_t>(r[1]));
    s.contacts.overlap.push_back(r[2]), s.contacts.in_contact.push_back(static_cast<std::uint8_t>(r[3]));
    s.contacts.branch.push_back(vec(r + 4)), s.contacts.force_normal.push_back(vec(r + 7));
    s.contacts.force_tangential.push_back(vec(r + 10));
  }
  return s;
}

TEST(ParallelSnapshot, WrittenTogetherIsTheSerialWritersFileOfTheSameState) {
  const Scene scene = gas_scene();
  Decomposed d = decompose(scene, MPI_COMM_WORLD);
  std::vector<dem::PairForce> pairs;
  d.system->run(40);  // with migrations across rank and periodic faces
  d.system->step_and_record(pairs);
  const io::Snapshot local = io::make_snapshot(*d.system, pairs, kRun);

  // gas fields on this rank's block: phi and a vector u_g, from their global cells
  LocalFields gas;
  gas.grid.n = {4, 5, 6};
  for (std::size_t a = 0; a < 3; ++a) gas.grid.spacing[a] = scene.config.box.length[static_cast<int>(a)] / static_cast<double>(gas.grid.n[a]);
  const auto range = [&](int a) { return d.dec->cell_range(a); };
  std::vector<double> phi, ug, phi_all(gas.grid.n_cells()), ug_all(3 * gas.grid.n_cells());
  for (int k = range(2)[0]; k < range(2)[1]; ++k)
    for (int j = range(1)[0]; j < range(1)[1]; ++j)
      for (int i = range(0)[0]; i < range(0)[1]; ++i) {
        phi.push_back(cell_value(i, j, k, 0));
        for (int s = 0; s < 3; ++s) ug.push_back(cell_value(i, j, k, 1 + s));
      }
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 4; ++i) {
        const auto c = static_cast<std::size_t>(i + 4 * (j + 5 * k));
        phi_all[c] = cell_value(i, j, k, 0);
        for (int s = 0; s < 3; ++s) ug_all[3 * c + static_cast<std::size_t>(s)] = cell_value(i, j, k, 1 + s);
      }
  gas.fields = {{"phi", "1", 1, phi}, {"u_g", "m/s", 3, ug}};

  const SharedDir dir("snapshot");
  const fs::path together = dir.path / "together.h5", serial = dir.path / "serial.h5";
  write_snapshot(*d.dec, together, local, &gas);

  const io::Snapshot whole = gather_snapshot(local);
  long straddling = 0, mine = 0;  // recorded pairs whose partner another rank owns
  for (std::size_t k = 0; k < local.contacts.size(); ++k)
    mine += std::binary_search(local.id.begin(), local.id.end(), local.contacts.id_j[k]) ? 0 : 1;
  MPI_Allreduce(&mine, &straddling, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (world_rank() == 0) {
    io::Snapshot s = whole;
    s.gas = io::GasFields{gas.grid, {{"phi", "1", 1, phi_all}, {"u_g", "m/s", 3, ug_all}}};
    io::write_snapshot(serial, s);
    EXPECT_EQ(expect_same_file(together, serial), 8u + 7u + 2u);  // particles, contacts, gas

    const io::Snapshot back = io::read_snapshot(together);  // the serial reader, unchanged
    EXPECT_EQ(back.n_particles(), scene.particles.n_owned);
    EXPECT_EQ(back.id, s.id);
    EXPECT_EQ(back.position, s.position);
    EXPECT_EQ(back.contacts.size(), s.contacts.size());
    EXPECT_GT(back.contacts.size(), 100u);
    ASSERT_TRUE(back.gas.has_value());
    EXPECT_EQ(back.gas->fields[0].values, phi_all);
    EXPECT_EQ(back.gas->fields[1].values, ug_all);
  }
  if (world_size() > 1) {
    EXPECT_GT(straddling, 10) << "no recorded pair straddles a rank face";
  }

  // Each physical pair once: the same pairs as the serial run of the scene after the same
  // steps (the two agree to round-off; no pair lies within that of the interaction range).
  dem::System alone(scene.config, scene.particles);
  alone.run(40);
  std::vector<dem::PairForce> serial_pairs;
  alone.step_and_record(serial_pairs);
  const io::Snapshot reference = io::make_snapshot(alone, serial_pairs, kRun);
  std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3> expected, got;
  const auto key = [](std::uint32_t a, std::uint32_t b) { return std::pair(std::min(a, b), std::max(a, b)); };
  for (std::size_t k = 0; k < reference.contacts.size(); ++k) {
    const auto& c = reference.contacts;
    expected[key(c.id_i[k], c.id_j[k])] = (c.id_i[k] < c.id_j[k] ? 1.0 : -1.0) * c.force_normal[k];
  }
  for (std::size_t k = 0; k < whole.contacts.size(); ++k) {
    const auto& c = whole.contacts;
    EXPECT_TRUE(got.emplace(key(c.id_i[k], c.id_j[k]), (c.id_i[k] < c.id_j[k] ? 1.0 : -1.0) * c.force_normal[k]).second)
        << "pair " << c.id_i[k] << "-" << c.id_j[k] << " recorded twice";
  }
  ASSERT_EQ(got.size(), expected.size());
  double worst = 0.0, scale = 0.0;
  for (const auto& [k, f] : expected) {
    const auto it = got.find(k);
    ASSERT_TRUE(it != got.end()) << "pair " << k.first << "-" << k.second << " missing";
    worst = std::max(worst, norm(it->second - f));
    scale = std::max(scale, norm(f));
  }
  EXPECT_LT(worst, 1e-9 * scale);
}

// ---- checkpoints

// The state a checkpoint holds, gathered by id on every world rank (writers only contribute).
constexpr std::size_t kRow = 24;
std::vector<double> particle_rows(const dem::Particles& p) {
  std::vector<double> rows;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    rows.insert(rows.end(), {static_cast<double>(p.id[i]), static_cast<double>(p.material[i]), p.radius[i], p.mass[i],
                             p.inv_mass[i], p.inv_inertia[i]});
    for (const Vec3& v : {p.x[i], p.v[i], p.omega[i], p.force[i], p.torque[i], p.external_force[i]})
      rows.insert(rows.end(), {v.x, v.y, v.z});
  }
  return rows;
}
std::map<std::uint32_t, std::vector<double>> by_id(const std::vector<double>& rows) {
  std::map<std::uint32_t, std::vector<double>> out;
  for (std::size_t k = 0; k < rows.size(); k += kRow) {
    const bool fresh = out.emplace(static_cast<std::uint32_t>(rows[k]), std::vector<double>(rows.begin() + static_cast<std::ptrdiff_t>(k),
                                                                                           rows.begin() + static_cast<std::ptrdiff_t>(k + kRow)))
                           .second;
    EXPECT_TRUE(fresh) << "particle id " << rows[k] << " twice";
  }
  return out;
}
using Keyed = std::map<std::pair<std::uint32_t, std::uint32_t>, Vec3>;
std::vector<double> history_rows(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b, std::span<const Vec3> h) {
  std::vector<double> rows;
  for (std::size_t e = 0; e < a.size(); ++e) rows.insert(rows.end(), {static_cast<double>(a[e]), static_cast<double>(b[e]), h[e].x, h[e].y, h[e].z});
  return rows;
}

// This process's block of a gas state whose every value comes from its global cell.
io::Checkpoint::Gas block_gas(const Decomposition& dec) {
  io::Checkpoint::Gas g;
  const auto r = [&](int a) { return dec.cell_range(a); };
  std::vector<double> face[3][3];
  for (int k = r(2)[0]; k < r(2)[1]; ++k)
    for (int j = r(1)[0]; j < r(1)[1]; ++j)
      for (int i = r(0)[0]; i < r(0)[1]; ++i) {
        g.p.push_back(cell_value(i, j, k, 0));
        g.eps_cell.push_back(cell_value(i, j, k, 1));
        for (int d = 0; d < 3; ++d)
          for (int f = 0; f < 3; ++f) face[f][d].push_back(cell_value(i, j, k, 2 + 3 * f + d));
      }
  for (int d = 0; d < 3; ++d) {
    g.u.insert(g.u.end(), face[0][d].begin(), face[0][d].end());
    g.eps_face.insert(g.eps_face.end(), face[1][d].begin(), face[1][d].end());
    g.h_prev.insert(g.h_prev.end(), face[2][d].begin(), face[2][d].end());
  }
  g.n_cells = g.p.size();
  g.rho_bar = 1.2, g.dt_prev = 1e-5, g.time = 0.25, g.steps = 17;
  return g;
}

// A decomposed run of the first `n` ranks after `steps` steps, checkpointed to `file`.
struct Written {
  std::vector<double> particles, histories;  // every writer's, on every world rank
  double time = 0.0;
  std::uint64_t step = 0;
};
Written write_on(int n, const fs::path& file, const Scene& scene, std::size_t steps, Decomposed* keep = nullptr) {
  const FirstRanks writers(n);
  Written w;
  std::vector<double> p, h;
  if (writers.in()) {
    Decomposed d = decompose(scene, writers.comm);
    d.system->run(steps);
    const io::Checkpoint::Gas gas = block_gas(*d.dec);
    const io::CheckpointData data = io::checkpoint_data(*d.system, kRun, &gas);
    write_checkpoint(*d.dec, file, data);
    p = particle_rows(d.system->particles());
    h = history_rows(data.history_id_a, data.history_id_b, data.history_displacement);
    w.time = d.system->time();
    w.step = d.system->steps();
    if (keep) *keep = std::move(d);
  }
  w.particles = allgather(p);
  w.histories = allgather(h);
  MPI_Bcast(&w.time, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  MPI_Bcast(&w.step, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  return w;
}

TEST(ParallelCheckpoint, WrittenOnNRanksReadsBackExactlyOnM) {
  const Scene scene = gas_scene();
  const SharedDir dir("checkpoint");
  for (int n = 1; n <= world_size(); ++n) {
    const fs::path file = dir.path / ("checkpoint_" + std::to_string(n) + ".h5");
    const Written w = write_on(n, file, scene, 30);
    const auto expected = by_id(w.particles);
    Keyed expected_h;
    for (std::size_t k = 0; k < w.histories.size(); k += 5)
      expected_h[{static_cast<std::uint32_t>(w.histories[k]), static_cast<std::uint32_t>(w.histories[k + 1])}] =
          Vec3{w.histories[k + 2], w.histories[k + 3], w.histories[k + 4]};
    ASSERT_EQ(expected.size(), scene.particles.n_owned);
    ASSERT_GT(expected_h.size(), 200u);  // enduring contacts with tangential springs
    for (int m = 1; m <= world_size(); ++m) {
      SCOPED_TRACE("written on " + std::to_string(n) + " ranks, read on " + std::to_string(m));
      const FirstRanks readers(m);
      std::vector<double> got_p, got_h, owners;
      if (readers.in()) {
        const Decomposition dec(readers.comm, scene.config.box.length, {0, 0, 0}, kCells);
        const io::Checkpoint c = read_checkpoint(dec, file);
        EXPECT_EQ(c.processes, std::optional<std::uint64_t>(static_cast<std::uint64_t>(n)));
        EXPECT_EQ(c.time, w.time);
        EXPECT_EQ(c.step, w.step);
        EXPECT_TRUE(std::is_sorted(c.particles.id.begin(), c.particles.id.end()));
        for (std::size_t i = 0; i < c.particles.n_owned; ++i) {
          EXPECT_TRUE(dec.owns(scene.config.box.wrap(c.particles.x[i]))) << "particle " << c.particles.id[i] << " on the wrong rank";
          owners.insert(owners.end(), {static_cast<double>(c.particles.id[i]), static_cast<double>(dec.rank())});
        }
        got_p = particle_rows(c.particles);
        for (std::size_t e = 0; e < c.history_id_a.size(); ++e) {
          const bool here = std::binary_search(c.particles.id.begin(), c.particles.id.end(), c.history_id_a[e]) ||
                            std::binary_search(c.particles.id.begin(), c.particles.id.end(), c.history_id_b[e]);
          EXPECT_TRUE(here) << "history " << c.history_id_a[e] << "-" << c.history_id_b[e] << " on a rank owning neither";
        }
        got_h = history_rows(c.history_id_a, c.history_id_b, c.history_displacement);
        // the gas block, value for value
        ASSERT_TRUE(c.gas.has_value());
        const io::Checkpoint::Gas want = block_gas(dec);
        EXPECT_EQ(c.gas->n_cells, want.n_cells);
        EXPECT_EQ(c.gas->u, want.u);
        EXPECT_EQ(c.gas->eps_face, want.eps_face);
        EXPECT_EQ(c.gas->h_prev, want.h_prev);
        EXPECT_EQ(c.gas->p, want.p);
        EXPECT_EQ(c.gas->eps_cell, want.eps_cell);
        EXPECT_EQ(c.gas->steps, 17u);
      }
      // every particle once, bit for bit, and every history on each rank owning one of its particles
      const auto got = by_id(allgather(got_p));
      EXPECT_TRUE(got == expected) << "particles differ";
      const std::vector<double> all_owners = allgather(owners);
      std::map<std::uint32_t, int> owner;
      for (std::size_t k = 0; k < all_owners.size(); k += 2) owner[static_cast<std::uint32_t>(all_owners[k])] = static_cast<int>(all_owners[k + 1]);
      // histories with the rank that holds them
      std::vector<double> tagged;
      for (std::size_t k = 0; k < got_h.size(); k += 5) {
        tagged.insert(tagged.end(), got_h.begin() + static_cast<std::ptrdiff_t>(k), got_h.begin() + static_cast<std::ptrdiff_t>(k + 5));
        tagged.push_back(world_rank());
      }
      const std::vector<double> all_h = allgather(tagged);
      std::map<std::pair<std::uint32_t, std::uint32_t>, std::set<int>> holders;
      for (std::size_t k = 0; k < all_h.size(); k += 6) {
        const std::pair key{static_cast<std::uint32_t>(all_h[k]), static_cast<std::uint32_t>(all_h[k + 1])};
        const auto it = expected_h.find(key);
        ASSERT_TRUE(it != expected_h.end()) << "history " << key.first << "-" << key.second << " not written";
        EXPECT_EQ(it->second, (Vec3{all_h[k + 2], all_h[k + 3], all_h[k + 4]}));
        EXPECT_TRUE(holders[key].insert(static_cast<int>(all_h[k + 5])).second) << "history twice on a rank";
      }
      for (const auto& [key, v] : expected_h) {
        const std::set<int> want{owner.at(key.first), owner.at(key.second)};
        EXPECT_EQ(holders[key], want) << "history " << key.first << "-" << key.second;
      }
    }
  }
}

// A checkpoint of N ranks is a checkpoint file of the serial layout: io::read_checkpoint
// reads it, and refuses (IoError) to make a bit-exact restart state of it.
TEST(ParallelCheckpoint, IsReadByTheSerialReaderWhichRefusesABitExactRestoreOfIt) {
  const Scene scene = gas_scene();
  const SharedDir dir("serial_reader");
  const fs::path file = dir.path / "checkpoint.h5";
  const Written w = write_on(world_size(), file, scene, 20);
  if (world_rank() == 0) {
    const io::Checkpoint c = io::read_checkpoint(file);
    EXPECT_EQ(c.particles.n_owned, scene.particles.n_owned);
    EXPECT_TRUE(std::is_sorted(c.particles.id.begin(), c.particles.id.end()));
    EXPECT_EQ(by_id(particle_rows(c.particles)), by_id(w.particles));
    EXPECT_EQ(c.history_id_a.size(), w.histories.size() / 5);
    EXPECT_EQ(c.nl_first, std::vector<std::uint32_t>(c.particles.n_owned + 1, 0));
    EXPECT_TRUE(c.ghost_owner.empty() && c.nl_partner.empty() && c.history_values.empty());
    EXPECT_EQ(c.processes, std::optional<std::uint64_t>(static_cast<std::uint64_t>(world_size())));
    ASSERT_TRUE(c.gas.has_value());
    EXPECT_EQ(c.gas->n_cells, 4u * 5u * 6u);
    try {
      (void)io::system_state(c);
      ADD_FAILURE() << "no error";
    } catch (const io::IoError& e) {
      EXPECT_NE(std::string(e.what()).find("processes of a domain decomposition"), std::string::npos) << e.what();
    }
  }
}

// A serial run's checkpoint (storage order, with its neighbour list) read on M ranks.
TEST(ParallelCheckpoint, ASerialRunsCheckpointReadsOnAnyRanks) {
  const Scene scene = gas_scene();
  const SharedDir dir("from_serial");
  const fs::path file = dir.path / "checkpoint.h5";
  dem::System alone(scene.config, scene.particles);
  alone.run(30);
  const io::CheckpointData data = io::checkpoint_data(alone, kRun);
  if (world_rank() == 0) io::write_checkpoint(file, data);
  MPI_Barrier(MPI_COMM_WORLD);
  const Decomposition dec(MPI_COMM_WORLD, scene.config.box.length, {0, 0, 0}, kCells);
  const io::Checkpoint c = read_checkpoint(dec, file);
  EXPECT_FALSE(c.processes.has_value());
  EXPECT_FALSE(c.gas.has_value());
  EXPECT_EQ(by_id(allgather(particle_rows(c.particles))), by_id(particle_rows(alone.particles())));
  unsigned long mine = c.history_id_a.size(), held = 0;
  MPI_Allreduce(&mine, &held, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_GE(held, data.history_id_a.size());  // each on one or two ranks
  EXPECT_GT(data.history_id_a.size(), 100u);
  for (std::size_t e = 0; e < c.history_id_a.size(); ++e) {
    bool found = false;
    for (std::size_t k = 0; k < data.history_id_a.size() && !found; ++k)
      found = data.history_id_a[k] == c.history_id_a[e] && data.history_id_b[k] == c.history_id_b[e] &&
              data.history_displacement[k] == c.history_displacement[e];
    EXPECT_TRUE(found) << "history " << c.history_id_a[e] << "-" << c.history_id_b[e];
  }
}

// ---- restart

struct State {
  Vec3 x, v, omega;
};
std::map<std::uint32_t, State> gather_state(const dem::Particles* p) {
  std::vector<double> mine;
  if (p)
    for (std::size_t i = 0; i < p->n_owned; ++i)
      mine.insert(mine.end(), {static_cast<double>(p->id[i]), p->x[i].x, p->x[i].y, p->x[i].z, p->v[i].x, p->v[i].y,
                               p->v[i].z, p->omega[i].x, p->omega[i].y, p->omega[i].z});
  const std::vector<double> all = allgather(mine);
  std::map<std::uint32_t, State> out;
  for (std::size_t k = 0; k < all.size(); k += 10)
    out[static_cast<std::uint32_t>(all[k])] = {{all[k + 1], all[k + 2], all[k + 3]}, {all[k + 4], all[k + 5], all[k + 6]},
                                               {all[k + 7], all[k + 8], all[k + 9]}};
  return out;
}
Keyed gather_keyed(const dem::System* s) {
  std::vector<double> mine;
  if (s) {
    const io::CheckpointData d = io::checkpoint_data(*s, kRun);
    mine = history_rows(d.history_id_a, d.history_id_b, d.history_displacement);
  }
  const std::vector<double> all = allgather(mine);
  Keyed out;
  for (std::size_t k = 0; k < all.size(); k += 5)
    out[{static_cast<std::uint32_t>(all[k]), static_cast<std::uint32_t>(all[k + 1])}] = {all[k + 2], all[k + 3], all[k + 4]};
  return out;
}

// N ranks -> checkpoint -> M ranks continues the run: after 60 more steps (2-3 rebuilds)
// positions, velocities, spins and the tangential springs agree with the uninterrupted run to
// round-off (the restart rebuilds at another step, so forces are summed in another order).
TEST(ParallelCheckpoint, RestartOnMRanksContinuesTheRunToRoundOff) {
  const Scene scene = gas_scene();
  const SharedDir dir("restart");
  constexpr std::size_t before = 35, after = 60;
  for (int n = 1; n <= world_size(); ++n) {
    const fs::path file = dir.path / ("checkpoint_" + std::to_string(n) + ".h5");
    Decomposed on;
    const Written w = write_on(n, file, scene, before, &on);
    if (on.system) on.system->run(after);
    const auto uninterrupted = gather_state(on.system ? &on.system->particles() : nullptr);
    const Keyed springs = gather_keyed(on.system.get());
    double v2 = 0, w2 = 0;
    for (const auto& [id, s] : uninterrupted) v2 += norm2(s.v), w2 += norm2(s.omega);
    const double v_rms = std::sqrt(v2 / static_cast<double>(uninterrupted.size()));
    const double w_rms = std::sqrt(w2 / static_cast<double>(uninterrupted.size()));
    ASSERT_GT(springs.size(), 200u);
    for (int m = 1; m <= world_size(); ++m) {
      SCOPED_TRACE("written on " + std::to_string(n) + " ranks, resumed on " + std::to_string(m));
      const FirstRanks readers(m);
      std::unique_ptr<dem::System> resumed;
      std::shared_ptr<const Decomposition> dec;
      if (readers.in()) {
        dec = std::make_shared<const Decomposition>(readers.comm, scene.config.box.length, std::array<int, 3>{0, 0, 0}, kCells);
        const io::Checkpoint c = read_checkpoint(*dec, file);
        resumed = std::make_unique<dem::System>(restore_system(scene.config, c, std::make_shared<MpiHalo>(dec, scene.config.box)));
        EXPECT_EQ(resumed->time(), w.time);
        EXPECT_EQ(resumed->steps(), w.step);
        resumed->run(after);
        EXPECT_EQ(resumed->steps(), w.step + after);
      }
      const auto continued = gather_state(resumed ? &resumed->particles() : nullptr);
      const Keyed continued_springs = gather_keyed(resumed.get());
      ASSERT_EQ(continued.size(), uninterrupted.size());
      double dx = 0, dv = 0, dw = 0;
      for (const auto& [id, s] : uninterrupted) {
        const State& r = continued.at(id);
        dx = std::max(dx, norm(scene.config.box.minimum_image(r.x, s.x)) / scene.config.box.length.x);
        dv = std::max(dv, norm(r.v - s.v) / v_rms);
        dw = std::max(dw, norm(r.omega - s.omega) / w_rms);
      }
      // measured at 1-3 ranks: 4.4e-16, <= 2.8e-14, <= 7.3e-14 and 5.8e-12 below; without the
      // saved forces put back (restore_system) they are 6e-4, 4e-2, 0.12 and 0.1
      EXPECT_LT(dx, 1e-14);
      EXPECT_LT(dv, 1e-12);
      EXPECT_LT(dw, 1e-12);
      // every spring kept, equal to round-off
      EXPECT_EQ(continued_springs.size(), springs.size());
      double dh = 0, h_max = 0;
      for (const auto& [key, h] : springs) {
        const auto it = continued_springs.find(key);
        if (it == continued_springs.end()) {
          ADD_FAILURE() << "spring " << key.first << "-" << key.second << " lost";
          continue;
        }
        dh = std::max(dh, norm(it->second - h));
        h_max = std::max(h_max, norm(h));
      }
      EXPECT_LT(dh, 1e-10 * h_max);
      if (world_rank() == 0)
        std::printf("[ restart  ] %d -> %d ranks: after %zu steps |dx|/L %.1e, |dv|/v_rms %.1e, |dw|/w_rms %.1e, "
                    "|dh|/h_max %.1e over %zu springs\n",
                    n, m, after, dx, dv, dw, dh / h_max, springs.size());
    }
  }
}

// ---- bad input: the same clear error on every rank, no deadlock

std::string rank0_text(const std::string& mine) { return broadcast(mine); }

TEST(ParallelIo, AMissingFileIsTheSameIoErrorOnEveryRank) {
  const Scene scene = gas_scene();
  const SharedDir dir("missing");
  const Decomposition dec(MPI_COMM_WORLD, scene.config.box.length, {0, 0, 0}, kCells);
  std::string what;
  try {
    (void)read_checkpoint(dec, dir.path / "nothing_here.h5");
    ADD_FAILURE() << "no error";
  } catch (const io::IoError& e) {
    what = e.what();
    EXPECT_EQ(e.file(), dir.path / "nothing_here.h5");
  }
  EXPECT_NE(what.find("no such file"), std::string::npos) << what;
  EXPECT_EQ(what, rank0_text(what));
}

TEST(ParallelIo, AForeignFileIsTheSameIoErrorOnEveryRank) {
  const Scene scene = gas_scene();
  const SharedDir dir("foreign");
  const fs::path foreign = dir.path / "foreign.h5", snapshot = dir.path / "snapshot.h5";
  if (world_rank() == 0) {  // an HDF5 file that is not a cgcm file
    io::h5::QuietErrors quiet;
    io::h5::Node root = io::h5::create_file(foreign);
    const std::vector<double> v{1.0, 2.0};
    io::h5::write_dataset<double>(root, "data", v, {2});
    io::h5::close_file(root);
  }
  Decomposed d = decompose(scene, MPI_COMM_WORLD);
  std::vector<dem::PairForce> pairs;
  d.system->step_and_record(pairs);
  write_snapshot(*d.dec, snapshot, io::make_snapshot(*d.system, pairs, kRun));
  const auto error_of = [&](const fs::path& file) {
    try {
      (void)read_checkpoint(*d.dec, file);
    } catch (const io::IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string not_cgcm = error_of(foreign), a_snapshot = error_of(snapshot);
  EXPECT_NE(not_cgcm.find("not a cgcm-checkpoint file"), std::string::npos) << not_cgcm;
  EXPECT_NE(a_snapshot.find("is \"cgcm-snapshot\", expected \"cgcm-checkpoint\""), std::string::npos) << a_snapshot;
  EXPECT_EQ(not_cgcm, rank0_text(not_cgcm));
  EXPECT_EQ(a_snapshot, rank0_text(a_snapshot));

  // writing over the foreign file is refused on every rank, and leaves it as it was
  std::string refused = "no error";
  try {
    write_snapshot(*d.dec, foreign, io::make_snapshot(*d.system, pairs, kRun));
  } catch (const io::IoError& e) {
    refused = e.what();
  }
  EXPECT_NE(refused.find("refusing to overwrite"), std::string::npos) << refused;
  EXPECT_EQ(refused, rank0_text(refused));
  if (world_rank() == 0) {
    io::h5::QuietErrors quiet;
    io::h5::Node root = io::h5::open_file(foreign);
    EXPECT_EQ(io::h5::read_dataset<double>(root, "data", {2}), (std::vector<double>{1.0, 2.0}));
    EXPECT_FALSE(fs::exists(io::temp_path(foreign)));
  }
}

// A damaged chunk that only some ranks read (the last rows of /particles/x, its last chunk:
// 50 000 rows of 24 B, 10 922 to a 256 KiB chunk, so the fifth from row 43 688) stops every
// rank at that dataset, each with the error of the rank whose read failed.
TEST(ParallelIo, ADamagedChunkReadBySomeRanksIsTheSameIoErrorOnEveryRank) {
  const Scene scene = gas_scene();
  const SharedDir dir("damaged");
  const fs::path file = dir.path / "checkpoint.h5";
  constexpr std::size_t n = 50000;
  if (world_rank() == 0) {
    io::Checkpoint c;
    c.run = kRun;
    c.dt = 1e-7, c.skin = 1e-5, c.displacement_bound = 0.0;
    c.box_length = scene.config.box.length;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 x{u(rng) * c.box_length.x, u(rng) * c.box_length.y, u(rng) * c.box_length.z};
      c.particles.add(x, {}, 5e-5, 2500.0, 0, static_cast<std::uint32_t>(i));
    }
    c.nl_first.assign(n + 1, 0);
    io::write_checkpoint(file, c);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const Decomposition dec(MPI_COMM_WORLD, scene.config.box.length, {0, 0, 0}, kCells);
  unsigned long mine = read_checkpoint(dec, file).particles.n_owned, total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_UNSIGNED_LONG, MPI_SUM, MPI_COMM_WORLD);
  ASSERT_EQ(total, n);  // intact, it reads
  if (world_rank() == 0) {  // flip a byte in the middle of the last chunk of /particles/x
    haddr_t address = 0;
    hsize_t bytes = 0, offset[2] = {0, 0}, chunks = 0;
    unsigned mask = 0;
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t x = H5Dopen2(f, "/particles/x", H5P_DEFAULT), space = H5Dget_space(x);
    EXPECT_GE(H5Dget_num_chunks(x, space, &chunks), 0);  // no ASSERT: the others wait
    EXPECT_EQ(chunks, 5u);
    EXPECT_GE(H5Dget_chunk_info(x, space, chunks - 1, offset, &mask, &address, &bytes), 0);
    EXPECT_EQ(offset[0], 43688u);
    H5Sclose(space), H5Dclose(x), H5Fclose(f);
    std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(static_cast<std::streamoff>(address + bytes / 2));
    char byte = 0;
    io.read(&byte, 1);
    byte = static_cast<char>(byte ^ 0x10);
    io.seekp(static_cast<std::streamoff>(address + bytes / 2));
    io.write(&byte, 1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  std::string what = "no error";
  try {
    (void)read_checkpoint(dec, file);
  } catch (const io::IoError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("/particles/x: cannot read dataset data (truncated or corrupt file?)"), std::string::npos) << what;
  EXPECT_EQ(what.find("failed on another process"), std::string::npos) << what;
  EXPECT_EQ(what, rank0_text(what));
}

// Bad input on one rank only: every rank throws the same error, nothing is written.
TEST(ParallelIo, BadInputOnOneRankIsTheSameErrorOnEveryRankAndWritesNothing) {
  const Scene scene = gas_scene();
  const SharedDir dir("bad_input");
  Decomposed d = decompose(scene, MPI_COMM_WORLD);
  std::vector<dem::PairForce> pairs;
  d.system->step_and_record(pairs);
  const int last = world_size() - 1;
  const auto error_of = [&](const io::Snapshot& s, const fs::path& file) {
    try {
      write_snapshot(*d.dec, file, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  io::Snapshot short_mass = io::make_snapshot(*d.system, pairs, kRun);
  if (world_rank() == last) short_mass.mass.push_back(1.0);
  const std::string sizes = error_of(short_mass, dir.path / "sizes.h5");
  EXPECT_NE(sizes.find("mass has"), std::string::npos) << sizes;
  EXPECT_EQ(sizes, rank0_text(sizes));

  if (world_size() > 1) {  // another time on the last rank than on rank 0
    io::Snapshot late = io::make_snapshot(*d.system, pairs, kRun);
    if (world_rank() == last) late.time += late.dt;
    const std::string clock = error_of(late, dir.path / "clock.h5");
    EXPECT_NE(clock.find("the snapshot's run, time, step, box or gas fields on rank " + std::to_string(last) +
                         " differ from rank 0's"),
              std::string::npos)
        << clock;
    EXPECT_EQ(clock, rank0_text(clock));
  }

  if (world_size() > 1) {  // a particle id owned twice (on rank 0 and on the last rank)
    io::Snapshot twice = io::make_snapshot(*d.system, pairs, kRun);
    std::uint32_t first = twice.id.empty() ? 0 : twice.id.front();
    MPI_Bcast(&first, 1, MPI_UINT32_T, 0, MPI_COMM_WORLD);
    if (world_rank() == last) {
      const auto at = std::lower_bound(twice.id.begin(), twice.id.end(), first);
      const auto k = at - twice.id.begin();
      twice.id.insert(at, first);
      twice.material.insert(twice.material.begin() + k, 0);
      twice.radius.insert(twice.radius.begin() + k, 5e-5);
      twice.mass.insert(twice.mass.begin() + k, 1e-9);
      for (auto* v : {&twice.position, &twice.velocity, &twice.angular_velocity, &twice.force}) v->insert(v->begin() + k, Vec3{});
    }
    const std::string dup = error_of(twice, dir.path / "twice.h5");
    EXPECT_NE(dup.find("particle id " + std::to_string(first) + " is held by two processes"), std::string::npos) << dup;
    EXPECT_EQ(dup, rank0_text(dup));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (world_rank() == 0)
    for (const char* name : {"sizes.h5", "clock.h5", "twice.h5"}) {
      EXPECT_FALSE(fs::exists(dir.path / name)) << name;
      EXPECT_FALSE(fs::exists(io::temp_path(dir.path / name))) << name;
    }
}

}  // namespace
}  // namespace cgcm::parallel
