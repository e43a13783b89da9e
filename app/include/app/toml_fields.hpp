#pragma once
// Reading the fields of one TOML table (tools.toml, motion scripts) with one
// wording for every error: "<where><key>: <why>", where `where` names the
// table ("tools.toml: tool 'grasper': "). Numbers in messages are written in
// their shortest form, as in the file: "value 1.6 out of range [0, 1]".
#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>

#include "core/result.hpp"

namespace ts {

// A number as messages show it (printf %g: 1.6, 0, 1e+06).
std::string tomlNumberText(double v);

class TomlFields {
 public:
  TomlFields(const toml::table& table, std::string where) : table_(table), where_(std::move(where)) {}

  [[nodiscard]] const toml::table& table() const { return table_; }
  [[nodiscard]] const std::string& where() const { return where_; }
  // "<where><key>: <why>".
  [[nodiscard]] Error error(const std::string& key, const std::string& why) const;

  // "KEY: unknown key" for the first key of the table not in `known`.
  [[nodiscard]] Status onlyKnownKeys(const std::set<std::string>& known) const;
  // A number (integer or float) in [lo, hi]. Errors: "missing" (absent and no
  // fallback), "expected a number", "value V out of range [LO, HI]".
  [[nodiscard]] Result<double> number(const std::string& key, double lo, double hi,
                                      std::optional<double> fallback = std::nullopt) const;
  // An integer in [lo, hi]. Errors: "missing" (absent and no fallback),
  // "expected an integer", "value V out of range [LO, HI]".
  [[nodiscard]] Result<std::int64_t> integer(const std::string& key, std::int64_t lo, std::int64_t hi,
                                             std::optional<std::int64_t> fallback = std::nullopt) const;
  // A boolean, `fallback` when absent. Error: "expected true or false".
  [[nodiscard]] Result<bool> boolean(const std::string& key, bool fallback) const;
  // A non-empty string. Errors: "missing", "expected a non-empty string".
  [[nodiscard]] Result<std::string> name(const std::string& key) const;

 private:
  const toml::table& table_;
  std::string where_;
};

}  // namespace ts
