#pragma once
// A headless view's output: the frames as DIR/NAME.mp4 (OpenCV VideoWriter,
// mp4v) or, where the codec is missing, as DIR/NAME/000000.png ..., plus the
// last frame as DIR/NAME.png (unless lastFrameStill is false), and each key frame N as
// DIR/NAME_NNNNNN.png (N counts the frames written, from 0: the numbering of the PNG frames, which in
// lock-step is the source's frame index). Everything is written under temporary names and renamed by
// finish(); a session that fails leaves nothing under the real names, and neither does one that ended
// before its last key frame.
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace ts::viewer {

class VideoOutput {
 public:
  // `keyframes`: increasing frame numbers to write as PNG as well (may be empty).
  VideoOutput(std::filesystem::path dir, std::string name, double fps, bool lastFrameStill = true,
              std::vector<std::int64_t> keyframes = {});
  ~VideoOutput();  // removes what finish() did not commit
  VideoOutput(const VideoOutput&) = delete;
  VideoOutput& operator=(const VideoOutput&) = delete;

  Status write(const cv::Mat& bgr);
  // Writes the last frame as NAME.png (when asked) and renames the video (or the PNG folder) and the key
  // frames into place; an error, with nothing renamed, when a key frame was never reached.
  Status finish();
  // The saved files' names, for the summary ("surgeon.mp4", "surgeon.png").
  [[nodiscard]] std::string describe() const;
  [[nodiscard]] std::int64_t frames() const { return count_; }
  [[nodiscard]] bool pngFrames() const { return pngFrames_; }
  // DIR/NAME_NNNNNN.png, the file key frame `frame` is written to.
  [[nodiscard]] static std::filesystem::path keyframePath(const std::filesystem::path& dir,
                                                          const std::string& name, std::int64_t frame);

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
  std::vector<std::int64_t> keyframes_;
  std::size_t keyframesWritten_ = 0;  // keyframes_[0 .. keyframesWritten_) are in their temporary files
};

}  // namespace ts::viewer
