#include "analytic_endoscope.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

namespace ts::vision::testing {

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

double hash2(int x, int y, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u +
                    seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  h ^= h >> 16;
  return (h & 0xffffff) / static_cast<double>(0xffffff);
}

double valueNoise(double x, double y, std::uint32_t seed) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  const double fx = x - ix, fy = y - iy;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = hash2(ix, iy, seed), b = hash2(ix + 1, iy, seed), c = hash2(ix, iy + 1, seed),
               d = hash2(ix + 1, iy + 1, seed);
  return (a * (1 - sx) + b * sx) * (1 - sy) + (c * (1 - sx) + d * sx) * sy;
}

double fbm(double x, double y, std::uint32_t seed) {
  return 0.55 * valueNoise(x, y, seed) + 0.3 * valueNoise(2.1 * x, 2.1 * y, seed + 7) +
         0.15 * valueNoise(4.3 * x, 4.3 * y, seed + 13);
}

struct Hit {
  int surface = 0;  // -1 outside FOV, 0 tissue, 1 + 2k shaft k, 2 + 2k strip k
  V3 colour{0, 0, 0};
};

double illumination(double dist) { return std::clamp(std::pow(80.0 / dist, 2.0), 0.6, 1.4); }

V3 tissueColour(const V3& q, std::uint32_t seed) {
  const double x = q.x(), y = q.y();
  const double m = fbm(0.08 * x + 13.0 * (seed % 17), 0.08 * y, seed);
  const V3 dark{60, 62, 165}, base{92, 102, 205}, light{125, 138, 228};  // BGR
  V3 c = m < 0.5 ? V3(dark + (base - dark) * (m / 0.5)) : V3(base + (light - base) * ((m - 0.5) / 0.5));
  // Bluish veins: thin meandering bands.
  const V3 vein{150, 100, 112};
  for (int k = 0; k < 3; ++k) {
    const double phase = 0.22 * (k + 1) * (x * std::cos(k * 1.7) + y * std::sin(k * 1.7)) +
                         3.0 * fbm(0.05 * x + k * 5.0, 0.05 * y, seed + 31 + static_cast<std::uint32_t>(k));
    const double v = std::abs(std::sin(phase));
    const double width = 0.08 + 0.04 * k;
    if (v < width) c = c + (vein - c) * (1.0 - v / width);
  }
  return c;
}

double tissueHighlight(const V3& q, std::uint32_t seed) {
  constexpr double cell = 12.0;
  const int cx = static_cast<int>(std::floor(q.x() / cell)), cy = static_cast<int>(std::floor(q.y() / cell));
  double best = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int gx = cx + dx, gy = cy + dy;
      if (hash2(gx, gy, seed + 101) > 0.3) continue;
      const V2 centre{(gx + hash2(gx, gy, seed + 102)) * cell, (gy + hash2(gx, gy, seed + 103)) * cell};
      const double radius = 0.4 + 1.6 * hash2(gx, gy, seed + 104);
      const double d2 = (V2(q.x(), q.y()) - centre).squaredNorm();
      best = std::max(best, std::exp(-d2 / (2 * radius * radius)));
    }
  }
  return best;
}

// Nearest hit of the ray (unit, from the origin) with tool k; returns distance or -1.
double hitTool(const AnalyticTool& t, const V3& ray, V3& normal, double& axial) {
  const V3 a = t.towardsEntry.normalized();
  const V3 p = t.tip;
  const double r = 0.5 * t.diameterMm;
  const double tMin = -(0.5 * t.markerWidthMm + t.beyondStripMm);
  // Cylinder: |(s·ray - p) - a((s·ray - p)·a)| = r.
  const V3 d = ray - a * ray.dot(a);
  const V3 m = -p - a * (-p).dot(a);
  const double qa = d.squaredNorm(), qb = 2 * d.dot(m), qc = m.squaredNorm() - r * r;
  const double disc = qb * qb - 4 * qa * qc;
  double best = -1;
  if (disc >= 0 && qa > 1e-12) {
    const double s = (-qb - std::sqrt(disc)) / (2 * qa);
    if (s > 0) {
      const V3 q = ray * s;
      const double ta = (q - p).dot(a);
      if (ta >= tMin && ta <= t.lengthMm) {
        best = s;
        axial = ta;
        normal = ((q - p) - a * ta) / r;
      }
    }
  }
  // Flat end at the tip side.
  const V3 capCentre = p + a * tMin;
  const double den = ray.dot(a);
  if (std::abs(den) > 1e-9) {
    const double s = capCentre.dot(a) / den;
    if (s > 0 && (best < 0 || s < best) && (ray * s - capCentre).norm() <= r) {
      best = s;
      axial = tMin;
      normal = den > 0 ? V3(-a) : a;
    }
  }
  return best;
}

Hit shade(const AnalyticScene& sc, const V2& px, bool surfaceOnly) {
  Hit h;
  const camera::FovCircle fov = sc.camera.fovOrFrame();
  if (std::hypot(px.x() - fov.cx, px.y() - fov.cy) > fov.radius) {
    h.surface = -1;
    return h;
  }
  const V3 ray = sc.camera.ray(px);
  double bestDist = 1e300;
  int bestTool = -1;
  V3 bestN;
  double bestAxial = 0;
  for (std::size_t k = 0; k < sc.tools.size(); ++k) {
    V3 nrm;
    double axial = 0;
    const double s = hitTool(sc.tools[k], ray, nrm, axial);
    if (s > 0 && s < bestDist) {
      bestDist = s;
      bestTool = static_cast<int>(k);
      bestN = nrm;
      bestAxial = axial;
    }
  }
  if (bestTool >= 0) {
    const AnalyticTool& t = sc.tools[static_cast<std::size_t>(bestTool)];
    const bool strip = std::abs(bestAxial) <= 0.5 * t.markerWidthMm;
    h.surface = 1 + 2 * bestTool + (strip ? 1 : 0);
    if (surfaceOnly) return h;
    const double e = illumination(bestDist);
    const double diff = std::max(0.0, bestN.dot(-ray));
    if (strip) {
      const V3 alb{t.markerBgr[0], t.markerBgr[1], t.markerBgr[2]};
      h.colour = alb * (255.0 * e * (0.3 + 0.7 * diff));
      if (t.flash) h.colour += V3::Constant(600.0 * std::pow(diff, 3.0));
    } else {
      const V3 alb{0.58, 0.55, 0.55};
      h.colour = alb * (255.0 * e * (0.3 + 0.7 * diff)) + V3::Constant(200.0 * e * std::pow(diff, 40.0));
    }
    return h;
  }
  h.surface = 0;
  if (surfaceOnly) return h;
  const V3 q = ray * (sc.tissueDepthMm / ray.z());
  const double e = illumination(q.norm());
  if (!sc.tissue) {
    h.colour = V3(120, 120, 120) * e;
    return h;
  }
  h.colour = tissueColour(q, sc.seed) * e;
  const double spec = tissueHighlight(q, sc.seed);
  h.colour += (V3::Constant(255.0) - h.colour) * std::min(1.0, 1.2 * spec);
  return h;
}

}  // namespace

cv::Mat renderAnalytic(const AnalyticScene& sc) {
  const int w = sc.camera.width, hgt = sc.camera.height;
  std::vector<int> corner(static_cast<std::size_t>((w + 1) * (hgt + 1)));
  for (int y = 0; y <= hgt; ++y) {
    for (int x = 0; x <= w; ++x) {
      corner[static_cast<std::size_t>(y * (w + 1) + x)] = shade(sc, V2(x - 0.5, y - 0.5), true).surface;
    }
  }
  cv::Mat img(hgt, w, CV_8UC3);
  cv::RNG rng(sc.seed * 7919u + 17u);
  constexpr int kSub = 8;
  for (int y = 0; y < hgt; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * (w + 1) + x);
      const int s00 = corner[i], s10 = corner[i + 1], s01 = corner[i + static_cast<std::size_t>(w) + 1],
                s11 = corner[i + static_cast<std::size_t>(w) + 2];
      const Hit centre = shade(sc, V2(x, y), false);
      V3 c = centre.colour;
      if (s00 != s10 || s00 != s01 || s00 != s11 || s00 != centre.surface) {
        c = V3::Zero();
        for (int sy = 0; sy < kSub; ++sy) {
          for (int sx = 0; sx < kSub; ++sx) {
            c += shade(sc, V2(x - 0.5 + (sx + 0.5) / kSub, y - 0.5 + (sy + 0.5) / kSub), false).colour;
          }
        }
        c /= kSub * kSub;
      }
      cv::Vec3b& out = img.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch) {
        const double v =
            c[ch] + (centre.surface >= 0 && sc.noiseSigma > 0 ? rng.gaussian(sc.noiseSigma) : 0.0);
        out[ch] = cv::saturate_cast<std::uint8_t>(v);
      }
    }
  }
  return img;
}

}  // namespace ts::vision::testing
