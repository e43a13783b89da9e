#pragma once
// What the tracker says about one tool in one frame (issue 3 §2).
#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace ts::vision {

struct ToolState {
  std::string tool;                       // ToolSpec::name
  int toolIndex = -1;
  bool visible = false;                   // with hysteresis (TrackerConfig)
  bool measured = false;                  // an accepted measurement in this frame (else predicted)
  double confidence = 0;                  // 0..1
  Eigen::Vector2d pixel{0, 0};            // strip centre in the (distorted) image, px
  double breadthPx = 0;                   // marker breadth across the shaft, px
  Eigen::Vector3d positionMm{0, 0, 0};    // strip centre on the axis, camera frame (filtered)
  Eigen::Vector3d velocityMmPerS{0, 0, 0};
  Eigen::Vector3d axis{0, 0, 0};          // unit shaft direction, tip towards the entry (last accepted measurement)
  std::int64_t frameIndex = 0;
  double captureTimeMs = 0;
};

}  // namespace ts::vision
