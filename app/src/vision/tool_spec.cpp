#include "app/vision/tool_spec.hpp"

#include <algorithm>
#include <set>

#include "app/toml_document.hpp"
#include "app/toml_fields.hpp"
#include "core/text_file.hpp"

namespace ts::vision {

bool ToolSpec::acceptsColour(int b, int g, int r) const {
  const int mx = std::max({b, g, r});
  const int mn = std::min({b, g, r});
  if (mx <= 0) return false;
  if (mx < minValue * 255.0) return false;
  const int delta = mx - mn;
  if (delta < minSaturation * mx) return false;
  if (delta == 0) return false;
  double h;  // degrees, as OpenCV's HSV (float) definition
  if (mx == r)
    h = 60.0 * (g - b) / delta;
  else if (mx == g)
    h = 120.0 + 60.0 * (b - r) / delta;
  else
    h = 240.0 + 60.0 * (r - g) / delta;
  if (h < 0) h += 360.0;
  if (hueLoDeg <= hueHiDeg) return h >= hueLoDeg && h <= hueHiDeg;
  return h >= hueLoDeg || h <= hueHiDeg;
}

std::string_view roleName(ToolRole role) {
  switch (role) {
    case ToolRole::Grasper:
      return "grasper";
    case ToolRole::Scissors:
      return "scissors";
    case ToolRole::Other:
      return "other";
  }
  return "other";
}

Result<std::vector<ToolSpec>> parseToolSpecs(std::string_view text, const std::string& sourceName) {
  auto parsed = parseTomlDocument(text, sourceName);
  if (!parsed) return parsed.error();
  const toml::table& root = *parsed;
  for (auto&& [k, v] : root) {
    (void)v;
    if (k.str() != "tool")
      return makeError(sourceName + ": unknown top-level key '" + escapeControls(k.str()) + "'");
  }
  const toml::array* tools = root["tool"].as_array();
  if (!tools || tools->empty()) return makeError(sourceName + ": tool: no [[tool]] entries");
  static const std::set<std::string> known{
      "name", "role", "hue", "min_saturation", "min_value", "diameter_mm", "marker_width_mm"};
  std::vector<ToolSpec> out;
  int index = 0;
  for (const toml::node& node : *tools) {
    ++index;
    const toml::table* t = node.as_table();
    if (!t) return makeError(sourceName + ": tool #" + std::to_string(index) + ": expected a table");
    ToolSpec s;
    auto name = TomlFields(*t, sourceName + ": tool '#" + std::to_string(index) + "': ").name("name");
    if (!name) return name.error();
    s.name = *name;
    const TomlFields c(*t, sourceName + ": tool '" + s.name + "': ");
    if (auto st = c.onlyKnownKeys(known); !st) return st.error();
    for (const ToolSpec& prev : out) {
      if (prev.name == s.name) return c.error("name", "duplicate tool name");
    }
    const toml::node* roleNode = t->get("role");
    if (!roleNode) return c.error("role", "missing");
    const std::optional<std::string> role = roleNode->value<std::string>();
    if (!roleNode->is_string()) return c.error("role", "expected a string (grasper | scissors | other)");
    if (*role == "grasper")
      s.role = ToolRole::Grasper;
    else if (*role == "scissors")
      s.role = ToolRole::Scissors;
    else if (*role == "other")
      s.role = ToolRole::Other;
    else
      return c.error("role", "'" + *role + "' is not one of grasper | scissors | other");
    const toml::node* hueNode = t->get("hue");
    if (!hueNode) return c.error("hue", "missing");
    const toml::array* hue = hueNode->as_array();
    if (!hue || hue->size() != 2 || !(*hue)[0].is_number() || !(*hue)[1].is_number())
      return c.error("hue", "expected [lo, hi] in degrees");
    s.hueLoDeg = *(*hue)[0].value<double>();
    s.hueHiDeg = *(*hue)[1].value<double>();
    for (double h : {s.hueLoDeg, s.hueHiDeg}) {
      if (!(h >= 0 && h <= 360))
        return c.error("hue", "value " + tomlNumberText(h) + " out of range [0, 360]");
    }
    auto sat = c.number("min_saturation", 0, 1);
    if (!sat) return sat.error();
    s.minSaturation = *sat;
    auto val = c.number("min_value", 0, 1);
    if (!val) return val.error();
    s.minValue = *val;
    auto dia = c.number("diameter_mm", 0.5, 50);
    if (!dia) return dia.error();
    s.diameterMm = *dia;
    auto width = c.number("marker_width_mm", 0.2, 50);
    if (!width) return width.error();
    s.markerWidthMm = *width;
    out.push_back(s);
  }
  if (out.size() > 7) return makeError(sourceName + ": tool: at most 7 tools are supported");
  return out;
}

Result<std::vector<ToolSpec>> loadToolSpecs(const std::filesystem::path& path) {
  const auto text = readTextFile(path);
  if (!text) return makeError(path.string() + ": cannot be read");
  return parseToolSpecs(*text, path.string());
}

}  // namespace ts::vision
