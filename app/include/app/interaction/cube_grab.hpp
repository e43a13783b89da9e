#pragma once
// The cube's grab state machine (thesis §3.5.1-3.5.2), fed one FrameInput per
// video frame. The pointer tool (by tools.toml name) hovers a point of the
// cube when its tip is within grabRadiusMm of it in 3D, or within grabRadiusPx
// in the image (both projected through the pinhole); the point's "Here <index>"
// label shows. A rising edge of button 1 while hovering grabs that point;
// holding moves the cube (cube_manipulation.hpp); releasing button 1, losing
// the tool (absent or untrusted for longer than lostTimeoutS; the cube holds
// still meanwhile and never follows an untrusted tip) or losing the switch link
// lets go. The offset
// from the tip to the grabbed point is taken at grab time and every motion is
// computed from the pose at grab time, so nothing jumps on the grab frame.
//
// Events (docs/CUBE.md): cube_grabbed {tool, point, index, motion};
// cube_released {tool, point, index, reason, centre_mm, rotation_wxyz, side_mm,
// axes_mm}, reason "button_released", "tool_lost", "link_lost" or "replaced";
// warning {source: "cube", message}, each message once per grab.
#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>

#include "app/interaction/cube_draw.hpp"
#include "app/interaction/cube_manipulation.hpp"
#include "app/interaction/event.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/interaction/pinhole_projection.hpp"
#include "app/interaction/virtual_cube.hpp"

namespace ts::interaction {

struct CubeGrabParams {
  double grabRadiusMm = 8;   // tip to point, camera frame
  double grabRadiusPx = 20;  // tip to point in the image; used when no point is within grabRadiusMm
  bool edgeHandles = true;   // edge midpoints can be grabbed (linear deformation, fig. 5.6)
  // The pointer absent or untrusted for at most this long keeps the grab (the cube
  // holds still); longer releases it. The menus' dwell uses the same rule and value.
  double lostTimeoutS = 0.1;
  CubeLimits limits;
};

class CubeGrab {
 public:
  CubeGrab(std::string pointerTool, const PinholeProjection& projection, const CubeGrabParams& params = {},
           const VirtualCube& cube = {});

  // One frame: hover, grab, move or release; the events of this frame.
  [[nodiscard]] EventList update(const FrameInput& frame);

  [[nodiscard]] const VirtualCube& cube() const { return cube_; }
  // Replaces the pose (e.g. the box fitted to a newly opened scan); a grab in
  // progress is let go with reason "replaced".
  [[nodiscard]] EventList setCube(const VirtualCube& cube, double tS);

  [[nodiscard]] const std::optional<CubePoint>& hovered() const { return hovered_; }
  [[nodiscard]] std::optional<CubePoint> grabbed() const;
  [[nodiscard]] const std::string& pointerTool() const { return pointerTool_; }
  void setProjection(const PinholeProjection& projection) { projection_ = projection; }

  [[nodiscard]] CubeDraw draw(const CubeDrawParams& params = {}) const;

 private:
  struct Grab {
    CubePoint point;
    VirtualCube atGrab;                    // pose when grabbed: motions are relative to it
    Eigen::Vector3d tipToPoint;            // grabbed point minus tip at grab time, mm
    std::set<std::string> warned;          // warnings already emitted during this grab
    std::optional<double> toolLostSinceS;  // first frame of the current gap in the pointer
  };

  [[nodiscard]] std::optional<CubePoint> pointNear(const ToolSample& tip) const;
  [[nodiscard]] Event released(double tS, const std::string& reason) const;

  std::string pointerTool_;
  PinholeProjection projection_;
  CubeGrabParams params_;
  VirtualCube cube_;
  std::optional<CubePoint> hovered_;
  std::optional<Grab> grab_;
  bool button1Before_ = false;
};

}  // namespace ts::interaction
