#include "app/toml_fields.hpp"

#include <algorithm>
#include <cstdio>

#include "app/toml_document.hpp"

namespace ts {

std::string tomlNumberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Error TomlFields::error(const std::string& key, const std::string& why) const {
  // Keys, names and values quoted from the file may hold control characters.
  return makeError(escapeControls(where_ + key + ": " + why));
}

Status TomlFields::onlyKnownKeys(const std::set<std::string>& known) const {
  for (auto&& [k, v] : table_) {
    (void)v;
    if (!known.count(std::string(k.str()))) return error(std::string(k.str()), "unknown key");
  }
  return {};
}

Result<double> TomlFields::number(const std::string& key, double lo, double hi,
                                  std::optional<double> fallback) const {
  const toml::node* n = table_.get(key);
  if (!n) {
    if (fallback) return *fallback;
    return error(key, "missing");
  }
  if (!n->is_number()) return error(key, "expected a number");
  const double v = *n->value<double>();
  if (!(v >= lo && v <= hi)) {
    return error(key, "value " + tomlNumberText(v) + " out of range [" + tomlNumberText(lo) + ", " +
                          tomlNumberText(hi) + "]");
  }
  return v;
}

Result<std::int64_t> TomlFields::integer(const std::string& key, std::int64_t lo, std::int64_t hi,
                                         std::optional<std::int64_t> fallback) const {
  const toml::node* n = table_.get(key);
  if (!n) {
    if (fallback) return *fallback;
    return error(key, "missing");
  }
  if (!n->is_integer()) return error(key, "expected an integer");
  const std::int64_t v = *n->value<std::int64_t>();
  if (v < lo || v > hi) {
    return error(key, "value " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "]");
  }
  return v;
}

Result<bool> TomlFields::boolean(const std::string& key, bool fallback) const {
  const toml::node* n = table_.get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) return error(key, "expected true or false");
  return *n->value<bool>();
}

Result<std::string> TomlFields::name(const std::string& key) const {
  const toml::node* n = table_.get(key);
  if (!n) return error(key, "missing");
  if (!n->is_string() || n->value<std::string>()->empty()) return error(key, "expected a non-empty string");
  std::string text = *n->value<std::string>();
  // A name is one line of a CSV column, a log line and an overlay label.
  if (std::any_of(text.begin(), text.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
    return error(key, "'" + text + "' holds a control character (a name is one line of text)");
  return text;
}

}  // namespace ts
