#pragma once
// How far the jaws spread across the shaft, measured in the image (thesis
// §4.1.1's "jaw opening" feature; docs/MENUS.md "Gestures"). The tracker gives
// the strip centre, the shaft's image direction and its breadth; ahead of the
// strip (over the jaws) cross-sections perpendicular to the shaft are walked
// outwards from the axis on both sides over grey (steel) pixels, a gap of
// tissue longer than maxGapBreadths ending a side. Closed jaws span about 0.7
// breadths; open ones grow with the distance from the hinge.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <optional>

namespace ts::vision {

struct JawSpreadParams {
  // Cross-sections from nearAlong to farAlong breadths ahead of the strip centre: the
  // hinge sits 0.6 diameters ahead (half the 2 mm strip + the 2 mm housing on a 5 mm
  // shaft), the jaw ends 2.6 ahead, foreshortened by the shaft's tilt.
  double nearAlong = 1.2;
  double farAlong = 2.2;
  int sections = 6;
  double reachBreadths = 2.5;    // the farthest from the axis a blade is looked for
  double maxGapBreadths = 0.45;  // non-steel run that ends a side (the gap between open blades is shorter)
  double maxSaturation = 0.12;   // steel is grey: HSV saturation at most this (the pale rim of fat beside a
                                 // jaw lies between 0.12 and 0.22)
  double minValue = 0.12;        // and not the dark border outside the FOV (HSV value 0-1)
  int minSections = 2;           // fewer cross-sections inside the image: no measurement
};

// Whether the nearest pixel to `p` is steel (grey and not dark) by `params`' colour test;
// false outside the image.
bool steelAt(const cv::Mat& bgr, const Eigen::Vector2d& p, const JawSpreadParams& params);

// The largest spread (both sides' reach / breadth) over the cross-sections, or
// nothing when too few lie inside the image or the inputs are degenerate.
// `bgr` CV_8UC3; `shaftDirPx` unit, from the tip towards the entry.
std::optional<double> measureJawSpread(const cv::Mat& bgr, const Eigen::Vector2d& tipPx,
                                       const Eigen::Vector2d& shaftDirPx, double breadthPx,
                                       const JawSpreadParams& params = {});

}  // namespace ts::vision
