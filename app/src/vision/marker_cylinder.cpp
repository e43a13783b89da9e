// Cylinder solve and strip tilt, the second stage of measureMarker
// (marker_stages.hpp). Two silhouette lines are two planes through the camera
// centre tangent to the cylinder of radius d/2; the axis lies d/2 behind both
// (the general form of thesis eq. (2), Z = f·d/d1, which is its on-axis case).
// The strip's boundaries, back-projected onto that cylinder, give the axis
// tilt (the strip's width along the axis is known) and the strip centre.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "marker_stages.hpp"

namespace ts::vision::stages {

namespace {

using namespace edges;  // NOLINT: the private helpers of app/vision

constexpr double kDegenerate = 1e-9;  // below it a sum of sines or a cross product is zero

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t h = v.size() / 2;
  return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
}

std::vector<V2> normalised(const camera::CameraModel& camera, const std::vector<V2>& px) {
  std::vector<V2> xs;
  xs.reserve(px.size());
  for (const V2& q : px) xs.push_back(camera.pixelToNormalized(q));
  return xs;
}

// How far the first `count` points lie off l (median, px).
double medianOffLinePx(const camera::CameraModel& camera, const Line2& l, const std::vector<V2>& xs,
                       std::size_t count) {
  std::vector<double> r;
  for (std::size_t i = 0; i < count && i < xs.size(); ++i) {
    const V2 dq = xs[i] - l.point;
    r.push_back(dq.x() * l.dir.y() - dq.y() * l.dir.x());
  }
  if (r.empty()) return 0.0;
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return std::abs(r[r.size() / 2]) * camera.fx;
}

// The strip's two boundaries on a line along the shaft, px along u from the
// line's origin, for a strip colour: the inside fraction integrated from just
// outside the blob to `centre`, from each side (unbiased for any symmetric
// blur); nullopt where the colours do not separate.
std::optional<std::pair<double, double>> stripBounds(const MarkerMeasureParams& p, const Profile& prof,
                                                     const ScanFrame& f, const V3& stripColour,
                                                     const V3& outLo, const V3& outHi, double centre) {
  const Unmixer ulo(stripColour, outLo), uhi(stripColour, outHi);
  if (ulo.contrast() < kMinContrast || uhi.contrast() < kMinContrast) return std::nullopt;
  const std::size_t ia = prof.index(f.a0 - p.boundaryOutsideNearPx), ic = prof.index(centre),
                    ib = prof.index(f.a1 + p.boundaryOutsideNearPx);
  double outside = 0, inside = 0;
  for (std::size_t i = ia; i <= ic; ++i) {
    const double w = (i == ia || i == ic) ? 0.5 : 1.0;
    outside += w * (1.0 - std::clamp(ulo.inside(prof.c[i]), p.unmixClampLo, p.unmixClampHi));
  }
  for (std::size_t i = ic; i <= ib; ++i) {
    const double w = (i == ic || i == ib) ? 0.5 : 1.0;
    inside += w * std::clamp(uhi.inside(prof.c[i]), p.unmixClampLo, p.unmixClampHi);
  }
  const double sLo = prof.s(ia) + outside * kStep, sHi = prof.s(ic) + inside * kStep;
  if (!(sHi > sLo)) return std::nullopt;
  return std::pair{sLo, sHi};
}

// The rays through the strip's two boundaries on lines along the shaft
// (params.boundaryLineOffsets across it).
std::vector<std::pair<V3, V3>> boundaryRays(const MarkerContext& ctx, const ScanFrame& f) {
  const MarkerMeasureParams& p = ctx.params;
  std::vector<std::pair<V3, V3>> rays;
  for (const double o : p.boundaryLineOffsets) {
    const V2 origin = ctx.c0 + f.n * (f.mid + o * f.hb);
    const double s0 = f.a0 - p.boundarySampleReachPx, s1 = f.a1 + p.boundarySampleReachPx;
    if (!ctx.inFov(origin + f.u * s0) || !ctx.inFov(origin + f.u * s1)) continue;
    const Profile prof = sampleLine(ctx.bgr, origin, f.u, s0, s1);
    const V3 outLo = prof.mean(f.a0 - p.boundaryOutsideFarPx, f.a0 - p.boundaryOutsideNearPx),
             outHi = prof.mean(f.a1 + p.boundaryOutsideNearPx, f.a1 + p.boundaryOutsideFarPx);
    // First with the blob's mean colour, then with the strip's colour on this
    // line from the core of the band found: the blob's mean mixes in its edge
    // pixels, so it is greyer than the strip, and pure strip pixels would
    // unmix to more than 1 (a wider strip, a wrong tilt).
    const auto first = stripBounds(p, prof, f, ctx.markerColour, outLo, outHi, 0.5 * (f.a0 + f.a1));
    if (!first) continue;
    const auto [lo, hi] = *first;
    const double core = std::max(p.stripCoreMinPx, p.stripCoreFraction * (hi - lo)), centre = 0.5 * (lo + hi);
    const auto bounds =
        stripBounds(p, prof, f, prof.mean(centre - core, centre + core), outLo, outHi, centre);
    if (!bounds) continue;
    rays.emplace_back(ctx.camera.ray(origin + f.u * bounds->first),
                      ctx.camera.ray(origin + f.u * bounds->second));
  }
  return rays;
}

// The strip on the cylinder through x0 whose axis lies in the plane spanned by
// e1 and rho, at tilt tau: a(tau) = cos(tau)·e1 + sin(tau)·rho.
struct StripOnCylinder {
  std::vector<std::pair<V3, V3>> rays;  // through the strip's two boundaries
  V3 x0, e1, rho;
  double radius = 0;
  int minLines = 2;

  struct Fit {
    double width = 0;   // median strip width along the axis, mm
    double centre = 0;  // median strip centre along the axis from x0, mm
    double spread = 0;  // mean distance of the boundary points from two circles, mm (withSpread)
  };
  [[nodiscard]] V3 axisAt(double tau) const {
    return (std::cos(tau) * e1 + std::sin(tau) * rho).normalized();
  }
  [[nodiscard]] std::optional<Fit> at(double tau, bool withSpread = false) const {
    const V3 a = axisAt(tau);
    std::vector<double> ws, cs, ls, hs;
    for (const auto& [rl, rh] : rays) {
      const auto ql = hitCylinder(rl, x0, a, radius), qh = hitCylinder(rh, x0, a, radius);
      if (!ql || !qh) continue;
      const double tl = (*ql - x0).dot(a), th = (*qh - x0).dot(a);
      ws.push_back(std::abs(th - tl));
      cs.push_back(0.5 * (tl + th));
      ls.push_back(tl);
      hs.push_back(th);
    }
    if (ws.size() < static_cast<std::size_t>(minLines)) return std::nullopt;
    Fit fit{median(ws), median(cs), 0};
    if (withSpread) {
      const double ml = median(ls), mh = median(hs);
      double sp = 0;
      for (std::size_t i = 0; i < ls.size(); ++i) sp += std::abs(ls[i] - ml) + std::abs(hs[i] - mh);
      fit.spread = sp / static_cast<double>(ls.size());
    }
    return fit;
  }
};

// Strip tilt: the roots of width(tau) = markerWidth over the scanned range,
// each refined by bisection; of them the one whose boundary points lie best
// on two circles of the cylinder (the sign of the tilt shows in which way the
// strip's edges curve). Without a root, the scanned tilt nearest to the
// width; without any strip fit, fallback.
double stripTilt(const MarkerMeasureParams& p, const StripOnCylinder& strip, double markerWidth,
                 double fallback) {
  double bestTau = fallback;
  double bestMiss = kInf;
  double prevTau = 0, prevF = 0;
  bool havePrev = false;
  std::vector<std::pair<double, double>> brackets;
  for (int i = 0; i <= p.tiltScanSteps; ++i) {
    const double tau = radians(-p.tiltScanMaxDeg + 2.0 * p.tiltScanMaxDeg * i / p.tiltScanSteps);
    const auto fit = strip.at(tau);
    if (!fit) {
      havePrev = false;
      continue;
    }
    const double f = fit->width - markerWidth;
    if (std::abs(f) < bestMiss) {
      bestMiss = std::abs(f);
      bestTau = tau;
    }
    if (havePrev && (f == 0 || (f > 0) != (prevF > 0))) brackets.emplace_back(prevTau, tau);
    prevTau = tau;
    prevF = f;
    havePrev = true;
  }
  double bestSpread = kInf;
  for (const auto& br : brackets) {
    double lo = br.first, hi = br.second;
    const auto atLo = strip.at(lo);
    if (!atLo) continue;
    const bool loAbove = atLo->width > markerWidth;
    for (int it = 0; it < p.tiltBisections; ++it) {
      const double midTau = 0.5 * (lo + hi);
      const auto atMid = strip.at(midTau);
      if (!atMid) break;
      if ((atMid->width > markerWidth) == loAbove)
        lo = midTau;
      else
        hi = midTau;
    }
    const double root = 0.5 * (lo + hi);
    const auto atRoot = strip.at(root, true);
    if (!atRoot) continue;
    if (atRoot->spread < bestSpread) {
      bestSpread = atRoot->spread;
      bestTau = root;
    }
  }
  return bestTau;
}

// 0..1: the strip width's agreement with the spec, the edge support, the fit.
double confidence(const MarkerMeasureParams& p, const MarkerMeasurement& m, double markerWidth) {
  const double widthErr = (m.stripWidthMm - markerWidth) / markerWidth;
  return std::exp(-widthErr * widthErr / (2 * p.widthErrorSigma * p.widthErrorSigma)) *
         std::min(1.0, m.edgePoints / p.fullEdgePoints) * std::exp(-m.edgeRmsPx / p.edgeRmsScalePx);
}

// Two silhouette lines (undistorted normalised coordinates) and their
// tangent planes through the camera centre, normals oriented away from the
// band's middle.
struct TangentPlanes {
  Line2 lo, hi;
  V3 n1, n2;
};

// nullopt when a line does not fit; stripOffLinePx is set when they do.
std::optional<TangentPlanes> tangentPlanes(const MarkerContext& ctx, const ScanFrame& f, const EdgeSet& es,
                                           double& stripOffLinePx) {
  const camera::CameraModel& camera = ctx.camera;
  const std::vector<V2> xlo = normalised(camera, es.lo), xhi = normalised(camera, es.hi);
  const double pxTol = ctx.params.lineFitMinResidualPx / camera.fx;
  const auto llo = fitLine(xlo, pxTol), lhi = fitLine(xhi, pxTol);
  if (!llo || !lhi) return std::nullopt;
  stripOffLinePx = std::max(medianOffLinePx(camera, *llo, xlo, es.stripLo),
                            medianOffLinePx(camera, *lhi, xhi, es.stripHi));
  const V2 bandMid = camera.pixelToNormalized(ctx.c0 + f.n * f.mid);
  const V3 m{bandMid.x(), bandMid.y(), 1.0};
  auto planeNormal = [&](const Line2& l) {
    const V2 nn{-l.dir.y(), l.dir.x()};
    V3 nrm{nn.x(), nn.y(), -nn.dot(l.point)};
    nrm.normalize();
    if (nrm.dot(m) > 0) nrm = -nrm;
    return nrm;
  };
  return TangentPlanes{*llo, *lhi, planeNormal(*llo), planeNormal(*lhi)};
}

// Where the axis can be: the point x0 beside the strip, and the plane through
// the camera and the image axis line, spanned by rho (the ray to x0) and e1
// (pointing along u in the image): a(tau) = cos(tau)·e1 + sin(tau)·rho. The
// tilt the silhouettes' convergence gives (n1 x n2; ill-conditioned over a
// short shaft, kept for the consistency check). failure: why not.
struct AxisFrame {
  V3 x0, rho, e1;
  double convergenceTilt = 0;
  const char* failure = nullptr;
};

AxisFrame axisFrame(const MarkerContext& ctx, const ScanFrame& f, const TangentPlanes& tp, double r) {
  const camera::CameraModel& camera = ctx.camera;
  const MarkerMeasureParams& p = ctx.params;
  AxisFrame out;
  // The ray through the silhouettes' midpoint beside the strip meets the
  // axis where it is r from both tangent planes: lambda = 2r / (sin a1 +
  // sin a2). Needs no axis direction.
  const V2 xc = camera.pixelToNormalized(ctx.c0);
  auto foot = [&](const Line2& l) { return V2(l.point + l.dir * (xc - l.point).dot(l.dir)); };
  const V2 xm = 0.5 * (foot(tp.lo) + foot(tp.hi));
  out.rho = V3(xm.x(), xm.y(), 1.0).normalized();
  const double sinSum = std::abs(tp.n1.dot(out.rho)) + std::abs(tp.n2.dot(out.rho));
  if (!(sinSum > kDegenerate)) {
    out.failure = "silhouettes do not bracket the strip";
    return out;
  }
  out.x0 = out.rho * (2 * r / sinSum);
  if (out.x0.z() <= 0) {
    out.failure = "axis behind the camera";
    return out;
  }
  V2 dn = tp.lo.dir + (tp.hi.dir.dot(tp.lo.dir) < 0 ? V2(-tp.hi.dir) : tp.hi.dir);
  dn.normalize();
  const V3 k =
      out.rho
          .cross(V3(xm.x() + p.axisPlaneStep * dn.x(), xm.y() + p.axisPlaneStep * dn.y(), 1.0).normalized())
          .normalized();
  out.e1 = k.cross(out.rho).normalized();
  const V2 p0 = camera.project(out.x0), p1 = camera.project(out.x0 + out.e1 * p.axisOrientStepMm);
  if ((p1 - p0).dot(f.u) < 0) out.e1 = -out.e1;
  V3 planesAxis = tp.n1.cross(tp.n2);
  if (planesAxis.norm() < kDegenerate) {
    out.failure = "silhouette lines coincide";
    return out;
  }
  planesAxis.normalize();
  if (planesAxis.dot(out.e1) < 0) planesAxis = -planesAxis;
  out.convergenceTilt = std::atan2(planesAxis.dot(out.rho), planesAxis.dot(out.e1));
  return out;
}

}  // namespace

CylinderSolve solveCylinder(const MarkerContext& ctx, const ScanFrame& f, const EdgeSet& es) {
  const camera::CameraModel& camera = ctx.camera;
  const MarkerMeasureParams& p = ctx.params;
  CylinderSolve out;
  auto fail = [&](const char* why) {
    out.measurement.ok = false;
    out.measurement.failure = why;
    return out;
  };
  const auto tp = tangentPlanes(ctx, f, es, out.evidence.stripOffLinePx);
  if (!tp) return fail("silhouette lines do not fit");
  const double r = 0.5 * ctx.spec.diameterMm;
  const AxisFrame ax = axisFrame(ctx, f, *tp, r);
  if (ax.failure) return fail(ax.failure);
  out.evidence.convergence = ax.convergenceTilt;

  // The axis tilt from the strip, whose width along the axis is known.
  const StripOnCylinder strip{boundaryRays(ctx, f), ax.x0, ax.e1, ax.rho, r, p.minBoundaryLines};
  if (strip.rays.size() < static_cast<std::size_t>(p.minBoundaryLines))
    return fail("strip boundaries not found");
  const double tau = stripTilt(p, strip, ctx.spec.markerWidthMm, out.evidence.convergence);
  out.evidence.strip = tau;
  const V3 axis = strip.axisAt(tau);
  const auto fit = strip.at(tau);
  if (!fit) return fail("strip does not meet the cylinder");
  MarkerMeasurement& res = out.measurement;
  res.positionMm = ax.x0 + axis * fit->centre;
  res.axis = axis;
  res.stripWidthMm = fit->width;
  res.pixel = camera.project(res.positionMm);
  const V2 xp{res.positionMm.x() / res.positionMm.z(), res.positionMm.y() / res.positionMm.z()};
  res.breadthPx = (tp->lo.distance(xp) + tp->hi.distance(xp)) * camera.fx;
  res.edgePoints = static_cast<int>(es.lo.size() + es.hi.size());
  res.edgeRmsPx = std::hypot(tp->lo.rms, tp->hi.rms) / std::sqrt(2.0) * camera.fx;
  res.confidence = confidence(p, res, ctx.spec.markerWidthMm);
  res.ok = true;
  return out;
}

}  // namespace ts::vision::stages
