#include "app/interaction/ring_layout.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace ts::interaction {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Signed difference a − b wrapped into [−180, 180).
double deltaDeg(double a, double b) { return wrapDeg(a - b + 180.0) - 180.0; }

}  // namespace

FovCircle FovCircle::inscribed(int width, int height) {
  return FovCircle{Eigen::Vector2d((width - 1) / 2.0, (height - 1) / 2.0), std::min(width, height) / 2.0};
}

double wrapDeg(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0) w += 360.0;
  return w >= 360.0 ? 0.0 : w;
}

Polar toPolar(const FovCircle& fov, const Eigen::Vector2d& px) {
  const Eigen::Vector2d d = px - fov.centre;
  return Polar{d.norm(), wrapDeg(std::atan2(d.y(), d.x()) * kDegPerRad)};
}

SectorLayout::SectorLayout(std::size_t count, double firstCentreDeg, double innerR, double outerR)
    : count_(count), firstCentreDeg_(firstCentreDeg), innerR_(innerR), outerR_(outerR) {
  assert(count_ > 0);
}

double SectorLayout::centreDeg(std::size_t i) const {
  return firstCentreDeg_ + static_cast<double>(i) * widthDeg();
}

std::optional<std::size_t> SectorLayout::locate(const Polar& p, std::optional<std::size_t> current,
                                                double hysteresisDeg, double hysteresisPx) const {
  const double slackPx = current ? hysteresisPx : 0.0;
  if (p.r < innerR_ - slackPx || p.r > outerR_ + slackPx) return std::nullopt;
  if (current && std::abs(deltaDeg(p.deg, centreDeg(*current))) <= widthDeg() / 2 + hysteresisDeg)
    return current;
  const double fromFirstStart = wrapDeg(p.deg - startDeg(0));
  const auto i = static_cast<std::size_t>(std::floor(fromFirstStart / widthDeg()));
  return std::min(i, count_ - 1);
}

Eigen::Vector2d SectorLayout::pointAt(const FovCircle& fov, std::size_t i, double radius) const {
  return pointAtDeg(fov, centreDeg(i), radius);
}

Eigen::Vector2d pointAtDeg(const FovCircle& fov, double deg, double radius) {
  const double a = deg / kDegPerRad;
  return fov.centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
}

}  // namespace ts::interaction
