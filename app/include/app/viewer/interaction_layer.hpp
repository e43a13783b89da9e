#pragma once
// The viewer's interaction: the menu system (ring or gesture, always on), the
// tool mode (cube or contour: which state machine takes button 1), and what
// they draw. Fed one FrameInput per frame on the display thread, with the
// frame's stamp as the clock; drawn through gfx::Overlay. The scans the menus
// open go to the scan view through ScanNavigator (scan_library.hpp).
// A closed contour is refined on the frame it closed on (ContourRefiner, on a
// worker; lock-step waits for it on that frame) and may be attached to the
// cube, which then carries it (CarriedContour, key A).
#include <Eigen/Core>
#include <memory>
#include <optional>

#include "app/interaction/carried_contour.hpp"
#include "app/interaction/contour_refiner.hpp"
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
  static constexpr float kLabelPx = 15.0f;  // text size of the menu, contour and cube labels

  InteractionLayer(const interaction::MenuConfig& menu, const interaction::FovCircle& fov,
                   interaction::ScanNavigator& scans, const std::string& pointerTool,
                   const gfx::Intrinsics& camera, const interaction::VirtualCube& cube,
                   const interaction::ContourRefineParams& refine = {});

  // One frame, in stream order: the events it caused. `frame` is the image the
  // input was measured on (8-bit BGR); a contour that closes is refined on it.
  interaction::EventList update(const interaction::FrameInput& input, const cv::Mat& frame);
  // Lock-step: a refinement is waited for on the frame its contour closed on (deterministic);
  // otherwise it is taken on the first frame after it is ready.
  void setWaitForRefinement(bool wait) { waitForRefinement_ = wait; }
  // Key A: attach the closed contour to the cube, or detach it (a refinement in
  // flight is waited for first, so the curve carried is the final one).
  interaction::EventList toggleAttach(double tS);
  void draw(gfx::Overlay& overlay) const;

  void setMode(ToolMode mode, double tS, interaction::EventList& events);
  [[nodiscard]] ToolMode mode() const { return mode_; }
  // The menu system in use; switching rebuilds the menu (a new ring, nothing held).
  void setMenuMode(interaction::MenuMode mode);
  [[nodiscard]] interaction::MenuMode menuMode() const { return menuConfig_.mode; }
  // The box the volume is drawn in: the cube (it carries the scan).
  [[nodiscard]] const interaction::VirtualCube& cube() const { return cube_.cube(); }
  // Replaces the cube (a carried contour keeps its place and is carried by the new box).
  interaction::EventList setCube(const interaction::VirtualCube& cube, double tS);
  // Back to the start: the given cube, no seeds, no contour.
  interaction::EventList reset(const interaction::VirtualCube& cube, double tS);
  [[nodiscard]] const interaction::SeedContour& contour() const { return contour_; }
  [[nodiscard]] const interaction::CarriedContour& carriedContour() const { return carried_; }

 private:
  interaction::MenuConfig menuConfig_;
  interaction::FovCircle fov_;
  interaction::ScanNavigator& scans_;
  gfx::Intrinsics camera_;
  std::unique_ptr<interaction::Menu> menu_;
  interaction::CubeGrab cube_;
  interaction::SeedContour contour_;
  interaction::ContourRefiner refiner_;
  interaction::CarriedContour carried_;
  bool waitForRefinement_ = false;
  ToolMode mode_ = ToolMode::Cube;
};

}  // namespace ts::viewer
