#pragma once
// How far the jaws spread across the shaft, measured in the image (thesis
// §4.1.1's "jaw opening" feature; docs/MENUS.md "Gestures"). The tracker gives
// the strip centre, the shaft's image direction and its breadth; ahead of the
// strip (over the jaws) each cross-section perpendicular to the shaft is read
// for runs of grey (steel) pixels, and its spread is the extent from the
// outermost run on one side to the outermost on the other. Open blades leave
// tissue between them, at the axis too, often wider than a blade: a walk out
// from the axis would end there and read them as closed. Closed jaws span
// about 0.7 breadths; open ones grow with the distance from the hinge.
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
  double reachBreadths = 2.5;  // the farthest from the axis a blade is looked for
  // A run of steel counts when at least this long (a blade shows 0.35-0.75 breadths across,
  // its thickness to its width; shorter runs are stray grey pixels of tissue or noise) ...
  double minRunBreadths = 0.1;
  // ... where non-steel gaps up to this long inside it are bridged (sensor noise lifts
  // single pixels of a dark, shadowed blade over the saturation cut).
  double bridgeBreadths = 0.13;
  double maxSaturation = 0.12;  // steel is grey: HSV saturation at most this (the pale rim of fat beside a
                                // jaw lies between 0.12 and 0.22)
  double minValue = 0.12;       // and not the dark border outside the FOV (HSV value 0-1)
  int minSections = 2;          // fewer cross-sections inside the image: no measurement
};

// Whether the nearest pixel to `p` is steel (grey and not dark) by `params`' colour test;
// false outside the image.
bool steelAt(const cv::Mat& bgr, const Eigen::Vector2d& p, const JawSpreadParams& params);

// The largest spread (extent of the counted steel runs / breadth) over the cross-sections, or
// nothing when too few lie inside the image or the inputs are degenerate.
// `bgr` CV_8UC3; `shaftDirPx` unit, from the tip towards the entry.
std::optional<double> measureJawSpread(const cv::Mat& bgr, const Eigen::Vector2d& tipPx,
                                       const Eigen::Vector2d& shaftDirPx, double breadthPx,
                                       const JawSpreadParams& params = {});

}  // namespace ts::vision
