// measureMarker (marker_measurement.hpp) as its stages (marker_stages.hpp):
// edge collection and cylinder solve from a start direction, the consistency
// check and its re-solves, and the retries from other start directions.
#include "app/vision/marker_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "marker_stages.hpp"

namespace ts::vision {

namespace stages {

MarkerContext::MarkerContext(const cv::Mat& image, const Blob& marker, const ToolSpec& tool,
                             const camera::CameraModel& intrinsics, const MarkerMeasureParams& numbers)
    : bgr(image),
      blob(marker),
      spec(tool),
      camera(intrinsics),
      params(numbers),
      c0(marker.centroid.x, marker.centroid.y),
      fov(intrinsics.fovOrFrame()),
      markerColour(V3::Zero()) {
  for (const cv::Point& p : blob.pixels) {
    const std::uint8_t* q = bgr.ptr<std::uint8_t>(p.y) + 3 * p.x;
    markerColour += V3(q[0], q[1], q[2]);
  }
  markerColour /= static_cast<double>(blob.pixels.size());
  markerSat = edges::saturation(markerColour);
}

bool MarkerContext::inFov(const V2& q) const { return edges::inFovCircle(bgr, fov, q, params.fovMarginPx); }

namespace {

// Consistency check. The tilt from the silhouettes' convergence is poorly
// conditioned but on clean silhouettes within a few degrees of the strip's;
// far apart, one line has followed an organ's edge or a vein beside the
// shaft. Likewise when the strip's own edges lie off a fitted line: the
// shaft's edges, the majority, followed something parallel beside it.
bool contradicted(const MarkerMeasureParams& p, const TiltEvidence& e) {
  return std::abs(e.convergence - e.strip) > radians(p.maxTiltDisagreementDeg) ||
         e.stripOffLinePx > p.maxStripOffLinePx;
}

// The edges with each side's shaft edges reduced to those on the line through
// the strip's edges (anchoredEdges): a consistent organ edge beside the shaft
// outnumbers the shaft's own edges in a plain fit, but does not pass through
// the strip's.
EdgeSet anchoredSet(const MarkerContext& ctx, const EdgeSet& es) {
  EdgeSet out;
  out.lo = anchoredEdges(es.lo, es.stripLo, ctx);
  out.hi = anchoredEdges(es.hi, es.stripHi, ctx);
  out.stripLo = es.stripLo;
  out.stripHi = es.stripHi;
  return out;
}

// The edges from the lines across the strip alone: short lines, but at the
// strip, where nothing beside the shaft can lead them.
EdgeSet stripOnlySet(const EdgeSet& es) {
  EdgeSet out;
  out.lo.assign(es.lo.begin(), es.lo.begin() + static_cast<std::ptrdiff_t>(es.stripLo));
  out.hi.assign(es.hi.begin(), es.hi.begin() + static_cast<std::ptrdiff_t>(es.stripHi));
  out.stripLo = es.stripLo;
  out.stripHi = es.stripHi;
  return out;
}

// Edge collection and cylinder solve from the start direction u0, then the
// consistency check: a contradicted solve is redone on the anchored edges
// and, when that is contradicted or fails too, on the strip's edges alone.
// support: the last edge pass's shaft lines, and whether the check failed.
MarkerMeasurement solveAlong(const MarkerContext& ctx, const V2& u0, bool shaftFound, bool anchorFirstPass,
                             ShaftSupport& support) {
  const MarkerMeasureParams& p = ctx.params;
  const CollectedEdges col = collectEdges(ctx, u0, shaftFound, anchorFirstPass);
  support = col.support;
  support.stripEdges = static_cast<int>(col.edges.stripLo + col.edges.stripHi);
  const auto minEdges = static_cast<std::size_t>(p.minEdgesPerSide);
  if (col.edges.lo.size() < minEdges || col.edges.hi.size() < minEdges) {
    MarkerMeasurement failed;
    failed.failure = "too few silhouette edges";
    return failed;
  }
  const CylinderSolve first = solveCylinder(ctx, col.frame, col.edges);
  MarkerMeasurement meas = first.measurement;
  const bool contradicts = contradicted(p, first.evidence);
  const bool stripEdges = col.edges.stripLo >= minEdges && col.edges.stripHi >= minEdges;
  support.contradicted = contradicts;
  if (!contradicts || !stripEdges) return meas;
  const CylinderSolve anchored = solveCylinder(ctx, col.frame, anchoredSet(ctx, col.edges));
  if (anchored.measurement.ok && !contradicted(p, anchored.evidence)) return anchored.measurement;
  if (!meas.ok) return meas;
  const CylinderSolve onStrip = solveCylinder(ctx, col.frame, stripOnlySet(col.edges));
  return onStrip.measurement.ok ? onStrip.measurement : meas;
}

MarkerMeasurement measureAlong(const MarkerContext& ctx, const V2& u0, bool shaftFound, bool anchorFirstPass,
                               ShaftSupport& support) {
  MarkerMeasurement m = solveAlong(ctx, u0, shaftFound, anchorFirstPass, support);
  m.shaftLines = support.lines;
  m.shaftEdges = support.edges;
  const int offered = 2 * support.lines + support.stripEdges;
  m.edgeSupport = offered > 0 ? std::min(1.0, m.edgePoints / static_cast<double>(offered)) : 0.0;
  return m;
}

// Retries. A measurement that failed has nothing to lose and is always
// measured again from the other starts (a side's edge pass may have followed
// an organ's border beside the shaft, which no support count shows). One that
// was contradicted, and whose shaft lines accepted under params.weakSupport
// of the edges they should give, started off the shaft: a broad shaft makes
// a run of all-grey directions and findShaftDirection takes its first, at the shaft's edge, where the
// lines drift off the silhouette; or the first edge pass turned onto an
// organ's edge beside the shaft. Measure again from the middle of that run
// and from across the blob's long axis, each also with the first passes'
// lines through the strip's edges (and from the first start with them), and
// keep the measurement whose shaft lines found the most edges. Measurements
// that are consistent or well supported are kept as they are.
MarkerMeasurement retryWeakStarts(const MarkerContext& ctx, const edges::ShaftDirection& shaft,
                                  MarkerMeasurement out, const ShaftSupport& support) {
  const MarkerMeasureParams& p = ctx.params;
  const bool weak = support.lines >= p.minShaftLinesForRetry && support.ratio() < p.weakSupport;
  if (!shaft.found || !(!out.ok || (support.contradicted && weak))) return out;
  double bestRatio = out.ok ? support.ratio() : -1;
  const bool firstFailed = !out.ok;
  auto retry = [&](const V2& d, bool anchorFirstPass) {
    ShaftSupport s;
    const MarkerMeasurement alt = measureAlong(ctx, d, true, anchorFirstPass, s);
    if (alt.ok && s.ratio() > bestRatio) {
      bestRatio = s.ratio();
      out = alt;
      out.retried = firstFailed;
    }
  };
  retry(shaft.dir, true);  // the plain first pass from shaft.dir is `out`
  for (V2 d : {shaft.runMiddle(), V2{-ctx.blob.principalAxis.y, ctx.blob.principalAxis.x}}) {
    if (d.dot(shaft.dir) < 0) d = -d;
    if (d.dot(shaft.dir) > std::cos(radians(p.sameStartDeg))) continue;  // the same start
    retry(d, false);
    retry(d, true);
  }
  return out;
}

}  // namespace

}  // namespace stages

double thesisDepthMm(const Blob& blob, const ToolSpec& spec, const camera::CameraModel& camera) {
  return blob.length > 0 ? camera.fx * spec.diameterMm / blob.length : 0;
}

MarkerMeasurement measureMarker(const cv::Mat& bgr, const Blob& blob, const ToolSpec& spec,
                                const camera::CameraModel& camera, const MarkerMeasureParams& params) {
  if (blob.pixels.size() < static_cast<std::size_t>(params.minBlobPixels)) {
    MarkerMeasurement failed;
    failed.failure = "blob too small";
    return failed;
  }
  const stages::MarkerContext ctx(bgr, blob, spec, camera, params);
  const edges::ShaftDirection shaft = edges::findShaftDirection(bgr, blob, ctx.fov);
  stages::ShaftSupport support;
  MarkerMeasurement out = stages::measureAlong(ctx, shaft.dir, shaft.found, false, support);
  return stages::retryWeakStarts(ctx, shaft, std::move(out), support);
}

}  // namespace ts::vision
