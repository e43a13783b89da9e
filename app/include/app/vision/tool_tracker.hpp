#pragma once
// Per-frame detection + measurement and, over time, one constant-velocity
// Kalman filter per tool with innovation gating, visible/lost hysteresis, a
// search window around the prediction and full-frame re-acquisition.
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "app/vision/blob_detector.hpp"
#include "app/vision/camera_intrinsics.hpp"
#include "app/vision/colour_classifier.hpp"
#include "app/vision/tool_spec.hpp"
#include "app/vision/tool_state.hpp"

namespace ts::vision {

struct TrackerConfig {
  int minArea = 12;              // px, blob area gate
  double maxElongation = 12.0;   // blob shape gate
  double minConfidence = 0.15;   // measurement gate
  int hitsToAcquire = 2;         // consecutive accepted frames before "visible"
  int missesToLose = 2;          // consecutive frames without one before "lost"
  double gateChi2 = 16.27;       // innovation gate, chi-square 3 dof, p = 0.001
  int rejectsToReset = 3;        // consecutive gated-out measurements that restart the filter
  double accelMmPerS2 = 4000;    // process noise: white acceleration
  double roiScale = 3.0;         // window half-size in marker breadths
  int roiMinHalfPx = 32;
  double defaultFrameMs = 1000.0 / 30.0;  // dt for the first step / equal timestamps
};

class ToolTracker {
 public:
  ToolTracker(CameraIntrinsics camera, std::vector<ToolSpec> tools, TrackerConfig config = {});
  ~ToolTracker();
  ToolTracker(const ToolTracker&) = delete;
  ToolTracker& operator=(const ToolTracker&) = delete;

  // One frame (CV_8UC3 BGR, the calibration's size). Returns one state per tool.
  const std::vector<ToolState>& process(const cv::Mat& bgr, std::int64_t frameIndex, double captureTimeMs);
  [[nodiscard]] const std::vector<ToolState>& states() const { return states_; }
  [[nodiscard]] const std::vector<ToolSpec>& tools() const { return tools_; }
  [[nodiscard]] const CameraIntrinsics& camera() const { return camera_; }
  // The search window used for tool i in the last frame (full frame when re-acquiring).
  [[nodiscard]] cv::Rect lastWindow(int tool) const;

 private:
  struct Track;
  CameraIntrinsics camera_;
  std::vector<ToolSpec> tools_;
  TrackerConfig config_;
  ColourClassifier classifier_;
  BlobDetector detector_;
  std::vector<Track> tracks_;
  std::vector<ToolState> states_;
  std::vector<Blob> blobs_;
};

}  // namespace ts::vision
