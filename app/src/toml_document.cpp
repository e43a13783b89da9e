#include "app/toml_document.hpp"

#include <sstream>

namespace ts {

Result<toml::table> parseTomlDocument(std::string_view text, const std::string& sourceName) {
  try {
    return toml::parse(text, sourceName);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << sourceName << ":" << e.source().begin.line << ": " << e.description();
    return makeError(os.str());
  }
}

}  // namespace ts
