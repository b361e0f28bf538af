// cgcm: the command line of the cgcm research artifact.
#include <CLI/CLI.hpp>
#include <csignal>
#include <exception>
#include <iostream>
#include <string>

#include "solver/app/closures_command.hpp"
#include "solver/app/figures_command.hpp"
#include "solver/app/fit_command.hpp"
#include "solver/app/info_command.hpp"
#include "solver/app/run_command.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) would kill the process with SIGXFSZ mid-write; ignored, the
  // write fails with EFBIG like a full disk, and `cgcm run` reports "failed" and keeps its files.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"cgcm: computationally generated constitutive models (Gu et al., J. Fluid Mech. 2019)"};
  app.require_subcommand(1);
  cgcm::app::register_closures_command(app);
  cgcm::app::register_info_command(app);
  cgcm::app::register_run_command(app);
  cgcm::app::register_figures_command(app);
  cgcm::app::register_fit_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << std::string("cgcm: error: ") + e.what() + "\n";  // one write (see run_command.cpp)
    return cgcm::app::kExitBadInput;
  }
  return 0;
}
