#include "app/camera/camera_model.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace ts::camera {

namespace {

// Newton's method for pixelToNormalized: OpenCV's default 5 fixed-point
// iterations leave ~0.1 px at the frame corners for k1 = -0.28; Newton with a
// numeric Jacobian converges in a few steps.
struct UndistortParams {
  int maxIterations = 30;
  double residualSq = 1e-26;   // |distort(x) - xd|² at which it stops (normalised units)
  double jacobianStep = 1e-7;  // forward-difference step (normalised units)
};

double coeff(const std::vector<double>& d, std::size_t i) { return i < d.size() ? d[i] : 0.0; }

// OpenCV's sensor tilt (cv::computeTiltProjectionMatrix): the image plane
// rotated by tx about x, then ty about y, projected back along z.
Eigen::Matrix3d tiltMatrix(double tauX, double tauY) {
  const double cX = std::cos(tauX), sX = std::sin(tauX), cY = std::cos(tauY), sY = std::sin(tauY);
  Eigen::Matrix3d rotX, rotY;
  rotX << 1, 0, 0, 0, cX, sX, 0, -sX, cX;
  rotY << cY, 0, -sY, 0, 1, 0, sY, 0, cY;
  const Eigen::Matrix3d rotXY = rotY * rotX;
  Eigen::Matrix3d projZ;
  projZ << rotXY(2, 2), 0, -rotXY(0, 2), 0, rotXY(2, 2), -rotXY(1, 2), 0, 0, 1;
  return projZ * rotXY;
}

}  // namespace

CameraModel defaultCamera(int width, int height) {
  const CameraModel reference;  // fx = fy = 500 at 640 px wide
  CameraModel cam;
  cam.width = width;
  cam.height = height;
  cam.fx = cam.fy = reference.fx * width / reference.width;
  cam.cx = (width - 1) / 2.0;
  cam.cy = (height - 1) / 2.0;
  return cam;
}

bool isDistortionCount(std::size_t n) { return n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14; }

bool CameraModel::hasDistortion() const {
  for (double k : distortion) {
    if (k != 0.0) return true;
  }
  return false;
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& xn) const {
  if (!hasDistortion()) return xn;
  const auto& d = distortion;
  const double k1 = coeff(d, 0), k2 = coeff(d, 1), p1 = coeff(d, 2), p2 = coeff(d, 3), k3 = coeff(d, 4);
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y;
  double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  if (d.size() >= 8) radial /= 1 + r2 * (coeff(d, 5) + r2 * (coeff(d, 6) + r2 * coeff(d, 7)));
  Eigen::Vector2d xd{x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x),
                     y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y};
  if (d.size() >= 12) {
    const double r4 = r2 * r2;
    xd.x() += coeff(d, 8) * r2 + coeff(d, 9) * r4;
    xd.y() += coeff(d, 10) * r2 + coeff(d, 11) * r4;
  }
  if (d.size() >= 14 && (coeff(d, 12) != 0.0 || coeff(d, 13) != 0.0)) {
    const Eigen::Matrix3d tilt = tiltMatrix(coeff(d, 12), coeff(d, 13));
    const Eigen::Vector3d v = tilt * Eigen::Vector3d{xd.x(), xd.y(), 1.0};
    const double inv = v.z() != 0.0 ? 1.0 / v.z() : 1.0;
    xd = {inv * v.x(), inv * v.y()};
  }
  return xd;
}

Eigen::Vector2d CameraModel::pixelToNormalized(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d xd{(px.x() - cx) / fx, (px.y() - cy) / fy};
  if (!hasDistortion()) return xd;
  const UndistortParams p;
  Eigen::Vector2d x = xd;
  for (int it = 0; it < p.maxIterations; ++it) {
    const Eigen::Vector2d f = distort(x) - xd;
    if (f.squaredNorm() < p.residualSq) break;
    const double h = p.jacobianStep;
    const Eigen::Vector2d fx1 = distort(x + Eigen::Vector2d{h, 0}) - xd;
    const Eigen::Vector2d fy1 = distort(x + Eigen::Vector2d{0, h}) - xd;
    Eigen::Matrix2d j;
    j.col(0) = (fx1 - f) / h;
    j.col(1) = (fy1 - f) / h;
    x -= j.inverse() * f;
  }
  return x;
}

Eigen::Vector2d CameraModel::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d xd = distort(Eigen::Vector2d{p.x() / p.z(), p.y() / p.z()});
  return {fx * xd.x() + cx, fy * xd.y() + cy};
}

Eigen::Vector3d CameraModel::ray(const Eigen::Vector2d& px) const {
  const Eigen::Vector2d xn = pixelToNormalized(px);
  return Eigen::Vector3d{xn.x(), xn.y(), 1.0}.normalized();
}

FovCircle CameraModel::fovOrFrame() const {
  if (fov) return *fov;
  const double hx = 0.5 * (width - 1), hy = 0.5 * (height - 1);
  return {hx, hy, std::sqrt(hx * hx + hy * hy) + 1.0};
}

}  // namespace ts::camera
