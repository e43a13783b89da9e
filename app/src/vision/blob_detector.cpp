#include "app/vision/blob_detector.hpp"

#include <algorithm>
#include <cmath>

namespace ts::vision {

namespace {
constexpr int kTile = 16;
}

BlobDetector::BlobDetector(const ColourClassifier& classifier, camera::FovCircle fov,
                           BlobDetectorOptions options)
    : classifier_(classifier), fov_(fov), options_(options) {}

void BlobDetector::rowSpan(int y, int& x0, int& x1) const {
  const double dy = y - fov_.cy;
  const double h2 = fov_.radius * fov_.radius - dy * dy;
  if (h2 <= 0) {
    x0 = x1 = 0;
    return;
  }
  const double h = std::sqrt(h2);
  // Pixel centres strictly inside the circle.
  x0 = static_cast<int>(std::ceil(fov_.cx - h));
  x1 = static_cast<int>(std::floor(fov_.cx + h)) + 1;
}

void BlobDetector::detect(const cv::Mat& bgr, cv::Rect window, std::uint8_t toolMask,
                          std::vector<Blob>& out) {
  out.clear();
  window &= cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (window.empty() || toolMask == 0) return;
  const int tw = (window.width + kTile - 1) / kTile, th = (window.height + kTile - 1) / kTile;
  tiles_.assign(static_cast<std::size_t>(tw * th), 0);
  bool any = false;
  // Pass 1: the even-x, even-y grid.
  for (int y = window.y + (window.y & 1); y < window.br().y; y += 2) {
    int x0, x1;
    rowSpan(y, x0, x1);
    x0 = std::max(x0, window.x);
    x1 = std::min(x1, window.br().x);
    x0 += x0 & 1;
    const std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* trow = tiles_.data() + static_cast<std::size_t>((y - window.y) / kTile * tw);
    for (int x = x0; x < x1; x += 2) {
      const std::uint8_t* p = row + 3 * x;
      if (classifier_.classify(p[0], p[1], p[2]) & toolMask) {
        trow[(x - window.x) / kTile] = 1;
        any = true;
      }
    }
  }
  if (!any) return;
  // Tiles with grid foreground, grown by one tile, grouped into disjoint rectangles.
  std::vector<cv::Rect> rects;
  for (int ty = 0; ty < th; ++ty) {
    for (int tx = 0; tx < tw; ++tx) {
      if (!tiles_[static_cast<std::size_t>(ty * tw + tx)]) continue;
      cv::Rect r(window.x + (tx - 1) * kTile, window.y + (ty - 1) * kTile, 3 * kTile, 3 * kTile);
      rects.push_back(r & window);
    }
  }
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < rects.size(); ++j) {
        if ((rects[i] & rects[j]).area() > 0) {
          rects[i] |= rects[j];
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          break;
        }
      }
    }
  }
  window_ = window;
  for (const cv::Rect& r : rects) processRegion(bgr, r, toolMask & static_cast<std::uint8_t>(0x7f), out);
}

void BlobDetector::processRegion(const cv::Mat& bgr, cv::Rect region, std::uint8_t toolMask,
                                 std::vector<Blob>& out) {
  // Classes on the region grown by 2 px (the opening's reach); outside the
  // frame, the FOV circle or the grown region counts as background.
  const cv::Rect e = cv::Rect(region.x - 2, region.y - 2, region.width + 4, region.height + 4) & window_;
  const int ew = e.width, eh = e.height;
  classes_.assign(static_cast<std::size_t>(ew * eh), 0);
  for (int y = e.y; y < e.br().y; ++y) {
    int x0, x1;
    rowSpan(y, x0, x1);
    x0 = std::max(x0, e.x);
    x1 = std::min(x1, e.br().x);
    const std::uint8_t* row = bgr.ptr<std::uint8_t>(y);
    std::uint8_t* c = classes_.data() + static_cast<std::size_t>((y - e.y) * ew - e.x);
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = row + 3 * x;
      c[x] = classifier_.classify(p[0], p[1], p[2]) & toolMask;
    }
  }
  // Opening as separable 3-wide AND then OR passes over the whole grown
  // region (outside it counts as background). Erosion values are exact on
  // the region grown by 1 and dilation values on the region itself, which is
  // all the labelling reads.
  const std::size_t ewz = static_cast<std::size_t>(ew);
  tmp_.assign(classes_.size(), 0);
  eroded_.assign(classes_.size(), 0);
  opened_.assign(classes_.size(), 0);
  for (int y = 0; y < eh; ++y) {
    const std::uint8_t* c = classes_.data() + static_cast<std::size_t>(y) * ewz;
    std::uint8_t* t = tmp_.data() + static_cast<std::size_t>(y) * ewz;
    for (int x = 1; x + 1 < ew; ++x) t[x] = c[x - 1] & c[x] & c[x + 1];
  }
  for (int y = 1; y + 1 < eh; ++y) {
    const std::uint8_t* t0 = tmp_.data() + static_cast<std::size_t>(y - 1) * ewz;
    const std::uint8_t* t1 = t0 + ewz;
    const std::uint8_t* t2 = t1 + ewz;
    std::uint8_t* er = eroded_.data() + static_cast<std::size_t>(y) * ewz;
    for (int x = 0; x < ew; ++x) er[x] = t0[x] & t1[x] & t2[x];
  }
  for (int y = 0; y < eh; ++y) {
    const std::uint8_t* er = eroded_.data() + static_cast<std::size_t>(y) * ewz;
    std::uint8_t* t = tmp_.data() + static_cast<std::size_t>(y) * ewz;
    t[0] = ew > 1 ? (er[0] | er[1]) : er[0];
    for (int x = 1; x + 1 < ew; ++x) t[x] = er[x - 1] | er[x] | er[x + 1];
    if (ew > 1) t[ew - 1] = er[ew - 2] | er[ew - 1];
  }
  for (int y = 0; y < eh; ++y) {
    const std::uint8_t* t1 = tmp_.data() + static_cast<std::size_t>(y) * ewz;
    const std::uint8_t* t0 = y > 0 ? t1 - ewz : nullptr;
    const std::uint8_t* t2 = y + 1 < eh ? t1 + ewz : nullptr;
    std::uint8_t* op = opened_.data() + static_cast<std::size_t>(y) * ewz;
    for (int x = 0; x < ew; ++x)
      op[x] = static_cast<std::uint8_t>(t1[x] | (t0 ? t0[x] : 0) | (t2 ? t2[x] : 0));
  }
  // 8-connected labelling per tool bit.
  labels_.assign(classes_.size(), 0);
  const double r2edge = (fov_.radius - 1.5) * (fov_.radius - 1.5);
  for (int bit = 0; bit < 7; ++bit) {
    const std::uint8_t b = static_cast<std::uint8_t>(1u << bit);
    if (!(toolMask & b)) continue;
    std::fill(labels_.begin(), labels_.end(), 0);
    int next = 0;
    for (int y = region.y; y < region.br().y; ++y) {
      for (int x = region.x; x < region.br().x; ++x) {
        const std::size_t i = static_cast<std::size_t>((y - e.y) * ew + (x - e.x));
        if (!(opened_[i] & b) || labels_[i]) continue;
        ++next;
        Blob blob;
        blob.tool = bit;
        stack_.clear();
        stack_.push_back(static_cast<int>(i));
        labels_[i] = next;
        while (!stack_.empty()) {
          const int k = stack_.back();
          stack_.pop_back();
          const int px = e.x + k % ew, py = e.y + k / ew;
          blob.pixels.emplace_back(px, py);
          const double fx = px - fov_.cx, fy = py - fov_.cy;
          if (fx * fx + fy * fy > r2edge || px <= window_.x || py <= window_.y || px >= window_.br().x - 1 ||
              py >= window_.br().y - 1)
            blob.touchesFovEdge = true;
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int qx = px + dx, qy = py + dy;
              if (qx < region.x || qy < region.y || qx >= region.br().x || qy >= region.br().y) continue;
              const std::size_t j = static_cast<std::size_t>((qy - e.y) * ew + (qx - e.x));
              if ((opened_[j] & b) && !labels_[j]) {
                labels_[j] = next;
                stack_.push_back(static_cast<int>(j));
              }
            }
          }
        }
        if (static_cast<int>(blob.pixels.size()) < options_.minArea) continue;
        if (options_.computeFeatures) {
          computeBlobFeatures(blob);
        } else {
          double sx = 0, sy = 0;
          int x0 = blob.pixels[0].x, x1 = x0, y0 = blob.pixels[0].y, y1 = y0;
          for (const cv::Point& p : blob.pixels) {
            sx += p.x;
            sy += p.y;
            x0 = std::min(x0, p.x);
            x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y);
            y1 = std::max(y1, p.y);
          }
          blob.area = static_cast<int>(blob.pixels.size());
          blob.centroid = {sx / blob.area, sy / blob.area};
          blob.bbox = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
        }
        out.push_back(std::move(blob));
      }
    }
  }
}

}  // namespace ts::vision
