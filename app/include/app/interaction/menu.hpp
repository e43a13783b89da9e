#pragma once
// The interface the viewer drives, whichever menu system is chosen
// (`toolsight view … --menu dwell|switch|gesture`, docs/MENUS.md):
//   auto menu = makeMenu(config, fov, navigator);   // navigator outlives menu
//   per frame: for (Event& e : menu->update(input)) log(e);  overlay(menu->draw());
// The menus are pure state machines on the frame clock FrameInput.tS.
#include <memory>

#include "app/interaction/event.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/interaction/menu_config.hpp"
#include "app/interaction/menu_draw.hpp"
#include "app/interaction/ring_layout.hpp"
#include "app/interaction/scan_navigator.hpp"
#include "app/interaction/sector_dwell.hpp"

namespace ts::interaction {

class Menu {
 public:
  virtual ~Menu() = default;
  // One frame, in stream order: the events it caused.
  virtual EventList update(const FrameInput& input) = 0;
  // What to draw after the last update.
  [[nodiscard]] virtual MenuDraw draw() const = 0;
};

// RingMenu for Dwell and Switch, GestureMode for Gesture.
std::unique_ptr<Menu> makeMenu(const MenuConfig& config, const FovCircle& fov, ScanNavigator& navigator);

// The hysteresis and lost timeout of the config, for SectorDwell.
SectorDwellParams sectorDwellParams(const MenuConfig& config);

// The tool that points: the one named config.pointerTool, else the first with
// config.pointerRole; nullptr when the frame has none.
const ToolSample* pointerSample(const FrameInput& input, const MenuConfig& config);
// Its tip if it is trusted on this frame, else nullopt: other tools never point.
std::optional<Eigen::Vector2d> pointerTip(const FrameInput& input, const MenuConfig& config);

}  // namespace ts::interaction
