#pragma once
// What the interaction and menu state machines see of one video frame: the
// frame's stream time (from its capture stamp), each tool's tip as the tracker
// measured it on that frame, and the handle switch. The viewer fills it from
// vision::ToolState and the switch source; tests fill it by hand. No Vulkan,
// no tracker: the state machines are testable with a fake clock.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace ts::interaction {

// Frame stamps are doubles of seconds; a duration of exactly 1.0 s measured as
// 0.99999999 after summing frame periods must still count (dwells, holds, gaps).
inline constexpr double kTimeEpsilonS = 1e-6;

struct ToolSample {
  std::string name;                  // tools.toml name
  std::string role;                  // tools.toml role: "grasper", "scissors" or "other"
  bool trusted = false;              // visible and confident on this frame; false: no grab, no dwell
  Eigen::Vector2d tipPx{0, 0};       // tip in the (distorted) image, px
  Eigen::Vector3d tipMm{0, 0, 0};    // tip in the camera frame, mm
  Eigen::Vector2d shaftDirPx{0, 0};  // unit image direction from the tip towards the entry; zero when unknown
  double shaftPxPerMm = 0;  // image length of 1 mm of shaft along shaftDirPx at the tip; 0 when unknown
};

struct SwitchState {
  bool button1 = false;
  bool button2 = false;
  bool linkOk = true;  // false while the radio link is lost (buttons then read released)
};

struct FrameInput {
  double tS = 0;  // stream time of the frame, s
  std::int64_t frameIndex = 0;
  std::vector<ToolSample> tools;
  SwitchState buttons;

  // The first tool with this name, or nullptr.
  [[nodiscard]] const ToolSample* tool(const std::string& toolName) const {
    for (const ToolSample& t : tools)
      if (t.name == toolName) return &t;
    return nullptr;
  }
  // The first tool with this role, or nullptr.
  [[nodiscard]] const ToolSample* toolWithRole(const std::string& toolRole) const {
    for (const ToolSample& t : tools)
      if (t.role == toolRole) return &t;
    return nullptr;
  }
};

}  // namespace ts::interaction
