#include "app/toml_document.hpp"

#include <sstream>

namespace ts {
std::string escapeControls(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[(static_cast<unsigned char>(c) >> 4) & 0xf];
      out += kHex[static_cast<unsigned char>(c) & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

Result<toml::table> parseTomlDocument(std::string_view text, const std::string& sourceName) {
  try {
    return toml::parse(text, sourceName);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    // toml++ quotes the offending character, which may be a line break.
    os << sourceName << ":" << e.source().begin.line << ": " << escapeControls(e.description());
    return makeError(os.str());
  }
}

}  // namespace ts
