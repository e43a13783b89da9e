#pragma once
// Parsing of the project's TOML inputs (tools.toml, motion scripts): one place
// that turns toml++'s syntax errors into "FILE:LINE: description". Shared by
// app/vision and app/sim (target toolsight_toml; fields: app/toml_fields.hpp).
#include <toml++/toml.h>

#include <string>
#include <string_view>

#include "core/result.hpp"

namespace ts {

// Text from a file fit to quote in a one-line message: a line break, tab or
// other control character written as an escape ("\\n", "\\t", "\\x1b").
std::string escapeControls(std::string_view text);

// The document's root table, or "sourceName:LINE: description" for a syntax error.
Result<toml::table> parseTomlDocument(std::string_view text, const std::string& sourceName);

}  // namespace ts
