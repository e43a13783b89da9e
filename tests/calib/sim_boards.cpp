#include "sim_boards.hpp"

#include <algorithm>

#include "app/sim/simulator.hpp"

namespace ts::calib::testing {
namespace {

Eigen::Vector3d toEigen(const cv::Vec3d& v) { return {v[0], v[1], v[2]}; }

}  // namespace

std::vector<sim::Prop> boardProps(const BoardSpec& spec, const BoardPose& pose, double squareThicknessMm,
                                  double liftMm) {
  const double s = spec.squareMm;
  const auto at = [&](double x, double y, double z) {
    return toEigen(pose.rotation * cv::Vec3d(x, y, z) + pose.translation);
  };
  const Eigen::Vector3d normal = toEigen(pose.rotation * cv::Vec3d(0, 0, 1));
  const Eigen::Vector3d xAxis = toEigen(pose.rotation * cv::Vec3d(1, 0, 0));
  const Eigen::Vector3d black{0.05, 0.05, 0.05};
  // The features' extent in board coordinates, then one pitch of white margin.
  const auto pts = boardPoints(spec);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& p : pts) {
    x0 = std::min<double>(x0, p.x), x1 = std::max<double>(x1, p.x);
    y0 = std::min<double>(y0, p.y), y1 = std::max<double>(y1, p.y);
  }
  const double margin = spec.kind == PatternKind::Chessboard ? 2.0 * s : s + spec.dotRadiusFraction * s;
  std::vector<sim::Prop> props;
  sim::Prop plate;
  plate.shape = sim::Prop::Shape::Box;
  plate.centre = at(0.5 * (x0 + x1), 0.5 * (y0 + y1), 1.0);  // 2 mm thick, front face at z = 0
  plate.axis = normal;
  plate.xAxis = xAxis;
  plate.size = {x1 - x0 + 2 * margin, y1 - y0 + 2 * margin, 2.0};
  plate.rgb = {0.92, 0.92, 0.92};
  props.push_back(plate);
  if (spec.kind == PatternKind::Chessboard) {
    for (int b = 0; b <= spec.rows; ++b) {
      for (int a = 0; a <= spec.cols; ++a) {
        if ((a + b) % 2 != 0) continue;
        sim::Prop sq;
        sq.shape = sim::Prop::Shape::Box;
        sq.centre = at((a - 0.5) * s, (b - 0.5) * s, -liftMm - 0.5 * squareThicknessMm);
        sq.axis = normal;
        sq.xAxis = xAxis;
        sq.size = {s, s, squareThicknessMm};
        sq.rgb = black;
        props.push_back(sq);
      }
    }
    return props;
  }
  for (const auto& p : pts) {
    sim::Prop dot;
    dot.shape = sim::Prop::Shape::Disc;
    dot.centre = at(p.x, p.y, -liftMm);
    dot.axis = normal;
    dot.size = {2.0 * spec.dotRadiusFraction * s, 0.0, 0.0};
    dot.rgb = black;
    props.push_back(dot);
  }
  return props;
}

std::vector<cv::Point3f> liftedBoardPoints(const BoardSpec& spec, double liftMm) {
  auto pts = boardPoints(spec);
  for (auto& p : pts) p.z = static_cast<float>(-liftMm);
  return pts;
}

sim::Prop whiteBackground(double depthMm) {
  sim::Prop p;
  p.shape = sim::Prop::Shape::Box;
  p.centre = {0, 0, depthMm + 1.0};
  p.size = {4.0 * depthMm, 4.0 * depthMm, 2.0};
  p.rgb = {0.92, 0.92, 0.92};
  return p;
}

camera::CameraModel simCamera(const camera::CameraModel& truth, std::optional<camera::FovCircle> fov) {
  camera::CameraModel cam = truth;
  cam.fov = fov;
  return cam;
}

Result<cv::Mat> renderProps(const gfx::Context& ctx, const camera::CameraModel& camera,
                            std::vector<sim::Prop> props, double lightMm, std::uint32_t seed) {
  sim::MotionScript s;
  s.source = "board";
  s.width = camera.width;
  s.height = camera.height;
  s.scene.tissue = false;
  s.scene.fovRadiusFrac = 2.0;  // without a disc in `camera`: a rectangular camera, the whole frame
  s.scene.autoExposure = false;
  s.scene.lightReferenceMm = lightMm;
  s.scene.seed = seed;
  s.props = std::move(props);
  auto simulator = sim::Simulator::create(ctx, s, {}, camera);
  if (!simulator) return simulator.error();
  auto frame = (*simulator)->frame(0);
  if (!frame) return frame.error();
  return frame->image;
}

}  // namespace ts::calib::testing
