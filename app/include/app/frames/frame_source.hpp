#pragma once
// One interface for every source of endoscope frames: a video file, a
// directory of images, a camera (cam:N, /dev/videoN), a GStreamer pipeline
// (gst:...) and, implemented in app/sim, the simulated endoscope. Frames are
// BGR8 and stamped when they are taken from the source.
#include <cstdint>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/result.hpp"

namespace ts::frames {

struct Frame {
  cv::Mat bgr;              // CV_8UC3
  std::int64_t index = 0;   // 0-based position in the stream (skipped frames keep their index)
  double timeMs = 0;        // stream time: file position, index / fps, or ms since a live source opened
  double capturedAtMs = 0;  // steady clock (ms, steadyNowMs()) when next() returned it: the latency origin
};

// Milliseconds of std::chrono::steady_clock (the clock of Frame::capturedAtMs).
double steadyNowMs();

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame; false at the end of the stream. An error is fatal for this
  // source (a frame that cannot be decoded is skipped with a warning, not an error).
  virtual Result<bool> next(Frame& frame) = 0;
  [[nodiscard]] virtual int width() const = 0;  // 0 when not known before the first frame
  [[nodiscard]] virtual int height() const = 0;
  [[nodiscard]] virtual double fps() const = 0;                         // nominal frame rate
  [[nodiscard]] virtual std::int64_t frameCount() const { return -1; }  // -1: unknown or live
  [[nodiscard]] virtual bool live() const { return false; }             // a camera: frames come in real time
  [[nodiscard]] virtual std::string name() const = 0;                   // for messages
};

struct SourceOptions {
  double fps = 30;  // image directories: the stream time step; cameras: requested rate (0 = default)
  int width = 0, height = 0;  // cameras: requested size (0 = the driver's default)
  bool loop = false;          // files and directories: start again at the end (stream time goes on)
};

// Opens "cam:N", "/dev/videoN", "gst:PIPELINE", a directory of images or a
// video file. "sim:..." is not handled here (the viewer opens it through app/sim).
// Errors name the source and the reason.
Result<std::unique_ptr<FrameSource>> openFrameSource(const std::string& spec, const SourceOptions& options);

// Lower-case extension tests shared by every reader of image and video paths.
bool isImagePath(const std::string& path);  // .png .jpg .jpeg .bmp .tif .tiff .pgm .ppm .pnm .webp
bool isVideoPath(const std::string& path);  // .mp4 .avi .mov .mkv .m4v .mpg .mpeg .webm .wmv

// True when this OpenCV build has the GStreamer videoio backend.
bool hasGStreamer();

}  // namespace ts::frames
