#pragma once
// A tracked instrument as declared in tools.toml (docs/TRACKING.md):
//   [[tool]] name, role, hue = [lo, hi] (deg, lo > hi wraps through 0),
//   min_saturation, min_value (0-1), diameter_mm, marker_width_mm.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace ts::vision {

enum class ToolRole { Grasper, Scissors, Other };

struct ToolSpec {
  std::string name;
  ToolRole role = ToolRole::Other;
  double hueLoDeg = 0, hueHiDeg = 0;  // inclusive; lo > hi wraps through 0/360
  double minSaturation = 0.5;
  double minValue = 0.12;
  double diameterMm = 5.0;
  double markerWidthMm = 2.0;

  // The colour test of thesis §2.3.1.2 on hue and saturation (plus a floor on
  // value that rejects near-black). b, g, r in 0-255.
  [[nodiscard]] bool acceptsColour(int b, int g, int r) const;
};

Result<std::vector<ToolSpec>> parseToolSpecs(std::string_view text, const std::string& sourceName);
Result<std::vector<ToolSpec>> loadToolSpecs(const std::filesystem::path& path);
std::string_view roleName(ToolRole role);

}  // namespace ts::vision
