#include "board_renderer.hpp"

#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace ts::calib {
namespace {

double coeff(const std::vector<double>& d, std::size_t i) { return i < d.size() ? d[i] : 0.0; }

// distortNormalized and its Jacobian d(xd, yd)/d(x, y).
struct Distorted {
  cv::Point2d p;
  cv::Matx22d jacobian;
};

Distorted distortWithJacobian(const std::vector<double>& d, cv::Point2d in) {
  const double x = in.x;
  const double y = in.y;
  const double k1 = coeff(d, 0), k2 = coeff(d, 1), p1 = coeff(d, 2), p2 = coeff(d, 3), k3 = coeff(d, 4);
  const double k4 = coeff(d, 5), k5 = coeff(d, 6), k6 = coeff(d, 7);
  const double s1 = coeff(d, 8), s2 = coeff(d, 9), s3 = coeff(d, 10), s4 = coeff(d, 11);
  const double r2 = x * x + y * y;
  const double num = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double den = 1.0 + r2 * (k4 + r2 * (k5 + r2 * k6));
  const double dnum = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);
  const double dden = k4 + r2 * (2.0 * k5 + 3.0 * k6 * r2);
  const double rad = num / den;
  const double drad = (dnum * den - num * dden) / (den * den);  // d rad / d r2
  Distorted out;
  out.p = {x * rad + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) + s1 * r2 + s2 * r2 * r2,
           y * rad + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y + s3 * r2 + s4 * r2 * r2};
  out.jacobian = {rad + 2.0 * x * x * drad + 2.0 * p1 * y + 6.0 * p2 * x + 2.0 * s1 * x + 4.0 * s2 * r2 * x,
                  2.0 * x * y * drad + 2.0 * p1 * x + 2.0 * p2 * y + 2.0 * s1 * y + 4.0 * s2 * r2 * y,
                  2.0 * x * y * drad + 2.0 * p1 * x + 2.0 * p2 * y + 2.0 * s3 * x + 4.0 * s4 * r2 * x,
                  rad + 2.0 * y * y * drad + 6.0 * p1 * y + 2.0 * p2 * x + 2.0 * s3 * y + 4.0 * s4 * r2 * y};
  return out;
}

// Inverts distortNormalized by Newton's method from `start`; exact to 1e-13
// (normalised units, ~1e-10 px) or false where the model folds over.
bool undistortNewton(const std::vector<double>& dist, cv::Point2d target, cv::Point2d start,
                     cv::Point2d& out) {
  cv::Point2d p = start;
  for (int iter = 0; iter < 50; ++iter) {
    const Distorted f = distortWithJacobian(dist, p);
    const cv::Point2d e = f.p - target;
    if (std::abs(e.x) < 1e-13 && std::abs(e.y) < 1e-13) {
      out = p;
      return true;
    }
    const cv::Matx22d& j = f.jacobian;
    const double det = j(0, 0) * j(1, 1) - j(0, 1) * j(1, 0);
    if (!(std::abs(det) > 1e-12)) return false;
    cv::Point2d step{(j(1, 1) * e.x - j(0, 1) * e.y) / det, (-j(1, 0) * e.x + j(0, 0) * e.y) / det};
    // Damp steps that would jump far: the model folds back beyond its valid radius.
    const double n = std::hypot(step.x, step.y);
    if (n > 0.5) step *= 0.5 / n;
    p -= step;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  }
  return false;
}

// Sample (a, b) of an ss x ss pixel: a sheared ("n-rooks") grid, so every one
// of the ss² samples has its own x and its own y. A plain grid would put an
// axis-aligned edge at only ss distinct sub-pixel positions (0.25 px for 4x4),
// which biases corner detection; this one resolves 1/ss² px.
cv::Point2d sampleOffset(int a, int b, int ss) {
  const double n = ss;
  return {(b + (a + 0.5) / n) / n - 0.5, (a + (b + 0.5) / n) / n - 0.5};
}

// Pattern reflectance at board point (x, y) mm: 0 black, 1 white.
double shade(const BoardSpec& b, double x, double y) {
  const double s = b.squareMm;
  switch (b.kind) {
    case PatternKind::Chessboard: {
      // cols x rows inner corners → (cols+1) x (rows+1) squares from (-s, -s); top-left square black.
      const auto ix = static_cast<long>(std::floor(x / s));
      const auto iy = static_cast<long>(std::floor(y / s));
      if (ix < -1 || iy < -1 || ix >= b.cols || iy >= b.rows) return 1.0;
      return ((ix + iy) % 2 == 0) ? 0.0 : 1.0;
    }
    case PatternKind::Circles:
    case PatternKind::AsymmetricCircles: {
      const double r = b.dotRadiusFraction * s;
      const auto i = static_cast<long>(std::lround(y / s));
      if (i < 0 || i >= b.rows) return 1.0;
      const double offset = b.kind == PatternKind::AsymmetricCircles ? static_cast<double>(i % 2) : 0.0;
      const double pitch = b.kind == PatternKind::AsymmetricCircles ? 2.0 : 1.0;
      const auto j = static_cast<long>(std::lround((x / s - offset) / pitch));
      if (j < 0 || j >= b.cols) return 1.0;
      const double cxm = (static_cast<double>(j) * pitch + offset) * s;
      const double cym = static_cast<double>(i) * s;
      const double dx = x - cxm;
      const double dy = y - cym;
      return dx * dx + dy * dy < r * r ? 0.0 : 1.0;
    }
  }
  return 1.0;
}

}  // namespace

cv::Point2d distortNormalized(const std::vector<double>& d, cv::Point2d p) {
  const double x = p.x;
  const double y = p.y;
  const double r2 = x * x + y * y;
  const double r4 = r2 * r2;
  const double r6 = r4 * r2;
  const double k1 = coeff(d, 0), k2 = coeff(d, 1), p1 = coeff(d, 2), p2 = coeff(d, 3), k3 = coeff(d, 4);
  const double k4 = coeff(d, 5), k5 = coeff(d, 6), k6 = coeff(d, 7);
  const double s1 = coeff(d, 8), s2 = coeff(d, 9), s3 = coeff(d, 10), s4 = coeff(d, 11);
  const double radial = (1.0 + k1 * r2 + k2 * r4 + k3 * r6) / (1.0 + k4 * r2 + k5 * r4 + k6 * r6);
  return {x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) + s1 * r2 + s2 * r4,
          y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y + s3 * r2 + s4 * r4};
}

BoardPose poseFromRodrigues(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  BoardPose pose;
  cv::Rodrigues(rvec, pose.rotation);
  pose.translation = tvec;
  return pose;
}

Result<BoardRenderer> BoardRenderer::create(const camera::CameraModel& model, int supersample) {
  if (model.width <= 0 || model.height <= 0)
    return makeError("board renderer: the camera model has no image size");
  if (supersample < 1 || supersample > 16) return makeError("board renderer: supersample must be 1..16");
  if (model.distortion.size() == 14 && (model.distortion[12] != 0.0 || model.distortion[13] != 0.0))
    return makeError("board renderer: the tilted-sensor distortion terms (tx, ty) are not supported");
  BoardRenderer r;
  r.model_ = model;
  r.supersample_ = supersample;
  const int w = model.width;
  const int h = model.height;
  const int ss = supersample;
  r.rays_.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                 static_cast<std::size_t>(ss * ss));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& range) {
    for (int v = range.start; v < range.end; ++v) {
      // Warm start: the previous sample's solution moved by the change of target.
      cv::Point2d lastTarget{(-0.5 - model.cx) / model.fx, (v - model.cy) / model.fy};
      cv::Point2d last = lastTarget;
      for (int u = 0; u < w; ++u) {
        cv::Vec2f* out = &r.rays_[(static_cast<std::size_t>(v) * static_cast<std::size_t>(w) +
                                   static_cast<std::size_t>(u)) *
                                  static_cast<std::size_t>(ss * ss)];
        for (int a = 0; a < ss; ++a) {
          for (int b = 0; b < ss; ++b) {
            const cv::Point2d o = sampleOffset(a, b, ss);
            const double px = u + o.x;
            const double py = v + o.y;
            const cv::Point2d target{(px - model.cx) / model.fx, (py - model.cy) / model.fy};
            cv::Point2d ray;
            if (undistortNewton(model.distortion, target, last + (target - lastTarget), ray) ||
                undistortNewton(model.distortion, target, target, ray)) {
              out[a * ss + b] = cv::Vec2f(static_cast<float>(ray.x), static_cast<float>(ray.y));
              last = ray;
              lastTarget = target;
            } else {
              out[a * ss + b] = cv::Vec2f(nan, nan);
            }
          }
        }
      }
    }
  });
  return r;
}

cv::Mat BoardRenderer::render(const BoardSpec& board, const BoardPose& pose,
                              const BoardRenderOptions& o) const {
  const int w = model_.width;
  const int h = model_.height;
  const int ss = supersample_;
  const int n = ss * ss;
  // Camera ray (x, y, 1) → board homogeneous point: H^-1 with H = [r1 r2 t].
  const cv::Matx33d hmat(pose.rotation(0, 0), pose.rotation(0, 1), pose.translation[0],  //
                         pose.rotation(1, 0), pose.rotation(1, 1), pose.translation[1],  //
                         pose.rotation(2, 0), pose.rotation(2, 1), pose.translation[2]);
  const cv::Matx33d hinv = hmat.inv();
  const bool hasFov = o.fov.has_value();
  const cv::Point2d vc = hasFov ? cv::Point2d(o.fov->cx, o.fov->cy) : cv::Point2d(model_.cx, model_.cy);
  const double vr = hasFov ? o.fov->radius : 0.5 * std::hypot(w, h);
  std::vector<cv::Point2d> offsets;
  for (int a = 0; a < ss; ++a)
    for (int b = 0; b < ss; ++b) offsets.push_back(sampleOffset(a, b, ss));
  cv::Mat1f img(h, w);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& range) {
    for (int v = range.start; v < range.end; ++v) {
      for (int u = 0; u < w; ++u) {
        const cv::Vec2f* rays =
            &rays_[(static_cast<std::size_t>(v) * static_cast<std::size_t>(w) + static_cast<std::size_t>(u)) *
                   static_cast<std::size_t>(n)];
        double sum = 0.0;
        for (int a = 0; a < ss; ++a) {
          for (int b = 0; b < ss; ++b) {
            if (hasFov) {
              const double dx = u + offsets[static_cast<std::size_t>(a * ss + b)].x - o.fov->cx;
              const double dy = v + offsets[static_cast<std::size_t>(a * ss + b)].y - o.fov->cy;
              if (dx * dx + dy * dy > o.fov->radius * o.fov->radius) {
                sum += o.fovOutside;
                continue;
              }
            }
            const cv::Vec2f ray = rays[a * ss + b];
            if (std::isnan(ray[0])) {
              sum += o.background;
              continue;
            }
            const cv::Vec3d q = hinv * cv::Vec3d(ray[0], ray[1], 1.0);
            if (!(q[2] > 0.0)) {
              sum += o.background;
              continue;
            }
            const double reflect = shade(board, q[0] / q[2], q[1] / q[2]);
            const double lit = o.black + (o.white - o.black) * reflect;
            double gain = 1.0;
            if (o.vignetting != 0.0) {
              const double dx = u + offsets[static_cast<std::size_t>(a * ss + b)].x - vc.x;
              const double dy = v + offsets[static_cast<std::size_t>(a * ss + b)].y - vc.y;
              gain = 1.0 - o.vignetting * (dx * dx + dy * dy) / (vr * vr);
            }
            sum += lit * gain;
          }
        }
        img(v, u) = static_cast<float>(sum / n);
      }
    }
  });
  if (o.noiseSigma > 0.0) {
    cv::Mat1f noise(h, w);
    cv::RNG rng(o.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, o.noiseSigma);
    img += noise;
  }
  cv::Mat out;
  img.convertTo(out, CV_8U);  // rounds and saturates
  if (o.bgr) cv::cvtColor(out, out, cv::COLOR_GRAY2BGR);
  return out;
}

cv::Mat BoardRenderer::renderWhite(const BoardRenderOptions& options) const {
  BoardSpec blank;
  blank.kind = PatternKind::Circles;
  blank.cols = 0;
  blank.rows = 0;
  BoardPose facing;
  facing.translation = {0.0, 0.0, 100.0};
  return render(blank, facing, options);
}

}  // namespace ts::calib
