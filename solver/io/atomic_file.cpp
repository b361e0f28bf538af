#include "solver/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "solver/io/error.hpp"

namespace cgcm::io {

namespace fs = std::filesystem;

fs::path temp_path(const fs::path& final) {
  fs::path t = final;
  t += ".tmp";
  return t;
}

void fsync_path(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(p, "", std::string("cannot open for fsync: ") + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // EINVAL: the file system does not support fsync on this kind of file (e.g. a directory)
  if (rc != 0 && err != EINVAL) throw IoError(p, "", std::string("fsync failed: ") + std::strerror(err));
}

void commit_file(const fs::path& tmp, const fs::path& final, bool durable) {
  if (durable) fsync_path(tmp);
  std::error_code ec;
  fs::rename(tmp, final, ec);
  if (ec) throw IoError(final, "", "cannot rename " + tmp.string() + " onto it: " + ec.message());
  if (durable) {
    const fs::path dir = final.has_parent_path() ? final.parent_path() : fs::path(".");
    fsync_path(dir);
  }
}

void write_atomically(const fs::path& final, const std::function<void(const fs::path&)>& write, bool durable) {
  if (final.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(final.parent_path(), ec);
    if (ec) throw IoError(final, "", "cannot create directory " + final.parent_path().string() + ": " + ec.message());
  }
  const fs::path tmp = temp_path(final);
  std::error_code ec;
  fs::remove(tmp, ec);  // a stale temporary of an interrupted write
  try {
    write(tmp);
    commit_file(tmp, final, durable);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

}  // namespace cgcm::io
