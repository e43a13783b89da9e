#include "core/markup_precheck.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "core/text_file.hpp"

namespace ts {
namespace {

// Where the depth limit was first passed: the 1-based line, if it was.
using DepthExceeded = std::optional<std::size_t>;

bool isBlank(char c) { return c == ' ' || c == '\t'; }

// YAML (and JSON, a subset of YAML's flow style). Block levels form a stack of
// indentation columns; a "- " marker at the column of a mapping key is that
// key's child (the compact style `key:\n- item`), everything else at the same
// column is a sibling. Quoted scalars end at their closing quote or at the end
// of the line, as FileStorage reads them.
class YamlDepth {
 public:
  explicit YamlDepth(int maxDepth) : max_(static_cast<std::size_t>(maxDepth)) {}

  DepthExceeded scan(std::string_view text) {
    std::size_t lineNo = 0;
    for (std::size_t start = 0; start <= text.size(); ++lineNo) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      if (!scanLine(text.substr(start, end - start))) return lineNo + 1;
      start = end + 1;
    }
    return std::nullopt;
  }

 private:
  struct BlockLevel {
    std::size_t column;
    bool dash;  // a "- " sequence entry, else a mapping key or scalar
  };

  bool tooDeep() const { return levels_.size() + flow_ > max_; }

  // Closes the levels a node at `column` ends, then opens its own unless it
  // is a flow collection (which the bracket count measures).
  bool push(std::size_t column, bool dash, bool opensLevel = true) {
    while (!levels_.empty() && (levels_.back().column > column ||
                                (levels_.back().column == column && !(dash && !levels_.back().dash))))
      levels_.pop_back();
    if (opensLevel) levels_.push_back({column, dash});
    return !tooDeep();
  }

  // False when the line passes the limit.
  bool scanLine(std::string_view line) {
    std::size_t i = 0;
    if (flow_ == 0) {
      while (i < line.size() && isBlank(line[i])) ++i;
      if (i == line.size() || line[i] == '#' || line[i] == '\r' || (i == 0 && line[i] == '%')) return true;
      while (i < line.size() && line[i] == '-' && (i + 1 == line.size() || isBlank(line[i + 1]))) {
        if (!push(i, true)) return false;
        ++i;
        while (i < line.size() && isBlank(line[i])) ++i;
      }
      if (i < line.size() && line[i] != '#' && !push(i, false, line[i] != '[' && line[i] != '{'))
        return false;
    }
    for (; i < line.size(); ++i) {
      const char c = line[i];
      const bool tokenStart = i == 0 || std::strchr(" \t[{,:", line[i - 1]) != nullptr;
      if ((c == '"' || c == '\'') && tokenStart) {
        i = closingQuote(line, i);
      } else if (c == '#' && (i == 0 || isBlank(line[i - 1]))) {
        return true;
      } else if (c == '[' || c == '{') {
        ++flow_;
        if (tooDeep()) return false;
      } else if ((c == ']' || c == '}') && flow_ > 0) {
        --flow_;
      }
    }
    return true;
  }

  // Index of the quote closing the one at `open` (or the line's last index).
  static std::size_t closingQuote(std::string_view line, std::size_t open) {
    const char q = line[open];
    for (std::size_t i = open + 1; i < line.size(); ++i) {
      if (q == '"' && line[i] == '\\') {
        ++i;
      } else if (line[i] == q) {
        if (q == '\'' && i + 1 < line.size() && line[i + 1] == '\'') {
          ++i;  // '' is an escaped quote inside a single-quoted scalar
          continue;
        }
        return i;
      }
    }
    return line.size();
  }

  std::size_t max_;
  std::size_t flow_ = 0;
  std::vector<BlockLevel> levels_;
};

// XML: elements opened and not yet closed.
DepthExceeded xmlDepth(std::string_view text, int maxDepth) {
  const auto skipPast = [&](std::size_t from, std::string_view end) {
    const std::size_t at = text.find(end, from);
    return at == std::string_view::npos ? text.size() : at + end.size();
  };
  int depth = 0;
  for (std::size_t i = text.find('<'); i < text.size(); i = text.find('<', i)) {
    const char next = i + 1 < text.size() ? text[i + 1] : '\0';
    if (next == '?') {
      i = skipPast(i, "?>");
    } else if (text.substr(i, 4) == "<!--") {
      i = skipPast(i, "-->");
    } else if (next == '!') {
      i = skipPast(i, ">");
    } else if (next == '/') {
      depth = std::max(0, depth - 1);
      i = skipPast(i, ">");
    } else if (std::isalpha(static_cast<unsigned char>(next)) || next == '_' || next == ':') {
      std::size_t j = i + 1;
      for (char quote = '\0'; j < text.size(); ++j) {
        if (quote != '\0') {
          if (text[j] == quote) quote = '\0';
        } else if (text[j] == '"' || text[j] == '\'') {
          quote = text[j];
        } else if (text[j] == '>') {
          break;
        }
      }
      const bool selfClosing = j < text.size() && text[j - 1] == '/';
      if (!selfClosing && ++depth > maxDepth)
        return static_cast<std::size_t>(
                   std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(i), '\n')) +
               1;
      i = j;
    } else {
      ++i;
    }
  }
  return std::nullopt;
}

// OpenCV's YAML reader (a file that starts with "%YAML") loops forever on
// some text after its first document: its document loop skips three
// characters past the end of the top-level collection and then spins on a '-'
// that does not start "---" (opencv persistence_yml.cpp, YAMLParser::parse;
// corpus calibration_yaml/second_document_dash.yml). So a YAML file is one
// document whose top level is a block collection at column 0: then the
// collection ends only at the end of the file. The reason for the first line
// that breaks this, with its 1-based number.
std::optional<std::string> yamlDocumentProblem(std::string_view text) {
  if (text.substr(0, 5) != "%YAML") return std::nullopt;
  const auto blankOrComment = [](std::string_view rest) {
    const std::size_t i = rest.find_first_not_of(" \t\r");
    return i == std::string_view::npos || rest[i] == '#';
  };
  bool marker = false, content = false, ended = false;
  std::size_t lineNo = 1;
  for (std::size_t start = text.find('\n'); start < text.size(); ++lineNo) {
    ++start;
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end;
    const std::string at = "line " + std::to_string(lineNo + 1) + ": ";
    if (blankOrComment(line)) continue;
    if (ended) return at + "text after the YAML document's end marker '...' (one document per file)";
    if (line.substr(0, 3) == "...") {
      ended = true;
      if (!blankOrComment(line.substr(3))) return at + "text after the YAML document's end marker '...'";
      continue;
    }
    if (line.substr(0, 3) == "---") {
      if (marker || content) return at + "a second YAML document ('---'; one document per file)";
      if (!blankOrComment(line.substr(3)))
        return at + "text after the YAML document marker '---' (the top level starts on the next line)";
      marker = true;
      continue;
    }
    if (!content && line[0] == '%' && !marker) continue;  // another directive
    if (!content) {
      if (isBlank(line[0]))
        return at + "the top level of the YAML document is indented (it starts at column 0)";
      if (line[0] == '[' || line[0] == '{')
        return at + "the top level of the YAML document is a flow collection (expected key: value lines)";
      content = true;
    }
  }
  return std::nullopt;
}

std::string sizeReason(std::uintmax_t bytes, const MarkupLimits& limits) {
  return std::to_string(bytes) + " bytes, over the limit of " + std::to_string(limits.maxBytes) +
         " bytes for a YAML, XML or JSON file";
}

}  // namespace

Status precheckMarkupText(std::string_view text, const std::string& name, const MarkupLimits& limits) {
  if (text.size() > limits.maxBytes) return makeError(name + ": " + sizeReason(text.size(), limits));
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    return makeError(name + ": binary data (a NUL byte at offset " + std::to_string(nul) +
                     "), not a YAML, XML or JSON text file");
  if (const auto problem = yamlDocumentProblem(text)) return makeError(name + ": " + *problem);
  DepthExceeded line = YamlDepth(limits.maxDepth).scan(text);
  if (!line) line = xmlDepth(text, limits.maxDepth);
  if (line)
    return makeError(name + ": line " + std::to_string(*line) + ": nested deeper than " +
                     std::to_string(limits.maxDepth) + " levels");
  return {};
}

Status precheckMarkupFile(const std::filesystem::path& path, const MarkupLimits& limits) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(name + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(name + ": not a regular file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return makeError(name + ": cannot be read (" + ec.message() + ")");
  if (bytes > limits.maxBytes) return makeError(name + ": " + sizeReason(bytes, limits));
  const std::optional<std::string> text = readTextFile(path);
  if (!text) return makeError(name + ": cannot be read");
  return precheckMarkupText(*text, name, limits);
}

}  // namespace ts
