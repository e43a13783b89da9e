#include "silhouette_edges.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ts::vision::edges {

bool inImage(const cv::Mat& img, double x, double y) {
  return x >= 0 && y >= 0 && x <= img.cols - 1 && y <= img.rows - 1;
}

// Bilinear BGR sample at a pixel-centre coordinate.
V3 sample(const cv::Mat& img, double x, double y) {
  x = std::clamp(x, 0.0, img.cols - 1.0);
  y = std::clamp(y, 0.0, img.rows - 1.0);
  const int x0 = std::min(static_cast<int>(x), img.cols - 2),
            y0 = std::min(static_cast<int>(y), img.rows - 2);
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

std::size_t Profile::index(double sv) const {
  const double k = std::round((sv - s0) / kStep);
  return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(c.size() - 1)));
}

V3 Profile::mean(double a, double b) const {
  if (a > b) std::swap(a, b);
  V3 m = V3::Zero();
  int n = 0;
  for (std::size_t i = index(a); i <= index(b); ++i, ++n) m += c[i];
  return n ? V3(m / n) : m;
}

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

Unmixer::Unmixer(const V3& insideColour, const V3& outside) : chat(insideColour.normalized()), o(outside) {
  cc = 1.0;
  co = chat.dot(o);
  oo = o.dot(o);
  det = cc * oo - co * co;
}

double Unmixer::contrast() const { return std::sqrt(std::max(0.0, det)); }

double Unmixer::inside(const V3& p) const {
  const double beta = (cc * o.dot(p) - co * chat.dot(p)) / det;
  return 1.0 - beta;
}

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
  // The contrast of each side is taken against the object near that edge (at
  // 0.6-0.8 of the half width), not its middle: a cylinder is darker towards
  // its silhouette and may carry a specular streak along its middle, which
  // would put half the contrast several pixels inside the silhouette.
  const double end = p.s(p.c.size() - 1);
  const V3 outLo = p.mean(p.s0, p.s0 + 1.5), outHi = p.mean(end - 1.5, end);
  const V3 inLo = p.mean(-halfWidth * 0.8, -halfWidth * 0.6), inHi = p.mean(halfWidth * 0.6, halfWidth * 0.8);
  const double cLo = (inLo - outLo).norm(), cHi = (inHi - outHi).norm();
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

// Consensus first (the line through two edge points that most points lie
// within 5·minResidual of: veins and highlights at the silhouette make
// outliers), then total least squares with kRejectSigmas rejection.
// 2 sigma, not 3: edges pulled 0.3-0.9 px off the silhouette by an organ's
// shading beside the far part of the shaft lie inside 3 sigma. Chosen on the
// analytic suite (test_vision_accuracy), checked on the simulator's report.
constexpr double kRejectSigmas = 2.0;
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
    const double cut = kRejectSigmas * std::max(l.rms, minResidual);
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
  const double qa = d.squaredNorm(), qb = 2 * d.dot(m), qc = m.squaredNorm() - r * r;
  const double disc = qb * qb - 4 * qa * qc;
  if (disc < 0 || qa <= 0) return std::nullopt;
  const double t = (-qb - std::sqrt(disc)) / (2 * qa);
  if (t <= 0) return std::nullopt;
  return V3(ray * t);
}

bool isGrey(const V3& col) { return saturation(col) < 0.25 && col.maxCoeff() > 20; }

// See the header: the shaft keeps its full breadth to the FOV edge, jaws do not.
int fullBreadthRun(const cv::Mat& bgr, const camera::FovCircle& fov, const V2& c0, const V2& d, double start,
                   double mid, double hb) {
  auto inFov = [&](const V2& q, double margin) {
    return std::hypot(q.x() - fov.cx, q.y() - fov.cy) < fov.radius - margin && inImage(bgr, q.x(), q.y());
  };
  constexpr int kStations = 16, kSide = 16;
  const V2 n{-d.y(), d.x()};
  const double step = std::max(1.0, 0.5 * hb), dq = hb / 10.0;
  double centre = mid;
  int run = 0;
  for (int i = 0; i < kStations; ++i) {
    const V2 q = c0 + d * (start + step * i) + n * centre;
    if (!inFov(q, 1)) return kStations;  // reached the FOV edge at full breadth
    if (!isGrey(sample(bgr, q.x(), q.y()))) break;
    auto side = [&](double sign) {
      int k = 0;
      for (; k < kSide; ++k) {
        const V2 p = q + n * (sign * (k + 1) * dq);
        if (!inFov(p, 1)) return kSide;
        if (!isGrey(sample(bgr, p.x(), p.y()))) break;
      }
      return k;
    };
    const int lo = side(-1.0), hi = side(+1.0);
    if ((lo + hi + 1) * dq < 0.85 * 2.0 * hb) break;
    centre += 0.5 * (hi - lo) * dq;
    ++run;
  }
  return run;
}

int shaftStations(const cv::Mat& bgr, const camera::FovCircle& fov, const V2& c0, const V2& d, double start,
                  double step, double mid, double hb) {
  const V2 n{-d.y(), d.x()};
  const double tol = std::max(2.5, 0.2 * hb), rr = hb + tol + 4.0;
  // A contrast edge within tol of s (inside towards -sign): the largest colour
  // difference between 1.5-3.5 px either side of a point in [s - tol, s + tol].
  auto edgeNear = [&](const Profile& p, double s, int sign) {
    double best = 0;
    for (double o = -tol; o <= tol; o += 0.5) {
      const double e = s + o;
      best = std::max(
          best, (p.mean(e - sign * 3.5, e - sign * 1.5) - p.mean(e + sign * 1.5, e + sign * 3.5)).norm());
    }
    return best >= 1.5 * kMinContrast;
  };
  int count = 0;
  for (int i = 0; i < kShaftStations; ++i) {
    const V2 origin = c0 + d * (start + step * i) + n * mid;
    const V2 a = origin - n * rr, b = origin + n * rr;
    if (std::hypot(a.x() - fov.cx, a.y() - fov.cy) >= fov.radius - 1 || !inImage(bgr, a.x(), a.y()) ||
        std::hypot(b.x() - fov.cx, b.y() - fov.cy) >= fov.radius - 1 || !inImage(bgr, b.x(), b.y()))
      return i > 0 && count == i ? kShaftStations : count;  // reached the FOV edge with a shaft all the way
    const Profile prof = sampleLine(bgr, origin, n, -rr, rr);
    if (edgeNear(prof, -hb, -1) && edgeNear(prof, hb, +1)) ++count;
  }
  return count;
}

}  // namespace ts::vision::edges
