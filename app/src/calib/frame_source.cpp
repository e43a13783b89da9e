#include "app/calib/frame_source.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <system_error>

#include "app/frames/frame_source.hpp"

namespace ts::calib {
namespace {

Status readImage(const std::string& path, const FrameSink& sink) {
  cv::Mat img;
  try {
    img = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return makeError(path + ": cannot read as an image (" + e.err + ")");
  }
  if (img.empty()) return makeError(path + ": cannot read as an image");
  if (img.depth() != CV_8U) {
    cv::Mat eight;
    img.convertTo(eight, CV_8U, img.depth() == CV_16U ? 1.0 / 257.0 : 1.0);
    img = eight;
  }
  return sink(path, img);
}

Status readVideo(const std::string& path, int every, const FrameSink& sink) {
  cv::VideoCapture cap;
  try {
    cap.open(path);
  } catch (const cv::Exception& e) {
    return makeError(path + ": cannot open as a video (" + e.err + ")");
  }
  if (!cap.isOpened()) return makeError(path + ": cannot open as a video");
  int index = 0;
  int delivered = 0;
  cv::Mat frame;
  while (cap.read(frame)) {
    if (!frame.empty() && index % every == 0) {
      ++delivered;
      if (auto s = sink(path + "#" + std::to_string(index), frame); !s) return s;
    }
    ++index;
  }
  if (delivered == 0) return makeError(path + ": the video has no readable frames");
  return {};
}

}  // namespace

Status forEachInputFrame(const std::vector<std::string>& inputs, int videoEvery, const FrameSink& sink) {
  if (videoEvery < 1) return makeError("--every: expected a positive frame step");
  if (inputs.empty()) return makeError("no images given");
  for (const auto& input : inputs) {
    std::error_code ec;
    const std::filesystem::path p(input);
    if (std::filesystem::is_directory(p, ec)) {
      std::vector<std::string> files;
      for (const auto& entry : std::filesystem::directory_iterator(p, ec)) {
        if (entry.is_regular_file() && frames::isImagePath(entry.path().string()))
          files.push_back(entry.path().string());
      }
      if (ec) return makeError(input + ": cannot list the directory (" + ec.message() + ")");
      if (files.empty()) return makeError(input + ": the directory holds no image files");
      std::sort(files.begin(), files.end());
      for (const auto& f : files)
        if (auto s = readImage(f, sink); !s) return s;
    } else if (!std::filesystem::exists(p, ec)) {
      return makeError(input + ": no such file or directory");
    } else if (frames::isVideoPath(input)) {
      if (auto s = readVideo(input, videoEvery, sink); !s) return s;
    } else {
      if (auto s = readImage(input, sink); !s) return s;
    }
  }
  return {};
}

}  // namespace ts::calib
