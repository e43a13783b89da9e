#include "app/interaction/menu.hpp"

#include "app/interaction/gesture_mode.hpp"
#include "app/interaction/ring_menu.hpp"

namespace ts::interaction {

std::unique_ptr<Menu> makeMenu(const MenuConfig& config, const FovCircle& fov, ScanNavigator& navigator) {
  if (config.mode == MenuMode::Gesture) return std::make_unique<GestureMode>(config, fov, navigator);
  return std::make_unique<RingMenu>(config, fov, navigator);
}

SectorDwellParams sectorDwellParams(const MenuConfig& config) {
  return SectorDwellParams{config.hysteresisDeg, config.hysteresisPx, config.lostTimeoutS};
}

const ToolSample* pointerSample(const FrameInput& input, const MenuConfig& config) {
  return config.pointerTool.empty() ? input.toolWithRole(config.pointerRole) : input.tool(config.pointerTool);
}

std::optional<Eigen::Vector2d> pointerTip(const FrameInput& input, const MenuConfig& config) {
  const ToolSample* pointer = pointerSample(input, config);
  if (!pointer || !pointer->trusted) return std::nullopt;
  return pointer->tipPx;
}

}  // namespace ts::interaction
