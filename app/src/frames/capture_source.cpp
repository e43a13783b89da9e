#include "app/frames/capture_source.hpp"

#include <filesystem>
#include <opencv2/videoio/registry.hpp>

#include "core/log.hpp"

namespace ts::frames {
namespace {

// A file's frames that fail to decode are skipped; this many in a row end the stream.
constexpr int kMaxUndecodableInARow = 100;

// A file through OpenCV's stream backends in their order, less gPhoto2: it reads
// cameras, not files, and given a file no other backend opens it enumerates the
// USB bus (libgphoto2's port driver then leaks libusb's device list: 22 kB in
// 5 007 allocations per junk video, seen by LeakSanitizer).
bool openVideoFile(cv::VideoCapture& cap, const std::string& path) {
  for (const cv::VideoCaptureAPIs api : cv::videoio_registry::getStreamBackends()) {
    if (api == cv::CAP_GPHOTO2) continue;
    if (cap.open(path, api) && cap.isOpened()) return true;
  }
  return false;
}

}  // namespace

void CaptureSource::readGeometry() {
  width_ = static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_WIDTH));
  height_ = static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_HEIGHT));
  const double f = cap_.get(cv::CAP_PROP_FPS);
  if (f > 0 && std::isfinite(f)) fps_ = f;
}

Result<std::unique_ptr<FrameSource>> CaptureSource::openFile(const std::string& path,
                                                             const SourceOptions& options) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(path + ": no such file or directory");
  auto s = std::unique_ptr<CaptureSource>(new CaptureSource);
  s->kind_ = Kind::File;
  s->name_ = path;
  s->loop_ = options.loop;
  try {
    if (!openVideoFile(s->cap_, path)) return makeError(path + ": cannot be opened as a video");
  } catch (const cv::Exception& e) {
    return makeError(path + ": cannot be opened as a video (" + e.err + ")");
  }
  s->readGeometry();
  const auto count = static_cast<std::int64_t>(s->cap_.get(cv::CAP_PROP_FRAME_COUNT));
  s->frameCount_ = count > 0 ? count : -1;
  return std::unique_ptr<FrameSource>(std::move(s));
}

Result<std::unique_ptr<FrameSource>> CaptureSource::openCamera(const std::string& spec, int index,
                                                               const std::string& device,
                                                               const SourceOptions& options) {
  auto s = std::unique_ptr<CaptureSource>(new CaptureSource);
  s->kind_ = Kind::Camera;
  s->name_ = spec;
  try {
    const bool ok = index >= 0 ? s->cap_.open(index, cv::CAP_V4L2) : s->cap_.open(device, cv::CAP_V4L2);
    if (!ok || !s->cap_.isOpened())
      return makeError(spec + ": the camera cannot be opened (no such device, or busy)");
  } catch (const cv::Exception& e) {
    return makeError(spec + ": the camera cannot be opened (" + e.err + ")");
  }
  if (options.width > 0) s->cap_.set(cv::CAP_PROP_FRAME_WIDTH, options.width);
  if (options.height > 0) s->cap_.set(cv::CAP_PROP_FRAME_HEIGHT, options.height);
  if (options.fps > 0) s->cap_.set(cv::CAP_PROP_FPS, options.fps);
  s->readGeometry();
  s->opened_ = std::chrono::steady_clock::now();
  return std::unique_ptr<FrameSource>(std::move(s));
}

Result<std::unique_ptr<FrameSource>> CaptureSource::openPipeline(const std::string& spec,
                                                                 const std::string& pipeline) {
  if (!hasGStreamer()) return makeError(spec + ": this OpenCV build has no GStreamer backend");
  auto s = std::unique_ptr<CaptureSource>(new CaptureSource);
  s->kind_ = Kind::GStreamer;
  s->name_ = spec;
  try {
    if (!s->cap_.open(pipeline, cv::CAP_GSTREAMER) || !s->cap_.isOpened())
      return makeError(spec + ": the GStreamer pipeline cannot be started");
  } catch (const cv::Exception& e) {
    return makeError(spec + ": the GStreamer pipeline cannot be started (" + e.err + ")");
  }
  s->readGeometry();
  s->opened_ = std::chrono::steady_clock::now();
  return std::unique_ptr<FrameSource>(std::move(s));
}

bool CaptureSource::rewind() {
  loopOffsetMs_ = lastTimeMs_ + 1000.0 / fps_;
  return cap_.set(cv::CAP_PROP_POS_FRAMES, 0);
}

Result<bool> CaptureSource::next(Frame& frame) {
  for (int bad = 0; bad < kMaxUndecodableInARow; ++bad) {
    bool ok = false;
    try {
      ok = cap_.read(frame.bgr);
    } catch (const cv::Exception& e) {
      log::debug(name_ + ": " + e.err);
    }
    const std::int64_t index = pos_++;
    if (ok && !frame.bgr.empty()) {
      frame.index = index;
      frame.capturedAtMs = steadyNowMs();
      if (kind_ == Kind::File) {
        const double t = cap_.get(cv::CAP_PROP_POS_MSEC);
        frame.timeMs = loopOffsetMs_ + (t > 0 || index == 0 ? t : 1000.0 * static_cast<double>(index) / fps_);
      } else {
        frame.timeMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - opened_).count();
      }
      lastTimeMs_ = frame.timeMs;
      if (width_ == 0) {
        width_ = frame.bgr.cols;
        height_ = frame.bgr.rows;
      }
      return true;
    }
    if (kind_ != Kind::File) return false;
    const bool atEnd = frameCount_ <= 0 || index >= frameCount_ - 1;
    if (atEnd) {
      if (!loop_ || !rewind()) return false;
      continue;
    }
    log::warn(name_ + ": frame " + std::to_string(index) + " cannot be decoded, skipped");
  }
  return false;
}

}  // namespace ts::frames
