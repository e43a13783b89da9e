#include <cmath>
#include <filesystem>

#include "app/frames/capture_source.hpp"
#include "app/frames/frame_source.hpp"
#include "app/frames/image_directory_source.hpp"

namespace ts::frames {
namespace {

// "cam:N" -> N (>= 0), or an error naming the text.
Result<int> cameraIndex(const std::string& spec) {
  const std::string digits = spec.substr(4);
  if (digits.empty() || digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos)
    return makeError(spec + ": expected cam:N with N a camera index 0-999");
  return std::stoi(digits);
}

}  // namespace

Result<std::unique_ptr<FrameSource>> openFrameSource(const std::string& spec, const SourceOptions& options) {
  if (spec.empty()) return makeError("SOURCE: empty");
  if (!std::isfinite(options.fps) || options.fps < 0)
    return makeError("--fps: expected a positive, finite rate");
  if (options.width < 0 || options.height < 0) return makeError("--size: expected WxH with positive sides");
  if (spec.rfind("cam:", 0) == 0) {
    auto index = cameraIndex(spec);
    if (!index) return index.error();
    return CaptureSource::openCamera(spec, *index, {}, options);
  }
  if (spec.rfind("/dev/video", 0) == 0) {
    std::error_code ec;
    if (!std::filesystem::exists(spec, ec)) return makeError(spec + ": no such camera device");
    return CaptureSource::openCamera(spec, -1, spec, options);
  }
  if (spec.rfind("gst:", 0) == 0) {
    if (spec.size() == 4) return makeError(spec + ": expected gst:PIPELINE");
    return CaptureSource::openPipeline(spec, spec.substr(4));
  }
  if (spec.rfind("sim:", 0) == 0) return makeError(spec + ": the simulator source is opened by the viewer");
  std::error_code ec;
  if (std::filesystem::is_directory(spec, ec)) return ImageDirectorySource::open(spec, options);
  if (!std::filesystem::exists(spec, ec)) return makeError(spec + ": no such file or directory");
  return CaptureSource::openFile(spec, options);
}

}  // namespace ts::frames
