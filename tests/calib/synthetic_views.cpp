#include "synthetic_views.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <system_error>

namespace ts::calib::testing {

camera::CameraModel truthCamera() {
  camera::CameraModel m;
  m.width = 640;
  m.height = 480;
  m.fx = 500.0;
  m.fy = 500.0;
  m.cx = 322.3;
  m.cy = 237.8;
  m.distortion = {-0.28, 0.08, 0.0, 0.0, 0.0};
  return m;
}

const BoardRenderer& truthRenderer() {
  static const BoardRenderer renderer = [] {
    auto r = BoardRenderer::create(truthCamera(), 4);
    if (!r) std::abort();
    return std::move(r).value();
  }();
  return renderer;
}

BoardSpec chessboard9x6() { return {PatternKind::Chessboard, 9, 6, 10.0, 0.3}; }
BoardSpec dotGrid7x5() { return {PatternKind::Circles, 7, 5, 15.0, 0.3}; }
BoardSpec asymmetricGrid4x11() { return {PatternKind::AsymmetricCircles, 4, 11, 8.0, 0.3}; }

BoardPose poseLookingAt(const BoardSpec& board, const camera::CameraModel& cam, double u, double v, double z,
                        double rxDeg, double ryDeg, double rzDeg) {
  const double d = std::numbers::pi / 180.0;
  cv::Matx33d rx, ry, rz;
  cv::Rodrigues(cv::Vec3d(rxDeg * d, 0, 0), rx);
  cv::Rodrigues(cv::Vec3d(0, ryDeg * d, 0), ry);
  cv::Rodrigues(cv::Vec3d(0, 0, rzDeg * d), rz);
  BoardPose pose;
  pose.rotation = rz * ry * rx;
  // The board's centre in board coordinates.
  const auto pts = boardPoints(board);
  cv::Point3d c(0, 0, 0);
  for (const auto& p : pts) c += cv::Point3d(p.x, p.y, p.z);
  c *= 1.0 / static_cast<double>(pts.size());
  const Eigen::Vector2d ray = cam.pixelToNormalized({u, v});
  const cv::Vec3d target(ray.x() * z, ray.y() * z, z);
  pose.translation = target - pose.rotation * cv::Vec3d(c.x, c.y, c.z);
  return pose;
}

std::vector<BoardPose> coveragePoses(const BoardSpec& board, const camera::CameraModel& cam,
                                     double depthScale) {
  struct P {
    double u, v, z, rx, ry, rz;
  };
  const P ps[] = {
      {170, 130, 260, 25, -20, 5},   {320, 120, 240, 30, 0, -10},  {470, 130, 260, 25, 20, 8},
      {160, 240, 250, 0, -30, 0},    {320, 240, 220, 10, 10, 20},  {480, 240, 250, 0, 30, -5},
      {170, 350, 260, -25, -20, -8}, {320, 360, 240, -30, 0, 10},  {470, 350, 260, -25, 20, 0},
      {320, 240, 300, -15, -15, 45}, {250, 200, 210, 20, 25, -30}, {390, 280, 210, -20, -25, 30},
  };
  std::vector<BoardPose> poses;
  for (const auto& p : ps)
    poses.push_back(poseLookingAt(board, cam, p.u, p.v, p.z * depthScale, p.rx, p.ry, p.rz));
  return poses;
}

BoardRenderOptions noisyOptions(std::uint32_t seed) {
  BoardRenderOptions o;
  o.noiseSigma = 2.0;
  o.seed = seed;
  return o;
}

namespace {

// Removes the scratch directories at exit unless a test failed (then they stay
// for inspection). Set up as a function-local static on first use.
struct ScratchCleanup {
  std::vector<std::filesystem::path> dirs;
  ~ScratchCleanup() {
    if (::testing::UnitTest::GetInstance()->Failed()) return;
    std::error_code ignored;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
  }
};

}  // namespace

std::filesystem::path scratchDir(const std::string& name) {
  static ScratchCleanup cleanup;
  // The process id keeps tests that ctest runs in parallel out of each other's files.
  const std::filesystem::path dir = std::filesystem::path(TOOLSIGHT_BINARY_DIR) / "test-output" / "calib" /
                                    (name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  cleanup.dirs.push_back(dir);
  return dir;
}

}  // namespace ts::calib::testing
