// Edge collection, the first stage of measureMarker (marker_stages.hpp):
// sub-pixel silhouette edges on lines across the strip and on lines that
// follow the shaft beyond it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "marker_stages.hpp"

namespace ts::vision::stages {

namespace {

using namespace edges;  // NOLINT: the private helpers of app/vision

// Rounding slack that keeps a stepped loop's last station.
constexpr double kLoopSlack = 1e-9;

// The scan frame for direction u: the blob's extents along and across it.
ScanFrame scanFrame(const MarkerContext& ctx, const V2& u) {
  ScanFrame f;
  f.u = u;
  f.n = V2{-u.y(), u.x()};
  std::tie(f.a0, f.a1) = blobExtent(ctx.blob, ctx.c0, f.u);
  std::tie(f.b0, f.b1) = blobExtent(ctx.blob, ctx.c0, f.n);
  f.mid = 0.5 * (f.b0 + f.b1);
  f.hb = 0.5 * (f.b1 - f.b0) + ctx.params.halfBreadthPadPx;
  return f;
}

// The stretch along u, [lo, hi] px from c0, where the strip reaches the
// silhouette on the side whose extreme across is bEdge: the t-range of the
// blob's pixels at that extreme (elsewhere a line across meets the strip's
// curved boundary before the silhouette).
std::pair<double, double> stripSideRange(const MarkerContext& ctx, const ScanFrame& f, double bEdge) {
  const MarkerMeasureParams& p = ctx.params;
  double lo = kInf, hi = -kInf;
  for (const cv::Point& px : ctx.blob.pixels) {
    const V2 q = V2(px.x, px.y) - ctx.c0;
    if (std::abs(q.dot(f.n) - bEdge) <= p.stripSideBandPx) {
      lo = std::min(lo, q.dot(f.u));
      hi = std::max(hi, q.dot(f.u));
    }
  }
  return {lo + p.stripSideInsetPx, hi - p.stripSideInsetPx};
}

// Near the ends of the strip's stretch of silhouette the strip is only a
// sliver at the silhouette and the shaft's grey lies behind it, where
// refineEdge takes the inside colour: keep an edge at e (inside towards
// -sign) only where the strip's colour fills the band behind it.
bool stripBehind(const MarkerContext& ctx, const Profile& prof, double e, int sign) {
  const MarkerMeasureParams& p = ctx.params;
  for (double sv = p.stripBehindFromPx; sv <= p.stripBehindToPx; sv += kStep) {
    if (saturation(prof.c[prof.index(e - sign * sv)]) < p.stripBehindSaturation * ctx.markerSat) return false;
  }
  return true;
}

// Lines across the strip, where it reaches the silhouette on either side.
void collectStripEdges(const MarkerContext& ctx, const ScanFrame& f, EdgeSet& es) {
  const MarkerMeasureParams& p = ctx.params;
  const double reach = f.hb + p.scanReachPx;
  const auto rLo = stripSideRange(ctx, f, f.b0), rHi = stripSideRange(ctx, f, f.b1);
  for (double t = std::min(rLo.first, rHi.first); t <= std::max(rLo.second, rHi.second) + kLoopSlack;
       t += p.stripLineStepPx) {
    const V2 origin = ctx.c0 + f.u * t + f.n * f.mid;
    if (!ctx.inFov(origin - f.n * reach) || !ctx.inFov(origin + f.n * reach)) continue;
    const Profile prof = sampleLine(ctx.bgr, origin, f.n, -reach, reach);
    const auto coarse = coarseEdges(prof, f.hb);
    if (!coarse) continue;
    if (t >= rLo.first && t <= rLo.second) {
      const auto e = refineEdge(prof, coarse->first, -1);
      if (e && stripBehind(ctx, prof, *e, -1)) es.lo.push_back(origin + f.n * *e);
    }
    if (t >= rHi.first && t <= rHi.second) {
      const auto e = refineEdge(prof, coarse->second, +1);
      if (e && stripBehind(ctx, prof, *e, +1)) es.hi.push_back(origin + f.n * *e);
    }
  }
  es.stripLo = es.lo.size();
  es.stripHi = es.hi.size();
}

// Lines following the shaft beyond the blob's far end, each centred on the
// previous line's edges, up to the FOV rim.
void collectShaftEdges(const MarkerContext& ctx, const ScanFrame& f, EdgeSet& es, ShaftSupport& sup) {
  const MarkerMeasureParams& p = ctx.params;
  const double len = std::clamp(p.shaftLengthHalfBreadths * f.hb, p.shaftLengthMinPx, p.shaftLengthMaxPx);
  double centre = f.mid, half = f.hb - p.shaftHalfInsetPx;
  const double start = f.a1 + p.shaftStartPx;
  for (double t = start; t <= start + len; t += p.shaftLineStepPx) {
    const V2 origin = ctx.c0 + f.u * t + f.n * centre;
    const double rr = half + p.scanReachPx;
    if (!ctx.inFov(origin - f.n * rr) || !ctx.inFov(origin + f.n * rr)) break;
    ++sup.lines;
    const Profile prof = sampleLine(ctx.bgr, origin, f.n, -rr, rr);
    const auto coarse = coarseEdges(prof, half);
    if (!coarse) continue;
    // An edge far from where the previous line puts it is a highlight or a
    // vein, not the silhouette.
    const auto lo = refineEdge(prof, coarse->first, -1);
    const auto hi = refineEdge(prof, coarse->second, +1);
    const bool okLo = lo && std::abs(*lo + half) <= p.shaftEdgeJumpPx;
    const bool okHi = hi && std::abs(*hi - half) <= p.shaftEdgeJumpPx;
    if (okLo) es.lo.push_back(origin + f.n * *lo);
    if (okHi) es.hi.push_back(origin + f.n * *hi);
    sup.edges += (okLo ? 1 : 0) + (okHi ? 1 : 0);
    if (okLo && okHi) {
      centre += 0.5 * (*lo + *hi);
      half = std::max(p.shaftMinHalfBreadthPx, 0.5 * (*hi - *lo));
    }
  }
}

// The direction the edges' two silhouette lines give (the mean of their
// directions, oriented along u); nullopt when a line does not fit or the turn
// from u is implausibly large.
std::optional<V2> edgeDirection(const MarkerContext& ctx, const ScanFrame& f, const EdgeSet& es,
                                bool anchored) {
  const MarkerMeasureParams& p = ctx.params;
  const auto llo = fitLine(anchored ? anchoredEdges(es.lo, es.stripLo, ctx) : es.lo, p.lineFitMinResidualPx),
             lhi = fitLine(anchored ? anchoredEdges(es.hi, es.stripHi, ctx) : es.hi, p.lineFitMinResidualPx);
  if (!llo || !lhi) return std::nullopt;
  V2 d1 = llo->dir, d2 = lhi->dir;
  if (d1.dot(f.u) < 0) d1 = -d1;
  if (d2.dot(f.u) < 0) d2 = -d2;
  const V2 nu = (d1 + d2).normalized();
  if (nu.dot(f.u) < std::cos(p.maxPassTurnDeg * CV_PI / 180.0)) return std::nullopt;
  return nu;
}

}  // namespace

CollectedEdges collectEdges(const MarkerContext& ctx, const V2& u0, bool shaftFound, bool anchorFirstPass) {
  CollectedEdges out;
  V2 u = u0;
  for (int pass = 0; pass < ctx.params.edgePasses; ++pass) {
    out.frame = scanFrame(ctx, u);
    out.edges = {};
    out.support = {};
    collectStripEdges(ctx, out.frame, out.edges);
    if (shaftFound) collectShaftEdges(ctx, out.frame, out.edges, out.support);
    if (pass + 1 == ctx.params.edgePasses) break;
    const auto turned = edgeDirection(ctx, out.frame, out.edges, anchorFirstPass);
    if (!turned) break;  // keep this pass's edges and direction
    u = *turned;
  }
  return out;
}

std::vector<V2> anchoredEdges(const std::vector<V2>& px, std::size_t nStrip, const MarkerContext& ctx) {
  const MarkerMeasureParams& p = ctx.params;
  const auto minEdges = static_cast<std::size_t>(p.minEdgesPerSide);
  if (nStrip < minEdges || px.size() < nStrip + minEdges) return px;
  std::vector<V2> xs;
  xs.reserve(px.size());
  for (const V2& q : px) xs.push_back(ctx.camera.pixelToNormalized(q));
  V2 anchor = V2::Zero();
  for (std::size_t i = 0; i < nStrip; ++i) anchor += xs[i];
  anchor /= static_cast<double>(nStrip);
  const double tol = p.anchorTolerancePx / ctx.camera.fx, minSpan = p.anchorMinSpanPx / ctx.camera.fx;
  std::size_t bestCount = 0;
  Line2 best;
  for (std::size_t j = nStrip; j < xs.size(); ++j) {
    const V2 d = xs[j] - anchor;
    if (d.norm() < minSpan) continue;
    const Line2 cand{anchor, d.normalized(), 0};
    std::size_t count = 0;
    for (std::size_t k = nStrip; k < xs.size(); ++k) count += cand.distance(xs[k]) <= tol ? 1 : 0;
    if (count > bestCount) {
      bestCount = count;
      best = cand;
    }
  }
  if (bestCount < minEdges) return px;
  std::vector<V2> out(px.begin(), px.begin() + static_cast<std::ptrdiff_t>(nStrip));
  for (std::size_t k = nStrip; k < xs.size(); ++k) {
    if (best.distance(xs[k]) <= tol) out.push_back(px[k]);
  }
  return out;
}

}  // namespace ts::vision::stages
