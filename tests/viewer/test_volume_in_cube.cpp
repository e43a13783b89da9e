// The cube carries the scan (issue 12 §3): the model matrix the viewer gives
// the engine for the volume (viewer::volumeBoxToCamera) follows the cube as
// the pointer tool moves, turns and resizes it. Numbers first (the matrix
// against poses worked out by hand), then the rendered volume's pixels, then
// one golden frame of the volume in a rotated cube.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "app/interaction/cube_grab.hpp"
#include "app/render/volume_source.hpp"
#include "app/viewer/volume_in_cube.hpp"
#include "cube_driver.hpp"
#include "engine/camera.hpp"
#include "engine/offscreen_target.hpp"
#include "engine/renderer.hpp"
#include "golden_compare.hpp"
#include "scans/transfer_presets.hpp"
#include "vulkan_fixture.hpp"

namespace ts::viewer {
namespace {

using interaction::CubeGrab;
using interaction::VirtualCube;

constexpr double kCos = 0.6, kSin = 0.8;  // the worked rotation about z: θ = acos 0.6 = 53.13°
constexpr int kWidth = 320, kHeight = 240;
const interaction::PinholeProjection kPinhole{250, 250, 159.5, 119.5};

gfx::Intrinsics engineCamera() {
  gfx::Intrinsics k;
  k.width = kWidth;
  k.height = kHeight;
  k.fx = kPinhole.fx;
  k.fy = kPinhole.fy;
  k.cx = kPinhole.cx;
  k.cy = kPinhole.cy;
  return k;
}

// The unit-box point u carried by the volume's model matrix, mm.
Eigen::Vector3d carried(const glm::mat4& m, const Eigen::Vector3d& u) {
  const glm::vec4 p =
      m * glm::vec4(static_cast<float>(u.x()), static_cast<float>(u.y()), static_cast<float>(u.z()), 1.0f);
  EXPECT_FLOAT_EQ(p.w, 1.0f);
  return {p.x, p.y, p.z};
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol, const std::string& what) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << what << ": (" << a.transpose() << ") vs (" << b.transpose() << ")";
}

struct Pointer : interaction::testing::CubeDriver {
  explicit Pointer(const VirtualCube& cube) : CubeDriver(kPinhole, cube) {}
};

// A side-40 cube 150 mm in front of the lens: all of it in a 320x240 view at f = 250.
VirtualCube smallCube() { return VirtualCube({0, 0, 150}, Eigen::Quaterniond::Identity(), 40); }

TEST(VolumeInCube, TheModelMatrixIsTheCubesBoxColumnMajor) {
  const glm::mat4 m = volumeBoxToCamera(VirtualCube());
  // Thesis §3.5.1's initial cube: side 100 centred at (0, 0, 100): diag(100) and translation z 100.
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      const float expected = c == 3 ? (r == 2 ? 100.0f : r == 3 ? 1.0f : 0.0f) : (r == c ? 100.0f : 0.0f);
      EXPECT_FLOAT_EQ(m[c][r], expected) << "column " << c << " row " << r;
    }
}

TEST(VolumeInCube, MovingTheCubeMovesTheVolume) {
  Pointer p(smallCube());
  p.drag({0, 0, 150}, {10, -5, 170});  // the centre grabbed and carried
  const glm::mat4 m = volumeBoxToCamera(p.grab.cube());
  expectNear(carried(m, {0, 0, 0}), {10, -5, 170}, 1e-4, "centre");
  expectNear(carried(m, {0.5, 0.5, 0.5}), {30, 15, 190}, 1e-4, "corner 6");
  expectNear(carried(m, {-0.5, 0.5, -0.5}), {-10, 15, 150}, 1e-4, "corner 3");
}

TEST(VolumeInCube, TurningAndResizingTheCubeTurnsAndScalesTheVolume) {
  // Corner 2 of the side-40 cube (Cc = (20, 20) about the centre) dragged to Cc' = (-6, 42):
  // |Cc'| / |Cc| = 1.5 -> side 60; (Cc x Cc')_z = 20·42 + 20·6 > 0: counter-clockwise;
  // cos θ = (-120 + 840) / (28.28·42.43) = 0.6. The volume: u -> (0, 0, 150) + 60·Rz(θ)·u.
  Pointer p(smallCube());
  p.drag({20, 20, 130}, {-6, 42, 130});
  EXPECT_NEAR(p.grab.cube().sideMm(), 60, 1e-9);
  const glm::mat4 m = volumeBoxToCamera(p.grab.cube());
  for (const Eigen::Vector3d& u :
       {Eigen::Vector3d(0.5, 0, 0), Eigen::Vector3d(0, 0.5, 0), Eigen::Vector3d(0, 0, 0.5),
        Eigen::Vector3d(0.5, 0.5, -0.5), Eigen::Vector3d(-0.3, 0.2, 0.4)}) {
    const Eigen::Vector3d expected(60 * (kCos * u.x() - kSin * u.y()), 60 * (kSin * u.x() + kCos * u.y()),
                                   150 + 60 * u.z());
    expectNear(carried(m, u), expected, 1e-4, "box point");
  }
  // Resizing along the diagonal alone (corner 6 of the far face, arcball with uniform resize): x1.25.
  Pointer q(smallCube());
  q.drag({20, 20, 170}, {25, 25, 175});
  const glm::mat4 r = volumeBoxToCamera(q.grab.cube());
  expectNear(carried(r, {0.5, 0.5, 0.5}), {25, 25, 175}, 1e-4, "grabbed corner");
  expectNear(carried(r, {-0.5, -0.5, -0.5}), {-25, -25, 125}, 1e-4, "opposite corner");
}

// A 64³ volume, background 0, a bright sphere (radius 6 voxels) off the box centre at voxel
// (40, 24, 30) and a dimmer bar along the box's x axis (j, k in 10..13): the bar shows the turn.
gfx::VolumeData sphereAndBar() {
  gfx::VolumeData v;
  v.nx = v.ny = v.nz = 64;
  v.voxels.assign(64 * 64 * 64, 0);
  for (int z = 0; z < 64; ++z)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const double d =
            std::sqrt((x - 40.0) * (x - 40.0) + (y - 24.0) * (y - 24.0) + (z - 30.0) * (z - 30.0));
        double value = 1000.0 * std::clamp(6.5 - d, 0.0, 1.0);
        if (y >= 10 && y <= 13 && z >= 10 && z <= 13 && x >= 6 && x <= 57) value = std::max(value, 700.0);
        v.voxels[static_cast<std::size_t>((z * 64 + y) * 64 + x)] = static_cast<std::uint16_t>(value);
      }
  return v;
}
// The sphere's centre in unit-box coordinates (voxel centres at (i + 0.5) / n - 0.5).
const Eigen::Vector3d kSphereInBox{40.5 / 64 - 0.5, 24.5 / 64 - 0.5, 30.5 / 64 - 0.5};

class VolumeInCubeRender : public ts::testing::VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    auto t = gfx::OffscreenTarget::create(ctx(), {kWidth, kHeight});
    ASSERT_TRUE(t.ok());
    target_ = std::move(t).value();
    auto r = gfx::Renderer::create(ctx(), *target_, engineCamera());
    ASSERT_TRUE(r.ok()) << r.message();
    renderer_ = std::move(r).value();
    auto h = renderer_->addVolume(sphereAndBar());
    ASSERT_TRUE(h.ok()) << h.message();
    volume_ = *h;
    auto t2 = renderer_->addTransferFunction(render::toTransferFunction(bone_));
    ASSERT_TRUE(t2.ok()) << t2.message();
    transfer_ = *t2;
  }
  // The viewer's frame: the volume in the cube's box (direct rendering, 0.6 opacity) and,
  // when asked, the cube's edges over it.
  cv::Mat draw(const VirtualCube& cube, bool edges) {
    gfx::FrameContent f;
    gfx::VolumeDraw d;
    d.volume = volume_;
    d.boxToCamera = volumeBoxToCamera(cube);
    d.mode = gfx::VolumeMode::Direct;
    d.transfer = transfer_;
    d.window = render::toValueWindow(*bone_.window);
    d.opacity = 0.6f;
    f.volumes.push_back(d);
    f.overlay.setCamera(engineCamera());
    if (edges) {
      const interaction::CubeDraw cd = interaction::cubeDraw(cube, std::nullopt, std::nullopt, {});
      for (const interaction::CubeSegment& s : cd.edges) {
        const std::array<glm::dvec3, 2> seg{glm::dvec3(s.aMm.x(), s.aMm.y(), s.aMm.z()),
                                            glm::dvec3(s.bMm.x(), s.bMm.y(), s.bMm.z())};
        f.overlay.polyline3D(seg, false, 1.5f, {0.35f, 0.85f, 1.0f, static_cast<float>(s.alpha)}, false);
      }
    }
    auto img = renderer_->renderAndRead(f);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.message());
    return img.ok() ? *img : cv::Mat();
  }
  // Centroid of the sphere's disc: the brightest blob (the bar is dimmer).
  static Eigen::Vector2d sphereCentroid(const cv::Mat& img) {
    cv::Mat g;
    cv::cvtColor(img, g, cv::COLOR_BGR2GRAY);
    double peak = 0;
    cv::minMaxLoc(g, nullptr, &peak);
    const cv::Moments m = cv::moments(g > 0.8 * peak, true);
    EXPECT_GT(m.m00, 10.0) << "no sphere";
    return {m.m10 / m.m00, m.m01 / m.m00};
  }
  std::unique_ptr<gfx::OffscreenTarget> target_;
  std::unique_ptr<gfx::Renderer> renderer_;
  gfx::VolumeHandle volume_ = 0;
  // The viewer's overlay: the CT bone preset's table over its own window (voxels in HU).
  const scans::TransferTable bone_ = scans::transferPreset(scans::TransferPreset::CtBone);
  gfx::TransferHandle transfer_{};
};

TEST_F(VolumeInCubeRender, TheDrawnSphereFollowsTheCube) {
  // Each pose's sphere centre worked out by hand: centre + side·Rz·u (θ as above).
  const Eigen::Vector3d u = kSphereInBox;
  Pointer moved(smallCube()), turned(smallCube());
  moved.drag({0, 0, 150}, {10, -5, 170});
  turned.drag({20, 20, 130}, {-6, 42, 130});
  const std::vector<std::pair<VirtualCube, Eigen::Vector3d>> poses{
      {smallCube(), Eigen::Vector3d(0, 0, 150) + 40 * u},
      {moved.grab.cube(), Eigen::Vector3d(10, -5, 170) + 40 * u},
      {turned.grab.cube(), Eigen::Vector3d(60 * (kCos * u.x() - kSin * u.y()),
                                           60 * (kSin * u.x() + kCos * u.y()), 150 + 60 * u.z())}};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const cv::Mat img = draw(poses[i].first, false);
    ASSERT_FALSE(img.empty());
    const Eigen::Vector3d& c = poses[i].second;
    const Eigen::Vector2d expected(kPinhole.fx * c.x() / c.z() + kPinhole.cx,
                                   kPinhole.fy * c.y() / c.z() + kPinhole.cy);
    const Eigen::Vector2d got = sphereCentroid(img);
    EXPECT_NEAR(got.x(), expected.x(), 1.0) << "pose " << i;
    EXPECT_NEAR(got.y(), expected.y(), 1.0) << "pose " << i;
  }
}

// The volume in a cube turned about an oblique axis, with the cube's depth-cued edges.
TEST_F(VolumeInCubeRender, RotatedCubeGolden) {
  const VirtualCube cube(
      {5, 0, 160}, Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0.4).normalized())), 50);
  const std::string golden = std::string(TOOLSIGHT_SOURCE_DIR) + "/tests/golden/viewer";
  const std::string failures = std::string(TOOLSIGHT_BINARY_DIR) + "/golden-failures";
  EXPECT_TRUE(ts::testing::matchesGolden(draw(cube, true), golden, "volume_in_rotated_cube", failures));
}

}  // namespace
}  // namespace ts::viewer
