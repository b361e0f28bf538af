#pragma once
// Identity of a run, stamped into every file it writes: the run id decides whether an
// existing file may be replaced (a run may rewrite its own files, e.g. on --resume, but
// not another run's), the scene text and hash say how the data were made.
#include <cstdint>
#include <string>
#include <string_view>

namespace cgcm::io {

struct RunInfo {
  std::string run_id;      // unique per run (make_run_id()); kept across --resume
  std::string scene_text;  // the scene as run (cgcm run: the effective scene, overrides applied)
  std::string scene_hash;  // caller's hash of scene_text (hash_text() if it has none)
  // cgcm run --start-from: the run this one began from, its time and step and the changed
  // scene keys, as JSON (summary.json "started_from"); empty for a run from its own start
  std::string started_from{};
};

// cgcm's version (CMake project version), e.g. "0.1.0".
[[nodiscard]] std::string cgcm_version();

// A new run id: UTC time stamp + 64 random bits, e.g. "20261213T130501Z-9f3c0a1b2c3d4e5f".
[[nodiscard]] std::string make_run_id();

// FNV-1a 64-bit hash of a text as 16 lower-case hex digits (stable across platforms).
[[nodiscard]] std::string hash_text(std::string_view text);

}  // namespace cgcm::io
