#pragma once
// HDF5 snapshots for analysis: one self-contained file per snapshot (layout in
// solver/io/README.md). Particles are stored sorted by id (so files of one run compare
// row by row), positions wrapped into the box; the contact list holds every recorded pair
// interaction with its normal/tangential force split.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "solver/dem/pair_force.hpp"
#include "solver/dem/system.hpp"
#include "solver/io/cell_fields.hpp"
#include "solver/io/run_info.hpp"

namespace cgcm::io {

inline constexpr const char* snapshot_format = "cgcm-snapshot";
inline constexpr std::uint64_t snapshot_format_version = 1;

struct ContactList {
  std::vector<std::uint32_t> id_i, id_j;    // particle ids of the pair
  std::vector<cgcm::Vec3> branch;            // x_i - x_j, minimum image [m]
  std::vector<cgcm::Vec3> force_normal;      // force on i from j along the branch (incl. cohesion) [N]
  std::vector<cgcm::Vec3> force_tangential;  // force on i from j normal to the branch [N]
  std::vector<double> overlap;              // r_i + r_j - |branch| [m] (< 0: cohesion across a gap)
  std::vector<std::uint8_t> in_contact;     // 1 when overlapping
  [[nodiscard]] std::size_t size() const noexcept { return id_i.size(); }
};

struct GasFields {
  CellGrid grid;
  std::vector<CellField> fields;  // x-fastest order (cell_fields.hpp)
};

// A sheared scene (Lees-Edwards boundary, solver/dem/shear.hpp): the imposed rate, the
// image offset delta at this step, and the whole-box temperature and stress of eqs. (2.15)
// and (2.16) relative to the streaming profile (the contact part from this step's pairs).
struct ShearRecord {
  double rate = 0.0;    // gamma_dot [1/s]
  double offset = 0.0;  // delta [m]
  double temperature = 0.0;                            // T [m^2/s^2]
  std::array<double, 9> stress_contact{}, stress_kinetic{};  // row-major [Pa], compression positive
  double pressure = 0.0, shear_stress = 0.0;           // tr(sigma)/3, -sigma_xz (symmetrised) [Pa]
  // homogeneity check (dem::layer_profile): mean peculiar u_x of z layers about 2 d thick,
  // bottom to top, and T relative to the layer means
  std::vector<double> layer_mean_cx;  // [m/s]
  double temperature_local = 0.0;     // [m^2/s^2]
};

struct Snapshot {
  RunInfo run;
  std::string cgcm_version;  // filled by read_snapshot (the writer stamps its own)
  double time = 0.0;         // [s]
  double dt = 0.0;           // [s]
  std::uint64_t step = 0;
  cgcm::Vec3 box_length{};    // [m]
  // owned particles, sorted by id
  std::vector<std::uint32_t> id, material;
  std::vector<double> radius, mass;                                // [m], [kg]
  std::vector<cgcm::Vec3> position, velocity, angular_velocity, force;  // [m], [m/s], [1/s], [N]
  ContactList contacts;
  std::optional<GasFields> gas;
  std::optional<ShearRecord> shear;  // only in sheared runs (group /shear)
  [[nodiscard]] std::size_t n_particles() const noexcept { return id.size(); }
};

struct WriteOptions {
  bool overwrite_foreign = false;  // replace a file of another run (or a foreign file)
  bool durable = true;             // fsync before the rename
};

// The contact list of pairs recorded by System::step_and_record (pairs index the current
// entries of `particles`; a partner that is a ghost, also a halo copy of another process's
// particle, is named by its entry). Orientation as recorded (force on i from j).
[[nodiscard]] ContactList make_contact_list(const dem::Particles& particles, std::span<const dem::PairForce> pairs);

// The shear record of the system after step_and_record(pairs).
[[nodiscard]] ShearRecord make_shear_record(const dem::System& system, std::span<const dem::PairForce> pairs);

// A snapshot of the system after step_and_record(pairs).
[[nodiscard]] Snapshot make_snapshot(const dem::System& system, std::span<const dem::PairForce> pairs, RunInfo run);

// DIR/snapshot_<step, 12 digits>.h5
[[nodiscard]] std::filesystem::path snapshot_path(const std::filesystem::path& dir, std::uint64_t step);

// Atomic (name.tmp + rename); an existing file of another run is refused unless
// options.overwrite_foreign. Throws IoError / std::invalid_argument (inconsistent sizes).
void write_snapshot(const std::filesystem::path& file, const Snapshot& snapshot, const WriteOptions& options = {});

// Throws IoError naming the file and dataset for a missing file, a foreign or truncated
// file, a missing dataset, a wrong dtype or shape.
[[nodiscard]] Snapshot read_snapshot(const std::filesystem::path& file);

}  // namespace cgcm::io
