#pragma once
// The one refinement path of a seed contour on an image, shared by
// `toolsight contour --refine snake` and the viewer (issue 12 §2): the
// active contour (active_contour.hpp) initialised by the seed contour with the
// seeds as soft anchors, then a closed spline through the snake's points,
// sampled as densely as the seed contour, so both curves are measured alike.
//
// liftToPlane gives a 2D contour its 3D curve: each pixel's viewing ray
// (undistorted pinhole) met with the best-fit plane of the 3D seeds, the
// plane planarArea measures on (contour_metrics.hpp).
#include <optional>

#include "app/interaction/active_contour.hpp"
#include "app/interaction/contour_metrics.hpp"
#include "app/interaction/frame_input.hpp"
#include "app/interaction/pinhole_projection.hpp"
#include "core/result.hpp"

namespace ts::interaction {

struct SnakeRefinement {
  Polyline2 contour;   // dense (about spacingPx apart), closed
  int iterations = 0;  // the snake's steps, all passes
};

// image: 8-bit grey or BGR; contour: the seed contour (closed); seeds: its seeds in px;
// blind: as refineContour's (e.g. instrumentMask). Fails as refineContour does.
Result<SnakeRefinement> refineSeedContour(const cv::Mat& image, const Polyline2& contour,
                                          const Polyline2& seeds, const ActiveContourParams& snake,
                                          double spacingPx, const cv::Mat& blind = cv::Mat());

// Where the tools cover the image, as a blind mask for the snake (CV_8UC1 of `size`, 255 on a
// tool): each trusted tool's shaft from its tip along shaftDirPx to the image's edge (a disc at
// the tip when the direction is unknown), diameterMm wide at the tip's depth (f·d/z px). The
// pointer tool rests on the last seed when the hold closes the contour; its shaft's edges are
// not the organ's.
cv::Mat instrumentMask(const FrameInput& frame, cv::Size size, const PinholeProjection& projection,
                       double diameterMm);

// The contour's points on the best-fit plane of planePoints (camera mm): nullopt when the projection
// is unset, there are fewer than 3 plane points, or a ray misses the plane in front of the camera.
std::optional<Polyline3> liftToPlane(const Polyline2& contourPx, const Polyline3& planePoints,
                                     const PinholeProjection& projection);

}  // namespace ts::interaction
