#include "app/vision/marker_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <cstdio>
#include <cstdlib>

#include <Eigen/Dense>

namespace ts::vision {

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

constexpr double kStep = 0.25;  // px between profile samples

bool inImage(const cv::Mat& img, double x, double y) {
  return x >= 0 && y >= 0 && x <= img.cols - 1 && y <= img.rows - 1;
}

// Bilinear BGR sample at a pixel-centre coordinate.
V3 sample(const cv::Mat& img, double x, double y) {
  x = std::clamp(x, 0.0, img.cols - 1.0);
  y = std::clamp(y, 0.0, img.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), img.cols - 2), y0 = std::min(static_cast<int>(y), img.rows - 2);
  const double fx = x - x0, fy = y - y0;
  const std::uint8_t* r0 = img.ptr<std::uint8_t>(y0) + 3 * x0;
  const std::uint8_t* r1 = img.ptr<std::uint8_t>(y0 + 1) + 3 * x0;
  V3 out;
  for (int c = 0; c < 3; ++c) {
    const double top = r0[c] * (1 - fx) + r0[c + 3] * fx;
    const double bot = r1[c] * (1 - fx) + r1[c + 3] * fx;
    out[c] = top * (1 - fy) + bot * fy;
  }
  return out;
}

double saturation(const V3& c) {
  const double mx = c.maxCoeff(), mn = c.minCoeff();
  return mx > 0 ? (mx - mn) / mx : 0;
}

struct Profile {
  std::vector<V3> c;
  double s0 = 0;
  [[nodiscard]] double s(std::size_t i) const { return s0 + kStep * static_cast<double>(i); }
  [[nodiscard]] std::size_t index(double s) const {
    const double k = std::round((s - s0) / kStep);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(c.size() - 1)));
  }
  [[nodiscard]] V3 mean(double a, double b) const {
    if (a > b) std::swap(a, b);
    V3 m = V3::Zero();
    int n = 0;
    for (std::size_t i = index(a); i <= index(b); ++i, ++n) m += c[i];
    return n ? V3(m / n) : m;
  }
};

Profile sampleLine(const cv::Mat& img, const V2& origin, const V2& dir, double s0, double s1) {
  Profile p;
  p.s0 = s0;
  const int n = static_cast<int>(std::floor((s1 - s0) / kStep)) + 1;
  p.c.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const V2 q = origin + dir * (s0 + kStep * i);
    p.c.push_back(sample(img, q.x(), q.y()));
  }
  return p;
}

// Fraction of "inside" in colour p, modelled as p = a·ĉ + beta·o: the inside
// has a known chromaticity ĉ but unknown brightness (shading), the outside a
// known colour o. Returns 1 - beta.
struct Unmixer {
  V3 chat, o;
  double det = 0, cc = 0, co = 0, oo = 0;
  Unmixer(const V3& insideColour, const V3& outside) : chat(insideColour.normalized()), o(outside) {
    cc = 1.0;
    co = chat.dot(o);
    oo = o.dot(o);
    det = cc * oo - co * co;
  }
  // The colour separation orthogonal to the inside chromaticity, in levels.
  [[nodiscard]] double contrast() const { return std::sqrt(std::max(0.0, det)); }
  [[nodiscard]] double inside(const V3& p) const {
    const double beta = (cc * o.dot(p) - co * chat.dot(p)) / det;
    return 1.0 - beta;
  }
};

constexpr double kMinContrast = 12.0;

// Edge between inside (towards -sign) and outside (towards +sign) near e0:
// e = a + sign·∫ inside(s) ds from a = e0 - 2.5·sign, over 5 px.
std::optional<double> refineEdge(const Profile& p, double e0, int sign) {
  double e = e0;
  for (int it = 0; it < 4; ++it) {
    const double sg = sign;
    const V3 in = p.mean(e - sg * 4.0, e - sg * 2.25);
    const V3 out = p.mean(e + sg * 2.25, e + sg * 4.0);
    const Unmixer u(in, out);
    if (u.contrast() < kMinContrast) return std::nullopt;
    const double a = e - sg * 2.0, b = e + sg * 2.0;
    const double first = p.s(0), last = p.s(p.c.size() - 1);
    if (std::min(a, b) < first || std::max(a, b) > last) return std::nullopt;
    const std::size_t ia = p.index(a), ib = p.index(b);
    const std::size_t lo = std::min(ia, ib), hi = std::max(ia, ib);
    double sum = 0;
    for (std::size_t i = lo; i <= hi; ++i) {
      const double w = (i == lo || i == hi) ? 0.5 : 1.0;
      sum += w * std::clamp(u.inside(p.c[i]), -0.5, 1.5);
    }
    const double aSnapped = p.s(ia);
    const double next = aSnapped + sg * sum * kStep;
    if (std::abs(next - e0) > 3.0) return std::nullopt;
    const bool done = std::abs(next - e) < 0.01;
    e = next;
    if (done) break;
  }
  return e;
}

// Coarse edges of a profile centred on an object: marching inwards from each
// end, the first place where the colour leaves the end's background colour
// for good (3 px in a row), by more than half the contrast to the middle.
std::optional<std::pair<double, double>> coarseEdges(const Profile& p, double halfWidth) {
  const V3 in = p.mean(-halfWidth * 0.4, halfWidth * 0.4);
  const double end = p.s(p.c.size() - 1);
  const V3 outLo = p.mean(p.s0, p.s0 + 1.5), outHi = p.mean(end - 1.5, end);
  const double cLo = (in - outLo).norm(), cHi = (in - outHi).norm();
  if (cLo < kMinContrast || cHi < kMinContrast) return std::nullopt;
  const std::size_t mid = p.index(0.0);
  constexpr std::size_t kRun = static_cast<std::size_t>(3.0 / kStep);
  std::optional<double> lo, hi;
  std::size_t run = 0;
  for (std::size_t i = 0; i < mid; ++i) {
    run = (p.c[i] - outLo).norm() > 0.5 * cLo ? run + 1 : 0;
    if (run >= kRun) {
      lo = p.s(i + 1 - kRun);
      break;
    }
  }
  run = 0;
  for (std::size_t i = p.c.size() - 1; i > mid; --i) {
    run = (p.c[i] - outHi).norm() > 0.5 * cHi ? run + 1 : 0;
    if (run >= kRun) {
      hi = p.s(i + kRun - 1);
      break;
    }
  }
  if (!lo || !hi) return std::nullopt;
  return std::make_pair(*lo, *hi);
}

struct Line2 {
  V2 point, dir;   // dir unit
  double rms = 0;
  [[nodiscard]] double distance(const V2& q) const { return std::abs((q - point).x() * dir.y() - (q - point).y() * dir.x()); }
};

// Consensus first (the line through two edge points that most points lie
// within 5·minResidual of: veins and highlights at the silhouette make
// outliers), then total least squares with 3-sigma rejection.
std::optional<Line2> fitLine(std::vector<V2> pts, double minResidual) {
  Line2 l;
  if (pts.size() >= 6) {
    std::uint32_t seed = 12345u;
    auto next = [&] {
      seed = seed * 1664525u + 1013904223u;
      return static_cast<std::size_t>(seed >> 8) % pts.size();
    };
    std::size_t bestCount = 0;
    Line2 best;
    const double tol = 5.0 * minResidual;
    for (int trial = 0; trial < 80; ++trial) {
      const std::size_t i = next(), j = next();
      const V2 d = pts[j] - pts[i];
      if (d.norm() < 20 * minResidual) continue;
      Line2 cand{pts[i], d.normalized(), 0};
      std::size_t count = 0;
      for (const V2& q : pts) count += cand.distance(q) <= tol ? 1 : 0;
      if (count > bestCount) {
        bestCount = count;
        best = cand;
      }
    }
    if (bestCount >= 4) {
      std::vector<V2> keep;
      for (const V2& q : pts) {
        if (best.distance(q) <= tol) keep.push_back(q);
      }
      pts = std::move(keep);
    }
  }
  for (int round = 0; round < 3; ++round) {
    if (pts.size() < 4) return std::nullopt;
    V2 c = V2::Zero();
    for (const V2& q : pts) c += q;
    c /= static_cast<double>(pts.size());
    Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
    for (const V2& q : pts) m += (q - c) * (q - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(m);
    l.point = c;
    l.dir = es.eigenvectors().col(1).normalized();
    double ss = 0;
    for (const V2& q : pts) ss += l.distance(q) * l.distance(q);
    l.rms = std::sqrt(ss / static_cast<double>(pts.size()));
    const double cut = 3.0 * std::max(l.rms, minResidual);
    std::vector<V2> keep;
    for (const V2& q : pts) {
      if (l.distance(q) <= cut) keep.push_back(q);
    }
    if (keep.size() == pts.size()) break;
    pts = std::move(keep);
  }
  return l;
}

// Nearest intersection of a ray from the origin with the cylinder.
std::optional<V3> hitCylinder(const V3& ray, const V3& x0, const V3& a, double r) {
  const V3 d = ray - a * ray.dot(a);
  const V3 m = -x0 - a * (-x0).dot(a);  // origin relative to axis, perpendicular part
  const double A = d.squaredNorm(), B = 2 * d.dot(m), C = m.squaredNorm() - r * r;
  const double disc = B * B - 4 * A * C;
  if (disc < 0 || A <= 0) return std::nullopt;
  const double t = (-B - std::sqrt(disc)) / (2 * A);
  if (t <= 0) return std::nullopt;
  return V3(ray * t);
}

struct EdgeSet {
  std::vector<V2> lo, hi;  // pixel edge points on the -n and +n sides
};

}  // namespace

double thesisDepthMm(const Blob& blob, const ToolSpec& spec, const CameraIntrinsics& camera) {
  return blob.length > 0 ? camera.fx * spec.diameterMm / blob.length : 0;
}

MarkerMeasurement measureMarker(const cv::Mat& bgr, const Blob& blob, const ToolSpec& spec,
                                const CameraIntrinsics& camera) {
  MarkerMeasurement out;
  auto fail = [&](const char* why) {
    out.ok = false;
    out.failure = why;
    return out;
  };
  if (blob.pixels.size() < 6) return fail("blob too small");
  const V2 c0{blob.centroid.x, blob.centroid.y};
  const FovCircle fov = camera.fovOrFrame();
  auto inFov = [&](const V2& q, double margin) {
    return std::hypot(q.x() - fov.cx, q.y() - fov.cy) < fov.radius - margin && inImage(bgr, q.x(), q.y());
  };
  auto extent = [&](const V2& d) {
    double lo = 1e300, hi = -1e300;
    for (const cv::Point& p : blob.pixels) {
      const double t = (V2(p.x, p.y) - c0).dot(d);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    return std::make_pair(lo, hi);
  };

  // 1. Shaft direction: the direction from the blob along which the image
  //    stays grey (low saturation, not black) the longest.
  const double size = std::max(blob.length, 6.0);
  double bestScore = -1;
  V2 u{-blob.principalAxis.y, blob.principalAxis.x};
  for (int k = 0; k < 72; ++k) {
    const double phi = k * CV_PI / 36.0;
    const V2 d{std::cos(phi), std::sin(phi)};
    const double start = extent(d).second + 2.0;
    int grey = 0;
    constexpr int kN = 20;
    for (int i = 0; i < kN; ++i) {
      const V2 q = c0 + d * (start + 1.2 * size * i / kN);
      if (!inFov(q, 1)) break;
      const V3 col = sample(bgr, q.x(), q.y());
      if (saturation(col) < 0.25 && col.maxCoeff() > 20) ++grey;
    }
    const double score = static_cast<double>(grey) / kN;
    if (score > bestScore) {
      bestScore = score;
      u = d;
    }
  }
  const bool shaftFound = bestScore >= 0.6;
  if (!shaftFound) u = V2{-blob.principalAxis.y, blob.principalAxis.x};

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
    for (double t = std::min(rLo.first, rHi.first); t <= std::max(rLo.second, rHi.second) + 1e-9; t += 0.5) {
      const V2 origin = c0 + u * t + n * mid;
      if (!inFov(origin - n * reach, 1) || !inFov(origin + n * reach, 1)) continue;
      const Profile prof = sampleLine(bgr, origin, n, -reach, reach);
      const auto coarse = coarseEdges(prof, hb);
      if (!coarse) continue;
      if (t >= rLo.first && t <= rLo.second) {
        if (const auto e = refineEdge(prof, coarse->first, -1)) edges.lo.push_back(origin + n * *e);
      }
      if (t >= rHi.first && t <= rHi.second) {
        if (const auto e = refineEdge(prof, coarse->second, +1)) edges.hi.push_back(origin + n * *e);
      }
    }
    if (shaftFound) {
      // Follow the shaft: each line is centred on the previous line's edges.
      const double len = std::clamp(5.0 * hb, 10.0, 120.0);
      double centre = mid, half = hb - 0.5;
      for (double t = a1 + 3.0; t <= a1 + 3.0 + len; t += 1.0) {
        const V2 origin = c0 + u * t + n * centre;
        const double rr = half + 7.0;
        if (!inFov(origin - n * rr, 1) || !inFov(origin + n * rr, 1)) break;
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
        if (okLo && okHi) {
          centre += 0.5 * (elo + ehi);
          half = std::max(3.0, 0.5 * (ehi - elo));
        }
      }
    }
    if (pass == 0) {
      const auto llo = fitLine(edges.lo, 0.1), lhi = fitLine(edges.hi, 0.1);
      if (!llo || !lhi) break;
      V2 d1 = llo->dir, d2 = lhi->dir;
      if (d1.dot(u) < 0) d1 = -d1;
      if (d2.dot(u) < 0) d2 = -d2;
      const V2 nu = (d1 + d2).normalized();
      if (nu.dot(u) < std::cos(30.0 * CV_PI / 180.0)) break;  // implausible turn: keep the first estimate
      u = nu;
    }
  }
  if (std::getenv("TS_DEBUG")) std::fprintf(stderr, "dbg shaft=%d score=%.2f u=(%.3f %.3f) a=[%.1f %.1f] mid=%.1f hb=%.1f lo=%zu hi=%zu\n", shaftFound, bestScore, u.x(), u.y(), a0, a1, mid, hb, edges.lo.size(), edges.hi.size());
  if (std::getenv("TS_DEBUG")) {
    for (const V2& q : edges.lo) std::fprintf(stderr, "E 0 %.4f %.4f\n", q.x(), q.y());
    for (const V2& q : edges.hi) std::fprintf(stderr, "E 1 %.4f %.4f\n", q.x(), q.y());
  }
  if (edges.lo.size() < 4 || edges.hi.size() < 4) return fail("too few silhouette edges");

  // 3. Undistorted silhouette lines -> tangent planes -> cylinder axis.
  auto normalise = [&](const std::vector<V2>& px) {
    std::vector<V2> xs;
    xs.reserve(px.size());
    for (const V2& q : px) xs.push_back(camera.pixelToNormalized(q));
    return xs;
  };
  const double pxTol = 0.1 / camera.fx;
  const auto llo = fitLine(normalise(edges.lo), pxTol), lhi = fitLine(normalise(edges.hi), pxTol);
  if (!llo || !lhi) return fail("silhouette lines do not fit");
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
  if (!(sinSum > 1e-9)) return fail("silhouettes do not bracket the strip");
  const V3 x0 = rho * (2 * r / sinSum);
  if (x0.z() <= 0) return fail("axis behind the camera");

  // Axis direction: in the plane through the camera and the image axis line,
  // a(tau) = cos(tau)·e1 + sin(tau)·rho. The silhouettes' convergence gives
  // tau only poorly (n1 x n2 is ill-conditioned over a short shaft); the strip,
  // whose width along the axis is known, gives it well: solve width(tau) = w.
  V2 dn = llo->dir + (lhi->dir.dot(llo->dir) < 0 ? V2(-lhi->dir) : lhi->dir);
  dn.normalize();
  const V3 k = rho.cross(V3(xm.x() + 0.01 * dn.x(), xm.y() + 0.01 * dn.y(), 1.0).normalized()).normalized();
  V3 e1 = k.cross(rho).normalized();
  {
    const V2 p0 = camera.project(x0), p1 = camera.project(x0 + e1 * 1.0);
    if ((p1 - p0).dot(u) < 0) e1 = -e1;
  }
  V3 planesAxis = n1.cross(n2);
  if (planesAxis.norm() < 1e-9) return fail("silhouette lines coincide");
  planesAxis.normalize();
  if (planesAxis.dot(e1) < 0) planesAxis = -planesAxis;
  const double tau0 = std::atan2(planesAxis.dot(rho), planesAxis.dot(e1));

  // Strip boundaries (pixels) along 9 lines parallel to the shaft.
  V3 markerColour = V3::Zero();
  for (const cv::Point& p : blob.pixels) {
    const std::uint8_t* q = bgr.ptr<std::uint8_t>(p.y) + 3 * p.x;
    markerColour += V3(q[0], q[1], q[2]);
  }
  markerColour /= static_cast<double>(blob.pixels.size());
  std::vector<std::pair<V3, V3>> boundaryRays;
  for (double o : {-0.6, -0.45, -0.3, -0.15, 0.0, 0.15, 0.3, 0.45, 0.6}) {
    const V2 origin = c0 + n * (mid + o * hb);
    const double s0 = a0 - 4.5, s1 = a1 + 4.5;
    if (!inFov(origin + u * s0, 1) || !inFov(origin + u * s1, 1)) continue;
    const Profile prof = sampleLine(bgr, origin, u, s0, s1);
    const Unmixer ulo(markerColour, prof.mean(a0 - 4.0, a0 - 2.5));
    const Unmixer uhi(markerColour, prof.mean(a1 + 2.5, a1 + 4.0));
    if (ulo.contrast() < kMinContrast || uhi.contrast() < kMinContrast) continue;
    const double centre = 0.5 * (a0 + a1);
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
    const double sLo = prof.s(ia) + outside * kStep, sHi = prof.s(ic) + inside * kStep;
    boundaryRays.emplace_back(camera.ray(origin + u * sLo), camera.ray(origin + u * sHi));
  }
  if (boundaryRays.size() < 2) return fail("strip boundaries not found");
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
  constexpr int kSteps = 170;
  double bestTau = tau0, bestMiss = 1e300;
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
      if ((w > spec.markerWidthMm) == loAbove) lo = midTau;
      else hi = midTau;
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
  if (!strip(bestTau, stripWidth, tc)) return fail("strip does not meet the cylinder");
  if (std::getenv("TS_DEBUG")) {
    std::fprintf(stderr, "S x0=(%.2f %.2f %.2f) a=(%.3f %.3f %.3f) tau0=%.1f tau=%.1f w=%.3f tc=%.3f nb=%zu\n", x0.x(),
                 x0.y(), x0.z(), axis.x(), axis.y(), axis.z(), tau0 * 180 / CV_PI, bestTau * 180 / CV_PI,
                 stripWidth, tc, brackets.size());
  }
  out.positionMm = x0 + axis * tc;
  out.axis = axis;
  out.stripWidthMm = stripWidth;
  out.pixel = camera.project(out.positionMm);
  const V2 xp{out.positionMm.x() / out.positionMm.z(), out.positionMm.y() / out.positionMm.z()};
  out.breadthPx = (llo->distance(xp) + lhi->distance(xp)) * camera.fx;
  out.edgePoints = static_cast<int>(edges.lo.size() + edges.hi.size());
  out.edgeRmsPx = std::hypot(llo->rms, lhi->rms) / std::sqrt(2.0) * camera.fx;
  const double widthErr = (out.stripWidthMm - spec.markerWidthMm) / spec.markerWidthMm;
  out.confidence = std::exp(-widthErr * widthErr / (2 * 0.25 * 0.25)) * std::min(1.0, out.edgePoints / 24.0) *
                   std::exp(-out.edgeRmsPx / 2.0);
  out.ok = true;
  return out;
}

}  // namespace ts::vision
