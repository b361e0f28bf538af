#include "reproduce/ode/check_output.hpp"

#include <chrono>
#include <cstdlib>

namespace cgcm::ode_checks {

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

void gnuplot(const fs::path& dir, const std::string& name, const std::string& script) {
  const fs::path gp = dir / (name + ".gp");
  {
    auto f = fmt::output_file(gp.string());
    f.print("set datafile separator ','\nset terminal pngcairo size 900,650 noenhanced\nset output '{}'\n",
            (dir / (name + ".png")).string());
    f.print("{}\n", script);
  }
  const std::string cmd = "gnuplot '" + gp.string() + "'";
  if (std::system(cmd.c_str()) != 0) fmt::print("  gnuplot failed on {}\n", gp.string());
  else fmt::print("  wrote {}\n", (dir / (name + ".png")).string());
}

double timed(const std::function<void()>& f, double min_s) {
  using C = std::chrono::steady_clock;
  const auto t0 = C::now();
  int n = 0;
  double el = 0.0;
  do {
    f();
    ++n;
    el = std::chrono::duration<double>(C::now() - t0).count();
  } while (el < min_s && n < 10000);
  return el / n;
}

}  // namespace cgcm::ode_checks
