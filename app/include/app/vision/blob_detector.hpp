#pragma once
// Colour segmentation + opening + connected components, restricted to the FOV
// circle and to a search window (thesis §2.3 steps 3-7).
//
// Speed: a 3x3 opening keeps only pixels that lie in a fully foreground 3x3
// square, and every such square contains a pixel with even x and even y. So
// the full frame is first classified on that quarter-density grid; only the
// 16x16 tiles (plus one tile around) where the grid found foreground are then
// classified at full resolution, opened and labelled. The blobs are exactly
// those of classify -> open -> label on the whole window.
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/vision/blob.hpp"
#include "app/vision/colour_classifier.hpp"

namespace ts::vision {

struct BlobDetectorOptions {
  int minArea = 12;             // px, after opening
  bool computeFeatures = true;  // false: area, centroid, bbox only
};

class BlobDetector {
 public:
  BlobDetector(const ColourClassifier& classifier, camera::FovCircle fov, BlobDetectorOptions options = {});

  // Blobs of the tools in `toolMask` inside `window` (clipped to the frame and
  // the FOV circle). `bgr` is CV_8UC3.
  void detect(const cv::Mat& bgr, cv::Rect window, std::uint8_t toolMask, std::vector<Blob>& out);

 private:
  void processRegion(const cv::Mat& bgr, cv::Rect region, std::uint8_t toolMask, std::vector<Blob>& out);
  void rowSpan(int y, int& x0, int& x1) const;  // FOV span of row y, [x0, x1)

  const ColourClassifier& classifier_;
  camera::FovCircle fov_;
  cv::Rect window_;
  BlobDetectorOptions options_;
  std::vector<std::uint8_t> tiles_, classes_, tmp_, eroded_, opened_;
  std::vector<int> labels_, stack_;
};

}  // namespace ts::vision
