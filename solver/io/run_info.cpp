#include "solver/io/run_info.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>

#ifndef CGCM_VERSION
#error "CGCM_VERSION must be defined by the build (solver/io/CMakeLists.txt)"
#endif

namespace cgcm::io {

std::string cgcm_version() { return CGCM_VERSION; }

std::string make_run_id() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &utc);
  std::random_device rd;
  const std::uint64_t r = (std::uint64_t{rd()} << 32) ^ std::uint64_t{rd()};
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(r));
  return std::string(stamp) + "-" + hex;
}

std::string hash_text(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace cgcm::io
