#pragma once
// What cgcm-ode-checks writes (README.md): CSV tables with a '# title' line and a header,
// gnuplot PNGs, and the wall time of a repeated integration.
#include <fmt/core.h>
#include <fmt/os.h>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace cgcm::ode_checks {

namespace fs = std::filesystem;

// A CSV with a '# title' line and a header line naming columns and units.
class Csv {
 public:
  Csv(const fs::path& path, const std::string& title, const std::string& header)
      : out_(fmt::output_file(path.string())) {
    out_.print("# {}\n{}\n", title, header);
    fmt::print("  wrote {}\n", path.string());
  }
  template <class... A>
  void row(fmt::format_string<A...> f, A&&... a) {
    out_.print(f, std::forward<A>(a)...);
    out_.print("\n");
  }
  void close() { out_.close(); }  // before gnuplot reads the file

 private:
  fmt::ostream out_;
};

bool have_gnuplot();

// dir/name.gp (pngcairo, comma-separated data, then `script`), run into dir/name.png.
// gnuplot axes of a temperature history T(t), log-log (the cooling and compaction plots).
inline const std::string kTemperatureHistoryAxes =
    "set logscale xy\nset format y '%.0e'\nset format x '1e%L'\nset grid\nset key bottom left\n"
    "set xlabel 't [s]'\nset ylabel 'T [m^2/s^2]'\n";
void gnuplot(const fs::path& dir, const std::string& name, const std::string& script);

// Mean wall time of f() repeated until at least min_s have elapsed.
double timed(const std::function<void()>& f, double min_s = 0.02);

// The relative tolerances of the accuracy-vs-cost tables.
inline const std::vector<double> kRtols = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};

}  // namespace cgcm::ode_checks
