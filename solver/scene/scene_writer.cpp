#include "solver/scene/scene_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <sstream>
#include <utility>
#include <string_view>
#include <vector>

#include "solver/scene/scene_error.hpp"

namespace cgcm::scene {

namespace {

// The tables in the order parse_scene reads them; any other table follows, sorted.
constexpr std::array<std::string_view, 8> kTableOrder = {"material", "gas",       "domain", "gravity",
                                                         "effects",  "initial",   "time_step", "run"};

bool bare_key(const std::string& k) {
  return !k.empty() && std::all_of(k.begin(), k.end(), [](unsigned char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else out += ch;
    }
  }
  return out + "\"";
}

std::string key_text(const std::string& k) { return bare_key(k) ? k : quoted(k); }

// Shortest decimal that reads back to the same double (fmt's "{}"), kept a TOML float.
std::string float_text(double x) {
  std::string t = fmt::format("{}", x);
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";  // "30" would read back as an integer
  return t;
}

std::string value_text(const toml::value& v, const std::string& where) {
  switch (v.type()) {
    case toml::value_t::boolean: return v.as_boolean() ? "true" : "false";
    case toml::value_t::integer: return std::to_string(v.as_integer());
    case toml::value_t::floating: return float_text(v.as_floating());
    case toml::value_t::string: return quoted(v.as_string().str);
    case toml::value_t::array: {
      std::string t = "[";
      const auto& a = v.as_array();
      for (std::size_t i = 0; i < a.size(); ++i) t += (i ? ", " : "") + value_text(a[i], where);
      return t + "]";
    }
    default:
      throw SceneError(where + ": a value of this type cannot be part of a scene");
  }
}

std::vector<std::string> sorted_keys(const toml::table& t) {
  std::vector<std::string> keys;
  for (const auto& [k, _] : t) keys.push_back(k);
  std::sort(keys.begin(), keys.end());
  return keys;
}

void write_table(std::string& out, const toml::table& t, const std::string& path) {
  for (const auto& k : sorted_keys(t))
    if (!t.at(k).is_table()) out += key_text(k) + " = " + value_text(t.at(k), path + k) + "\n";
  for (const auto& k : sorted_keys(t))
    if (t.at(k).is_table()) {
      const std::string sub = path.empty() ? key_text(k) : path + "." + key_text(k);
      out += "\n[" + sub + "]\n";
      write_table(out, t.at(k).as_table(), sub);
    }
}

void flatten(const toml::table& t, const std::string& prefix, std::map<std::string, std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + k;
    if (v.is_table()) flatten(v.as_table(), key + ".", out);
    else out[key] = value_text(v, key);
  }
}

std::map<std::string, std::string> flat(const std::string& text) {
  std::istringstream in(text);
  const toml::value root = toml::parse(in, "scene");
  std::map<std::string, std::string> out;
  flatten(root.as_table(), "", out);
  return out;
}

}  // namespace

std::vector<std::string> scene_differences(const std::string& a, const std::string& b,
                                           const std::vector<std::string>& ignore) {
  const auto fa = flat(a), fb = flat(b);
  std::map<std::string, std::pair<std::string, std::string>> both;
  for (const auto& [k, v] : fa) both[k] = {v, "(default)"};
  for (const auto& [k, v] : fb) {
    auto it = both.find(k);
    if (it == both.end()) both[k] = {"(default)", v};
    else it->second.second = v;
  }
  std::vector<std::string> out;
  for (const auto& [k, ab] : both) {
    if (ab.first == ab.second) continue;
    if (std::any_of(ignore.begin(), ignore.end(), [&](const std::string& p) { return k.starts_with(p); })) continue;
    out.push_back(k + ": " + ab.first + " -> " + ab.second);
  }
  return out;
}

std::string canonical_scene_text(const toml::value& root) {
  const toml::table& top = root.as_table();
  std::string out;
  toml::table scalars, rest;
  for (const auto& [k, v] : top) (v.is_table() ? rest : scalars)[k] = v;
  write_table(out, scalars, "");
  const auto emit = [&](const std::string& k) {
    out += "\n[" + key_text(k) + "]\n";
    write_table(out, rest.at(k).as_table(), key_text(k));
    rest.erase(k);
  };
  for (const auto name : kTableOrder)
    if (rest.count(std::string(name)) != 0) emit(std::string(name));
  for (const auto& k : sorted_keys(rest)) emit(k);
  return out;
}

}  // namespace cgcm::scene
