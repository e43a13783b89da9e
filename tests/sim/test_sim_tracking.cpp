// The tracking module's ToolTracker on simulated endoscope frames (issue 3 §4,
// table 2.1 protocol, reduced): the marker at 5 positions per depth 30..100 mm,
// 640x480, fx = fy = 500, noise on; RMS x, y, z errors per depth against the
// simulator's ground truth. Targets of the issue: RMS z <= 0.5 mm, RMS x, y <= 0.25 mm.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/report/tracking_protocol.hpp"
#include "app/sim/simulator.hpp"
#include "app/vision/tool_tracker.hpp"
#include "position_errors.hpp"
#include "test_camera.hpp"
#include "vulkan_fixture.hpp"

namespace ts::sim {
namespace {

struct DepthErrors {
  int depth = 0, lost = 0;
  ts::testing::PositionErrors errors;  // of the poses acquired
};

// Asserted on the table 2.1 protocol: the targets, RMS z <= 0.5 mm and RMS
// x, y <= 0.25 mm at every depth, every pose acquired (docs/SIM.md has the tables:
// reached RMS z <= 0.38 mm, x, y <= 0.08 mm, with and without jaws, pinhole and
// k1 = -0.28). Random poses: see RandomPosesOverFovWithJaws.
constexpr double kTargetZ = 0.5;
constexpr double kTargetXY = 0.25;

void expectTargets(const std::vector<DepthErrors>& rows) {
  for (const auto& e : rows) {
    EXPECT_EQ(e.lost, 0) << "depth " << e.depth;
    EXPECT_LE(e.errors.rms().z(), kTargetZ) << "depth " << e.depth;
    EXPECT_LE(e.errors.rms().x(), kTargetXY) << "depth " << e.depth;
    EXPECT_LE(e.errors.rms().y(), kTargetXY) << "depth " << e.depth;
  }
}

class SimTracking : public ts::testing::VulkanTest {};

struct SimPose {
  int group = 0;  // the row it counts in (the depth in the table 2.1 protocol)
  Eigen::Vector3d tip{0, 0, 60}, towardsEntry{-1, -0.6, -0.5};
};

// Each pose held for a second of the script; the tracker (fresh per pose) sees
// three exposures of its render. Rows of errors per group, in pose order.
std::vector<DepthErrors> runPoses(gfx::Context& ctx, const camera::CameraModel& cam,
                                  const std::vector<SimPose>& poses, bool jaws) {
  vision::ToolSpec spec;
  spec.name = "grasper";
  spec.role = vision::ToolRole::Grasper;
  spec.hueLoDeg = 200;
  spec.hueHiDeg = 250;
  MotionScript s;
  s.source = "table21";
  s.width = cam.width;
  s.height = cam.height;
  s.fps = 30;
  ToolTrack track;
  track.name = spec.name;
  struct Pos {
    int depth;
    double t;
  };
  std::vector<Pos> positions;
  double t = 0;
  for (const SimPose& pose : poses) {
    Keyframe k;
    k.tip = pose.tip;
    k.entry = k.tip + 120.0 * pose.towardsEntry.normalized();
    k.t = t;
    track.keyframes.push_back(k);
    k.t = t + 0.9;  // held for the sample at t + 0.5
    track.keyframes.push_back(k);
    positions.push_back({pose.group, t + 0.5});
    t += 1.0;
  }
  s.durationS = t;
  s.tools.push_back(track);
  s.scene.noiseSigma = 2.0;
  s.scene.seed = 21;
  s.scene.jaws = jaws;
  auto sim = Simulator::create(ctx, s, {spec}, cam);
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.message());
  if (!sim.ok()) return {};
  std::vector<DepthErrors> out;
  int frame = 0;
  for (const Pos& p : positions) {
    if (out.empty() || out.back().depth != p.depth) {
      DepthErrors e;
      e.depth = p.depth;
      out.push_back(e);
    }
    DepthErrors& e = out.back();
    auto radiance = (*sim)->renderRadiance(p.t);
    EXPECT_TRUE(radiance.ok());
    if (!radiance.ok()) return {};
    const ToolTruth truth = (*sim)->truthAt(p.t)[0];
    vision::ToolTracker tracker((*sim)->camera(), {spec});
    // Three exposures (independent noise) of the static pose: acquired after two.
    std::vector<vision::ToolState> st;
    for (int k = 0; k < 3; ++k) {
      const cv::Mat img = (*sim)->expose(*radiance, frame++);
      st = tracker.process(img, k, k * 1000.0 / 30.0);
    }
    if (!st[0].visible) {
      ++e.lost;
      continue;
    }
    e.errors.add(st[0].positionMm - truth.positionMm);
  }
  return out;
}

// Table 2.1 protocol, reduced: 5 positions per depth (the centre and
// +/-min(10 mm, 0.2 z) in x and y), the shaft towards (-1, -0.6, -0.5).
std::vector<DepthErrors> runProtocol(gfx::Context& ctx, const camera::CameraModel& cam, int depthStep,
                                     bool jaws) {
  std::vector<SimPose> poses;
  for (int depth = 30; depth <= 100; depth += depthStep) {
    const double step = std::min(10.0, 0.2 * depth);
    const int grid[5][2] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    for (const auto& g : grid) {
      SimPose p;
      p.group = depth;
      p.tip = {g[0] * step, g[1] * step, static_cast<double>(depth)};
      poses.push_back(p);
    }
  }
  return runPoses(ctx, cam, poses, jaws);
}

void print(const char* title, const std::vector<DepthErrors>& rows) {
  std::printf("%s\ndepth  n lost  mean_x  mean_y  mean_z   rms_x  rms_y  rms_z  med|z|  (mm)\n", title);
  for (const auto& e : rows) {
    const Eigen::Vector3d mean = e.errors.mean(), rms = e.errors.rms();
    std::printf("%5d %2d %4d %7.3f %7.3f %7.3f %7.3f %6.3f %6.3f %6.3f\n", e.depth, e.errors.count(), e.lost,
                mean.x(), mean.y(), mean.z(), rms.x(), rms.y(), rms.z(), e.errors.medianAbsZ());
  }
}

camera::CameraModel camera640() { return ts::testing::testCamera(); }

// The tool as the tracker's own analytic renderer draws it: no jaws, the shaft
// ends just past the strip.
TEST_F(SimTracking, Table21DepthsPinholeWithoutJaws) {
  const auto rows = runProtocol(ctx(), camera640(), 10, false);
  ASSERT_EQ(rows.size(), 8u);
  print("ToolTracker on simulated frames without jaws, 640x480, fx = fy = 500, noise sigma 2", rows);
  expectTargets(rows);
}

// With the jaw blades (the realistic tool): the shaft is told from the jaws by
// keeping its full breadth (it used to measure the blades' width: z 8-35 mm off).
TEST_F(SimTracking, Table21DepthsPinholeWithJaws) {
  const auto rows =
      runProtocol(ctx(), camera640(), 20, true);  // every 20 mm: the binary stays under a minute
  ASSERT_EQ(rows.size(), 4u);
  print("ToolTracker on simulated frames with jaws, 640x480, fx = fy = 500, noise sigma 2", rows);
  expectTargets(rows);
}

// A wide scope, k1 = -0.28 (issue 3 §4): the simulator distorts the pinhole render,
// the tracker undistorts its edge points.
TEST_F(SimTracking, Table21DepthsDistortedWithoutJaws) {
  camera::CameraModel cam = camera640();
  cam.distortion = {-0.28, 0, 0, 0, 0};
  const auto rows = runProtocol(ctx(), cam, 20, false);
  ASSERT_EQ(rows.size(), 4u);
  print("ToolTracker on simulated frames without jaws, k1 = -0.28, 640x480, fx = fy = 500, noise sigma 2",
        rows);
  expectTargets(rows);
}

// Issue 3 §4: random positions over 80 % of the FOV (the tip's image within 0.8
// of the simulator's FOV radius, 0.48 x 480 px), depth 30-100 mm, the shaft
// 50-90 deg from the view ray (nearer the camera towards the entry), random
// azimuth; seeded; the realistic tool with its jaws. Rows: 30-65 and 65-100 mm.
TEST_F(SimTracking, RandomPosesOverFovWithJaws) {
  const camera::CameraModel cam = camera640();
  cv::RNG rng(2028);
  std::vector<SimPose> poses;
  for (int i = 0; i < 16; ++i) {
    const double depth = rng.uniform(30.0, 100.0);
    const double rad = 0.8 * 0.48 * 480 * std::sqrt(rng.uniform(0.0, 1.0)), phi = rng.uniform(0.0, 2 * CV_PI);
    const Eigen::Vector3d ray = cam.ray({cam.cx + rad * std::cos(phi), cam.cy + rad * std::sin(phi)});
    const double theta = rng.uniform(50.0, 90.0) * CV_PI / 180.0, az = rng.uniform(0.0, 2 * CV_PI);
    const Eigen::Vector3d e1 = ray.cross(Eigen::Vector3d(0, 1, 0)).normalized(),
                          e2 = ray.cross(e1).normalized();
    SimPose p;
    p.group = depth < 65 ? 30 : 65;
    p.tip = ray * (depth / ray.z());
    p.towardsEntry = -std::cos(theta) * ray + std::sin(theta) * (std::cos(az) * e1 + std::sin(az) * e2);
    poses.push_back(p);
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const SimPose& a, const SimPose& b) { return a.group < b.group; });
  const auto rows = runPoses(ctx(), cam, poses, true);
  ASSERT_EQ(rows.size(), 2u);
  print("ToolTracker on simulated frames with jaws, random poses over 80 % of the FOV (rows: from 30, 65 mm)",
        rows);
  // The targets in both rows. 65-100 mm was RMS z 0.51 mm with one pose
  // never acquired ((-16.7, 3.0, 77.4): start direction 10 deg off the broad
  // shaft, "too few silhouette edges" in every exposure) until failed, weakly
  // supported measurements were also re-measured from other start directions
  // (2026-12-16): that pose 0.013 mm, the row 0.48 (two poses ~1.06 mm off).
  expectTargets(rows);
}

// Thesis fig. 2.11 (the report's [rods] set): the marker resting on five white
// rod tops on a white base plate, no tissue. All grey there, so the shaft is
// found by its silhouette keeping the blob's breadth, not by grey alone (which
// picked a direction across the shaft: 2 of 5 never acquired, one 0.5 mm off).
// Every pose acquired, every pose within the targets (|x|, |y| <= 0.25, |z| <=
// 0.5 mm). The 78 mm pose was 0.59 mm off in z: its shaft lies against the grey
// plate, so its lines come from the strip's ~13 px edges alone, within 1 deg of
// vertical, and one render of the 3 x 3 supersample drew them up to 1/6 px inside
// the silhouette (SimRender.SubpixelPassesResolveANearVerticalEdge); with the
// protocol's four rotated-grid passes: 0.09 mm.
TEST_F(SimTracking, RodsOfFigure211AllAcquired) {
  const auto poses = report::rodPoses();
  auto res = report::trackPoses(ctx(), report::protocolCamera(false), poses, report::ProtocolOptions{});
  ASSERT_TRUE(res.ok()) << res.message();
  ASSERT_EQ(res->size(), 5u);
  double sz = 0;
  for (const report::PoseResult& r : *res) {
    ASSERT_TRUE(r.tracked) << "rod " << r.pose.rod;
    const Eigen::Vector3d e = r.error();
    std::printf("rod %d depth %d: error %.3f %.3f %.3f mm\n", r.pose.rod, r.pose.depthBin, e.x(), e.y(),
                e.z());
    EXPECT_LE(std::abs(e.x()), kTargetXY) << "rod " << r.pose.rod;
    EXPECT_LE(std::abs(e.y()), kTargetXY) << "rod " << r.pose.rod;
    EXPECT_LE(std::abs(e.z()), kTargetZ) << "rod " << r.pose.rod;
    sz += e.z() * e.z();
  }
  EXPECT_LE(std::sqrt(sz / 5.0), kTargetZ);
}

// Every pose of a set of the report tracked, every depth row within the
// issue's targets (RMS z <= 0.5, x, y <= 0.25 mm).
void expectEveryRowWithinTargets(const std::vector<report::PoseResult>& res, const char* set) {
  for (const report::PoseResult& r : res) EXPECT_TRUE(r.tracked) << set << " pose " << r.pose.tip.transpose();
  for (const report::DepthRow& row : report::summarise(res)) {
    std::printf("%s %3d mm: n %d lost %d RMS x %.3f y %.3f z %.3f mm\n", set, row.depth, row.n, row.lost,
                row.rms.x(), row.rms.y(), row.rms.z());
    EXPECT_EQ(row.lost, 0) << set << " depth " << row.depth;
    EXPECT_LE(row.rms.z(), kTargetZ) << set << " depth " << row.depth;
    EXPECT_LE(row.rms.x(), kTargetXY) << set << " depth " << row.depth;
    EXPECT_LE(row.rms.y(), kTargetXY) << set << " depth " << row.depth;
  }
}

// Indices of `poses` in the depth rows `rows`, and of the single poses `single`
// (tip x, y, depth bin in mm), in set order: the report's traced poses tracked
// with the renders and noise of the whole set (report::trackPosesOf).
struct GridPoint {
  double x, y;
  int depth;
};
std::vector<std::size_t> posesOf(const std::vector<report::ProtocolPose>& poses, std::vector<int> rows,
                                 std::vector<GridPoint> single = {}) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const report::ProtocolPose& p = poses[i];
    const bool inRow = std::find(rows.begin(), rows.end(), p.depthBin) != rows.end();
    const bool picked = std::any_of(single.begin(), single.end(), [&](const GridPoint& g) {
      return g.depth == p.depthBin && std::abs(g.x - p.tip.x()) < 1e-9 && std::abs(g.y - p.tip.y()) < 1e-9;
    });
    if (inRow || picked) out.push_back(i);
  }
  return out;
}

// The report's grid at 40 mm: on this broad shaft ~20 deg of directions are all
// grey and the first of them (the run's edge, ~10 deg off) was the start; the
// shaft lines drifted off the silhouette (12 edges of ~220) and pose (-8, 0, 40)
// was 4.1 mm off in z (RMS z 1.37 at 40 mm). Since the weak-support re-measure
// (a contradicted measurement with under 20 % of its shaft edges is measured
// again from other start directions): 0.03 mm. The poses are tracked at their
// places in the whole grid set's sequence, as the report does (its noise
// follows the sequence: the 40 mm poses alone, renumbered from 0, do not show
// it); every 40 mm pose within the targets.
TEST_F(SimTracking, ReportGrid40mmBroadShaftStart) {
  const auto poses =
      report::gridPoses(report::PoseSet::Grid, report::protocolDepths(report::PoseSet::Grid, false));
  // The 40 mm row, the 100 mm row and the pose (10, -10) at 90 mm of the whole grid set.
  const auto only = posesOf(poses, {40, 100}, {{10, -10, 90}});
  ASSERT_EQ(only.size(), 19u);
  auto res =
      report::trackPosesOf(ctx(), report::protocolCamera(false), poses, only, report::ProtocolOptions{});
  ASSERT_TRUE(res.ok()) << res.message();
  double sz = 0;
  int n = 0;
  for (const report::PoseResult& r : *res) {
    if (r.pose.depthBin != 40) continue;
    ++n;
    ASSERT_TRUE(r.tracked) << "pose " << r.pose.tip.transpose();
    const Eigen::Vector3d e = r.error();
    std::printf("grid 40 mm pose (%.0f, %.0f): error %.3f %.3f %.3f mm\n", r.pose.tip.x(), r.pose.tip.y(),
                e.x(), e.y(), e.z());
    EXPECT_LE(std::abs(e.x()), kTargetXY) << "pose " << r.pose.tip.transpose();
    EXPECT_LE(std::abs(e.y()), kTargetXY) << "pose " << r.pose.tip.transpose();
    EXPECT_LE(std::abs(e.z()), kTargetZ) << "pose " << r.pose.tip.transpose();
    sz += e.z() * e.z();
  }
  ASSERT_EQ(n, 9);
  EXPECT_LE(std::sqrt(sz / 9.0), kTargetZ);
  // Before the anchored re-fit the pose (10, -10) was lost at 90 and at 100 mm
  // (see ReportDistortedOrganEdgeBesideTheShaft); the full set is `toolsight
  // report tracking`.
  expectEveryRowWithinTargets(*res, "grid");
}

// The report's distorted set (k1 = -0.28). The pose (10, -10,
// 100) has the gallbladder's edge running along the shaft's upper silhouette
// from the strip on: the shaft lines follow it, a plain fit of that side takes
// the organ's edge (46 of 64 edges), the strip's edges lie 14 px off it and
// the strip meets no cylinder: 2.37 mm in z (row RMS z 0.835), and at 90 mm
// that pose was lost. The contradicted measurement is now fitted again through
// the strip's edges (anchoredEdges): that pose 0.49 mm, the row 0.33. Tracked:
// the 100 mm row and that pose at 90 mm, in the whole set's sequence (the full
// set is `toolsight report tracking`).
TEST_F(SimTracking, ReportDistortedOrganEdgeBesideTheShaft) {
  const auto poses = report::gridPoses(report::PoseSet::Distorted,
                                       report::protocolDepths(report::PoseSet::Distorted, false));
  const auto only = posesOf(poses, {100}, {{10, -10, 90}});
  ASSERT_EQ(only.size(), 10u);
  auto res =
      report::trackPosesOf(ctx(), report::protocolCamera(true), poses, only, report::ProtocolOptions{});
  ASSERT_TRUE(res.ok()) << res.message();
  expectEveryRowWithinTargets(*res, "distorted");
}

// The report's random set (64 poses over 80 % of the FOV, shaft 50-90° from
// the view ray), its far row. Its 100 mm row was RMS z 0.541 mm, mostly pose
// 14 (1.06 mm): near the FOV edge, the edges of the shaft's far part on one
// side drift 0.3-0.9 px off the silhouette (an organ's shading beside it),
// inside the line fit's 3-sigma cut; with 2 sigma (fitLine, kRejectSigmas)
// the row is 0.40. Tracked: that 100 mm row (7 poses) in the whole set's
// sequence (the full set is `toolsight report tracking`).
TEST_F(SimTracking, ReportRandomSetFarRow) {
  const report::ProtocolOptions options{};
  const auto camera = report::protocolCamera(false);
  const auto poses = report::randomPoses(camera, options.randomPoses, options.seed);
  const auto only = posesOf(poses, {100});
  ASSERT_EQ(only.size(), 7u);
  ASSERT_EQ(only[1], 14u);
  auto res = report::trackPosesOf(ctx(), camera, poses, only, options);
  ASSERT_TRUE(res.ok()) << res.message();
  expectEveryRowWithinTargets(*res, "random");
}

// The report's distorted set with the jaw blades (report tracking --jaws). At
// (10, -10, 100) the first pass's lines took the gallbladder's edge beside the
// shaft and turned the direction 20 deg off, weakly supported (19 of 126 shaft
// edges), and so did the re-measures from other starts: 2.06 mm in z, row RMS
// z 0.58 (grid 100 mm with jaws: 0.78). The re-measure now also fits the first
// pass through the strip's edges: 0.29 (grid 0.33). Tracked: the 100 mm row
// in the whole set's sequence (the full set is `toolsight report tracking --jaws`).
TEST_F(SimTracking, ReportWithJawsDistortedOrganEdgeTurnsNoDirection) {
  report::ProtocolOptions options;
  options.jaws = true;
  const auto poses = report::gridPoses(report::PoseSet::Distorted,
                                       report::protocolDepths(report::PoseSet::Distorted, false));
  const auto only = posesOf(poses, {100});
  ASSERT_EQ(only.size(), 9u);
  auto res = report::trackPosesOf(ctx(), report::protocolCamera(true), poses, only, options);
  ASSERT_TRUE(res.ok()) << res.message();
  expectEveryRowWithinTargets(*res, "distorted, jaws");
}

}  // namespace
}  // namespace ts::sim
