#pragma once
// The tunable numbers of measureMarker (marker_measurement.hpp), one field per
// decision, each with its unit and the reason for its value. The defaults are
// the values the tracker's report figures (docs/TRACKING.md) were measured
// with. Pure arithmetic (midpoints, degrees to radians, "not found" sentinels)
// stays in the code.
#include <array>

namespace ts::vision {

struct MarkerMeasureParams {
  // --- Entry ---------------------------------------------------------------
  // Fewest blob pixels worth measuring, pixels: below it the blob's extents
  // and mean colour are noise.
  int minBlobPixels = 6;
  // Distance from the FOV rim (and the image border) a sample must keep, px:
  // the rim's vignetting is neither shaft nor tissue.
  double fovMarginPx = 1.0;

  // --- Edge collection (scan lines across the shaft) -------------------------
  // Edge passes. Every pass but the last turns the scan direction onto the
  // direction its edges give, so the last one scans perpendicular to the
  // silhouettes rather than to the blob's first guess.
  int edgePasses = 2;
  // Added to half the blob's extent across the shaft, px: the extent runs
  // between pixel centres, the silhouette lies half a pixel beyond them.
  double halfBreadthPadPx = 0.5;
  // Reach of a scan line beyond the expected silhouette on each side, px:
  // room for the blur and a breadth error of the blob without reaching far
  // into the background.
  double scanReachPx = 7.0;
  // A blob pixel counts as on the strip's side edge within this distance of
  // the blob's extreme across the shaft, px.
  double stripSideBandPx = 2.5;
  // Lines across the strip stop this far inside the ends of the strip's
  // stretch of silhouette, px: at those ends the strip's round boundary meets
  // the silhouette tangentially.
  double stripSideInsetPx = 1.5;
  // Spacing of the lines across the strip, px along the shaft.
  double stripLineStepPx = 0.5;
  // An edge on a line across the strip is kept only when the strip's colour
  // fills [from, to] px inside the edge: otherwise the edge's inside colour
  // is the shaft's grey behind a sliver of strip.
  double stripBehindFromPx = 2.0;
  double stripBehindToPx = 4.25;
  // "The strip's colour": saturation at least this fraction of the blob's
  // mean saturation.
  double stripBehindSaturation = 0.7;
  // Where the shaft-following lines start beyond the blob's far end, px:
  // clear of the strip's boundary blur.
  double shaftStartPx = 3.0;
  // Length of the shaft followed, in padded half breadths, clamped to
  // [min, max] px: long enough to fix the silhouettes' direction, short
  // enough to stay on the straight shaft near the strip.
  double shaftLengthHalfBreadths = 5.0;
  double shaftLengthMinPx = 10.0;
  double shaftLengthMaxPx = 120.0;
  // Spacing of the shaft-following lines, px along the shaft.
  double shaftLineStepPx = 1.0;
  // The first shaft line's half breadth is the padded half breadth less this,
  // px (the unpadded half extent of the blob).
  double shaftHalfInsetPx = 0.5;
  // A shaft edge more than this from where the previous line puts it is a
  // highlight or a vein, not the silhouette, px.
  double shaftEdgeJumpPx = 3.0;
  // Smallest half breadth a shaft line is centred with, px: a narrower one
  // is a line that has lost the silhouette.
  double shaftMinHalfBreadthPx = 3.0;
  // Smallest residual the robust line fit assumes, px: sub-pixel edges are
  // not better than this, and a perfect fit must not reject every point.
  double lineFitMinResidualPx = 0.1;
  // Largest turn of the scan direction between edge passes, deg: a larger
  // one means the first pass's edges followed something else.
  double maxPassTurnDeg = 30.0;
  // Fewest edge points on one side that a line is fitted through; also the
  // fewest strip edges per side for the strip-anchored re-solves.
  int minEdgesPerSide = 4;

  // --- Strip-anchored edges ------------------------------------------------
  // A shaft edge is on a candidate line through the strip's edges within this
  // distance, px (undistorted): a silhouette is straight there.
  double anchorTolerancePx = 0.5;
  // Candidate lines are drawn only to shaft edges at least this far from the
  // strip edges' mean, px: a nearer one gives a poorly defined direction.
  double anchorMinSpanPx = 5.0;

  // --- Cylinder solve: the strip's boundaries --------------------------------
  // Lines along the shaft on which the strip's two boundaries are measured,
  // as offsets across the shaft in half breadths: spread over the middle of
  // the strip, where its boundary is well inside the silhouette.
  std::array<double, 9> boundaryLineOffsets{-0.6, -0.45, -0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6};
  // A boundary line samples from this far beyond the blob's ends, px.
  double boundarySampleReachPx = 4.5;
  // The background colour beside each end is the mean over [near, far] px
  // beyond it, and the boundary integration starts at `near`.
  double boundaryOutsideNearPx = 2.5;
  double boundaryOutsideFarPx = 4.0;
  // Unmixed inside fractions are clamped to [lo, hi]: noise may push them
  // past 0 and 1, a clamp at exactly 0 and 1 would bias the integral.
  double unmixClampLo = -0.5;
  double unmixClampHi = 1.5;
  // The strip's own colour on a line is the mean over its core: the middle
  // this fraction of the first boundaries' span on each side of the centre,
  // at least the minimum, px.
  double stripCoreFraction = 0.25;
  double stripCoreMinPx = 0.5;
  // Fewest lines with both boundaries for a strip width.
  int minBoundaryLines = 2;

  // --- Cylinder solve: the axis -------------------------------------------
  // Step along the image axis line that, with the ray through the
  // silhouettes' midpoint, spans the plane holding the axis (normalised image
  // units: any small non-zero step spans the same plane).
  double axisPlaneStep = 0.01;
  // Step along the axis whose projection tells which way the axis points in
  // the image, mm.
  double axisOrientStepMm = 1.0;

  // --- Strip tilt (width(tau) = marker width) --------------------------------
  // The tilt tau of the axis out of the image plane is scanned over
  // [-max, max] deg in this many steps (5 deg: width(tau) is smooth), each
  // root refined by this many bisections (2^-30 of a step).
  double tiltScanMaxDeg = 85.0;
  int tiltScanSteps = 34;
  int tiltBisections = 30;

  // --- Consistency check ---------------------------------------------------
  // The silhouettes' convergence tilt and the strip's tilt agree within a few
  // degrees on clean silhouettes; beyond this one line followed something
  // beside the shaft, deg.
  double maxTiltDisagreementDeg = 20.0;
  // The strip's own edges lie on the fitted lines within this (median), px:
  // beyond it the shaft's edges followed something parallel beside it.
  double maxStripOffLinePx = 1.0;

  // --- Confidence ----------------------------------------------------------
  // confidence = exp(-e²/2σ²)·min(1, edges/full)·exp(-rms/scale), e the
  // relative strip width error.
  double widthErrorSigma = 0.25;  // relative width error at one sigma
  double fullEdgePoints = 24.0;   // edge points that count as full support
  double edgeRmsScalePx = 2.0;    // edge RMS that costs a factor e, px

  // --- Retries from other start directions -----------------------------------
  // A measurement that failed is always re-measured from the other starts; one
  // that was contradicted is re-measured when its shaft lines accepted under
  // this fraction of the two edges each should give: the start direction was
  // then off the shaft.
  double weakSupport = 0.2;
  // ... and only when at least this many shaft lines lay inside the FOV:
  // over fewer lines the fraction says nothing about the start direction.
  int minShaftLinesForRetry = 8;
  // An alternative start within this of the first is the same start, deg.
  double sameStartDeg = 3.0;
};

}  // namespace ts::vision
