#include "app/scanview/scan_view.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "scans/display.hpp"

namespace ts::scanview {

std::string orientationLetters(const std::array<double, 3>& d) {
  // LPS: +x patient left, +y posterior, +z head (superior).
  const char pos[3] = {'L', 'P', 'S'}, neg[3] = {'R', 'A', 'I'};
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(d[static_cast<std::size_t>(a)]) > std::abs(d[static_cast<std::size_t>(b)]);
  });
  std::string out;
  for (const int axis : order) {
    const double v = d[static_cast<std::size_t>(axis)];
    if (std::abs(v) < 0.25 && !out.empty()) break;  // ignore small obliquity
    out += v >= 0 ? pos[axis] : neg[axis];
  }
  return out;
}

namespace {
std::string prettyDate(const std::string& yyyymmdd) {
  if (yyyymmdd.size() != 8) return yyyymmdd;
  return yyyymmdd.substr(0, 4) + "-" + yyyymmdd.substr(4, 2) + "-" + yyyymmdd.substr(6, 2);
}
std::array<double, 3> negate(const std::array<double, 3>& v) { return {-v[0], -v[1], -v[2]}; }
}  // namespace

Result<ScanContent> readScanContent(const scans::CatalogueSeries& entry) {
  ScanContent content;
  content.date = entry.date;
  if (entry.category == scans::Category::Ct || entry.category == scans::Category::Mri) {
    auto v = scans::loadSeriesVolume(entry.files);
    if (!v) return v.error();
    content.volume = std::move(v).value();
    return content;
  }
  for (const auto& f : entry.files) {
    auto img = scans::readScanImage(f);
    if (!img) return img.error();
    content.images.push_back(std::move(img).value());
  }
  return content;
}

Status ScanView::open(const scans::CatalogueSeries& entry) {
  auto content = readScanContent(entry);
  if (!content) return content.error();
  return openContent(std::move(content).value());
}

Status ScanView::openContent(ScanContent content) {
  if (content.volume) return openVolume(std::move(*content.volume), std::move(content.date));
  return openImages(std::move(content.images));
}

Status ScanView::openVolume(scans::SeriesVolume volume, std::string date) {
  if (volume.slices == 0 || volume.voxels.empty()) return makeError("scan view: the series has no slices");
  close();
  modality_ = volume.modality;
  description_ = volume.seriesDescription;
  date_ = std::move(date);
  window_ = volume.window ? *volume.window : scans::Window{400, 1800};
  if (!volume.window) {
    const auto [lo, hi] = std::minmax_element(volume.voxels.begin(), volume.voxels.end());
    window_ = {0.5 * (*lo + *hi), std::max(1.0, static_cast<double>(*hi - *lo))};
  }
  index_ = volume.slices / 2;
  volume_ = std::move(volume);
  openedWindow_ = window_;
  return {};
}

Status ScanView::openImages(std::vector<scans::ScanImage> images) {
  if (images.empty()) return makeError("scan view: no images");
  close();
  images_ = std::move(images);
  for (std::size_t i = 0; i < images_.size(); ++i) {
    for (unsigned f = 0; f < images_[i].header.frames; ++f) frames_.emplace_back(i, f);
  }
  const auto& h = images_.front().header;
  modality_ = h.modality;
  description_ = h.seriesDescription.empty() ? h.studyDescription : h.seriesDescription;
  date_ = h.bestDate();
  window_ = scans::defaultWindow(images_.front());
  openedWindow_ = window_;
  index_ = 0;
  return {};
}

void ScanView::close() {
  volume_.reset();
  images_.clear();
  frames_.clear();
  index_ = 0;
}

std::size_t ScanView::count() const { return volume_ ? volume_->slices : frames_.size(); }

void ScanView::next() {
  if (index_ + 1 < count()) ++index_;
}

void ScanView::previous() {
  if (index_ > 0) --index_;
}

Status ScanView::show(std::size_t index) {
  if (index >= count())
    return makeError(std::string(volume_ ? "slice " : "image ") + std::to_string(index) +
                     " out of range (the series has " + std::to_string(count()) +
                     (volume_ ? " slices)" : " images)"));
  index_ = index;
  return {};
}

void ScanView::setWindow(const scans::Window& w) { window_ = {w.centre, std::max(w.width, 1e-6)}; }

void ScanView::apply(ScanCommand command) {
  if (!isOpen()) return;
  switch (command) {
    case ScanCommand::Next:
      next();
      break;
    case ScanCommand::Previous:
      previous();
      break;
    case ScanCommand::WiderWindow:
      setWindow({window_.centre, window_.width * 1.25});
      break;
    case ScanCommand::NarrowerWindow:
      setWindow({window_.centre, window_.width / 1.25});
      break;
    case ScanCommand::LevelUp:
      setWindow({window_.centre + 0.1 * window_.width, window_.width});
      break;
    case ScanCommand::LevelDown:
      setWindow({window_.centre - 0.1 * window_.width, window_.width});
      break;
    case ScanCommand::ResetWindow:
      window_ = openedWindow_;
      break;
  }
}

std::string ScanView::positionLabel() const {
  if (!isOpen()) return "";
  return std::string(volume_ ? "slice " : "image ") + std::to_string(index_ + 1) + "/" +
         std::to_string(count());
}

std::string ScanView::titleLabel() const {
  std::string t = modality_;
  if (!description_.empty()) t += "  " + description_;
  if (!date_.empty()) t += "  " + prettyDate(date_);
  return t;
}

std::array<std::string, 4> ScanView::edgeLetters() const {
  std::array<double, 3> row{1, 0, 0}, col{0, 1, 0};
  bool known = true;
  if (volume_) {
    row = volume_->rowDirection;
    col = volume_->columnDirection;
  } else if (!frames_.empty()) {
    const auto& g = images_[frames_[index_].first].header.geometry;
    known = g.hasOrientation;
    row = g.rowDirection;
    col = g.columnDirection;
  }
  if (!known) return {"", "", "", ""};
  // Columns increase to the right along rowDirection; rows increase downwards along columnDirection.
  return {orientationLetters(negate(row)), orientationLetters(row), orientationLetters(negate(col)),
          orientationLetters(col)};
}

cv::Mat ScanView::currentImage() const {
  if (!isOpen()) return {};
  scans::Image8 img;
  if (volume_) {
    const auto& v = *volume_;
    const std::size_t plane = static_cast<std::size_t>(v.columns) * v.rows;
    const std::uint8_t* pad = v.padding.empty() ? nullptr : v.padding.data() + plane * index_;
    img = scans::renderGrey(v.voxels.data() + plane * index_, v.columns, v.rows, window_,
                            v.invertedForDisplay, pad);
  } else {
    const auto [i, f] = frames_[index_];
    auto r = scans::renderFrame(images_[i], f, window_);
    if (!r) return {};
    img = std::move(r).value();
  }
  cv::Mat m(static_cast<int>(img.height), static_cast<int>(img.width), img.channels == 3 ? CV_8UC3 : CV_8UC1,
            img.pixels.data());
  cv::Mat bgr;
  cv::cvtColor(m, bgr, img.channels == 3 ? cv::COLOR_RGB2BGR : cv::COLOR_GRAY2BGR);
  return bgr;
}

void ScanView::compose(int width, int height, cv::Mat& canvas, gfx::FrameContent& frame) const {
  canvas.create(height, width, CV_8UC3);
  canvas.setTo(cv::Scalar(0, 0, 0));
  frame.clear();
  frame.clearColor = glm::vec4(0, 0, 0, 1);
  frame.video = &canvas;
  if (!isOpen()) {
    frame.overlay.text("no scan selected", {20.0f, height / 2.0f}, 18, glm::vec4(1));
    return;
  }
  const cv::Mat img = currentImage();
  if (!img.empty()) {
    // Fit with square pixels (pixel spacing), letterboxed.
    double sx = 1.0, sy = 1.0;
    if (volume_) {
      sx = volume_->spacing[0];
      sy = volume_->spacing[1];
    } else {
      const auto& g = images_[frames_[index_].first].header.geometry;
      if (g.hasSpacing) {
        sx = g.spacingX;
        sy = g.spacingY;
      }
    }
    const double physW = img.cols * sx, physH = img.rows * sy;
    const double scale = std::min((width - 40) / physW, (height - 60) / physH);
    const int w = std::max(1, static_cast<int>(std::lround(physW * scale)));
    const int h = std::max(1, static_cast<int>(std::lround(physH * scale)));
    const cv::Rect roi((width - w) / 2, (height - h) / 2, w, h);
    cv::resize(img, canvas(roi), cv::Size(w, h), 0, 0, cv::INTER_LINEAR);
  }
  const glm::vec4 white(1), soft(0.85f, 0.9f, 1.0f, 1.0f);
  frame.overlay.text(titleLabel(), {8.0f, 18.0f}, 12, white);
  frame.overlay.text(positionLabel(), {10.0f, static_cast<float>(height - 10)}, 16, white);
  char wl[64];
  std::snprintf(wl, sizeof(wl), "W %.0f  L %.0f", window_.width, window_.centre);
  frame.overlay.text(wl, {static_cast<float>(width - 130), static_cast<float>(height - 10)}, 14, soft);
  const auto letters = edgeLetters();
  frame.overlay.text(letters[0], {6.0f, height / 2.0f + 6}, 18, soft);
  frame.overlay.text(letters[1], {static_cast<float>(width - 24), height / 2.0f + 6}, 18, soft);
  frame.overlay.text(letters[2], {width / 2.0f - 6, 44.0f}, 18, soft);
  frame.overlay.text(letters[3], {width / 2.0f - 6, static_cast<float>(height - 30)}, 18, soft);
}

}  // namespace ts::scanview
