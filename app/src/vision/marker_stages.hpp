#pragma once
// Private to app/vision: the stages of measureMarker (marker_measurement.hpp).
//   collectEdges   (marker_edges.cpp)    sub-pixel silhouette edges on lines
//                                        across the strip and along the shaft;
//   solveCylinder  (marker_cylinder.cpp) tangent planes -> axis point, the
//                                        strip's boundaries -> strip tilt ->
//                                        position, axis, confidence;
//   measureAlong   (marker_measurement.cpp) both, then the consistency check
//                                        and its re-solves on anchored edges;
//   measureMarker  retries from other start directions when weakly supported.
#include <cstddef>
#include <limits>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "app/camera/camera_model.hpp"
#include "app/vision/blob.hpp"
#include "app/vision/marker_measure_params.hpp"
#include "app/vision/marker_measurement.hpp"
#include "app/vision/tool_spec.hpp"
#include "silhouette_edges.hpp"

namespace ts::vision::stages {

using edges::V2;
using edges::V3;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline double radians(double deg) { return deg * CV_PI / 180.0; }

// What every stage reads about the one blob being measured.
struct MarkerContext {
  const cv::Mat& bgr;
  const Blob& blob;
  const ToolSpec& spec;
  const camera::CameraModel& camera;
  const MarkerMeasureParams& params;
  V2 c0;                  // blob centroid, px
  camera::FovCircle fov;  // the scope's field of view (or the frame)
  V3 markerColour;        // mean BGR over the blob's pixels
  double markerSat = 0;   // its saturation

  MarkerContext(const cv::Mat& image, const Blob& marker, const ToolSpec& tool,
                const camera::CameraModel& intrinsics, const MarkerMeasureParams& numbers);
  // q at least params.fovMarginPx inside the FOV and the image.
  [[nodiscard]] bool inFov(const V2& q) const;
};

// The frame the scan lines are laid in: u along the shaft (towards it from
// the blob), n across; the blob's extents [a0, a1] along u and [b0, b1]
// across, px from c0, the middle `mid` of the latter and the padded half
// breadth `hb`.
struct ScanFrame {
  V2 u{1, 0}, n{0, 1};
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0, mid = 0, hb = 0;
};

// Silhouette edge points, px, on the -n (lo) and +n (hi) sides; the first
// stripLo / stripHi of each come from the lines across the strip, the rest
// from the lines following the shaft.
struct EdgeSet {
  std::vector<V2> lo, hi;
  std::size_t stripLo = 0, stripHi = 0;
};

// The shaft-following lines of a measurement's last edge pass: how many lay
// inside the FOV and how many silhouette edges (both sides) they accepted.
struct ShaftSupport {
  int lines = 0, edges = 0;
  int stripEdges = 0;         // edges the lines across the strip found (both sides)
  bool contradicted = false;  // the consistency check failed
  // Accepted edges per edge the lines should give (two each); 0 without lines.
  [[nodiscard]] double ratio() const { return lines > 0 ? edges / (2.0 * lines) : 0.0; }
};

struct CollectedEdges {
  ScanFrame frame;
  EdgeSet edges;
  ShaftSupport support;
};

// Edge collection from the start direction u0: params.edgePasses passes of
// lines across the strip and, when the shaft was found, along it. With
// anchorFirstPass, the direction the first passes turn onto is fitted through
// anchoredEdges (an organ's edge along one side of the shaft does not turn it
// onto itself; not by default: where another tool's shaft hides part of the
// strip, the strip's edges are that shaft's).
CollectedEdges collectEdges(const MarkerContext& ctx, const V2& u0, bool shaftFound, bool anchorFirstPass);

// Of one side's edges (the first nStrip from the strip's lines), the strip's
// and the shaft edges on the line through the strip edges' mean and the shaft
// edge that most shaft edges lie within params.anchorTolerancePx of
// (undistorted coordinates, where a silhouette is straight); px unchanged
// when there are too few.
std::vector<V2> anchoredEdges(const std::vector<V2>& px, std::size_t nStrip, const MarkerContext& ctx);

// The two estimates of the axis tilt out of the image plane the consistency
// check compares (radians), and how far the strip's own edges lie off the
// fitted silhouette lines (median, px). Filled as far as the solve got; 0 for
// what it did not reach.
struct TiltEvidence {
  double convergence = 0;  // from the silhouettes' convergence (n1 x n2)
  double strip = 0;        // from the strip's width
  double stripOffLinePx = 0;
};

struct CylinderSolve {
  MarkerMeasurement measurement;
  TiltEvidence evidence;
};

// Cylinder solve of one edge set: undistorted silhouette lines -> tangent
// planes -> the axis point beside the strip; the strip's boundaries -> the
// axis tilt (stripTilt) -> the strip centre, the axis, the confidence.
CylinderSolve solveCylinder(const MarkerContext& ctx, const ScanFrame& frame, const EdgeSet& es);

}  // namespace ts::vision::stages
