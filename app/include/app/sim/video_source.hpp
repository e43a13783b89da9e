#pragma once
// A source of endoscope frames for the viewer and tests: the simulator, later
// a camera or a file. Frames are BGR8 with their index and capture time.
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include "core/result.hpp"

namespace ts::sim {

struct VideoFrame {
  cv::Mat bgr;             // CV_8UC3
  std::int64_t index = 0;
  double timeMs = 0;       // capture time
};

class VideoSource {
 public:
  virtual ~VideoSource() = default;
  // The next frame, or false at the end of the stream.
  virtual Result<bool> next(VideoFrame& frame) = 0;
  [[nodiscard]] virtual int width() const = 0;
  [[nodiscard]] virtual int height() const = 0;
};

}  // namespace ts::sim
