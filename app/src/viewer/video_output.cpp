#include "app/viewer/video_output.hpp"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

namespace ts::viewer {

namespace fs = std::filesystem;

VideoOutput::VideoOutput(fs::path dir, std::string name, double fps, bool lastFrameStill)
    : dir_(std::move(dir)),
      name_(std::move(name)),
      fps_(fps > 0 ? fps : 30),
      lastFrameStill_(lastFrameStill) {}

VideoOutput::~VideoOutput() {
  if (finished_) return;
  writer_.release();
  std::error_code ec;
  if (!tmpVideo_.empty()) fs::remove(tmpVideo_, ec);
  if (!tmpFrames_.empty()) fs::remove_all(tmpFrames_, ec);
}

Status VideoOutput::open(const cv::Size& size) {
  opened_ = true;
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) return makeError(dir_.string() + ": cannot create the folder (" + ec.message() + ")");
  // The extension picks the container, so the temporary name keeps ".mp4" last.
  tmpVideo_ = dir_ / ("." + name_ + ".part.mp4");
  try {
    writer_.open(tmpVideo_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, size);
  } catch (const cv::Exception&) {
    writer_.release();
  }
  if (writer_.isOpened()) return {};
  fs::remove(tmpVideo_, ec);
  tmpVideo_.clear();
  pngFrames_ = true;
  tmpFrames_ = dir_ / ("." + name_ + ".part");
  fs::remove_all(tmpFrames_, ec);
  fs::create_directories(tmpFrames_, ec);
  if (ec) return makeError(tmpFrames_.string() + ": cannot create the folder (" + ec.message() + ")");
  return {};
}

Status VideoOutput::write(const cv::Mat& bgr) {
  if (!opened_)
    if (auto st = open(bgr.size()); !st) return st;
  if (lastFrameStill_) bgr.copyTo(last_);
  if (pngFrames_) {
    char file[32];
    std::snprintf(file, sizeof file, "%06lld.png", static_cast<long long>(count_));
    if (!cv::imwrite((tmpFrames_ / file).string(), bgr))
      return makeError((dir_ / name_).string() + ": frame cannot be written");
  } else {
    writer_.write(bgr);
  }
  ++count_;
  return {};
}

Status VideoOutput::finish() {
  if (!opened_) return {};
  writer_.release();
  std::error_code ec;
  const fs::path png = dir_ / (name_ + ".png");
  const fs::path pngTmp = dir_ / ("." + name_ + ".part.png");
  if (!last_.empty() && !cv::imwrite(pngTmp.string(), last_))
    return makeError(png.string() + ": cannot be written");
  const fs::path target = pngFrames_ ? dir_ / name_ : dir_ / (name_ + ".mp4");
  const fs::path from = pngFrames_ ? tmpFrames_ : tmpVideo_;
  if (fs::is_directory(target, ec)) fs::remove_all(target, ec);
  fs::rename(from, target, ec);
  if (ec) return makeError(target.string() + ": " + ec.message());
  if (!last_.empty()) {
    fs::rename(pngTmp, png, ec);
    if (ec) return makeError(png.string() + ": " + ec.message());
  }
  finished_ = true;
  return {};
}

std::string VideoOutput::describe() const {
  if (!opened_) return {};
  const std::string video = pngFrames_ ? name_ + "/ (PNG frames)" : name_ + ".mp4";
  return lastFrameStill_ ? video + ", " + name_ + ".png" : video;
}

}  // namespace ts::viewer
