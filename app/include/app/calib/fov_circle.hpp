#pragma once
// The scope's circular field of view: a bright disc inside a dark border.
// Detection: Otsu threshold of the (mean) image → the largest bright region →
// its outer boundary away from the image edges → least-squares circle; then
// each of 720 rays from the centre finds the sub-pixel crossing of the level
// half-way between the local inside and outside grey levels, and a geometric
// least-squares fit with outlier rejection gives the circle.
// No circle (std::nullopt) when the bright region touches all four image edges
// (a rectangular camera), when the border is not clearly darker, when too
// little of the boundary is visible, or when the border is not round (most
// rays find no edge on the fitted circle: a letterbox).
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "app/camera/camera_file.hpp"

namespace ts::calib {

// `image`: 8-bit or float, one or three channels (use the mean of the frames).
std::optional<camera::FovCircle> detectFovCircle(const cv::Mat& image);

// Geometric least-squares circle through points (algebraic Kåsa fit, then
// Gauss-Newton on the distances). nullopt for fewer than 3 points or a degenerate set.
std::optional<camera::FovCircle> fitCircle(const std::vector<cv::Point2d>& points);

}  // namespace ts::calib
