#pragma once
// Image buffers for a capture loop that hands its frames on to other threads
// (the tracker, the display) without allocating once warmed up: take() gives
// back a buffer that nobody else holds any more (OpenCV's reference count is
// 1: only the pool's own handle), so a source that reads into the frame it is
// given (VideoCapture::read) fills it in place; keep() adopts the frame's
// buffer after the read (a source that made a new image, or the first frames).
// A buffer still held elsewhere is never handed out. Used by one thread only.
#include <array>
#include <opencv2/core/mat.hpp>

namespace ts::frames {

class FramePool {
 public:
  // The most frames the viewer's threads hold at once: the one being read, the tracker's input,
  // the one it measures, its newest result, the display's frame and its last frame, and with
  // --predict the frame the states are carried to; one more so that a frame read while all of
  // those are held is still kept.
  static constexpr std::size_t kBuffers = 8;

  [[nodiscard]] cv::Mat take() const {
    for (const cv::Mat& m : buffers_)
      if (free(m)) return m;
    return {};
  }
  void keep(const cv::Mat& frame) {
    if (frame.empty() || frame.u == nullptr) return;
    for (const cv::Mat& m : buffers_)
      if (m.u == frame.u) return;
    // An empty slot first: a buffer that came free while the source allocated this frame is
    // handed out next time, not dropped (replacing it kept the pool at two or three buffers and
    // 1080p video allocated, and page-faulted, one frame in four).
    for (cv::Mat& m : buffers_)
      if (m.empty()) {
        m = frame;
        return;
      }
    for (cv::Mat& m : buffers_)
      if (free(m)) {
        m = frame;
        return;
      }
  }

 private:
  [[nodiscard]] static bool free(const cv::Mat& m) {
    return !m.empty() && m.u != nullptr && m.u->refcount == 1;
  }
  std::array<cv::Mat, kBuffers> buffers_;
};

}  // namespace ts::frames
