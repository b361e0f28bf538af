#pragma once
// The .pvd collection index of a time series (ParaView's format; VTK 9.1 has no writer
// for it, so it is written here: a few lines of XML). It is rewritten atomically
// (name.tmp + rename) after every added file, so ParaView can open the series in one
// click at any moment of a run. The run id is kept in an XML comment, which ParaView's
// reader ignores.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace cgcm::io {

class PvdIndex {
 public:
  struct Entry {
    double time = 0.0;  // [s]
    std::string file;   // relative to the .pvd's directory ('/' separators)
    int part = 0;       // piece number (parallel pieces later)
  };

  // The index of run `run_id` at `path`. An existing index of the same run is loaded (a
  // resumed run appends to it); one of another run, or a file that is not a cgcm index,
  // throws IoError unless overwrite_foreign (then the series starts empty). Nothing is
  // written until the first add().
  PvdIndex(std::filesystem::path path, std::string run_id, bool overwrite_foreign = false, bool durable = true);

  // Add (or replace, same file and part) an entry and rewrite the index. `file` may be
  // absolute or relative to the current directory; it is stored relative to the index.
  void add(double time, const std::filesystem::path& file, int part = 0);
  // Forget the entries later than `time` (a run resumed from an earlier checkpoint) and
  // rewrite the index.
  void drop_after(double time);
  // Write the index now (atomically).
  void write() const;

  [[nodiscard]] const std::vector<Entry>& entries() const noexcept { return entries_; }
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& run_id() const noexcept { return run_id_; }
  // Whether `file` (as for add()) is listed.
  [[nodiscard]] bool contains(const std::filesystem::path& file) const;
  // `file` as stored in the index.
  [[nodiscard]] std::string relative(const std::filesystem::path& file) const;

  // Parse an index written by PvdIndex; throws IoError if it cannot be read or parsed.
  struct Parsed {
    std::optional<std::string> run_id;
    std::vector<Entry> entries;
  };
  [[nodiscard]] static Parsed read(const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  std::string run_id_;
  bool durable_ = true;
  std::vector<Entry> entries_;
};

}  // namespace cgcm::io
