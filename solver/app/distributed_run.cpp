#include "solver/app/distributed_run.hpp"

#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

#include "solver/app/run_command.hpp"
#include "solver/app/run_steps.hpp"
#include "solver/app/run_summary.hpp"
#include "solver/dem/diverged.hpp"
#include "solver/dem/shear.hpp"
#include "solver/io/coordination.hpp"
#include "solver/io/run_files.hpp"
#include "solver/parallel/distributed_simulation.hpp"
#include "solver/parallel/parallel_io.hpp"
#include "solver/parallel/parallel_vtk.hpp"
#include "solver/simulation/gas_checkpoint.hpp"
#include "solver/simulation/run_start.hpp"
#include "solver/simulation/system_builder.hpp"

namespace cgcm::app {

namespace {

int rank_of(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

// The string of process `root` on every process.
std::string broadcast(std::string s, MPI_Comm comm, int root = 0) {
  unsigned long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, root, comm);
  s.resize(n);
  MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, root, comm);
  return s;
}

// Runs f on rank 0; its error message (empty: none) is thrown on every process.
template <class F>
void on_rank0(MPI_Comm comm, F&& f) {
  std::string error;
  if (rank_of(comm) == 0) try {
      f();
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "unknown error";
    }
  error = broadcast(error, comm);
  if (!error.empty()) throw std::runtime_error(error);
}

// HDF5 snapshots and checkpoints, and the VTK series (a piece per process), written by every
// process together (parallel_io.hpp, parallel_vtk.hpp).
class DistributedRecorder final : public Recorder {
 public:
  // balance: after each snapshot's checkpoint, move the cut planes when the load exceeds
  // parallel::kRebalanceThreshold (parallel::rebalance), continuing from that checkpoint.
  DistributedRecorder(const scene::Scene& scene, parallel::DistributedSimulation& parts, const io::RunInfo& info,
                      std::filesystem::path dir, bool force, bool balance)
      : scene_(scene), parts_(parts), sim_(*parts.simulation), info_(info), dir_(std::move(dir)), force_(force),
        hdf5_(scene.run.hdf5), balance_(balance) {
    if (scene.run.vtk) vtk_.emplace(*parts_.decomposition, dir_, info_.run_id, force_);
  }

  void resumed_at(double time) override {
    if (vtk_) vtk_->drop_after(time);
    last_ = {true, sim_.dem().time(), sim_.dem().steps()};
  }
  void snapshot(const std::vector<dem::PairForce>& pairs, nlohmann::json& summary) override {
    const double t0 = MPI_Wtime();
    if (scene_.shear.rate != 0.0) {
      const dem::System& sys = sim_.dem();
      const io::ShearRecord r = parallel::shear_record(parts_.decomposition->comm(), sys, pairs);
      summary["shear"]["series"].push_back(shear_entry(r, sys.time(), sys.steps()));
    }
    write_snapshot(pairs);
    output_s_ += MPI_Wtime() - t0;
    ++snapshots_;
    write_checkpoint(false, /*snapshot=*/true);
    if (balance_) rebalance(summary);
  }
  void checkpoint(bool durable) override { write_checkpoint(durable, /*snapshot=*/false); }

  // Point-to-point traffic of this process since the run began, over every split: the DEM
  // halo's, and the gas cells' halos with one and two ghost layers.
  [[nodiscard]] parallel::HaloTraffic dem_traffic() const {
    parallel::HaloTraffic t = dem_traffic_;
    return t += parts_.halo->traffic();
  }
  [[nodiscard]] parallel::CellHaloTraffic cell_traffic(int layers) const {
    parallel::CellHaloTraffic t = cell_traffic_[layers == 1 ? 0 : 1];
    return t += cells(layers);
  }

 private:
  // With every process's exact state (a resume on as many processes continues bit for bit);
  // snapshot: written with a snapshot, right before the balance check (which such a resume
  // makes again).
  void write_checkpoint(bool durable, bool snapshot) {
    const double t0 = MPI_Wtime();
    parallel::write_run_checkpoint(parts_, io::checkpoint_path(dir_), info_, {force_, durable}, snapshot);
    last_ = {true, sim_.dem().time(), sim_.dem().steps()};
    output_s_ += MPI_Wtime() - t0;
  }
  void write_snapshot(const std::vector<dem::PairForce>& pairs) {
    const dem::System& sys = sim_.dem();
    std::optional<simulation::Simulation::GasOutput> g;
    if (sim_.has_gas()) g = sim_.gas_output();
    if (vtk_) {
      const auto z = io::coordination_numbers(pairs, sys.particles(), *parts_.halo);
      vtk_->write_particles(sys.particles(), z, sys.time(), sys.steps());
      if (g) {
        const io::CellGrid block{g->n, {0.0, 0.0, 0.0}, {g->h, g->h, g->h}};
        vtk_->write_fields(whole_cells(), block, g->first, gas_fields(*g), sys.time(), sys.steps());
      }
    }
    if (hdf5_) {
      const io::Snapshot local = io::make_snapshot(sys, pairs, info_);
      const io::WriteOptions opt{force_, /*durable=*/false};
      const std::filesystem::path file = io::snapshot_path(dir_ / "hdf5", sys.steps());
      if (g) {
        const parallel::LocalFields fields{io::CellGrid{whole_cells(), {0.0, 0.0, 0.0}, {g->h, g->h, g->h}},
                                           gas_fields(*g)};
        parallel::write_snapshot(*parts_.decomposition, file, local, &fields, opt);
      } else {
        parallel::write_snapshot(*parts_.decomposition, file, local, nullptr, opt);
      }
    }
  }

  // The run continues on moved cut planes from the checkpoint just written; the new split is
  // recorded in summary["load"]["rebalances"].
  void rebalance(nlohmann::json& summary) {
    const double time = sim_.dem().time();
    const std::uint64_t step = sim_.dem().steps();
    const parallel::HaloTraffic dem = parts_.halo->traffic();
    const parallel::CellHaloTraffic one = cells(1), two = cells(2);
    const parallel::Rebalance r = parallel::rebalance(scene_, parts_, io::checkpoint_path(dir_));
    if (!r.moved) return;
    dem_traffic_ += dem;  // the new split's halos count from zero
    cell_traffic_[0] += one;
    cell_traffic_[1] += two;
    if (vtk_) vtk_.emplace(*parts_.decomposition, dir_, info_.run_id, force_);  // the pieces of the new split
    std::vector<double> planes = parts_.decomposition->planes().at[static_cast<std::size_t>(r.axis)];
    summary["load"]["rebalances"].push_back(
        {{"time_s", time}, {"step", step}, {"axis", r.axis}, {"before", r.before}, {"after", r.after}, {"planes_m", planes}});
  }
  [[nodiscard]] parallel::CellHaloTraffic cells(int layers) const {
    return parts_.gas ? parts_.gas->cell_traffic(layers) : parallel::CellHaloTraffic{};
  }
  // The whole gas grid's cells per axis.
  [[nodiscard]] std::array<std::size_t, 3> whole_cells() const {
    const auto& n = sim_.gas()->grid().dims();
    return {static_cast<std::size_t>(n[0]), static_cast<std::size_t>(n[1]), static_cast<std::size_t>(n[2])};
  }

  const scene::Scene& scene_;
  parallel::DistributedSimulation& parts_;  // re-split by rebalance(): read its members at each use
  simulation::Simulation& sim_;             // rebuilt in place (Simulation::replace)
  const io::RunInfo& info_;
  std::filesystem::path dir_;
  bool force_, hdf5_, balance_;
  parallel::HaloTraffic dem_traffic_;             // of the splits before the current one
  std::array<parallel::CellHaloTraffic, 2> cell_traffic_{};
  std::optional<parallel::VtkSeries> vtk_;
};

// A new run from another run's state (--start-from): each process reads its part of the
// checkpoint, or keeps its particles of the snapshot (which every process reads whole, as it
// builds a scene's initial state), and steps on with this scene's physics from t = 0.
parallel::DistributedSimulation start_parts(const scene::Scene& scene, const simulation::StartFrom& from,
                                            MPI_Comm comm) {
  auto dec = parallel::decompose(scene, comm);
  if (from.snapshot) {
    dem::Particles p = simulation::snapshot_particles(io::read_snapshot(from.file), scene);
    simulation::adopt_particles(p, scene, from);
    return parallel::distribute(scene, std::move(dec), std::move(p), std::nullopt);
  }
  io::Checkpoint local = parallel::read_checkpoint(*dec, from.file, from.carry_gas);
  simulation::adopt_particles(local.particles, scene, from);
  const dem::SystemConfig config = simulation::make_system_config(scene);
  auto halo = std::make_shared<parallel::MpiHalo>(dec, config.box);
  dem::System system(config, std::move(local.particles), halo);
  system.seed_history(local.history_id_a, local.history_id_b, local.history_displacement);
  std::optional<gas::GasState> gas;
  if (from.carry_gas) gas = simulation::started_gas(local);
  return parallel::assemble(scene, std::move(dec), std::move(halo), std::move(system), std::move(gas));
}

// The run's parts on this process: new from the scene or from another run's state
// (--start-from), or (--resume) from the checkpoint in dir: bit for bit (exact) when it holds
// the exact state of as many processes (the writing run's grid and planes), else through a
// rebuild on this run's even planes (round-off).
parallel::DistributedSimulation open_parts(const scene::Scene& scene, const RunOptions& options,
                                           const std::filesystem::path& dir, MPI_Comm comm, bool& exact) {
  exact = false;
  if (!options.resume && !options.start_from.empty())
    return start_parts(scene, simulation::resolve_start_from(scene, options.start_from), comm);
  if (!options.resume) return parallel::distribute(scene, comm);
  if (std::optional<parallel::ExactResume> r = parallel::resume_exact(scene, comm, io::checkpoint_path(dir))) {
    exact = true;
    // The writing run checked its balance right after a snapshot's checkpoint (and may have
    // moved its planes, continuing from this file): so does the resumed run.
    if (r->snapshot && options.balance) (void)parallel::rebalance(scene, r->parts, io::checkpoint_path(dir));
    return std::move(r->parts);
  }
  auto dec = parallel::decompose(scene, comm);
  const io::Checkpoint local = parallel::read_checkpoint(*dec, io::checkpoint_path(dir));
  const dem::SystemConfig config = simulation::make_system_config(scene);
  auto halo = std::make_shared<parallel::MpiHalo>(dec, config.box);
  dem::System system = parallel::restore_system(config, local, halo);
  return parallel::assemble(scene, std::move(dec), std::move(halo), std::move(system), simulation::gas_state(local));
}

// The message of a divergence every process stopped at (dem::System::diverged_together, the
// gas CFL): the lowest-ranked process's own, not a DivergedElsewhereError.
std::string diverged_message(const dem::DivergedError& e, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int mine = dynamic_cast<const dem::DivergedElsewhereError*>(&e) ? size : rank_of(comm);
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return e.what();
  return broadcast(rank_of(comm) == first ? e.what() : "", comm, first) + " (process " + std::to_string(first) + ")";
}

// A failure on this process alone inside a step (the others may wait in a collective call,
// so only MPI_Abort stops them): this process writes summary.json itself, status "failed"
// with its message and the resume point, from what every process already agreed on (the
// start of the summary, the last checkpoint), then aborts every process with kExitFailed.
[[noreturn]] void abort_run(MPI_Comm comm, const std::string& what, nlohmann::json summary,
                            const std::filesystem::path& dir, const LastCheckpoint& last) {
  const int rank = rank_of(comm);
  int size = 1;
  MPI_Comm_size(comm, &size);
  summary["status"] = "failed";
  summary["error"] = "process " + std::to_string(rank) + ": " + what + " (every process was stopped)";
  summary["processes"] = size;
  summary["outputs"] = {{"paraview", (dir / "particles.pvd").string()},
                        {"hdf5", (dir / "hdf5").string()},
                        {"checkpoint", last.exists ? io::checkpoint_path(dir).string() : ""}};
  if (last.exists) summary["checkpoint"] = {{"time_s", last.time}, {"step", last.step}};
  // A failure of every process at once (a collective write error) has each write it: through
  // a temporary of its own, renamed onto summary.json, so the file is always one whole summary.
  const std::filesystem::path tmp = dir / ("summary.json." + std::to_string(rank) + ".tmp");
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary);
    out << summary.dump(2) << "\n";
    if (!out) ec = std::make_error_code(std::errc::io_error);
  }
  if (!ec) std::filesystem::rename(tmp, dir / "summary.json", ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    std::cerr << "cgcm: summary.json not written\n";
  }
  std::cerr << "cgcm: error (process " << rank << "): " << what
            << "; every process stops; the last checkpoint written resumes the run with --resume\n";
  MPI_Abort(comm, kExitFailed);
  std::abort();
}

// summary["traffic"]: messages and bytes each process sent per DEM step (DEM halo) and per gas
// step (gas cells' halos), mean and largest over the processes (the inputs of
// bench/mpi/coupled_model.py), and the particles that changed process.
void traffic(nlohmann::json& summary, const DistributedRecorder& rec, const dem::Halo& halo, std::uint64_t steps,
             std::size_t gas_steps) {
  const double ranks = halo.sum_over_ranks(1.0);
  auto entry = [&](double local, double per) {
    const double n = per > 0.0 ? per : 1.0;
    return nlohmann::json{{"mean", halo.sum_over_ranks(local) / ranks / n}, {"max", halo.max_over_ranks(local) / n}};
  };
  const parallel::HaloTraffic d = rec.dem_traffic();
  const auto s = static_cast<double>(steps), g = static_cast<double>(gas_steps);
  summary["traffic"]["dem_halo_per_step"] = {{"messages", entry(static_cast<double>(d.messages), s)},
                                             {"bytes", entry(static_cast<double>(d.bytes), s)}};
  summary["traffic"]["migrated_particles"] = halo.sum_over_ranks(static_cast<double>(d.migrated));
  if (gas_steps == 0) return;
  for (int layers : {1, 2}) {
    const parallel::CellHaloTraffic c = rec.cell_traffic(layers);
    summary["traffic"][layers == 1 ? "gas_cells_per_gas_step" : "mapping_cells_per_gas_step"] = {
        {"messages", entry(static_cast<double>(c.messages), g)}, {"bytes", entry(static_cast<double>(c.bytes), g)}};
  }
}

}  // namespace

nlohmann::json run_scene_distributed(const scene::Scene& scene, const RunOptions& options, MPI_Comm comm) {
  const std::filesystem::path dir =
      options.out_dir.empty() ? std::filesystem::path("runs") / scene.name : options.out_dir;
  const bool root = rank_of(comm) == 0;

  // 1. open: the identity (checked on rank 0, before anything is written), then the parts
  io::RunInfo info;
  on_rank0(comm, [&] { info = simulation::run_identity(scene, {dir, options.force, options.resume, options.start_from}); });
  info.run_id = broadcast(info.run_id, comm);
  info.scene_text = broadcast(info.scene_text, comm);
  info.scene_hash = broadcast(info.scene_hash, comm);
  info.started_from = broadcast(info.started_from, comm);
  bool exact = false;
  parallel::DistributedSimulation parts = open_parts(scene, options, dir, comm, exact);
  simulation::Simulation& sim = *parts.simulation;
  nlohmann::json summary = summary_start(scene, sim, info, options.resume);
  if (options.resume) summary["resumed_at"]["exact"] = exact;
  summary["warnings"] = nlohmann::json::array();
  if (root) {
    for (const std::string& d : scene.deprecations) std::cerr << "cgcm: note: " << d << "\n";
    for (const auto& w : summary["warnings"]) std::cerr << "cgcm: warning: " << w.get<std::string>() << "\n";
  }
  for (const std::string& d : scene.deprecations) summary["warnings"].push_back(d);
  if (!info.started_from.empty()) summary["started_from"] = nlohmann::json::parse(info.started_from);

  // 2. step, writing as it goes
  InterruptGuard guard;
  on_rank0(comm, [&] {
    if (options.force && !options.resume) io::remove_previous_run(dir);
    std::filesystem::create_directories(dir / "hdf5");
    write_scene_files(dir, scene);
  });
  DistributedRecorder rec(scene, parts, info, dir, options.force, options.balance);
  if (options.resume) rec.resumed_at(sim.dem().time());
  const auto stop = [&] { return parts.halo->max_over_ranks(interrupted() ? 1.0 : 0.0) > 0.0; };
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t step_start = sim.dem().steps();
  std::string status, error;
  try {
    const BoxMeter meter{[&](const std::vector<dem::PairForce>& pairs) {
                           return parallel::shear_record(comm, parts.simulation->dem(), pairs).shear_stress;
                         },
                         [&] {
                           double mine = dem::particle_mass(parts.simulation->dem().particles()), all = 0.0;
                           MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, comm);
                           return all;
                         }};
    status = step_loop(scene, sim, rec, summary, options, stop, meter);
    rec.checkpoint(true);
  } catch (const dem::DivergedError& e) {  // on every process at the same step: no checkpoint of this state
    status = "diverged";
    error = diverged_message(e, comm);
  } catch (const std::exception& e) {
    abort_run(comm, e.what(), summary, dir, rec.last());
  }
  const double wall = parts.halo->max_over_ranks(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count());

  // 3. finish: summary.json (rank 0), written last
  summary["status"] = status;
  if (!error.empty()) summary["error"] = error;
  summary["snapshots"] = rec.snapshots();
  summary_finish(summary, sim, dir, rec.last(), wall, sim.dem().steps() - step_start);
  summary["output_s"] = parts.halo->max_over_ranks(rec.output_seconds());
  traffic(summary, rec, *parts.halo, sim.dem().steps() - step_start,
          sim.gas_driver() ? sim.gas_driver()->cost().gas_steps : 0);
  on_rank0(comm, [&] { io::write_text(dir / "summary.json", summary.dump(2) + "\n"); });
  return summary;
}

}  // namespace cgcm::app
