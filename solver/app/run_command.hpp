#pragma once
// `cgcm run SCENE [--out DIR] [--set key=value ...] [--force]`.

namespace CLI {
class App;
}

namespace cgcm::app {

void register_run_command(CLI::App& app);

}  // namespace cgcm::app
