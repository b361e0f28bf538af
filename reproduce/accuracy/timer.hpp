#pragma once
// Wall-clock stopwatch for the cost columns of the sweeps (ratios within one run only:
// the machine is shared and absolute numbers are noisy).
#include <chrono>

namespace cgcm::accuracy {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace cgcm::accuracy
