#pragma once
// The image files of a directory, sorted by name, as a stream at a fixed rate.
#include <filesystem>
#include <vector>

#include "app/frames/frame_source.hpp"

namespace ts::frames {

class ImageDirectorySource final : public FrameSource {
 public:
  static Result<std::unique_ptr<FrameSource>> open(const std::string& dir, const SourceOptions& options);
  Result<bool> next(Frame& frame) override;
  [[nodiscard]] int width() const override { return width_; }
  [[nodiscard]] int height() const override { return height_; }
  [[nodiscard]] double fps() const override { return fps_; }
  [[nodiscard]] std::int64_t frameCount() const override {
    return loop_ ? -1 : static_cast<std::int64_t>(files_.size());
  }
  [[nodiscard]] std::string name() const override { return dir_; }

 private:
  ImageDirectorySource() = default;
  std::string dir_;
  std::vector<std::filesystem::path> files_;
  double fps_ = 30;
  bool loop_ = false;
  int width_ = 0, height_ = 0;
  std::int64_t pos_ = 0, pass_ = 0;
};

}  // namespace ts::frames
