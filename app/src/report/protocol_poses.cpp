// The poses of the table 2.1 protocol (thesis §2.5, issue 3 §4).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "app/report/tracking_protocol.hpp"

namespace ts::report {

namespace {

const Eigen::Vector3d kGridTowardsEntry = Eigen::Vector3d(-1.0, -0.6, -0.5).normalized();
constexpr double kEntryDistanceMm = 120;

}  // namespace

std::string_view poseSetName(PoseSet set) {
  switch (set) {
    case PoseSet::Grid:
      return "grid";
    case PoseSet::Rods:
      return "rods";
    case PoseSet::Distorted:
      return "distorted";
    case PoseSet::Random:
      return "random";
  }
  return "?";
}

const std::array<ThesisRow, 8>& thesisTable21() {
  // Thesis table 2.1: "Error in estimating the x, y and z coordinates".
  static const std::array<ThesisRow, 8> rows{{{30, 33, 3, 1.5, 1.5},
                                              {40, 43, 3, 1.5, 1.5},
                                              {50, 53, 3, 1.5, 1.5},
                                              {60, 63, 3, 1, 1},
                                              {70, 72, 2, 1, 1},
                                              {80, 82, 2, 1, 1},
                                              {90, 87, -3, 1.5, 1.5},
                                              {100, 97, -3, 1, 1}}};
  return rows;
}

const std::vector<Rod>& rodLayout() {
  // Five rods on a ring around the view axis, 72° apart, the tallest nearest the
  // centre of the image; every top stays within ~55 % of the FOV radius.
  static const std::vector<Rod> rods = [] {
    std::vector<Rod> out;
    const double heights[5] = {15, 30, 45, 60, 75};
    for (int i = 0; i < 5; ++i) {
      const double top = kRodPlateDepthMm - heights[i];
      const double a = 2.0 * std::numbers::pi * i / 5.0 + 0.3;
      const double rPx = 90.0;  // image distance of the top's centre from the principal point
      out.push_back({heights[i], Eigen::Vector2d(std::cos(a), std::sin(a)) * (rPx * top / 500.0)});
    }
    return out;
  }();
  return rods;
}

camera::CameraModel protocolCamera(bool distorted) {
  camera::CameraModel c;
  c.fx = c.fy = 500;
  c.cx = 319.5;
  c.cy = 239.5;
  c.width = 640;
  c.height = 480;
  if (distorted) c.distortion = {-0.28, 0, 0, 0, 0};
  return c;
}

vision::ToolSpec protocolTool() {
  vision::ToolSpec s;
  s.name = "grasper";
  s.role = vision::ToolRole::Grasper;
  s.hueLoDeg = 200;
  s.hueHiDeg = 250;
  s.minSaturation = 0.5;
  s.minValue = 0.12;
  s.diameterMm = 5.0;
  s.markerWidthMm = 2.0;
  return s;
}

std::vector<int> protocolDepths(PoseSet set, bool quick) {
  if (set == PoseSet::Distorted)
    return quick ? std::vector<int>{50, 100} : std::vector<int>{30, 40, 50, 60, 70, 80, 90, 100};
  return quick ? std::vector<int>{30, 60, 100} : std::vector<int>{30, 40, 50, 60, 70, 80, 90, 100};
}

std::vector<ProtocolPose> gridPoses(PoseSet set, const std::vector<int>& depths) {
  std::vector<ProtocolPose> out;
  for (const int depth : depths) {
    // Thesis: dots 10 mm apart; closer than 50 mm the spacing shrinks so the corners stay in the FOV.
    const double step = std::min(10.0, 0.2 * depth);
    for (int gy = -1; gy <= 1; ++gy) {
      for (int gx = -1; gx <= 1; ++gx) {
        ProtocolPose p;
        p.set = set;
        p.depthBin = depth;
        p.tip = {gx * step, gy * step, static_cast<double>(depth)};
        p.entry = p.tip + kEntryDistanceMm * kGridTowardsEntry;
        out.push_back(p);
      }
    }
  }
  return out;
}

std::vector<ProtocolPose> rodPoses() {
  std::vector<ProtocolPose> out;
  const double r = 0.5 * protocolTool().diameterMm;
  const auto& rods = rodLayout();
  for (std::size_t i = 0; i < rods.size(); ++i) {
    ProtocolPose p;
    p.set = PoseSet::Rods;
    p.rod = static_cast<int>(i);
    // The shaft lies on the top face: its axis one radius above it (towards the lens).
    p.tip = {rods[i].xyMm.x(), rods[i].xyMm.y(), kRodPlateDepthMm - rods[i].heightMm - r};
    p.depthBin = static_cast<int>(std::lround(p.tip.z()));
    // Reaching in from outside the ring and rising towards the lens, 67° from the view axis.
    const Eigen::Vector2d out2 = rods[i].xyMm.normalized();
    const Eigen::Vector3d towards = Eigen::Vector3d(out2.x(), out2.y(), -0.42).normalized();
    p.entry = p.tip + kEntryDistanceMm * towards;
    out.push_back(p);
  }
  return out;
}

std::vector<ProtocolPose> randomPoses(const camera::CameraModel& camera, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const camera::FovCircle fov = camera.fov
                                    ? *camera.fov
                                    : camera::FovCircle{(camera.width - 1) / 2.0, (camera.height - 1) / 2.0,
                                                        0.48 * std::min(camera.width, camera.height)};
  std::vector<ProtocolPose> out;
  for (int k = 0; k < count; ++k) {
    ProtocolPose p;
    p.set = PoseSet::Random;
    const double rho = 0.8 * fov.radius * std::sqrt(unit(rng)), phi = 2.0 * std::numbers::pi * unit(rng);
    const double depth = 30.0 + 70.0 * unit(rng);
    const Eigen::Vector3d ray = camera.ray({fov.cx + rho * std::cos(phi), fov.cy + rho * std::sin(phi)});
    p.tip = ray * (depth / ray.z());
    p.depthBin = static_cast<int>(std::lround(depth / 10.0)) * 10;
    // The shaft at `angle` from the viewing line through the tip, on the lens side.
    const double angle = (50.0 + 40.0 * unit(rng)) * std::numbers::pi / 180.0,
                 azimuth = 2.0 * std::numbers::pi * unit(rng);
    const Eigen::Vector3d v = p.tip.normalized();
    const Eigen::Vector3d e1 = v.unitOrthogonal(), e2 = v.cross(e1);
    const Eigen::Vector3d towards =
        -std::cos(angle) * v + std::sin(angle) * (std::cos(azimuth) * e1 + std::sin(azimuth) * e2);
    p.entry = p.tip + kEntryDistanceMm * towards;
    out.push_back(p);
  }
  return out;
}

}  // namespace ts::report
