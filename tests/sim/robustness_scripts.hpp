#pragma once
// Motion-script helpers shared by the simulated robustness tests (tests/sim).
#include <string>
#include <utility>
#include <vector>

#include "app/report/tracking_protocol.hpp"
#include "app/sim/motion_script.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::sim {

namespace tv = ts::vision;

inline camera::CameraModel camera640() { return report::protocolCamera(false); }

// The protocol's blue grasper and a green tool.
inline std::vector<tv::ToolSpec> specs() {
  const tv::ToolSpec blue = report::protocolTool();
  tv::ToolSpec green = blue;
  green.name = "scissors";
  green.role = tv::ToolRole::Scissors;
  green.hueLoDeg = 90;
  green.hueHiDeg = 150;
  return {blue, green};
}

inline Keyframe key(double t, Eigen::Vector3d tip, const Eigen::Vector3d& towardsEntry) {
  Keyframe k;
  k.t = t;
  k.tip = tip;
  k.entry = tip + 120.0 * towardsEntry.normalized();
  return k;
}

inline MotionScript script(double durationS, std::uint32_t seed) {
  MotionScript s;
  s.source = "robustness";
  s.durationS = durationS;
  s.fps = 30;
  s.scene.seed = seed;
  s.scene.jaws = false;  // the tool as the accuracy protocol renders it (docs/SIM.md: jaws)
  return s;
}

inline ToolTrack track(const std::string& name, std::vector<Keyframe> keys) {
  ToolTrack t;
  t.name = name;
  t.keyframes = std::move(keys);
  return t;
}

}  // namespace ts::sim
