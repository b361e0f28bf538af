#include "solver/scene/table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "solver/scene/did_you_mean.hpp"
#include "solver/scene/scene_error.hpp"

namespace cgcm::scene {

namespace {

std::string location_of(const toml::value& v) {
  const auto loc = v.location();
  return fmt::format("{}:{}", loc.file_name(), loc.line());
}

std::string type_name(const toml::value& v) {
  switch (v.type()) {
    case toml::value_t::boolean:
      return "a boolean";
    case toml::value_t::integer:
      return "an integer";
    case toml::value_t::floating:
      return "a number";
    case toml::value_t::string:
      return "a string";
    case toml::value_t::array:
      return "an array";
    case toml::value_t::table:
      return "a table";
    default:
      return "a date/time";
  }
}

// The literal of a value as written in the scene ("" when toml11 has no source for it).
std::string literal_of(const toml::value& v) {
  const auto loc = v.location();
  const std::string& line = loc.line_str();
  if (loc.column() < 1 || loc.column() - 1 + loc.region() > line.size()) return {};
  std::string lit = line.substr(loc.column() - 1, loc.region());
  lit.erase(std::remove(lit.begin(), lit.end(), '_'), lit.end());
  return lit;
}

// toml11 3.7 reads an integer beyond 64 bits as INT64_MAX/MIN (decimal, hex, octal) or
// wrapped (binary), and a float beyond DBL_MAX as DBL_MAX, without an error; re-reading the
// literal tells such a value from one that is really there.
bool integer_literal_fits(const toml::value& v) {
  std::string lit = literal_of(v);
  if (lit.empty()) return true;
  std::string sign;
  if (lit[0] == '+' || lit[0] == '-') {
    if (lit[0] == '-') sign = "-";
    lit.erase(0, 1);
  }
  int base = 10;
  if (lit.size() > 2 && lit[0] == '0' && (lit[1] == 'x' || lit[1] == 'o' || lit[1] == 'b')) {
    base = lit[1] == 'x' ? 16 : lit[1] == 'o' ? 8 : 2;
    lit.erase(0, 2);
  }
  const std::string digits = sign + lit;
  long long x = 0;
  const auto r = std::from_chars(digits.data(), digits.data() + digits.size(), x, base);
  return r.ec != std::errc::result_out_of_range;
}

bool float_literal_fits(const toml::value& v, double x) {
  if (std::abs(x) != std::numeric_limits<double>::max()) return true;
  const std::string lit = literal_of(v);
  const char* first = lit.data() + (!lit.empty() && lit[0] == '+' ? 1 : 0);
  double y = 0.0;
  const auto r = std::from_chars(first, lit.data() + lit.size(), y);
  return lit.empty() || r.ec != std::errc::result_out_of_range;
}

}  // namespace

void refuse_literals_toml11_misreads(const std::string& text, const std::string& file_name) {
  std::size_t line = 1;
  for (std::size_t i = 0; i + 1 < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '0' || text[i + 1] != 'b' || (i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) ||
                                                          text[i - 1] == '_' || text[i - 1] == '.')))
      continue;
    std::size_t digits = 0, j = i + 2;
    for (; j < text.size() && (text[j] == '0' || text[j] == '1' || text[j] == '_'); ++j) digits += text[j] != '_';
    if (digits > 62)
      throw SceneError(fmt::format("{}:{}: the binary integer {} has {} digits; at most 62 can be read",
                                   file_name, line, text.substr(i, std::min<std::size_t>(j - i, 24)) + "...", digits));
    i = j - 1;
  }
}

std::string Range::describe() const {
  auto num = [](double x) {
    return std::abs(x) >= 1e300 ? std::string(x < 0 ? "-inf" : "inf") : fmt::format("{:g}", x);
  };
  return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi), hi_open ? ")" : "]");
}

TableReader::TableReader(const toml::value& value, std::string path) : value_(&value), path_(std::move(path)) {
  if (!value.is_table()) throw SceneError(location_of(value) + ": [" + path_ + "] must be a table");
}

bool TableReader::has(std::string_view key) const { return value_->as_table().count(std::string(key)) != 0; }

const toml::value& TableReader::get(std::string_view key) const {
  read_.emplace_back(key);
  return value_->as_table().at(std::string(key));
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  const std::string at = has(key) ? location_of(value_->as_table().at(std::string(key))) : location_of(*value_);
  throw SceneError(fmt::format("{}: [{}] {} {}", at, path_.empty() ? "top level" : path_, key, message));
}

std::string TableReader::where(std::string_view key) const {
  const std::string at = has(key) ? location_of(value_->as_table().at(std::string(key))) : location_of(*value_);
  return fmt::format("{}: [{}] {}", at, path_.empty() ? "top level" : path_, key);
}

double TableReader::number(std::string_view key, double fallback, Range range) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  const double x = numeric(key, v, "must be a number, not " + type_name(v));
  if (!std::isfinite(x)) fail(key, "must be finite");
  if (!range.contains(x)) fail(key, fmt::format("= {:g} is outside the allowed range {}", x, range.describe()));
  return x;
}

double TableReader::numeric(std::string_view key, const toml::value& v, const std::string& not_a_number) const {
  if (v.is_floating()) {
    if (!float_literal_fits(v, v.as_floating())) fail(key, "= " + literal_of(v) + " is beyond the largest double");
    return v.as_floating();
  }
  if (!v.is_integer()) fail(key, not_a_number);
  if (!integer_literal_fits(v)) fail(key, "= " + literal_of(v) + " does not fit a 64-bit integer");
  return static_cast<double>(v.as_integer());
}

double TableReader::required_number(std::string_view key, Range range) {
  if (!has(key)) fail(key, fmt::format("is required (a number in {})", range.describe()));
  return number(key, 0.0, range);
}

long long TableReader::integer(std::string_view key, long long fallback, long long lo, long long hi) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_integer()) fail(key, "must be an integer, not " + type_name(v));
  if (!integer_literal_fits(v)) fail(key, "= " + literal_of(v) + " does not fit a 64-bit integer");
  const long long x = v.as_integer();
  if (x < lo || x > hi) fail(key, fmt::format("= {} is outside the allowed range [{}, {}]", x, lo, hi));
  return x;
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_boolean()) fail(key, "must be true or false, not " + type_name(v));
  return v.as_boolean();
}

std::string TableReader::string(std::string_view key, std::string fallback) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_string()) fail(key, "must be a string, not " + type_name(v));
  return v.as_string().str;
}

std::size_t TableReader::choice(std::string_view key, std::size_t fallback,
                                std::initializer_list<std::string_view> allowed) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const std::string s = string(key, "");
  std::size_t i = 0;
  for (auto a : allowed) {
    if (s == a) return i;
    ++i;
  }
  std::string list;
  for (auto a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
  fail(key, fmt::format("= \"{}\" is not one of the allowed values {}", s, list));
}

std::array<double, 3> TableReader::triple(std::string_view key, std::array<double, 3> fallback, Range range) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_array() || v.as_array().size() != 3) fail(key, "must be an array of 3 numbers, e.g. [40, 40, 160]");
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    out[i] = numeric(key, v.as_array()[i], "must be an array of 3 numbers");
    if (!std::isfinite(out[i]) || !range.contains(out[i]))
      fail(key, fmt::format("component {} = {:g} is outside the allowed range {}", i, out[i], range.describe()));
  }
  return out;
}

std::array<bool, 3> TableReader::bool_triple(std::string_view key, std::array<bool, 3> fallback) {
  known_.emplace_back(key);
  if (!has(key)) return fallback;
  const toml::value& v = get(key);
  if (!v.is_array() || v.as_array().size() != 3) fail(key, "must be an array of 3 booleans");
  std::array<bool, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!v.as_array()[i].is_boolean()) fail(key, "must be an array of 3 booleans");
    out[i] = v.as_array()[i].as_boolean();
  }
  return out;
}

std::optional<TableReader> TableReader::table(std::string_view key) {
  known_.emplace_back(key);
  if (!has(key)) return std::nullopt;
  const toml::value& v = get(key);
  if (!v.is_table()) fail(key, "must be a table ([" + std::string(key) + "]), not " + type_name(v));
  return TableReader(v, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

void TableReader::finish() const {
  for (const auto& [k, v] : value_->as_table()) {
    if (std::find(read_.begin(), read_.end(), k) != read_.end()) continue;
    (void)v;
    // Suggest among the keys this table understands (those it tried to read).
    const std::string near = closest_match(k, known_);
    fail(k, "is not a known key" + (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
  }
}

}  // namespace cgcm::scene
