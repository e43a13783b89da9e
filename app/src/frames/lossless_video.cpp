#include "app/frames/lossless_video.hpp"

#include <opencv2/core.hpp>
#include <vector>

namespace ts::frames {

namespace fs = std::filesystem;

namespace {

// The probe: two frames of uniform noise, a pattern no lossy codec keeps exactly.
struct Ffv1Probe {
  int width = 64, height = 48, frames = 2;
  double fps = 30;
};

}  // namespace

int ffv1Fourcc() { return cv::VideoWriter::fourcc('F', 'F', 'V', '1'); }

bool openFfv1Writer(cv::VideoWriter& writer, const fs::path& file, double fps, const cv::Size& size) {
  try {
    return writer.open(file.string(), cv::CAP_FFMPEG, ffv1Fourcc(), fps, size);
  } catch (const cv::Exception&) {
    writer.release();
    return false;
  }
}

bool ffv1IsLossless(const fs::path& scratch) {
  const Ffv1Probe probe;
  const fs::path file = scratch / "ffv1-probe.mkv";
  std::vector<cv::Mat> written;
  bool same = false;
  {
    cv::VideoWriter w;
    if (openFfv1Writer(w, file, probe.fps, cv::Size(probe.width, probe.height))) {
      for (int f = 0; f < probe.frames; ++f) {
        cv::Mat img(probe.height, probe.width, CV_8UC3);
        cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(256));
        written.push_back(img);
        w.write(img);
      }
      w.release();
      cv::VideoCapture r(file.string(), cv::CAP_FFMPEG);
      same = r.isOpened();
      for (const cv::Mat& img : written) {
        cv::Mat back;
        if (!same || !r.read(back) || back.size() != img.size() || back.type() != img.type()) {
          same = false;
          break;
        }
        same = cv::norm(back, img, cv::NORM_INF) == 0;
      }
    }
  }
  std::error_code ec;
  fs::remove(file, ec);
  return same;
}

}  // namespace ts::frames
