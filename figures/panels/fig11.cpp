// Figure 11: snapshots on the mid-x (y-z) plane, <phi> = 0.3, Fr_p = 65 (errata #17): (a) phi,
// non-cohesive; (b) phi, Bo* = 960; (c) T, Bo* = 960. cgcm-analyze .vti fields rendered by
// figures/render_snapshot.py --fields.
#include "figures/panels/figures.hpp"
#include "figures/panels/helpers.hpp"

namespace cgcm::figures {

FigureResult figure_11(const Context& ctx) {
  FigureResult res;
  struct Item {
    const char* id;
    double bo;
    const char* array;
    const char* what;
  };
  const Item items[] = {{"fig11a", 0.0, "phi", "Fig. 11(a): phi, non-cohesive"},
                        {"fig11b", 960.0, "phi", "Fig. 11(b): phi, Bo* = 960"},
                        {"fig11c", 960.0, "T", "Fig. 11(c): granular temperature, Bo* = 960"}};
  for (const Item& it : items) {
    const Selector s = cohesive(it.bo);
    const auto runs = ctx.select(s);
    const fs::path dir = runs.empty() ? fs::path{} : fields_dir(*runs.front());
    if (dir.empty()) {
      res.skipped.push_back(skipped_msg(it.id, s, " and its cgcm-analyze .vti fields (fields/run*/fields.pvd)"));
      continue;
    }
    Panel p;
    p.id = it.id;
    p.title = it.what;
    p.render = Panel::Render{dir, it.array, true, std::string(it.what) + "; run " + runs.front()->name};
    res.panels.push_back(p);
  }
  return res;
}

}  // namespace cgcm::figures
