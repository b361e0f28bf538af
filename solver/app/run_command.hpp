#pragma once
// `cgcm run SCENE [--out DIR] [--set key=value ...] [--force] [--resume]`.
//
// Exit status (the run's summary.json "status" in brackets):
//   0    the run ended as asked ("finished", or "stopped" by --max-steps)
//   2    nothing was run: a bad scene, option or output directory (the message names it)
//   3    "diverged": the state became non-finite or exploded
//   4    "failed": any other error during the run (a write error, a bad path, no memory)
//   130  "interrupted": Ctrl-C or SIGTERM; the checkpoint resumes it with --resume

namespace CLI {
class App;
}

namespace cgcm::app {

inline constexpr int kExitBadInput = 2;
inline constexpr int kExitDiverged = 3;
inline constexpr int kExitFailed = 4;
inline constexpr int kExitInterrupted = 130;

void register_run_command(CLI::App& app);

}  // namespace cgcm::app
