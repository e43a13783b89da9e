#pragma once
// A headless view's output: the frames as DIR/NAME.mp4 (OpenCV VideoWriter,
// mp4v) or, where the codec is missing, as DIR/NAME/000000.png ..., plus the
// last frame as DIR/NAME.png (unless lastFrameStill is false). Everything is written under temporary names
// and renamed by finish(); a session that fails leaves nothing under the real names.
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "core/result.hpp"

namespace ts::viewer {

class VideoOutput {
 public:
  VideoOutput(std::filesystem::path dir, std::string name, double fps, bool lastFrameStill = true);
  ~VideoOutput();  // removes what finish() did not commit
  VideoOutput(const VideoOutput&) = delete;
  VideoOutput& operator=(const VideoOutput&) = delete;

  Status write(const cv::Mat& bgr);
  // Writes the last frame as NAME.png (when asked) and renames the video (or the PNG folder) into place.
  Status finish();
  // The saved files' names, for the summary ("surgeon.mp4", "surgeon.png").
  [[nodiscard]] std::string describe() const;
  [[nodiscard]] std::int64_t frames() const { return count_; }
  [[nodiscard]] bool pngFrames() const { return pngFrames_; }

 private:
  Status open(const cv::Size& size);
  std::filesystem::path dir_;
  std::string name_;
  double fps_;
  bool lastFrameStill_;
  cv::VideoWriter writer_;
  bool pngFrames_ = false;
  bool opened_ = false, finished_ = false;
  std::filesystem::path tmpVideo_, tmpFrames_;
  cv::Mat last_;
  std::int64_t count_ = 0;
};

}  // namespace ts::viewer
