#include "solver/simulation/gas_checkpoint.hpp"

#include <cstddef>

namespace cgcm::simulation {

io::Checkpoint::Gas gas_checkpoint(const gas::GasState& st) {
  io::Checkpoint::Gas g;
  g.n_cells = st.p.size();
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    g.u.insert(g.u.end(), st.u[k].begin(), st.u[k].end());
    g.eps_face.insert(g.eps_face.end(), st.eps_f[k].begin(), st.eps_f[k].end());
    g.h_prev.insert(g.h_prev.end(), st.h_prev[k].begin(), st.h_prev[k].end());
  }
  g.p = st.p;
  g.eps_cell = st.eps_c;
  g.rho_bar = st.rho_bar;
  g.dt_prev = st.dt_prev;
  g.time = st.time;
  g.steps = st.steps;
  return g;
}

std::optional<gas::GasState> gas_state(const io::Checkpoint& ck) {
  if (!ck.gas) return std::nullopt;
  const io::Checkpoint::Gas& g = *ck.gas;
  const auto n = static_cast<std::ptrdiff_t>(g.n_cells);
  gas::GasState st;
  for (int d = 0; d < 3; ++d) {
    const auto k = static_cast<std::size_t>(d);
    st.u[k].assign(g.u.begin() + d * n, g.u.begin() + (d + 1) * n);
    st.eps_f[k].assign(g.eps_face.begin() + d * n, g.eps_face.begin() + (d + 1) * n);
    st.h_prev[k].assign(g.h_prev.begin() + d * n, g.h_prev.begin() + (d + 1) * n);
  }
  st.p = g.p;
  st.eps_c = g.eps_cell;
  st.rho_bar = g.rho_bar;
  st.dt_prev = g.dt_prev;
  st.time = g.time;
  st.steps = static_cast<std::size_t>(g.steps);
  return st;
}

}  // namespace cgcm::simulation
