#include "solver/io/run_files.hpp"

#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <vector>

#include "solver/io/atomic_file.hpp"

namespace cgcm::io {

bool holds_a_run(const std::filesystem::path& dir) {
  for (const char* f : {"summary.json", "particles.pvd", "checkpoint.h5", "hdf5", "vtk", "scene.toml"})
    if (std::filesystem::exists(dir / f)) return true;
  return false;
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  write_atomically(file, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  });
}

void remove_previous_run(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const auto remove_matching = [](const fs::path& d, const std::string& prefix, std::initializer_list<const char*> exts) {
    if (!fs::is_directory(d)) return;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      if (!e.is_regular_file() || !name.starts_with(prefix)) continue;
      for (const char* x : exts)
        if (name.ends_with(x)) doomed.push_back(e.path());
    }
    for (const auto& f : doomed) fs::remove(f);
  };
  remove_matching(dir / "hdf5", "snapshot_", {".h5", ".h5.tmp"});
  remove_matching(dir / "vtk", "", {".vtp", ".vti", ".tmp"});
  for (const char* f : {"particles.pvd", "fields.pvd", "checkpoint.h5", "summary.json"}) fs::remove(dir / f);
}

}  // namespace cgcm::io
