#pragma once
// Drives a CubeGrab frame by frame (25 fps, fake clock) with the pointer tool's
// tip and the switch: the cube tests' and the volume-in-cube test's hand.
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "app/interaction/cube_grab.hpp"

namespace ts::interaction::testing {

struct CubeDriver {
  static constexpr double kFrameS = 0.04;
  CubeGrab grab;
  std::int64_t frame = 0;

  explicit CubeDriver(const PinholeProjection& projection, const VirtualCube& cube = {})
      : grab("pointer", projection, {}, cube) {}

  EventList step(const std::optional<Eigen::Vector3d>& tipMm, bool button1, bool trusted = true,
                 bool linkOk = true) {
    FrameInput in;
    in.frameIndex = ++frame;
    in.tS = static_cast<double>(frame) * kFrameS;
    if (tipMm) {
      ToolSample s;
      s.name = "pointer";
      s.role = "other";
      s.trusted = trusted;
      s.tipMm = *tipMm;
      in.tools.push_back(s);
    }
    in.buttons.button1 = button1;
    in.buttons.linkOk = linkOk;
    return grab.update(in);
  }
  // Hover `from`, press there, drag to `to`, keep holding.
  void drag(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    (void)step(from, false);
    (void)step(from, true);
    (void)step(to, true);
  }
};

}  // namespace ts::interaction::testing
