#pragma once
// Frames through OpenCV's VideoCapture: a video file (stream time from the
// file's position), a camera (cam:N or /dev/videoN through V4L2; stream time
// from the steady clock since it opened) or a GStreamer pipeline.
#include <chrono>
#include <opencv2/videoio.hpp>

#include "app/frames/frame_source.hpp"

namespace ts::frames {

class CaptureSource final : public FrameSource {
 public:
  enum class Kind { File, Camera, GStreamer };
  static Result<std::unique_ptr<FrameSource>> openFile(const std::string& path, const SourceOptions& options);
  // index >= 0: cam:N; otherwise `device` is a V4L2 device path.
  static Result<std::unique_ptr<FrameSource>> openCamera(const std::string& spec, int index,
                                                         const std::string& device,
                                                         const SourceOptions& options);
  static Result<std::unique_ptr<FrameSource>> openPipeline(const std::string& spec,
                                                           const std::string& pipeline);

  Result<bool> next(Frame& frame) override;
  [[nodiscard]] int width() const override { return width_; }
  [[nodiscard]] int height() const override { return height_; }
  [[nodiscard]] double fps() const override { return fps_; }
  [[nodiscard]] std::int64_t frameCount() const override { return loop_ ? -1 : frameCount_; }
  [[nodiscard]] bool live() const override { return kind_ != Kind::File; }
  [[nodiscard]] std::string name() const override { return name_; }

 private:
  CaptureSource() = default;
  void readGeometry();
  bool rewind();

  Kind kind_ = Kind::File;
  std::string name_;
  cv::VideoCapture cap_;
  int width_ = 0, height_ = 0;
  double fps_ = 30;
  bool loop_ = false;
  std::int64_t frameCount_ = -1;
  std::int64_t pos_ = 0;     // index of the next frame
  double loopOffsetMs_ = 0;  // stream time of the passes already played (loop)
  double lastTimeMs_ = 0;
  std::chrono::steady_clock::time_point opened_ = std::chrono::steady_clock::now();
};

}  // namespace ts::frames
