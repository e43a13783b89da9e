#pragma once
// `toolsight track --overlay OUT.mp4`: the input frames with what the tracker
// says drawn on them by the engine, off-screen, with the surgeon view's tool
// markers (surgeon_overlay.hpp) plus each tool's shaft line and confidence, and
// the untrusted states in the doubt colour with their flags. Written by
// VideoOutput (mp4v, or PNG frames in OUT's folder without the extension
// where the codec is missing), whole or not at all: nothing under the real
// name until finish().
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/vision/tool_state.hpp"
#include "core/result.hpp"

namespace ts::viewer {

class OverlayVideo {
 public:
  // out: the video's name (".mp4"); its checks (not an input, the extension, folders) are the caller's.
  // Creates the Vulkan context and an off-screen target of the camera's size.
  static Result<std::unique_ptr<OverlayVideo>> open(const std::filesystem::path& out,
                                                    const camera::CameraModel& camera, double fps);
  ~OverlayVideo();  // without finish(): the temporaries are removed
  OverlayVideo(const OverlayVideo&) = delete;
  OverlayVideo& operator=(const OverlayVideo&) = delete;

  // One frame (BGR8, the camera's size) with the states the tracker returned for it.
  Status frame(const cv::Mat& bgr, const std::vector<vision::ToolState>& states);
  // Renames the video (or the PNG folder) into place.
  Status finish();
  // What was written: "out.mp4" or "out/ (PNG frames)".
  [[nodiscard]] std::string describe() const;

 private:
  struct Impl;
  explicit OverlayVideo(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// The PNG-frame folder OverlayVideo falls back to for `out` (out without its extension).
std::filesystem::path overlayFramesFolder(const std::filesystem::path& out);

}  // namespace ts::viewer
