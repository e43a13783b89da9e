#pragma once
// Sub-pixel measurement of a strip marker on a cylindrical shaft, and its 3D
// position (beyond thesis §2.4, eq. 2):
//  1. the shaft's image direction from the marker blob and the grey shaft
//     (of the two ways along it, the one that keeps the full breadth: the
//     jaws beyond the strip are grey too, but narrower);
//  2. silhouette edges to sub-pixel along many scan lines perpendicular to it,
//     across the strip and along the shaft (colour unmixing against the local
//     background, integrated across the edge: unbiased for any symmetric blur);
//  3. edge points undistorted and fitted with two lines = two planes through
//     the camera centre tangent to the cylinder of radius d/2; the axis is the
//     line at distance d/2 behind both (the general form of Z = f·d/d1, which
//     is its on-axis case; equivalently D = r / sin(theta/2));
//  4. the strip's two boundaries along lines parallel to the axis, back-
//     projected onto the cylinder: the strip centre on the axis gives x, y, z.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>

#include "app/camera/camera_model.hpp"
#include "app/vision/blob.hpp"
#include "app/vision/marker_measure_params.hpp"
#include "app/vision/tool_spec.hpp"

namespace ts::vision {

struct MarkerMeasurement {
  bool ok = false;
  std::string failure;                  // why not, when !ok
  Eigen::Vector2d pixel{0, 0};          // image of the strip centre on the axis (distorted pixels)
  double breadthPx = 0;                 // silhouette distance across the shaft at the strip, px
  Eigen::Vector3d positionMm{0, 0, 0};  // strip centre on the shaft axis, camera frame
  Eigen::Vector3d axis{0, 0, 0};        // unit shaft direction, from the tip towards the shaft (entry)
  double stripWidthMm = 0;              // measured strip width: a consistency check against the spec
  double edgeRmsPx = 0;                 // RMS residual of the silhouette fit
  int edgePoints = 0;
  double confidence = 0;  // 0..1
  // The shaft-following lines of the edge pass measured (inside the FOV) and the
  // silhouette edges they accepted (both sides; two per line on a whole shaft).
  int shaftLines = 0, shaftEdges = 0;
  // Edges the solve used per edge its scan offered (two per shaft line inside the FOV
  // and those found across the strip), 0..1: about 1 for a whole shaft, small when
  // the solve stood on a few edges (a hidden shaft, or a re-solve on the strip alone).
  // Independent of the marker's size in px.
  double edgeSupport = 0;
  // The first solve failed and this one is from another start direction (measureMarker's
  // retries): it stands on edges the first pass did not choose.
  bool retried = false;
};

// The stages (app/src/vision/marker_stages.hpp) run from the shaft direction
// of step 1; a measurement that fails the consistency check of the strip's
// tilt against the silhouettes' and whose shaft edges are weakly supported is
// re-measured from other start directions. params: the tunable numbers.
MarkerMeasurement measureMarker(const cv::Mat& bgr, const Blob& blob, const ToolSpec& spec,
                                const camera::CameraModel& camera, const MarkerMeasureParams& params = {});

// Thesis eq. (2), kept for comparison: Z = f·d/d1 with d1 the blob breadth.
double thesisDepthMm(const Blob& blob, const ToolSpec& spec, const camera::CameraModel& camera);

}  // namespace ts::vision
