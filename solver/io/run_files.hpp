#pragma once
// The files of a run directory that are not snapshots: whether a directory already holds a
// run, atomic text files (scene.toml, summary.json), and clearing an earlier run (--force).
#include <filesystem>
#include <string>

namespace cgcm::io {

// Does `dir` hold any file cgcm run writes (summary, indices, checkpoint, hdf5/, vtk/, scene)?
[[nodiscard]] bool holds_a_run(const std::filesystem::path& dir);

// `text` into `file` atomically (tmp + rename); throws std::runtime_error naming the file.
void write_text(const std::filesystem::path& file, const std::string& text);

// --force: the files an earlier run left in `dir` (only the names cgcm writes), so that no
// snapshot of the old run survives among the new ones (an analysis pools every
// hdf5/snapshot_*.h5 it finds). Call it once the new run has been set up without error.
void remove_previous_run(const std::filesystem::path& dir);

}  // namespace cgcm::io
