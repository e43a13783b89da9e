// Rendered frames of the simulated endoscope (engine, lavapipe): the marker
// lands on its true pixel, the FOV outside is black, the noise is seeded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "app/sim/simulator.hpp"
#include "test_camera.hpp"
#include "vulkan_fixture.hpp"

namespace ts::sim {
namespace {

vision::ToolSpec blueTool() {
  vision::ToolSpec s;
  s.name = "grasper";
  s.hueLoDeg = 200;
  s.hueHiDeg = 250;
  return s;
}

camera::CameraModel camera(int w, int h) { return ts::testing::testCamera(w, h); }

MotionScript staticScript(int w, int h, const Eigen::Vector3d& tip, const Eigen::Vector3d& entry) {
  MotionScript s;
  s.source = "test";
  s.width = w;
  s.height = h;
  s.durationS = 1;
  ToolTrack t;
  t.name = "grasper";
  Keyframe k;
  k.tip = tip;
  k.entry = entry;
  k.jawDeg = 25;
  t.keyframes.push_back(k);
  s.tools.push_back(t);
  return s;
}

// Centroid of the pixels that pass the tool's colour test.
cv::Point2d markerCentroid(const cv::Mat& bgr, const vision::ToolSpec& spec, int* count) {
  double sx = 0, sy = 0;
  int n = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      if (spec.acceptsColour(p[0], p[1], p[2])) sx += x, sy += y, ++n;
    }
  }
  *count = n;
  return n ? cv::Point2d(sx / n, sy / n) : cv::Point2d(-1, -1);
}

class SimRender : public ts::testing::VulkanTest {};

TEST_F(SimRender, MarkerCentroidOnTheTruthPixel) {
  // The shaft across the view, so the strip's visible half is centred on its axis.
  for (const Eigen::Vector3d& tip : {Eigen::Vector3d(6, -4, 50), Eigen::Vector3d(-12, 8, 80)}) {
    MotionScript s = staticScript(320, 240, tip, tip + Eigen::Vector3d(-80, -50, 0));
    s.scene.noiseSigma = 0;
    auto sim = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
    ASSERT_TRUE(sim.ok()) << sim.message();
    auto f = (*sim)->frame(0);
    ASSERT_TRUE(f.ok()) << f.message();
    ASSERT_EQ(f->image.type(), CV_8UC3);
    ASSERT_EQ(f->image.size(), cv::Size(320, 240));
    ASSERT_EQ(f->truth.size(), 1u);
    ASSERT_TRUE(f->truth[0].visible);
    int n = 0;
    const cv::Point2d c = markerCentroid(f->image, blueTool(), &n);
    // The strip is 2 mm x 5 mm: its area in px is about breadth x (2/5) breadth.
    const double b = f->truth[0].breadthPx;
    EXPECT_GT(n, 0.6 * 0.4 * b * b);
    EXPECT_LT(n, 1.4 * 0.4 * b * b);
    EXPECT_NEAR(c.x, f->truth[0].pixel.x(), 1.0);
    EXPECT_NEAR(c.y, f->truth[0].pixel.y(), 1.0);
  }
}

// The rendered strip is the strip: the pixels passing the colour test are those
// whose centre's ray meets the cylinder first within the marker's width (an
// independent ray cast), for the tilted shaft of the accuracy protocol.
TEST_F(SimRender, StripMaskMatchesARayCast) {
  const camera::CameraModel cam = camera(640, 480);
  const Eigen::Vector3d axis = Eigen::Vector3d(-1, -0.6, -0.5).normalized();
  for (const double depth : {40.0, 90.0}) {
    const Eigen::Vector3d tip(0, 0, depth);
    MotionScript s = staticScript(640, 480, tip, tip + 120.0 * axis);
    s.scene.noiseSigma = 0;
    s.scene.tissue = false;
    s.scene.jaws = false;
    s.scene.supersample = 4;
    auto sim = Simulator::create(ctx(), s, {blueTool()}, cam);
    ASSERT_TRUE(sim.ok()) << sim.message();
    auto f = (*sim)->frame(0);
    ASSERT_TRUE(f.ok()) << f.message();
    int rendered = 0;
    const cv::Point2d cr = markerCentroid(f->image, blueTool(), &rendered);
    double sx = 0, sy = 0;
    int cast = 0;
    const double r = 2.5;
    for (int y = 0; y < 480; ++y) {
      for (int x = 0; x < 640; ++x) {
        const Eigen::Vector3d d((x - cam.cx) / cam.fx, (y - cam.cy) / cam.fy, 1.0);
        const Eigen::Vector3d dp = d - d.dot(axis) * axis, op = -tip + tip.dot(axis) * axis;
        const double qa = dp.dot(dp), qb = 2 * dp.dot(op), qc = op.dot(op) - r * r,
                     disc = qb * qb - 4 * qa * qc;
        if (disc < 0) continue;
        const double t = (-qb - std::sqrt(disc)) / (2 * qa);
        if (std::abs((t * d - tip).dot(axis)) <= 1.0) sx += x, sy += y, ++cast;
      }
    }
    ASSERT_GT(cast, 100);
    EXPECT_NEAR(rendered, cast, 0.03 * cast) << depth;
    EXPECT_NEAR(cr.x, sx / cast, 0.1) << depth;
    EXPECT_NEAR(cr.y, sy / cast, 0.1) << depth;
    // The blob centroid is several px from the strip centre here: what the tracker must correct.
    EXPECT_GT(std::hypot(cr.x - f->truth[0].pixel.x(), cr.y - f->truth[0].pixel.y()), 3.0) << depth;
  }
}

// The distorted frame is the pinhole frame moved by the lens model: the marker's
// centroid with distortion is where the distortion takes the pinhole centroid.
TEST_F(SimRender, DistortionMovesTheMarkerByTheLensModel) {
  camera::CameraModel cam = camera(320, 240);
  cam.distortion = {-0.28, 0.06, 0, 0, 0};
  const Eigen::Vector3d tip(18, 10, 50);  // far off axis, where k1 moves it by several px
  MotionScript s = staticScript(320, 240, tip, tip + Eigen::Vector3d(-80, 50, 0));
  s.scene.noiseSigma = 0;
  auto distorted = Simulator::create(ctx(), s, {blueTool()}, cam);
  s.scene.distortion = false;
  auto pinhole = Simulator::create(ctx(), s, {blueTool()}, cam);
  ASSERT_TRUE(distorted.ok() && pinhole.ok());
  EXPECT_TRUE((*pinhole)->camera().distortion.empty());
  auto fd = (*distorted)->frame(0), fp = (*pinhole)->frame(0);
  ASSERT_TRUE(fd.ok() && fp.ok());
  int nd = 0, np = 0;
  const cv::Point2d cd = markerCentroid(fd->image, blueTool(), &nd),
                    cp = markerCentroid(fp->image, blueTool(), &np);
  ASSERT_GT(nd, 20);
  ASSERT_GT(np, 20);
  const Eigen::Vector2d moved =
      cam.project(Eigen::Vector3d((cp.x - cam.cx) / cam.fx, (cp.y - cam.cy) / cam.fy, 1.0));
  ASSERT_GT((moved - Eigen::Vector2d(cp.x, cp.y)).norm(), 3.0);  // the distortion matters here (~4.7 px)
  EXPECT_NEAR(cd.x, moved.x(), 0.3);
  EXPECT_NEAR(cd.y, moved.y(), 0.3);
  EXPECT_NEAR(cd.x, fd->truth[0].pixel.x(), 2.0);  // the strip's visible half vs its centre on the axis
  EXPECT_NEAR(cd.y, fd->truth[0].pixel.y(), 2.0);
}

// Supersampling keeps the pixel grid: the marker does not move with the factor.
TEST_F(SimRender, SupersamplingKeepsThePixelGrid) {
  const Eigen::Vector3d tip(-7, 5, 60);
  MotionScript s = staticScript(320, 240, tip, tip + Eigen::Vector3d(-60, -70, -30));
  s.scene.noiseSigma = 0;
  s.scene.tissue = false;
  std::vector<cv::Point2d> c;
  for (const int n : {1, 2, 4}) {
    s.scene.supersample = n;
    auto sim = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
    ASSERT_TRUE(sim.ok()) << sim.message();
    auto f = (*sim)->frame(0);
    ASSERT_TRUE(f.ok()) << f.message();
    int count = 0;
    c.push_back(markerCentroid(f->image, blueTool(), &count));
    ASSERT_GT(count, 50);
  }
  EXPECT_NEAR(c[1].x, c[2].x, 0.15);
  EXPECT_NEAR(c[1].y, c[2].y, 0.15);
  EXPECT_NEAR(c[0].x, c[2].x, 0.3);
  EXPECT_NEAR(c[0].y, c[2].y, 0.3);
}

// A near-vertical edge's coverage. With one render of the s x s grid every row
// of an edge pixel samples the same s columns, so its coverage comes in steps of
// 1/s and a straight edge 0.6 deg off vertical is drawn up to 1/(2s) px off its
// true line, over tens of rows (the 78 mm rod of the accuracy protocol was
// measured 0.6 mm deep for this). The rotated-grid passes resolve it in steps of
// 1/(s·n). Edge position per row from the coverage of a flat white plate on
// black, against the projection of its edge.
TEST_F(SimRender, SubpixelPassesResolveANearVerticalEdge) {
  const camera::CameraModel cam = camera(320, 240);
  MotionScript s;
  s.source = "test";
  s.width = 320;
  s.height = 240;
  s.durationS = 1;
  Prop plate;
  plate.shape = Prop::Shape::Box;
  const double tilt = 0.6 * 3.14159265358979323846 / 180.0;
  const Eigen::Vector3d xAxis(std::cos(tilt), std::sin(tilt), 0.0),
      yAxis(-std::sin(tilt), std::cos(tilt), 0.0);
  plate.centre = Eigen::Vector3d(20.3, 0, 60);
  plate.axis = Eigen::Vector3d(0, 0, 1);
  plate.xAxis = xAxis;
  plate.size = Eigen::Vector3d(40, 70, 0.01);
  plate.rgb = Eigen::Vector3d(0.8, 0.8, 0.8);
  s.props.push_back(plate);
  s.scene.noiseSigma = 0;
  s.scene.tissue = false;
  s.scene.vignetting = 0;
  s.scene.specular = 0;
  s.scene.fovRadiusFrac = 2.0;
  s.scene.supersample = 3;
  // The plate's near face's left edge, projected: u(v) on the line through two of its points.
  const Eigen::Vector3d front = plate.centre - Eigen::Vector3d(0, 0, 0.005) - 20.0 * xAxis;
  const Eigen::Vector2d a = cam.project(front - 30.0 * yAxis), b = cam.project(front + 30.0 * yAxis);
  const auto trueU = [&](double v) { return a.x() + (b.x() - a.x()) * (v - a.y()) / (b.y() - a.y()); };
  std::vector<double> maxError, rmsError;
  for (const int passes : {1, 4}) {
    s.scene.subpixelPasses = passes;
    auto sim = Simulator::create(ctx(), s, {}, cam);
    ASSERT_TRUE(sim.ok()) << sim.message();
    auto f = (*sim)->frame(0);
    ASSERT_TRUE(f.ok()) << f.message();
    cv::Mat grey;
    cv::cvtColor(f->image, grey, cv::COLOR_BGR2GRAY);
    double worst = 0, sum2 = 0;
    int rows = 0;
    for (int v = 40; v < 200; ++v) {
      const double u = trueU(v);
      const int lo = static_cast<int>(std::floor(u)) - 3, hi = lo + 7;
      const double full = grey.at<std::uint8_t>(v, hi + 2);
      ASSERT_GT(full, 60.0) << "row " << v;
      ASSERT_LT(full, 250.0) << "row " << v;
      ASSERT_EQ(grey.at<std::uint8_t>(v, lo - 1), 0) << "row " << v;
      double covered = 0;
      for (int x = lo; x <= hi; ++x) covered += grey.at<std::uint8_t>(v, x) / full;
      const double e = hi + 0.5 - covered - u;  // the coverage's edge, minus the true one, px
      worst = std::max(worst, std::abs(e));
      sum2 += e * e;
      ++rows;
    }
    maxError.push_back(worst);
    rmsError.push_back(std::sqrt(sum2 / rows));
  }
  std::printf("edge error vs truth, px: 1 pass max %.3f rms %.3f; 4 passes max %.3f rms %.3f\n", maxError[0],
              rmsError[0], maxError[1], rmsError[1]);
  // One pass: the steps of 1/3 (up to 1/6 px off); four: steps of 1/12 (1/24 px).
  EXPECT_GT(maxError[0], 0.12);
  EXPECT_LT(maxError[1], 0.06);
  EXPECT_LT(rmsError[1], 0.03);
  EXPECT_LT(rmsError[1], 0.5 * rmsError[0]);
}

TEST_F(SimRender, OutsideTheFovIsBlackAndTheTissueIsLit) {
  MotionScript s = staticScript(320, 240, {0, 0, 60}, {-60, -40, 0});
  s.scene.supersample = 1;
  auto sim = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
  ASSERT_TRUE(sim.ok()) << sim.message();
  const camera::FovCircle fov = *(*sim)->camera().fov;
  EXPECT_NEAR(fov.radius, 0.48 * 240, 1e-9);
  auto f = (*sim)->frame(0);
  ASSERT_TRUE(f.ok()) << f.message();
  int outside = 0, outsideLit = 0, inside = 0, insideLit = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const double r = std::hypot(x - fov.cx, y - fov.cy);
      const cv::Vec3b p = f->image.at<cv::Vec3b>(y, x);
      const bool lit = p[0] + p[1] + p[2] > 0;
      if (r > fov.radius + 0.5) ++outside, outsideLit += lit;
      if (r < fov.radius - 2) ++inside, insideLit += (p[0] + p[1] + p[2] > 30);
    }
  }
  EXPECT_GT(outside, 10000);
  EXPECT_EQ(outsideLit, 0);
  EXPECT_GT(insideLit, 0.95 * inside);  // tissue fills the view, no black holes
  // Tissue is reddish: mean R > G, B inside the FOV.
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8U);
  cv::circle(mask, cv::Point(160, 120), 100, cv::Scalar(255), cv::FILLED);
  const cv::Scalar m = cv::mean(f->image, mask);
  EXPECT_GT(m[2], m[1]);
  EXPECT_GT(m[2], m[0]);
}

TEST_F(SimRender, NoiseIsSeededAndHasItsSigma) {
  MotionScript s = staticScript(320, 240, {0, 0, 60}, {-60, -40, 0});
  s.scene.supersample = 1;
  s.scene.noiseSigma = 3.0;
  s.scene.seed = 7;
  auto sim = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
  ASSERT_TRUE(sim.ok()) << sim.message();
  auto radiance = (*sim)->renderRadiance(0.0);
  ASSERT_TRUE(radiance.ok()) << radiance.message();
  const cv::Mat a = (*sim)->expose(*radiance, 0), b = (*sim)->expose(*radiance, 0),
                c = (*sim)->expose(*radiance, 1);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
  auto again = (*sim)->frame(0);  // the whole path is deterministic too
  ASSERT_TRUE(again.ok()) << again.message();
  EXPECT_EQ(cv::norm(again->image, a, cv::NORM_INF), 0.0);

  s.scene.seed = 8;
  auto other = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
  ASSERT_TRUE(other.ok()) << other.message();
  EXPECT_GT(cv::norm((*other)->expose(*radiance, 0), a, cv::NORM_L1), 0.0);

  // Noise statistics against the noise-free exposure, away from clipping.
  s.scene.noiseSigma = 0;
  auto clean = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
  ASSERT_TRUE(clean.ok()) << clean.message();
  const cv::Mat z = (*clean)->expose(*radiance, 0);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      for (int ch = 0; ch < 3; ++ch) {
        const int v0 = z.at<cv::Vec3b>(y, x)[ch];
        if (v0 < 20 || v0 > 235) continue;
        const double d = a.at<cv::Vec3b>(y, x)[ch] - v0;
        sum += d, sum2 += d * d, ++n;
      }
    }
  }
  ASSERT_GT(n, 10000);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.1);
  EXPECT_NEAR(sd, 3.0, 0.3);
}

TEST_F(SimRender, MotionBlurSmearsAMovingMarker) {
  MotionScript s = staticScript(320, 240, {-30, 0, 60}, {-110, -40, 10});
  Keyframe end = s.tools[0].keyframes[0];
  end.t = 1.0;
  end.tip = {30, 0, 60};  // 60 mm/s: 2 mm per frame at 30 fps, 8 px
  end.entry = {-50, -40, 10};
  s.tools[0].keyframes.push_back(end);
  s.scene.noiseSigma = 0;
  s.scene.tissue = false;
  s.scene.supersample = 2;
  auto sharp = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
  s.scene.motionBlur = 8;
  s.scene.shutter = 1.0;
  auto blurred = Simulator::create(ctx(), s, {blueTool()}, camera(320, 240));
  ASSERT_TRUE(sharp.ok() && blurred.ok());
  auto a = (*sharp)->frame(15), b = (*blurred)->frame(15);
  ASSERT_TRUE(a.ok() && b.ok());
  // Blur spreads the marker over more columns; the truth (mid-exposure) stays put.
  const auto columns = [](const cv::Mat& img) {
    int lo = img.cols, hi = -1;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
        if (p[0] > 40 && p[0] > p[2] + 40) lo = std::min(lo, x), hi = std::max(hi, x);
      }
    return hi - lo;
  };
  EXPECT_GE(columns(b->image), columns(a->image) + 3);
  EXPECT_EQ(a->truth[0].pixel, b->truth[0].pixel);
}

TEST_F(SimRender, SimulatorSourceYieldsEveryFrameThenEnds) {
  MotionScript s = staticScript(160, 120, {0, 0, 60}, {-60, -40, 0});
  s.durationS = 0.1;  // 3 frames at 30 fps
  s.scene.supersample = 1;
  auto sim = Simulator::create(ctx(), s, {blueTool()}, camera(160, 120));
  ASSERT_TRUE(sim.ok()) << sim.message();
  SimulatorSource source(**sim);
  EXPECT_EQ(source.width(), 160);
  EXPECT_EQ(source.height(), 120);
  frames::Frame f;
  for (int i = 0; i < 3; ++i) {
    auto more = source.next(f);
    ASSERT_TRUE(more.ok()) << more.message();
    ASSERT_TRUE(*more);
    EXPECT_EQ(f.index, i);
    EXPECT_NEAR(f.timeMs, 1000.0 * i / 30.0, 1e-9);
    EXPECT_EQ(f.bgr.size(), cv::Size(160, 120));
    ASSERT_EQ(source.lastTruth().size(), 1u);
    EXPECT_TRUE(source.lastTruth()[0].visible);
  }
  auto end = source.next(f);
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(*end);
}

// A script tool that the tools file does not declare is an error naming it.
TEST_F(SimRender, UnknownToolIsAnError) {
  MotionScript s = staticScript(160, 120, {0, 0, 60}, {-60, -40, 0});
  s.source = "move.toml";
  s.tools[0].name = "hook";
  auto sim = Simulator::create(ctx(), s, {blueTool()}, camera(160, 120));
  ASSERT_FALSE(sim.ok());
  EXPECT_EQ(sim.message(), "move.toml: tool 'hook': name: not in the tools file (it has: grasper)");
}

}  // namespace
}  // namespace ts::sim
