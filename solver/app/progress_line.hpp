#pragma once
// The live progress line of long runs: simulated time, % done, particle-steps/s, ETA.
// Written to stderr with '\r' only when stderr is a terminal (CI logs stay short).

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace cgcm::app {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled = ::isatty(STDERR_FILENO) != 0) : enabled_(enabled) {}

  // Redraws at most every 0.5 s.
  void update(double t, double t_end, double particle_steps) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double frac = t_end > 0.0 ? t / t_end : 1.0;
    const double eta = frac > 0.0 ? wall * (1.0 - frac) / frac : 0.0;
    const auto s = static_cast<long long>(eta);
    std::fputs(fmt::format("\r  t = {:.4g} s  {:5.1f} %  {:.3g} particle-steps/s  ETA {:02d}:{:02d}:{:02d}   ", t,
                           100.0 * frac, wall > 0.0 ? particle_steps / wall : 0.0, s / 3600, (s / 60) % 60, s % 60)
                   .c_str(),
               stderr);
    drawn_ = true;
  }
  void finish() {
    if (enabled_ && drawn_) std::fputs("\n", stderr);
    drawn_ = false;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace cgcm::app
