#include "app/frames/image_directory_source.hpp"

#include <algorithm>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/log.hpp"

namespace ts::frames {

Result<std::unique_ptr<FrameSource>> ImageDirectorySource::open(const std::string& dir,
                                                                const SourceOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps))
    return makeError("--fps: expected a positive frame rate for an image directory");
  auto s = std::unique_ptr<ImageDirectorySource>(new ImageDirectorySource);
  s->dir_ = dir;
  s->fps_ = options.fps;
  s->loop_ = options.loop;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file() && isImagePath(e.path().string())) s->files_.push_back(e.path());
  if (ec) return makeError(dir + ": cannot list the directory (" + ec.message() + ")");
  std::sort(s->files_.begin(), s->files_.end());
  if (s->files_.empty()) return makeError(dir + ": the directory holds no image files");
  const cv::Mat first = cv::imread(s->files_.front().string(), cv::IMREAD_COLOR);
  if (!first.empty()) {
    s->width_ = first.cols;
    s->height_ = first.rows;
  }
  return std::unique_ptr<FrameSource>(std::move(s));
}

Result<bool> ImageDirectorySource::next(Frame& frame) {
  const auto n = static_cast<std::int64_t>(files_.size());
  for (std::int64_t tries = 0; tries < n; ++tries) {
    if (pos_ >= n * (pass_ + 1)) {
      if (!loop_) return false;
      ++pass_;
    }
    const std::int64_t index = pos_++;
    const std::filesystem::path& p = files_[static_cast<std::size_t>(index % n)];
    frame.bgr = cv::imread(p.string(), cv::IMREAD_COLOR);
    frame.index = index;
    frame.timeMs = 1000.0 * static_cast<double>(index) / fps_;
    frame.capturedAtMs = steadyNowMs();
    if (!frame.bgr.empty()) return true;
    log::warn(p.string() + ": cannot be decoded, frame " + std::to_string(index) + " skipped");
  }
  return makeError(dir_ + ": no image of the directory can be decoded");
}

}  // namespace ts::frames
