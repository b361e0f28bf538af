#pragma once
// Strict, typed reading of one TOML table of a scene: every key is read through this
// class, which records it, so finish() can report any key that was not read as unknown
// (with a "did you mean" suggestion). Errors carry file:line of the offending value.

#include <array>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <toml.hpp>
#include <utility>
#include <vector>

namespace cgcm::scene {

struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  [[nodiscard]] bool contains(double v) const noexcept {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  [[nodiscard]] std::string describe() const;
  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
};

// Throws SceneError (file:line) for a binary integer literal of more than 62 digits: toml11
// 3.7 reads those with a signed overflow (undefined behaviour), so they must not reach it.
void refuse_literals_toml11_misreads(const std::string& text, const std::string& file_name);

class TableReader {
 public:
  // `value` must be a table; `path` is its dotted name ("" for the top level).
  TableReader(const toml::value& value, std::string path);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key, double fallback, Range range);
  [[nodiscard]] double required_number(std::string_view key, Range range);
  [[nodiscard]] long long integer(std::string_view key, long long fallback, long long lo, long long hi);
  [[nodiscard]] bool boolean(std::string_view key, bool fallback);
  [[nodiscard]] std::string string(std::string_view key, std::string fallback);
  // One of `allowed`; returns its index.
  [[nodiscard]] std::size_t choice(std::string_view key, std::size_t fallback,
                                   std::initializer_list<std::string_view> allowed);
  [[nodiscard]] std::array<double, 3> triple(std::string_view key, std::array<double, 3> fallback, Range range);
  [[nodiscard]] std::array<bool, 3> bool_triple(std::string_view key, std::array<bool, 3> fallback);
  // A sub-table; std::nullopt when absent. Error if the key holds something else.
  [[nodiscard]] std::optional<TableReader> table(std::string_view key);

  // Throws SceneError for every key present but never read.
  void finish() const;

  // "file:line: [path] key" for messages about a value that was read fine but is
  // inconsistent with another one.
  [[nodiscard]] std::string where(std::string_view key) const;
  [[nodiscard]] const std::string& path() const noexcept { return path_; }

 private:
  [[nodiscard]] const toml::value& get(std::string_view key) const;
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // A number (float or integer) as double; fails with `not_a_number` for any other type
  // and for a literal beyond the range toml11 reads without noticing.
  [[nodiscard]] double numeric(std::string_view key, const toml::value& v, const std::string& not_a_number) const;

  const toml::value* value_;
  std::string path_;
  mutable std::vector<std::string> read_;  // keys present and read
  std::vector<std::string> known_;         // every key asked for (present or not)
};

}  // namespace cgcm::scene
