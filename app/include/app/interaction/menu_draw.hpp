#pragma once
// What a menu shows on a frame, as plain data for the viewer to turn into
// gfx::Overlay calls (sector(), arc(), text()). Angles and radii are those of
// Overlay: degrees, 0 = +x (right), 90 = +y (down), startDeg < endDeg drawn
// clockwise on screen; radii in px about `centre`.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "app/interaction/menu_config.hpp"

namespace ts::interaction {

struct SectorDraw {
  double innerR = 0, outerR = 0;  // px
  double startDeg = 0, endDeg = 0;
  Rgba colour;               // the item's configured colour (translucent)
  bool highlighted = false;  // the pointer's tip is in it: draw it stronger / outlined
};

struct LabelDraw {
  std::string text;
  Eigen::Vector2d px{0, 0};  // centre of the text
};

struct ArcDraw {
  double radius = 0;                // px
  double startDeg = 0, endDeg = 0;  // grows from startDeg clockwise with the dwell
};

struct MenuDraw {
  Eigen::Vector2d centre{0, 0};     // FOV centre, px
  std::vector<SectorDraw> sectors;  // ring sectors or gesture regions; empty: nothing shown
  std::vector<LabelDraw> labels;    // one per sector, same order
  std::optional<ArcDraw> progress;  // dwell or cross-hold progress
  std::optional<LabelDraw> status;  // "CT: none", "CT: unavailable" for statusShowS
};

}  // namespace ts::interaction
