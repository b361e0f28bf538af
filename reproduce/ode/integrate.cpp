#include "reproduce/ode/integrate.hpp"

#include <cmath>

#include <cvode/cvode.h>

namespace cgcm::ode {

RunResult run_with_events(Cvode& cv, const std::vector<double>& t_out, const SampleFn& sample,
                          const std::vector<bool>& stop_root) {
  RunResult r;
  for (const double tout : t_out) {
    for (;;) {
      const int flag = cv.advance(tout);
      r.flag = flag;
      if (flag < 0) {
        r.stats = cv.stats();
        return r;
      }
      if (flag != CV_ROOT_RETURN) break;
      Event ev{cv.t(), cv.y(), cv.root_info()};
      bool stop = false;
      for (std::size_t i = 0; i < ev.info.size(); ++i)
        if (ev.info[i] != 0 && i < stop_root.size() && stop_root[i]) stop = true;
      r.events.push_back(ev);
      if (stop) {
        if (sample) sample(ev.t, ev.y);
        r.stopped = true;
        r.stats = cv.stats();
        return r;
      }
      cv.reinit(ev.t, ev.y);
    }
    if (sample) sample(cv.t(), cv.y());
  }
  r.stats = cv.stats();
  return r;
}

std::vector<double> geometric_times(double a, double b, int n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    t[static_cast<std::size_t>(i)] = a * std::pow(b / a, n == 1 ? 1.0 : static_cast<double>(i) / (n - 1));
  return t;
}

}  // namespace cgcm::ode
