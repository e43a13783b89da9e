// toolsight track INPUT --calibration cam.yml --tools tools.toml [--out track.csv]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "app/cli.hpp"
#include "app/vision/tool_tracker.hpp"
#include "core/atomic_file.hpp"
#include "core/log.hpp"

namespace ts::cli {

namespace {

namespace fs = std::filesystem;
namespace tv = ts::vision;

// Frames from a video file, an image directory (sorted by name) or a camera.
class FrameSource {
 public:
  static Result<FrameSource> open(const std::string& input, double fps) {
    FrameSource s;
    s.name_ = input;
    s.fps_ = fps;
    std::error_code ec;
    if (fs::is_directory(input, ec)) {
      for (const auto& e : fs::directory_iterator(input)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff" ||
            ext == ".ppm")
          s.files_.push_back(e.path());
      }
      std::sort(s.files_.begin(), s.files_.end());
      if (s.files_.empty()) return makeError(input + ": directory holds no images");
      return s;
    }
    s.cap_ = std::make_shared<cv::VideoCapture>();
    if (input.rfind("cam:", 0) == 0) {
      int index = -1;
      try {
        index = std::stoi(input.substr(4));
      } catch (...) {
        return makeError(input + ": expected cam:N");
      }
      s.live_ = true;
      if (!s.cap_->open(index)) return makeError(input + ": camera cannot be opened");
      return s;
    }
    if (input.rfind("/dev/video", 0) == 0) {
      s.live_ = true;
      if (!s.cap_->open(input, cv::CAP_V4L2)) return makeError(input + ": camera cannot be opened");
      return s;
    }
    if (!fs::exists(input, ec)) return makeError(input + ": no such file or directory");
    if (!s.cap_->open(input) || !s.cap_->isOpened()) return makeError(input + ": cannot be opened as a video");
    s.frameCount_ = static_cast<std::int64_t>(s.cap_->get(cv::CAP_PROP_FRAME_COUNT));
    const double f = s.cap_->get(cv::CAP_PROP_FPS);
    if (f > 0) s.fps_ = f;
    return s;
  }

  // Next frame; false at the end. Frames that cannot be decoded are reported and skipped.
  bool next(cv::Mat& frame, std::int64_t& index, double& timeMs) {
    if (!files_.empty()) {
      while (pos_ < static_cast<std::int64_t>(files_.size())) {
        const fs::path& p = files_[static_cast<std::size_t>(pos_)];
        frame = cv::imread(p.string(), cv::IMREAD_COLOR);
        index = pos_++;
        timeMs = 1000.0 * static_cast<double>(index) / fps_;
        if (!frame.empty()) return true;
        log::warn(p.string() + ": cannot be decoded, frame " + std::to_string(index) + " skipped");
      }
      return false;
    }
    for (int tries = 0; tries < 100; ++tries) {
      const bool ok = cap_->read(frame);
      index = pos_++;
      if (ok && !frame.empty()) {
        if (live_) {
          timeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
        } else {
          const double t = cap_->get(cv::CAP_PROP_POS_MSEC);
          timeMs = t > 0 ? t : 1000.0 * static_cast<double>(index) / fps_;
        }
        return true;
      }
      if (live_ || frameCount_ <= 0 || index >= frameCount_ - 1) return false;
      log::warn(name_ + ": frame " + std::to_string(index) + " cannot be decoded, skipped");
    }
    return false;
  }

 private:
  std::string name_;
  std::vector<fs::path> files_;
  std::shared_ptr<cv::VideoCapture> cap_;
  std::int64_t pos_ = 0, frameCount_ = 0;
  double fps_ = 30;
  bool live_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct TrackArgs {
  std::string input, calibration, tools, out;
  double fps = 30;
  std::int64_t maxFrames = -1;
};

std::string fmt(double v, int prec) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, v);
  return buf;
}

int runTrack(const TrackArgs& a) {
  auto cam = tv::loadIntrinsics(a.calibration);
  if (!cam) return fail(cam.message());
  auto tools = tv::loadToolSpecs(a.tools);
  if (!tools) return fail(tools.message());
  auto src = FrameSource::open(a.input, a.fps);
  if (!src) return fail(src.message());
  tv::ToolTracker tracker(*cam, *tools);

  std::optional<StagedFile> staged;  // removes its temporary on every early return
  if (!a.out.empty()) staged.emplace(a.out);
  const fs::path tmpPath = staged ? staged->tmp() : fs::path();
  std::ofstream file;
  if (!a.out.empty()) {
    file.open(tmpPath, std::ios::binary | std::ios::trunc);
    if (!file) return fail(a.out + ": cannot be written");
  }
  std::ostream& os = a.out.empty() ? std::cout : static_cast<std::ostream&>(file);
  os << "frame,t_ms,tool,visible,u,v,breadth_px,x_mm,y_mm,z_mm\n";
  cv::Mat frame;
  std::int64_t index = 0, processed = 0;
  double t = 0;
  while ((a.maxFrames < 0 || processed < a.maxFrames) && src->next(frame, index, t)) {
    if (frame.cols != cam->width || frame.rows != cam->height) {
      if (!a.out.empty()) {
        file.close();
        fs::remove(tmpPath);
      }
      return fail(a.input + ": frame " + std::to_string(index) + " is " + std::to_string(frame.cols) + "x" +
                  std::to_string(frame.rows) + ", the calibration is " + std::to_string(cam->width) + "x" +
                  std::to_string(cam->height));
    }
    for (const tv::ToolState& s : tracker.process(frame, index, t)) {
      os << index << ',' << fmt(t, 3) << ',' << s.tool << ',' << (s.visible ? 1 : 0) << ',';
      if (s.visible) {
        os << fmt(s.pixel.x(), 3) << ',' << fmt(s.pixel.y(), 3) << ',' << fmt(s.breadthPx, 3) << ','
           << fmt(s.positionMm.x(), 3) << ',' << fmt(s.positionMm.y(), 3) << ',' << fmt(s.positionMm.z(), 3);
      } else {
        os << ",,,,,";
      }
      os << '\n';
    }
    ++processed;
  }
  if (processed == 0) {
    if (!a.out.empty()) {
      file.close();
      fs::remove(tmpPath);
    }
    return fail(a.input + ": no readable frames");
  }
  if (!a.out.empty()) {
    file.close();
    if (!file) return fail(a.out + ": write failed");
    if (auto st = staged->commit(); !st) return fail(st.message());
  }
  log::info("track: " + std::to_string(processed) + " frames");
  return 0;
}

}  // namespace

void registerTrack(CLI::App& app, Outcome& outcome) {
  auto args = std::make_shared<TrackArgs>();
  auto* sub = app.add_subcommand("track", "Track the colour-marked tools in a video, image directory or camera");
  sub->add_option("INPUT", args->input, "video file, directory of images (sorted by name), cam:N or /dev/videoN")
      ->required();
  sub->add_option("--calibration", args->calibration, "OpenCV FileStorage YAML (camera_matrix, distortion_coefficients)")
      ->required();
  sub->add_option("--tools", args->tools, "tools.toml")->required();
  sub->add_option("--out", args->out, "CSV output (default: stdout)");
  sub->add_option("--fps", args->fps, "frame rate for image directories (t_ms)")->default_val(30.0);
  sub->add_option("--max-frames", args->maxFrames, "stop after this many frames (cameras)");
  sub->callback([&outcome, args] { outcome.status = runTrack(*args); });
}

}  // namespace ts::cli
