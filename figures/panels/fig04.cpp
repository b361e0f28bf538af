// Figure 4: snapshots of (a) T, (b) div u_s, (c) the solid velocity, non-cohesive Fr_p = 65
// (errata #17), <phi> = 0.1: mid-x slices of the cgcm-analyze .vti fields of the run
// (DIR/fields/run*/fields.pvd), rendered by figures/render_snapshot.py --fields.
// render_snapshot.py colours a vector by its magnitude: (c) shows |u_s|, not u_s,z, and the
// phi = 0.3 iso-contour is not drawn.
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_04(const Context& ctx) {
  FigureResult res;
  const Selector s = non_cohesive(65.0, 0.1);
  const auto runs = ctx.select(s);
  const fs::path dir = runs.empty() ? fs::path{} : fields_dir(*runs.front());
  if (dir.empty()) {
    res.skipped.push_back(skipped_msg("fig04", s, " and its cgcm-analyze .vti fields (fields/run*/fields.pvd)"));
    return res;
  }
  const char* arrays[] = {"T", "div_u_s", "u_s"};
  const char* what[] = {"Fig. 4(a): granular temperature T on the mid-x plane", "Fig. 4(b): div u_s on the mid-x plane",
                        "Fig. 4(c): |u_s| on the mid-x plane (the paper: vertical u_s with the phi = 0.3 contour)"};
  const char* ids[] = {"fig04a", "fig04b", "fig04c"};
  for (int k = 0; k < 3; ++k) {
    Panel p;
    p.id = ids[k];
    p.title = what[k];
    p.render = Panel::Render{dir, arrays[k], true, std::string(what[k]) + "; run " + runs.front()->name};
    res.panels.push_back(p);
  }
  res.notes.push_back("fig04c: render_snapshot.py colours vectors by magnitude: |u_s| instead of u_s,z; no phi contour");
  return res;
}

}  // namespace cgcm::figures
