#pragma once
// How a closed contour is measured (thesis §3.3.1) and compared with a true
// region (future work §5.3.2: pixel counts hide shape errors).
//
// Area in pixels is the thesis's criterion: the number of pixels of the
// filled contour. A pixel counts when its centre lies inside the closed
// polyline (even–odd rule, pixel (0,0) centred on (0,0)), so the count is an
// unbiased estimate of the enclosed area; cv::fillPoly would also count every
// pixel the outline touches (+ about half the perimeter). polygonArea() gives
// the exact (shoelace) area of the polyline for comparison.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace ts::interaction {

using Polyline2 = std::vector<Eigen::Vector2d>;  // closed: last joins first
using Polyline3 = std::vector<Eigen::Vector3d>;

// CV_8UC1 of `size`: 255 where the pixel centre is inside `contour`, else 0.
[[nodiscard]] cv::Mat rasterizeContour(const Polyline2& contour, cv::Size size);
// Shoelace area of the closed polyline, px² (positive either way round).
[[nodiscard]] double polygonArea(const Polyline2& contour);
// Area enclosed by a closed 3D curve, projected on the best-fit plane of
// `planePoints` (least squares, through their centroid, normal = smallest
// principal axis); mm² when the points are in mm.
[[nodiscard]] double planarArea(const Polyline3& curve, const Polyline3& planePoints);
// Mean of the points of a closed polyline (where the area label goes).
[[nodiscard]] Eigen::Vector2d centroid(const Polyline2& contour);

// A contour's mask against a true mask (both CV_8UC1 of one size, non-zero =
// inside). Boundary pixels are the mask's pixels with a 4-neighbour outside;
// distances are Euclidean (exact distance transform) between the two
// boundaries, symmetric: the mean over both boundaries' pixels, and the
// largest of either's distances (Hausdorff).
struct RegionComparison {
  double areaPx = 0, truthAreaPx = 0;
  double areaErrorPct = 0;  // 100 · |area − truth| / truth
  double iou = 0, dice = 0;
  double meanDistancePx = 0, hausdorffPx = 0;
};
[[nodiscard]] RegionComparison compareRegions(const cv::Mat& mask, const cv::Mat& truth);

}  // namespace ts::interaction
