#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iterator>
#include <opencv2/videoio/registry.hpp>
#include <string_view>

#include "app/frames/frame_source.hpp"

namespace ts::frames {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

template <std::size_t N>
bool oneOf(const std::string& ext, const std::string_view (&list)[N]) {
  return std::any_of(std::begin(list), std::end(list), [&](std::string_view e) { return ext == e; });
}

}  // namespace

double steadyNowMs() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool isImagePath(const std::string& path) {
  static constexpr std::string_view kExts[] = {".png",  ".jpg", ".jpeg", ".bmp", ".tif",
                                               ".tiff", ".pgm", ".ppm",  ".pnm", ".webp"};
  return oneOf(lowerExtension(path), kExts);
}

bool isVideoPath(const std::string& path) {
  static constexpr std::string_view kExts[] = {".mp4", ".avi",  ".mov",  ".mkv", ".m4v",
                                               ".mpg", ".mpeg", ".webm", ".wmv"};
  return oneOf(lowerExtension(path), kExts);
}

bool hasGStreamer() {
  for (const cv::VideoCaptureAPIs api : cv::videoio_registry::getStreamBackends())
    if (api == cv::CAP_GSTREAMER) return true;
  return false;
}

}  // namespace ts::frames
