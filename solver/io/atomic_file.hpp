#pragma once
// Never lose what is written: every file goes to `name.tmp` first and is renamed onto
// `name` only once it is complete (and, with `durable`, flushed to disk together with its
// directory entry). A crash or an exception leaves the previous `name` untouched.
#include <filesystem>
#include <functional>

namespace cgcm::io {

// `final` with ".tmp" appended (same directory, so the rename is atomic).
[[nodiscard]] std::filesystem::path temp_path(const std::filesystem::path& final);

// fsync a file (or directory); throws IoError on failure.
void fsync_path(const std::filesystem::path& p);

// Rename a complete `tmp` onto `final` (atomic on POSIX); with `durable`, fsync the file
// before and the directory after the rename.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& final, bool durable);

// Create the parent directory, call write(tmp) and commit; on any exception the temporary
// is removed and the exception propagates. `final` is never left half-written.
void write_atomically(const std::filesystem::path& final, const std::function<void(const std::filesystem::path&)>& write,
                      bool durable = true);

}  // namespace cgcm::io
