#pragma once
// The simulated endoscope (issue 3 §3, docs/SIM.md): renders the motion
// script's scene with the engine (pinhole, supersampled), then on the CPU
// applies lens distortion (cv::remap), vignetting, the circular FOV and
// seeded Gaussian sensor noise, and reports the ground truth per tool.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/frames/frame_source.hpp"
#include "app/sim/motion_script.hpp"
#include "app/vision/tool_spec.hpp"
#include "core/result.hpp"
#include "engine/context_fwd.hpp"

namespace ts::sim {

struct ToolTruth {
  std::string tool;
  bool visible = false;                 // in front of the camera and the tip's pixel inside the FOV circle
  Eigen::Vector3d positionMm{0, 0, 0};  // strip centre on the axis, camera frame
  Eigen::Vector3d axis{0, 0, 1};        // unit, from the tip towards the entry
  Eigen::Vector2d pixel{0, 0};          // projection of positionMm, with the camera's distortion
  double breadthPx = 0;  // distance between the two silhouette lines at the tip (undistorted, x fx)
  double jawDeg = 0;
  std::array<bool, 2> switches{false, false};
  double visibleFraction = 0;  // of the strip's image area, seen by the camera (markerVisibleFraction)
};

struct SimFrame {
  cv::Mat image;  // BGR8, the script's size
  std::vector<ToolTruth> truth;
  int index = 0;
  double timeMs = 0;
};

// The camera at the script's frame size: the calibration scaled when its size differs.
camera::CameraModel fitCameraToSize(const camera::CameraModel& camera, int width, int height);

// Truth for one tool pose (no rendering).
ToolTruth computeTruth(const camera::CameraModel& camera, const vision::ToolSpec& tool, const Keyframe& pose);

class Simulator {
 public:
  // `tools` must name every tool of the script; `camera` must have the script's size
  // (see fitCameraToSize). Without an FOV circle in `camera`, one of radius
  // fov_radius·min(w, h) at the image centre is used (and reported by camera()).
  static Result<std::unique_ptr<Simulator>> create(const gfx::Context& ctx, MotionScript script,
                                                   std::vector<vision::ToolSpec> tools,
                                                   camera::CameraModel camera);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  [[nodiscard]] int frameCount() const { return script_.frameCount(); }
  [[nodiscard]] const MotionScript& script() const { return script_; }
  // The camera the frames are taken with (distortion cleared when the script turns it off).
  [[nodiscard]] const camera::CameraModel& camera() const { return camera_; }

  // Frame i: render at t = i / fps (averaging sub-frames with motion blur), then post-process.
  Result<SimFrame> frame(int index);
  // The two halves of frame(): the noise-free radiance (CV_32FC3, 0-255, distorted,
  // before vignetting, FOV and noise) at time tS, and the sensor (vignetting, FOV,
  // noise seeded by the script's seed and the frame index) turning it into BGR8.
  Result<cv::Mat> renderRadiance(double tS);
  [[nodiscard]] cv::Mat expose(const cv::Mat& radiance, int frameIndex);
  [[nodiscard]] std::vector<ToolTruth> truthAt(double tS) const;
  // The script's flashes of frame `frameIndex`, added to a radiance of that frame (frame() does this).
  void addFlashes(cv::Mat& radiance, int frameIndex, const std::vector<ToolTruth>& truth) const;

 private:
  Simulator() = default;
  struct Gpu;
  Status renderPinhole(double tS, cv::Mat& accumulate);  // adds to accumulate (canvas size, CV_32FC3)

  MotionScript script_;
  std::vector<vision::ToolSpec> specs_;  // one per script tool, in script order
  camera::CameraModel camera_;
  std::unique_ptr<Gpu> gpu_;
  int padX_ = 0, padY_ = 0;  // canvas margin rendered around the frame for distortion
  cv::Mat mapX_, mapY_;      // output pixel -> canvas pixel (empty without distortion)
  cv::Mat sensorGain_;       // CV_32F: vignetting x FOV coverage
  cv::Mat sensorGain3_;      // the same on 3 channels
  cv::Mat sensorInside_;     // CV_8U: 255 where the gain is > 0 (noise is added there)
  cv::Mat lit_, noise_;      // expose()'s buffers, reused frame to frame
  cv::Mat accum_;            // renderRadiance()'s sum of renders when distortion remaps it
};

// The simulator as a frame source (frames 0 .. frameCount-1), with the truth of
// the last frame (its tools' poses and handle switches). Looped, the script
// starts again at its end while frame indices and times go on increasing.
class SimulatorSource final : public frames::FrameSource {
 public:
  explicit SimulatorSource(Simulator& sim, bool loop = false) : sim_(sim), loop_(loop) {}
  Result<bool> next(frames::Frame& frame) override;
  [[nodiscard]] int width() const override { return sim_.camera().width; }
  [[nodiscard]] int height() const override { return sim_.camera().height; }
  [[nodiscard]] double fps() const override { return sim_.script().fps; }
  [[nodiscard]] std::int64_t frameCount() const override { return loop_ ? -1 : sim_.frameCount(); }
  [[nodiscard]] std::string name() const override { return "sim:" + sim_.script().source; }
  [[nodiscard]] const std::vector<ToolTruth>& lastTruth() const { return truth_; }

 private:
  Simulator& sim_;
  bool loop_ = false;
  std::int64_t loops_ = 0;
  int next_ = 0;
  std::vector<ToolTruth> truth_;
};

}  // namespace ts::sim
