#include "app/vision/marker_measurement.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>

#include "silhouette_edges.hpp"

namespace ts::vision {

namespace {

using namespace edges;  // NOLINT: the private helpers of this file

// Below this fraction of the edges its shaft lines should give, a measurement
// that fails the consistency check is re-measured from other start directions.
// From the data (2026-12-16, contradicted measurements, edges / 2 lines): the
// bad starts 0.05-0.13 (report and analytic suites), the next 0.27 (a good pose).
constexpr double kWeakSupport = 0.2;

// The shaft-following lines of a measurement: how many lay inside the FOV and
// how many silhouette edges (both sides) they accepted.
struct ShaftSupport {
  int lines = 0, edges = 0;
  bool contradicted = false;  // the tilt / strip consistency check failed
};

struct EdgeSet {
  std::vector<V2> lo, hi;                // pixel edge points on the -n and +n sides
  std::size_t stripLo = 0, stripHi = 0;  // the first ones, from the lines across the strip
};

// The edges of one side (the first nStrip from the strip's lines) that lie on
// the line through the strip edges' mean and one of the shaft edges that most
// shaft edges lie within kAnchorTolPx of (in undistorted coordinates, where a
// silhouette is straight), with the strip's edges; unchanged when there are
// too few.
constexpr double kAnchorTolPx = 0.5;
std::vector<V2> anchoredEdges(const std::vector<V2>& px, std::size_t nStrip, const camera::CameraModel& camera) {
  if (nStrip < 4 || px.size() < nStrip + 4) return px;
  std::vector<V2> xs;
  xs.reserve(px.size());
  for (const V2& q : px) xs.push_back(camera.pixelToNormalized(q));
  V2 anchor = V2::Zero();
  for (std::size_t i = 0; i < nStrip; ++i) anchor += xs[i];
  anchor /= static_cast<double>(nStrip);
  const double tol = kAnchorTolPx / camera.fx, minSpan = 5.0 / camera.fx;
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
  if (bestCount < 4) return px;
  std::vector<V2> out(px.begin(), px.begin() + static_cast<std::ptrdiff_t>(nStrip));
  for (std::size_t k = nStrip; k < xs.size(); ++k) {
    if (best.distance(xs[k]) <= tol) out.push_back(px[k]);
  }
  return out;
}

}  // namespace

double thesisDepthMm(const Blob& blob, const ToolSpec& spec, const camera::CameraModel& camera) {
  return blob.length > 0 ? camera.fx * spec.diameterMm / blob.length : 0;
}

MarkerMeasurement measureMarker(const cv::Mat& bgr, const Blob& blob, const ToolSpec& spec,
                                const camera::CameraModel& camera) {
  MarkerMeasurement out;
  auto fail = [&](const char* why) {
    out.ok = false;
    out.failure = why;
    return out;
  };
  if (blob.pixels.size() < 6) return fail("blob too small");
  const V2 c0{blob.centroid.x, blob.centroid.y};
  const camera::FovCircle fov = camera.fovOrFrame();
  auto inFov = [&](const V2& q, double margin) { return inFovCircle(bgr, fov, q, margin); };
  auto extent = [&](const V2& d) { return blobExtent(blob, c0, d); };

  const ShaftDirection shaft = findShaftDirection(bgr, blob, fov);
  const bool shaftFound = shaft.found;
  const V2 shaftDir = shaft.dir;

  V3 markerColour = V3::Zero();
  for (const cv::Point& p : blob.pixels) {
    const std::uint8_t* q = bgr.ptr<std::uint8_t>(p.y) + 3 * p.x;
    markerColour += V3(q[0], q[1], q[2]);
  }
  markerColour /= static_cast<double>(blob.pixels.size());
  const double markerSat = saturation(markerColour);

  // Steps 2-5 from an initial shaft direction u0. support: the shaft lines
  // of the final pass that were inside the FOV and the edges they gave.
  auto measureAlong = [&](const V2& u0, ShaftSupport& sup, bool anchor0) {
    MarkerMeasurement meas;
    auto failAlong = [&](const char* why) {
      meas.ok = false;
      meas.failure = why;
      return meas;
    };
    V2 u = u0;
    // 2. Silhouette edge points, twice: the second pass scans perpendicular to
    //    the direction the first pass's edges give.
    EdgeSet edges;
    V2 n;
    double a0 = 0, a1 = 0, mid = 0, hb = 0;
    for (int pass = 0; pass < 2; ++pass) {
      n = V2{-u.y(), u.x()};
      std::tie(a0, a1) = extent(u);
      const auto [b0, b1] = extent(n);
      mid = 0.5 * (b0 + b1);
      hb = 0.5 * (b1 - b0) + 0.5;
      const double reach = hb + 7.0;
      edges = {};
      sup = {};
      // Strip lines only where the strip reaches the silhouette: the t-range of
      // the blob's lateral extremes (elsewhere a perpendicular line crosses the
      // strip's curved boundary first).
      auto sideRange = [&](double bEdge) {
        double lo = 1e300, hi = -1e300;
        for (const cv::Point& p : blob.pixels) {
          const V2 q = V2(p.x, p.y) - c0;
          if (std::abs(q.dot(n) - bEdge) <= 2.5) {
            lo = std::min(lo, q.dot(u));
            hi = std::max(hi, q.dot(u));
          }
        }
        return std::make_pair(lo + 1.5, hi - 1.5);
      };
      const auto rLo = sideRange(b0), rHi = sideRange(b1);
      // Near the ends of the strip's stretch of silhouette the strip is only a
      // sliver at the silhouette (its boundary circle meets the silhouette
      // tangentially) and the shaft's grey lies behind it, where refineEdge
      // takes the inside colour: keep an edge only where the strip fills the
      // 2-4.25 px behind it.
      auto stripBehind = [&](const Profile& prof, double e, int sign) {
        for (double sv = 2.0; sv <= 4.25; sv += kStep) {
          if (saturation(prof.c[prof.index(e - sign * sv)]) < 0.7 * markerSat) return false;
        }
        return true;
      };
      for (double t = std::min(rLo.first, rHi.first); t <= std::max(rLo.second, rHi.second) + 1e-9;
           t += 0.5) {
        const V2 origin = c0 + u * t + n * mid;
        if (!inFov(origin - n * reach, 1) || !inFov(origin + n * reach, 1)) continue;
        const Profile prof = sampleLine(bgr, origin, n, -reach, reach);
        const auto coarse = coarseEdges(prof, hb);
        if (!coarse) continue;
        if (t >= rLo.first && t <= rLo.second) {
          const auto e = refineEdge(prof, coarse->first, -1);
          if (e && stripBehind(prof, *e, -1)) edges.lo.push_back(origin + n * *e);
        }
        if (t >= rHi.first && t <= rHi.second) {
          const auto e = refineEdge(prof, coarse->second, +1);
          if (e && stripBehind(prof, *e, +1)) edges.hi.push_back(origin + n * *e);
        }
      }
      edges.stripLo = edges.lo.size();
      edges.stripHi = edges.hi.size();
      if (shaftFound) {
        // Follow the shaft: each line is centred on the previous line's edges.
        const double len = std::clamp(5.0 * hb, 10.0, 120.0);
        double centre = mid, half = hb - 0.5;
        for (double t = a1 + 3.0; t <= a1 + 3.0 + len; t += 1.0) {
          const V2 origin = c0 + u * t + n * centre;
          const double rr = half + 7.0;
          if (!inFov(origin - n * rr, 1) || !inFov(origin + n * rr, 1)) break;
          ++sup.lines;
          const Profile prof = sampleLine(bgr, origin, n, -rr, rr);
          const auto coarse = coarseEdges(prof, half);
          if (!coarse) continue;
          // Edges more than 3 px from where the previous line puts them are
          // a highlight or a vein, not the silhouette.
          const auto rlo = refineEdge(prof, coarse->first, -1);
          const auto rhi = refineEdge(prof, coarse->second, +1);
          const double elo = rlo.value_or(-1e9), ehi = rhi.value_or(1e9);
          const bool okLo = std::abs(elo + half) <= 3.0, okHi = std::abs(ehi - half) <= 3.0;
          if (okLo) edges.lo.push_back(origin + n * elo);
          if (okHi) edges.hi.push_back(origin + n * ehi);
          sup.edges += (okLo ? 1 : 0) + (okHi ? 1 : 0);
          if (okLo && okHi) {
            centre += 0.5 * (elo + ehi);
            half = std::max(3.0, 0.5 * (ehi - elo));
          }
        }
      }
      if (pass == 0) {
        // anchor0: through the strip's edges (anchoredEdges), so that an organ's
        // edge running along one side of the shaft does not turn the direction
        // onto itself. Not by default: where the other tool's shaft hides part
        // of the strip, the strip's edges are that shaft's.
        const auto llo = fitLine(anchor0 ? anchoredEdges(edges.lo, edges.stripLo, camera) : edges.lo, 0.1),
                   lhi = fitLine(anchor0 ? anchoredEdges(edges.hi, edges.stripHi, camera) : edges.hi, 0.1);
        if (!llo || !lhi) break;
        V2 d1 = llo->dir, d2 = lhi->dir;
        if (d1.dot(u) < 0) d1 = -d1;
        if (d2.dot(u) < 0) d2 = -d2;
        const V2 nu = (d1 + d2).normalized();
        if (nu.dot(u) < std::cos(30.0 * CV_PI / 180.0)) break;  // implausible turn: keep the first estimate
        u = nu;
      }
    }
    if (edges.lo.size() < 4 || edges.hi.size() < 4) return failAlong("too few silhouette edges");

    // Steps 3-4 for a set of edge points; tau0 and bestTau: the axis tilt
    // from the silhouettes' convergence and from the strip.
    auto solve = [&](const EdgeSet& es, double& tau0, double& bestTau, double& stripOffPx) {
      MarkerMeasurement res;
      auto failRes = [&](const char* why) {
        res.ok = false;
        res.failure = why;
        return res;
      };
      // 3. Undistorted silhouette lines -> tangent planes -> cylinder axis.
      auto normalise = [&](const std::vector<V2>& px) {
        std::vector<V2> xs;
        xs.reserve(px.size());
        for (const V2& q : px) xs.push_back(camera.pixelToNormalized(q));
        return xs;
      };
      const double pxTol = 0.1 / camera.fx;
      const std::vector<V2> xlo = normalise(es.lo), xhi = normalise(es.hi);
      const auto llo = fitLine(xlo, pxTol), lhi = fitLine(xhi, pxTol);
      if (!llo || !lhi) return failRes("silhouette lines do not fit");
      // How far the strip's own edge points lie off the lines (median, px).
      auto offStrip = [&](const Line2& l, const std::vector<V2>& xs, std::size_t count) {
        std::vector<double> r;
        for (std::size_t i = 0; i < count && i < xs.size(); ++i) {
          const V2 dq = xs[i] - l.point;
          r.push_back(dq.x() * l.dir.y() - dq.y() * l.dir.x());
        }
        if (r.empty()) return 0.0;
        std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
        return std::abs(r[r.size() / 2]) * camera.fx;
      };
      stripOffPx = std::max(offStrip(*llo, xlo, es.stripLo), offStrip(*lhi, xhi, es.stripHi));
      const V2 bandMid = camera.pixelToNormalized(c0 + n * mid);
      const V3 m{bandMid.x(), bandMid.y(), 1.0};
      auto planeNormal = [&](const Line2& l) {
        const V2 nn{-l.dir.y(), l.dir.x()};
        V3 nrm{nn.x(), nn.y(), -nn.dot(l.point)};
        nrm.normalize();
        if (nrm.dot(m) > 0) nrm = -nrm;
        return nrm;
      };
      const V3 n1 = planeNormal(*llo), n2 = planeNormal(*lhi);
      const double r = 0.5 * spec.diameterMm;

      // Depth, locally: the ray through the silhouettes' midpoint beside the
      // strip meets the axis where it is r from both tangent planes:
      // lambda = 2r / (sin a1 + sin a2). Needs no axis direction.
      const V2 xc = camera.pixelToNormalized(c0);
      auto foot = [&](const Line2& l) { return V2(l.point + l.dir * (xc - l.point).dot(l.dir)); };
      const V2 xm = 0.5 * (foot(*llo) + foot(*lhi));
      const V3 rho = V3(xm.x(), xm.y(), 1.0).normalized();
      const double sinSum = std::abs(n1.dot(rho)) + std::abs(n2.dot(rho));
      if (!(sinSum > 1e-9)) return failRes("silhouettes do not bracket the strip");
      const V3 x0 = rho * (2 * r / sinSum);
      if (x0.z() <= 0) return failRes("axis behind the camera");

      // Axis direction: in the plane through the camera and the image axis line,
      // a(tau) = cos(tau)·e1 + sin(tau)·rho. The silhouettes' convergence gives
      // tau only poorly (n1 x n2 is ill-conditioned over a short shaft); the strip,
      // whose width along the axis is known, gives it well: solve width(tau) = w.
      V2 dn = llo->dir + (lhi->dir.dot(llo->dir) < 0 ? V2(-lhi->dir) : lhi->dir);
      dn.normalize();
      const V3 k =
          rho.cross(V3(xm.x() + 0.01 * dn.x(), xm.y() + 0.01 * dn.y(), 1.0).normalized()).normalized();
      V3 e1 = k.cross(rho).normalized();
      {
        const V2 p0 = camera.project(x0), p1 = camera.project(x0 + e1 * 1.0);
        if ((p1 - p0).dot(u) < 0) e1 = -e1;
      }
      V3 planesAxis = n1.cross(n2);
      if (planesAxis.norm() < 1e-9) return failRes("silhouette lines coincide");
      planesAxis.normalize();
      if (planesAxis.dot(e1) < 0) planesAxis = -planesAxis;
      tau0 = std::atan2(planesAxis.dot(rho), planesAxis.dot(e1));

      // Strip boundaries (pixels) along 9 lines parallel to the shaft.
      std::vector<std::pair<V3, V3>> boundaryRays;
      for (double o : {-0.6, -0.45, -0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6}) {
        const V2 origin = c0 + n * (mid + o * hb);
        const double s0 = a0 - 4.5, s1 = a1 + 4.5;
        if (!inFov(origin + u * s0, 1) || !inFov(origin + u * s1, 1)) continue;
        const Profile prof = sampleLine(bgr, origin, u, s0, s1);
        const V3 outLo = prof.mean(a0 - 4.0, a0 - 2.5), outHi = prof.mean(a1 + 2.5, a1 + 4.0);
        // Boundaries for a strip colour: the inside fraction integrated from
        // 2.5 px outside the blob to the middle between them, from each side.
        auto bounds = [&](const V3& stripColour, double centre, double& sLo, double& sHi) {
          const Unmixer ulo(stripColour, outLo), uhi(stripColour, outHi);
          if (ulo.contrast() < kMinContrast || uhi.contrast() < kMinContrast) return false;
          const std::size_t ia = prof.index(a0 - 2.5), ic = prof.index(centre), ib = prof.index(a1 + 2.5);
          double outside = 0, inside = 0;
          for (std::size_t i = ia; i <= ic; ++i) {
            const double w = (i == ia || i == ic) ? 0.5 : 1.0;
            outside += w * (1.0 - std::clamp(ulo.inside(prof.c[i]), -0.5, 1.5));
          }
          for (std::size_t i = ic; i <= ib; ++i) {
            const double w = (i == ic || i == ib) ? 0.5 : 1.0;
            inside += w * std::clamp(uhi.inside(prof.c[i]), -0.5, 1.5);
          }
          sLo = prof.s(ia) + outside * kStep;
          sHi = prof.s(ic) + inside * kStep;
          return sHi > sLo;
        };
        // First with the blob's mean colour, then with the strip's colour on this
        // line from the middle of the band found: the blob's mean mixes in its
        // edge pixels, so it is greyer than the strip, and pure strip pixels
        // would unmix to more than 1 (a wider strip, a wrong tilt).
        double sLo = 0, sHi = 0;
        if (!bounds(markerColour, 0.5 * (a0 + a1), sLo, sHi)) continue;
        const double core = std::max(0.5, 0.25 * (sHi - sLo)), centre = 0.5 * (sLo + sHi);
        if (!bounds(prof.mean(centre - core, centre + core), centre, sLo, sHi)) continue;
        boundaryRays.emplace_back(camera.ray(origin + u * sLo), camera.ray(origin + u * sHi));
      }
      if (boundaryRays.size() < 2) return failRes("strip boundaries not found");
      auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        const std::size_t h = v.size() / 2;
        return v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
      };
      // Median width and centre (along the axis from x0) for a tilt, and how far
      // the boundary points are from lying on two circles of the cylinder.
      auto strip = [&](double tau, double& width, double& centre, double* spread = nullptr) {
        const V3 a = (std::cos(tau) * e1 + std::sin(tau) * rho).normalized();
        std::vector<double> ws, cs, ls, hs;
        for (const auto& [rl, rh] : boundaryRays) {
          const auto ql = hitCylinder(rl, x0, a, r), qh = hitCylinder(rh, x0, a, r);
          if (!ql || !qh) continue;
          const double tl = (*ql - x0).dot(a), th = (*qh - x0).dot(a);
          ws.push_back(std::abs(th - tl));
          cs.push_back(0.5 * (tl + th));
          ls.push_back(tl);
          hs.push_back(th);
        }
        if (ws.size() < 2) return false;
        width = median(ws);
        centre = median(cs);
        if (spread) {
          const double ml = median(ls), mh = median(hs);
          double sp = 0;
          for (std::size_t i = 0; i < ls.size(); ++i) sp += std::abs(ls[i] - ml) + std::abs(hs[i] - mh);
          *spread = sp / static_cast<double>(ls.size());
        }
        return true;
      };
      // Scan tau in (-85, 85) deg for the roots of width(tau) = w; refine each by
      // bisection and keep the one whose boundary points lie best on two circles
      // (the sign of the tilt shows in which way the strip's edges curve).
      constexpr int kSteps = 34;  // 5 deg: width(tau) is smooth; bisection refines
      bestTau = tau0;
      double bestMiss = 1e300;
      double prevTau = 0, prevF = 0;
      bool havePrev = false;
      std::vector<std::pair<double, double>> brackets;
      for (int i = 0; i <= kSteps; ++i) {
        const double tau = (-85.0 + 170.0 * i / kSteps) * CV_PI / 180.0;
        double w = 0, c = 0;
        if (!strip(tau, w, c)) {
          havePrev = false;
          continue;
        }
        const double f = w - spec.markerWidthMm;
        if (std::abs(f) < bestMiss) {
          bestMiss = std::abs(f);
          bestTau = tau;
        }
        if (havePrev && (f == 0 || (f > 0) != (prevF > 0))) brackets.emplace_back(prevTau, tau);
        prevTau = tau;
        prevF = f;
        havePrev = true;
      }
      double bestSpread = 1e300;
      for (const auto& br : brackets) {
        double lo = br.first, hi = br.second, wlo = 0, c = 0;
        if (!strip(lo, wlo, c)) continue;
        const bool loAbove = wlo > spec.markerWidthMm;
        for (int it = 0; it < 30; ++it) {
          const double midTau = 0.5 * (lo + hi);
          double w = 0;
          if (!strip(midTau, w, c)) break;
          if ((w > spec.markerWidthMm) == loAbove)
            lo = midTau;
          else
            hi = midTau;
        }
        const double root = 0.5 * (lo + hi);
        double w = 0, sp = 0;
        if (!strip(root, w, c, &sp)) continue;
        if (sp < bestSpread) {
          bestSpread = sp;
          bestTau = root;
        }
      }
      V3 axis = (std::cos(bestTau) * e1 + std::sin(bestTau) * rho).normalized();
      double stripWidth = 0, tc = 0;
      if (!strip(bestTau, stripWidth, tc)) return failRes("strip does not meet the cylinder");
      res.positionMm = x0 + axis * tc;
      res.axis = axis;
      res.stripWidthMm = stripWidth;
      res.pixel = camera.project(res.positionMm);
      const V2 xp{res.positionMm.x() / res.positionMm.z(), res.positionMm.y() / res.positionMm.z()};
      res.breadthPx = (llo->distance(xp) + lhi->distance(xp)) * camera.fx;
      res.edgePoints = static_cast<int>(es.lo.size() + es.hi.size());
      res.edgeRmsPx = std::hypot(llo->rms, lhi->rms) / std::sqrt(2.0) * camera.fx;
      const double widthErr = (res.stripWidthMm - spec.markerWidthMm) / spec.markerWidthMm;
      res.confidence = std::exp(-widthErr * widthErr / (2 * 0.25 * 0.25)) *
                       std::min(1.0, res.edgePoints / 24.0) * std::exp(-res.edgeRmsPx / 2.0);
      res.ok = true;
      return res;
    };
    double tau0 = 0, tilt = 0, stripOff = 0;
    meas = solve(edges, tau0, tilt, stripOff);
    // The tilt from the silhouettes' convergence is poorly conditioned but on
    // clean silhouettes within a few degrees of the strip's; far apart, one
    // line has followed an organ's edge or a vein beside the shaft: measure
    // again from the edges on the strip alone (short lines, but at the strip).
    // Likewise when the strip's own edges lie more than 1 px off a line (the
    // shaft's edges, the majority, followed something parallel beside it).
    auto contradicted = [](double convergenceTilt, double stripTilt, double stripOffPx) {
      return std::abs(convergenceTilt - stripTilt) > 20.0 * CV_PI / 180.0 || stripOffPx > 1.0;
    };
    const bool contradicts = contradicted(tau0, tilt, stripOff);
    const bool stripEdges = edges.stripLo >= 4 && edges.stripHi >= 4;
    sup.contradicted = contradicts;
    // First, the lines again through the strip's edges: of each side's shaft
    // edges, those on the line through the strip's edges and one of them that
    // most lie on (a consistent organ edge beside the shaft outnumbers the
    // shaft's own edges in a plain fit, but does not pass through the strip's).
    bool anchoredOk = false;
    if (contradicts && stripEdges) {
      EdgeSet anchored;
      anchored.lo = anchoredEdges(edges.lo, edges.stripLo, camera);
      anchored.hi = anchoredEdges(edges.hi, edges.stripHi, camera);
      anchored.stripLo = edges.stripLo;
      anchored.stripHi = edges.stripHi;
      double t0 = 0, t1 = 0, off = 0;
      MarkerMeasurement alt = solve(anchored, t0, t1, off);
      if (alt.ok && !contradicted(t0, t1, off)) {
        meas = alt;
        anchoredOk = true;
      }
    }
    if (!anchoredOk && meas.ok && contradicts && stripEdges) {
      EdgeSet onStrip;
      onStrip.lo.assign(edges.lo.begin(), edges.lo.begin() + static_cast<std::ptrdiff_t>(edges.stripLo));
      onStrip.hi.assign(edges.hi.begin(), edges.hi.begin() + static_cast<std::ptrdiff_t>(edges.stripHi));
      onStrip.stripLo = edges.stripLo;
      onStrip.stripHi = edges.stripHi;
      double t0 = 0, t1 = 0, off = 0;
      if (MarkerMeasurement alt = solve(onStrip, t0, t1, off); alt.ok) meas = alt;
    }
    return meas;
  };
  ShaftSupport support;
  out = measureAlong(shaftDir, support, false);
  // Weakly supported: the consistency check failed (or the measurement did)
  // and the shaft-following lines accepted under kWeakSupport of the two
  // edges each should give. The start direction was then off the shaft (a
  // broad shaft makes a run of ~20 deg of all-grey directions and the first,
  // its edge, was taken: the lines drift off the silhouette, 12 edges of ~220;
  // with jaws at 77 mm, 10 deg off: 4 edges of 164, "too few silhouette
  // edges"), or the first pass turned it onto an organ's edge beside the
  // shaft (the report with jaws, k1 = -0.28, (10, -10, 100): 20 deg, 2.06 mm
  // in z). Measure again from the middle of that run and from across the
  // blob's long axis, and from all three with the first pass's lines through
  // the strip's edges, and keep the measurement whose shaft lines found the
  // most edges. Measurements that are consistent or well supported are not
  // touched.
  auto ratio = [](const ShaftSupport& s) { return s.lines > 0 ? s.edges / (2.0 * s.lines) : 0.0; };
  if (shaftFound && (support.contradicted || !out.ok) && support.lines >= 8 &&
      ratio(support) < kWeakSupport) {
    double bestRatio = out.ok ? ratio(support) : -1;
    auto retry = [&](const V2& d, bool anchor0) {
      ShaftSupport s;
      const MarkerMeasurement alt = measureAlong(d, s, anchor0);
      if (alt.ok && ratio(s) > bestRatio) {
        bestRatio = ratio(s);
        out = alt;
      }
    };
    retry(shaftDir, true);  // the plain first pass from shaftDir is `out`
    // The middle of the run of best grey scores, and across the blob's long axis.
    for (V2 d : {shaft.runMiddle(), V2{-blob.principalAxis.y, blob.principalAxis.x}}) {
      if (d.dot(shaftDir) < 0) d = -d;
      if (d.dot(shaftDir) > std::cos(3.0 * CV_PI / 180.0)) continue;  // the same start
      retry(d, false);
      retry(d, true);
    }
  }
  return out;
}

}  // namespace ts::vision
