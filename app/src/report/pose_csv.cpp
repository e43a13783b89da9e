// truth.csv / track.csv rows for `toolsight compare` (app/report/track_comparison.hpp).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <utility>

#include "app/report/track_comparison.hpp"
#include "core/text_file.hpp"

namespace ts::report {

namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool parseWhole(const std::string& text, std::int64_t& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtoll(text.c_str(), &end, 10);
  return !text.empty() && end == text.c_str() + text.size() && errno == 0;
}

// Positions beyond 1 km are not a camera's: refused, so depth bins stay countable.
constexpr double kMaxPositionMm = 1e6;

bool parsePosition(const std::string& text, double& v) {
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size() && std::isfinite(v) &&
         std::abs(v) <= kMaxPositionMm;
}

// Tool names reach --json, whose strings must be UTF-8 (RFC 8259 §8.1): the
// test is the JSON writer's own, which throws on anything else.
bool isUtf8(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

}  // namespace

Result<std::vector<PoseRow>> parsePoseCsv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) return makeError(name + ": empty (expected a header line)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = splitFields(line);
  const char* const kColumns[] = {"frame", "tool", "visible", "x_mm", "y_mm", "z_mm"};
  std::size_t column[6] = {};
  for (int c = 0; c < 6; ++c) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != kColumns[c]) ++i;
    if (i == header.size()) return makeError(name + ":1: no column '" + kColumns[c] + "'");
    column[c] = i;
  }
  std::vector<PoseRow> rows;
  std::map<std::pair<std::int64_t, std::string>, int> seen;  // (frame, tool) -> line
  for (int lineNo = 2; std::getline(in, line); ++lineNo) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = splitFields(line);
    const std::string where = name + ":" + std::to_string(lineNo) + ": ";
    if (f.size() != header.size())
      return makeError(where + std::to_string(f.size()) + " fields, the header has " +
                       std::to_string(header.size()));
    PoseRow r;
    if (!parseWhole(f[column[0]], r.frame) || r.frame < 0)
      return makeError(where + "frame '" + f[column[0]] + "' is not a frame index");
    r.tool = f[column[1]];
    if (r.tool.empty()) return makeError(where + "empty tool name");
    if (!isUtf8(r.tool)) return makeError(where + "the tool name is not UTF-8");
    const std::string& visible = f[column[2]];
    if (visible != "0" && visible != "1") return makeError(where + "visible '" + visible + "' is not 0 or 1");
    r.visible = visible == "1";
    const std::string* xyz[3] = {&f[column[3]], &f[column[4]], &f[column[5]]};
    const int given = !xyz[0]->empty() + !xyz[1]->empty() + !xyz[2]->empty();
    if (given != 0 && given != 3) return makeError(where + "x_mm, y_mm, z_mm: give all three or none");
    if (given == 3) {
      double* out[3] = {&r.x, &r.y, &r.z};
      for (int a = 0; a < 3; ++a)
        if (!parsePosition(*xyz[a], *out[a]))
          return makeError(where + kColumns[3 + a] + " '" + *xyz[a] + "' is not a position within 1e6 mm");
      r.hasPosition = true;
    }
    const auto [it, fresh] = seen.emplace(std::pair{r.frame, r.tool}, lineNo);
    if (!fresh)
      return makeError(where + "frame " + std::to_string(r.frame) + " of " + r.tool +
                       " again (first on line " + std::to_string(it->second) + ")");
    rows.push_back(std::move(r));
  }
  return rows;
}

Result<std::vector<PoseRow>> readPoseCsv(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    return makeError(file.string() + ": is a folder, expected a CSV file");
  const auto text = readTextFile(file);
  if (!text) return makeError(file.string() + ": cannot be read");
  return parsePoseCsv(*text, file.string());
}

}  // namespace ts::report
