#include "app/viewer/video_output.hpp"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

namespace ts::viewer {

namespace fs = std::filesystem;

namespace {
// The temporary name of a key frame (hidden, ".png" last so the extension picks the codec).
fs::path keyframeTemp(const fs::path& dir, const std::string& name, std::int64_t frame) {
  const fs::path real = VideoOutput::keyframePath(dir, name, frame);
  return dir / ("." + real.stem().string() + ".part.png");
}
}  // namespace

VideoOutput::VideoOutput(fs::path dir, std::string name, double fps, bool lastFrameStill,
                         std::vector<std::int64_t> keyframes)
    : dir_(std::move(dir)),
      name_(std::move(name)),
      fps_(fps > 0 ? fps : 30),
      lastFrameStill_(lastFrameStill),
      keyframes_(std::move(keyframes)) {}

fs::path VideoOutput::keyframePath(const fs::path& dir, const std::string& name, std::int64_t frame) {
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%06lld.png", static_cast<long long>(frame));
  return dir / (name + suffix);
}

VideoOutput::~VideoOutput() {
  if (finished_) return;
  writer_.release();
  std::error_code ec;
  for (std::size_t i = 0; i < keyframesWritten_; ++i)
    fs::remove(keyframeTemp(dir_, name_, keyframes_[i]), ec);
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
  if (keyframesWritten_ < keyframes_.size() && keyframes_[keyframesWritten_] == count_) {
    if (!cv::imwrite(keyframeTemp(dir_, name_, count_).string(), bgr))
      return makeError(keyframePath(dir_, name_, count_).string() + ": cannot be written");
    ++keyframesWritten_;
  }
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
  if (keyframesWritten_ < keyframes_.size())
    return makeError("--keyframes: the session ended after " + std::to_string(count_) +
                     " frames, before key frame " + std::to_string(keyframes_[keyframesWritten_]));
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
  for (const std::int64_t k : keyframes_) {
    fs::rename(keyframeTemp(dir_, name_, k), keyframePath(dir_, name_, k), ec);
    if (ec) return makeError(keyframePath(dir_, name_, k).string() + ": " + ec.message());
  }
  finished_ = true;
  return {};
}

std::string VideoOutput::describe() const {
  if (!opened_) return {};
  const std::string video = pngFrames_ ? name_ + "/ (PNG frames)" : name_ + ".mp4";
  std::string d = lastFrameStill_ ? video + ", " + name_ + ".png" : video;
  if (!keyframes_.empty())
    d += ", " + std::to_string(keyframes_.size()) + " key frames " + name_ + "_NNNNNN.png";
  return d;
}

}  // namespace ts::viewer
