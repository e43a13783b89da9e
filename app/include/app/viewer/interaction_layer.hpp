#pragma once
// The viewer's interaction: the menu system (ring or gesture, always on), the
// tool mode (cube or contour: which state machine takes button 1), and what
// they draw. Fed one FrameInput per frame on the display thread, with the
// frame's stamp as the clock; drawn through gfx::Overlay. The scans the menus
// open go to the scan view through ScanNavigator (scan_library.hpp).
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "app/interaction/cube_grab.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/interaction/menu.hpp"
#include "app/interaction/menu_config.hpp"
#include "app/interaction/seed_contour.hpp"
#include "engine/camera.hpp"
#include "engine/overlay.hpp"

namespace ts::viewer {

enum class ToolMode { Cube, Contour };

class InteractionLayer {
 public:
  InteractionLayer(const interaction::MenuConfig& menu, const interaction::FovCircle& fov,
                   interaction::ScanNavigator& scans, const std::string& pointerTool,
                   const gfx::Intrinsics& camera, const interaction::VirtualCube& cube);

  // One frame, in stream order: the events it caused.
  interaction::EventList update(const interaction::FrameInput& input);
  void draw(gfx::Overlay& overlay) const;

  void setMode(ToolMode mode, double tS, interaction::EventList& events);
  [[nodiscard]] ToolMode mode() const { return mode_; }
  // The menu system in use; switching rebuilds the menu (a new ring, nothing held).
  void setMenuMode(interaction::MenuMode mode);
  [[nodiscard]] interaction::MenuMode menuMode() const { return menuConfig_.mode; }
  // The box the volume is drawn in: the cube (it carries the scan).
  [[nodiscard]] const interaction::VirtualCube& cube() const { return cube_.cube(); }
  interaction::EventList setCube(const interaction::VirtualCube& cube, double tS) {
    return cube_.setCube(cube, tS);
  }
  // Back to the start: the given cube, no seeds, no contour.
  interaction::EventList reset(const interaction::VirtualCube& cube, double tS);
  [[nodiscard]] const interaction::SeedContour& contour() const { return contour_; }

 private:
  interaction::MenuConfig menuConfig_;
  interaction::FovCircle fov_;
  interaction::ScanNavigator& scans_;
  gfx::Intrinsics camera_;
  std::unique_ptr<interaction::Menu> menu_;
  interaction::CubeGrab cube_;
  interaction::SeedContour contour_;
  ToolMode mode_ = ToolMode::Cube;
};

}  // namespace ts::viewer
