#include "solver/scene/scene_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "solver/scene/scene_error.hpp"
#include "solver/scene/scene_tables.hpp"
#include "solver/scene/scene_writer.hpp"
#include "solver/scene/table_reader.hpp"

namespace cgcm::scene {

namespace {

void apply_override(toml::value& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set " + assignment + ": expected table.key=value, e.g. --set material.d=150e-6");
  const std::string path = assignment.substr(0, eq);
  std::istringstream in("value = " + assignment.substr(eq + 1));
  toml::value parsed;
  try {
    refuse_literals_toml11_misreads(in.str(), "--set " + path);
    parsed = toml::parse(in, "--set " + path);
  } catch (const std::exception& e) {
    throw SceneError("--set " + assignment + ": the value is not valid TOML (strings need quotes: key=\"plain\")\n" +
                     e.what());
  }
  toml::value* node = &root;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw SceneError("--set " + assignment + ": empty key in '" + path + "'");
    if (dot == std::string::npos) {
      node->as_table()[key] = parsed.as_table().at("value");
      return;
    }
    auto& table = node->as_table();
    if (table.count(key) == 0) table[key] = toml::table{};
    node = &table[key];
    if (!node->is_table()) throw SceneError("--set " + assignment + ": '" + key + "' is not a table");
    start = dot + 1;
  }
}

// The scene's TOML with the --set overrides applied (before any validation).
toml::value parse_toml(const std::string& text, const std::string& file_name, const std::vector<std::string>& overrides) {
  toml::value root;
  try {
    std::istringstream in(text);
    refuse_literals_toml11_misreads(text, file_name);
    root = toml::parse(in, file_name);
  } catch (const toml::syntax_error& e) {
    throw SceneError(std::string("scene is not valid TOML:\n") + e.what());
  }
  for (const auto& o : overrides) apply_override(root, o);
  return root;
}

// Scene::text and ::hash: the validated scene written back with every choice the reader
// made from outside the file (the name from the file name, the seed's default, where the
// particle file is) made explicit, so the text runs the same simulation from any folder.
void record_effective_scene(toml::value& root, Scene& s) {
  auto& top = root.as_table();
  top["name"] = s.name;
  top["seed"] = static_cast<toml::integer>(s.seed);
  if (s.initial.kind == InitialKind::file) top["initial"].as_table()["file"] = s.initial.file.string();
  s.text = canonical_scene_text(root);
  s.hash = fnv1a(s.text);
}

}  // namespace

std::uint64_t fnv1a(const std::string& text) noexcept {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

double stokes_time(const Scene& s) noexcept {
  return s.material.rho_p * s.material.d * s.material.d / (18.0 * s.gas.mu_g);
}

std::array<int, 3> gas_cells(const Scene& s, const std::string& where) {
  const std::string at = where.empty() ? s.file.string() + ": [gas] cell_size" : where;
  const double d = s.material.d;
  std::array<double, 3> n{};
  for (std::size_t k = 0; k < 3; ++k) {
    n[k] = s.domain.size[k] / s.gas.cell_size;
    if (std::abs(n[k] - std::round(n[k])) > 1e-9 * n[k] || std::round(n[k]) < 1.0)
      throw SceneError(fmt::format("{} = {:g} d does not divide the box length {:g} d along {} (choose a box length "
                                   "that is a multiple of the cell size)",
                                   at, s.gas.cell_size / d, s.domain.size[k] / d, "xyz"[k]));
    n[k] = std::round(n[k]);
  }
  // the limits of gas::Grid (int per axis, 32-bit cell index)
  const double cells = n[0] * n[1] * n[2];
  if (cells > 4294967295.0)
    throw SceneError(fmt::format("{}: the gas grid would have {:.3g} cells, more than the 2^32 - 1 it can index", at,
                                 cells));
  for (std::size_t k = 0; k < 3; ++k)
    if (n[k] > static_cast<double>(std::numeric_limits<int>::max()))
      throw SceneError(fmt::format("{}: the gas grid would have {:.3g} cells along {}, more than the 2^31 - 1 per axis "
                                   "it can index",
                                   at, n[k], "xyz"[k]));
  return {static_cast<int>(n[0]), static_cast<int>(n[1]), static_cast<int>(n[2])};
}

// The steps, one per table (scene_tables.hpp), in the order of the checks; then what
// needs several tables at once, and the effective scene.
Scene parse_scene(const std::string& text, const std::string& file_name, const std::vector<std::string>& overrides) {
  toml::value root = parse_toml(text, file_name, overrides);
  Scene s;
  s.file = file_name;
  s.original_text = text;
  s.overrides = overrides;

  TableReader top(root, "");
  s.name = top.string("name", std::filesystem::path(file_name).stem().string());
  s.seed = static_cast<std::uint64_t>(top.integer("seed", static_cast<long long>(s.seed), 0, (1ll << 62)));
  const TableReader material = detail::read_material(top, s);
  const std::string cell_size_where = detail::read_gas(top, s);
  detail::check_denser_than_gas(material, s);
  const double tau = stokes_time(s);
  detail::read_domain(top, s);
  detail::read_gravity(top, s);
  detail::read_effects(top, s);
  detail::read_initial(top, s);
  detail::read_time_step(top, s);
  detail::read_shear(top, s, tau);
  detail::read_neighbour(top, s);
  detail::read_run(top, s, tau);
  top.finish();

  // the gas grid must tile the periodic box (checked here so `cgcm info` says it too)
  if (s.effects.gas) (void)gas_cells(s, cell_size_where);
  record_effective_scene(root, s);
  return s;
}

Scene parse_recorded_scene(const std::string& recorded_text, const std::string& file_name) {
  // outputs of older versions: the file followed by "\n# --set <override>" per override
  std::string text = recorded_text;
  std::vector<std::string> overrides;
  const std::string marker = "\n# --set ";
  while (true) {
    const auto pos = text.rfind(marker);
    if (pos == std::string::npos || text.find('\n', pos + 1) != std::string::npos) break;
    overrides.push_back(text.substr(pos + marker.size()));
    text.resize(pos);
  }
  std::reverse(overrides.begin(), overrides.end());
  return parse_scene(text, file_name, overrides);
}

Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(file.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), file.string(), overrides);
}

}  // namespace cgcm::scene
