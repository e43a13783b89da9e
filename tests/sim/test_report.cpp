// `toolsight report tracking` as a library (issue 3 §4): the quick report's
// structure, and its numbers against independent computations — the poses'
// geometry, the statistics recomputed from the per-pose rows, one pose tracked
// again from scratch, and the CSV files read back.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "app/report/tracking_report.hpp"
#include "app/vision/tool_tracker.hpp"
#include "vulkan_fixture.hpp"

namespace ts::report {
namespace {

namespace fs = std::filesystem;

class Report : public ts::testing::VulkanTest {};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> readLines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(ReportPoses, GridIsNineNeighbouringPointsPerDepth) {
  const auto poses = gridPoses(PoseSet::Grid, {30, 100});
  ASSERT_EQ(poses.size(), 18u);
  for (const ProtocolPose& p : poses) {
    const double step = p.depthBin == 30 ? 6.0 : 10.0;  // min(10, 0.2 z)
    EXPECT_DOUBLE_EQ(p.tip.z(), p.depthBin);
    const double gx = p.tip.x() / step, gy = p.tip.y() / step;
    EXPECT_NEAR(gx, std::round(gx), 1e-12);
    EXPECT_NEAR(gy, std::round(gy), 1e-12);
    EXPECT_LE(std::abs(gx), 1.0 + 1e-12);
    EXPECT_LE(std::abs(gy), 1.0 + 1e-12);
    // The shaft 67 deg from the optical axis, towards the lens.
    const Eigen::Vector3d a = (p.entry - p.tip).normalized();
    EXPECT_NEAR(std::acos(-a.z()) * 180 / 3.14159265358979323846, 66.79, 0.01);
  }
  std::set<std::pair<long, long>> distinct;
  for (int k = 0; k < 9; ++k)
    distinct.insert({std::lround(poses[k].tip.x() * 10), std::lround(poses[k].tip.y() * 10)});
  EXPECT_EQ(distinct.size(), 9u);
}

TEST(ReportPoses, RodsRestTheShaftOnEachTopFace) {
  const auto poses = rodPoses();
  const auto& rods = rodLayout();
  ASSERT_EQ(poses.size(), 5u);
  ASSERT_EQ(rods.size(), 5u);
  std::set<long> heights;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Rod& rod = rods[static_cast<std::size_t>(poses[i].rod)];
    heights.insert(std::lround(rod.heightMm));
    // The axis of the 5 mm shaft is 2.5 mm above the top face, straight over the rod's axis.
    EXPECT_NEAR(poses[i].tip.z(), kRodPlateDepthMm - rod.heightMm - 2.5, 1e-12);
    EXPECT_NEAR((poses[i].tip.head<2>() - rod.xyMm).norm(), 0.0, 1e-12);
    EXPECT_GE(poses[i].tip.z(), 30.0);
    EXPECT_LE(poses[i].tip.z(), 100.0);
    // The shaft leaves the top face: it rises towards the lens.
    EXPECT_LT(poses[i].entry.z(), poses[i].tip.z());
  }
  EXPECT_EQ(heights.size(), 5u);
}

TEST(ReportPoses, RandomPosesCoverTheFovWithTheShaftAngleRange) {
  const camera::CameraModel cam = protocolCamera(false);
  const auto a = randomPoses(cam, 200, 5), b = randomPoses(cam, 200, 5), c = randomPoses(cam, 200, 6);
  ASSERT_EQ(a.size(), 200u);
  double maxRho = 0, minAngle = 180, maxAngle = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].tip, b[i].tip);
    const Eigen::Vector2d px = cam.project(a[i].tip);
    const double rho = std::hypot(px.x() - 319.5, px.y() - 239.5);
    maxRho = std::max(maxRho, rho);
    EXPECT_LE(rho, 0.8 * 0.48 * 480 + 1e-6);
    EXPECT_GE(a[i].tip.z(), 30.0);
    EXPECT_LE(a[i].tip.z(), 100.0);
    EXPECT_EQ(a[i].depthBin, 10 * std::lround(a[i].tip.z() / 10));
    const Eigen::Vector3d axis = (a[i].entry - a[i].tip).normalized();
    const double deg = std::acos(std::abs(axis.dot(a[i].tip.normalized()))) * 180 / 3.14159265358979323846;
    minAngle = std::min(minAngle, deg);
    maxAngle = std::max(maxAngle, deg);
    EXPECT_LE(axis.dot(a[i].tip.normalized()), 1e-12) << "the shaft points back towards the lens side";
  }
  EXPECT_GE(minAngle, 50.0 - 1e-9);
  EXPECT_LE(maxAngle, 90.0 + 1e-9);
  EXPECT_LT(minAngle, 53.0);  // the range is used, not a corner of it
  EXPECT_GT(maxAngle, 87.0);
  EXPECT_GT(maxRho, 0.75 * 0.8 * 230.4);
  EXPECT_NE(a[0].tip, c[0].tip);
}

TEST(ReportPoses, ThesisTableIsTheThesisText) {
  const auto& t = thesisTable21();
  ASSERT_EQ(t.size(), 8u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].depth, 30 + 10 * static_cast<int>(i));
    // Thesis table 2.1: z error = calculated z - actual z.
    EXPECT_DOUBLE_EQ(t[i].errorZ, t[i].calculatedZ - t[i].depth);
  }
  EXPECT_DOUBLE_EQ(t[6].errorX, 1.5);
  EXPECT_DOUBLE_EQ(t[7].errorY, 1.0);
}

void checkQuickReportHasEverySetAndDepth(const TrackingReport& r) {
  ASSERT_EQ(r.sets.size(), 4u);
  const PoseSet order[4] = {PoseSet::Grid, PoseSet::Rods, PoseSet::Distorted, PoseSet::Random};
  const std::size_t poses[4] = {27, 5, 18, 8};
  for (std::size_t s = 0; s < 4; ++s) {
    const SetReport& set = r.sets[s];
    EXPECT_EQ(set.set, order[s]);
    EXPECT_EQ(set.poses.size(), poses[s]) << poseSetName(set.set);
    int total = 0;
    for (const DepthRow& row : set.rows) total += row.n + row.lost;
    EXPECT_EQ(total, static_cast<int>(poses[s])) << poseSetName(set.set);
    for (std::size_t k = 1; k < set.rows.size(); ++k) EXPECT_LT(set.rows[k - 1].depth, set.rows[k].depth);
  }
  std::vector<int> depths;
  for (const DepthRow& row : r.sets[0].rows) depths.push_back(row.depth);
  EXPECT_EQ(depths, (std::vector<int>{30, 60, 100}));
  EXPECT_EQ(r.sets[1].rows.size(), 5u);  // one rod per row
  EXPECT_TRUE(r.sets[2].camera.hasDistortion());
  EXPECT_DOUBLE_EQ(r.sets[2].camera.distortion.at(0), -0.28);
  EXPECT_FALSE(r.sets[0].camera.hasDistortion());
  // The protocol's frames are trackable: most poses of every set are found.
  for (const SetReport& set : r.sets) {
    int tracked = 0;
    for (const PoseResult& p : set.poses) tracked += p.tracked ? 1 : 0;
    EXPECT_GE(tracked, static_cast<int>(set.poses.size()) / 2) << poseSetName(set.set);
  }
}

void checkRowsAreTheStatisticsOfThePoses(const TrackingReport& r) {
  for (const SetReport& set : r.sets) {
    std::map<int, std::vector<Eigen::Vector3d>> errors;
    std::map<int, int> lost;
    for (const PoseResult& p : set.poses) {
      // The truth is the simulator's truth for the pose asked for.
      EXPECT_NEAR((p.truth.positionMm - p.pose.tip).norm(), 0.0, 1e-9);
      const sim::ToolTruth expect = sim::computeTruth(
          set.camera, protocolTool(), sim::Keyframe{0, p.pose.tip, p.pose.entry, 0, {false, false}});
      EXPECT_NEAR(p.truth.breadthPx, expect.breadthPx, 1e-9);
      if (p.tracked) {
        errors[p.pose.depthBin].push_back(p.estimateMm - p.pose.tip);
      } else {
        ++lost[p.pose.depthBin];
      }
    }
    for (const DepthRow& row : set.rows) {
      const auto& e = errors[row.depth];
      EXPECT_EQ(row.n, static_cast<int>(e.size()));
      EXPECT_EQ(row.lost, lost[row.depth]);
      for (int axis = 0; axis < 3; ++axis) {
        double sum = 0, sq = 0;
        for (const auto& v : e) sum += v[axis], sq += v[axis] * v[axis];
        const double n = std::max<double>(1, static_cast<double>(e.size()));
        EXPECT_NEAR(row.mean[axis], sum / n, 1e-9) << poseSetName(set.set) << " " << row.depth;
        EXPECT_NEAR(row.rms[axis], std::sqrt(sq / n), 1e-9) << poseSetName(set.set) << " " << row.depth;
      }
    }
  }
}

void checkPixelScaleIsBreadthOverDiameter(const TrackingReport& r) {
  ASSERT_EQ(r.pixelScale.size(), 3u);
  for (const PixelScaleRow& row : r.pixelScale) {
    EXPECT_DOUBLE_EQ(row.theoryPxPerMm, 500.0 / row.depth);
    double measured = 0, truth = 0;
    int n = 0;
    for (const PoseResult& p : r.sets[0].poses) {
      if (p.pose.depthBin != row.depth || !p.tracked) continue;
      measured += p.breadthPx / 5.0;
      truth += p.truth.breadthPx / 5.0;
      ++n;
    }
    ASSERT_EQ(row.n, n);
    ASSERT_GT(n, 0);
    EXPECT_NEAR(row.measuredPxPerMm, measured / n, 1e-12);
    EXPECT_NEAR(row.truthPxPerMm, truth / n, 1e-12);
    // The silhouette of a 5 mm cylinder is a little wider than f·d/Z (2·f·r/sqrt(z² - r²) on the axis).
    EXPECT_GT(row.truthPxPerMm, row.theoryPxPerMm);
    EXPECT_LT(row.truthPxPerMm, row.theoryPxPerMm * 1.05);
  }
}

// One pose of the report, rendered and tracked again by the test: the same estimate.
void checkAnEstimateIsTheTrackersOnThatPose(gfx::Context& ctx, const TrackingReport& r) {
  const std::size_t index = 13;  // grid, 60 mm, the centre point
  const PoseResult& p = r.sets[0].poses.at(index);
  ASSERT_EQ(p.pose.depthBin, 60);
  ASSERT_TRUE(p.tracked);
  sim::MotionScript s;
  s.width = 640;
  s.height = 480;
  s.scene.seed = r.options.seed;
  s.scene.noiseSigma = r.options.noiseSigma;
  s.scene.jaws = r.options.jaws;
  s.scene.subpixelPasses = r.options.subpixelPasses;
  sim::ToolTrack track;
  track.name = "grasper";
  track.keyframes.push_back(sim::Keyframe{0, p.pose.tip, p.pose.entry, 0, {false, false}});
  s.tools.push_back(track);
  auto simulator = sim::Simulator::create(ctx, s, {protocolTool()}, protocolCamera(false));
  ASSERT_TRUE(simulator.ok()) << simulator.message();
  auto radiance = (*simulator)->renderRadiance(0.0);
  ASSERT_TRUE(radiance.ok());
  vision::ToolTracker tracker((*simulator)->camera(), {protocolTool()});
  vision::ToolState st;
  for (int k = 0; k < r.options.exposures; ++k) {
    // The report numbers its frames through the set: pose i has frames exposures·i + k.
    st = tracker.process((*simulator)->expose(*radiance, r.options.exposures * static_cast<int>(index) + k),
                         k, k * 1000.0 / 30.0)[0];
  }
  ASSERT_TRUE(st.visible);
  EXPECT_NEAR((st.positionMm - p.estimateMm).norm(), 0.0, 1e-9);
  EXPECT_NEAR(st.breadthPx, p.breadthPx, 1e-9);
}

// A pose tracked alone by trackPosesOf, at its place in its set's run: the
// run's estimate (the SimTracking tests track the report's traced poses so).
void checkAPoseTrackedAloneIsTheRunsPose(gfx::Context& ctx, const TrackingReport& r) {
  const std::size_t index = 22;  // grid, 100 mm, the centre point
  const PoseResult& p = r.sets[0].poses.at(index);
  ASSERT_EQ(p.pose.depthBin, 100);
  ASSERT_TRUE(p.tracked);
  const auto poses = gridPoses(PoseSet::Grid, protocolDepths(PoseSet::Grid, true));
  auto alone = trackPosesOf(ctx, protocolCamera(false), poses, {index}, r.options);
  ASSERT_TRUE(alone.ok()) << alone.message();
  ASSERT_EQ(alone->size(), 1u);
  ASSERT_TRUE(alone->at(0).tracked);
  EXPECT_EQ(alone->at(0).pose.tip, p.pose.tip);
  EXPECT_NEAR((alone->at(0).estimateMm - p.estimateMm).norm(), 0.0, 1e-9);
  EXPECT_NEAR(alone->at(0).breadthPx, p.breadthPx, 1e-9);
}

void checkTextHasEveryTableBesideTheThesisAndTargets(const TrackingReport& r) {
  const std::string text = formatTrackingReport(r);
  for (const char* head : {"[grid]", "[rods]", "[distorted]", "[random]", "Pixel -> mm factor",
                           "RMS z <= 0.50 mm", "RMS x, y <= 0.25 mm"}) {
    EXPECT_NE(text.find(head), std::string::npos) << head;
  }
  // Every grid row carries the thesis's numbers for its depth.
  std::istringstream in(text);
  int gridRows = 0;
  bool inGrid = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("[", 0) == 0) inGrid = line.rfind("[grid]", 0) == 0;
    const std::size_t first = line.find_first_not_of(' ');
    if (!inGrid || first == std::string::npos || !std::isdigit(static_cast<unsigned char>(line[first])))
      continue;
    const int depth = std::stoi(line);
    const auto& t = thesisTable21()[static_cast<std::size_t>((depth - 30) / 10)];
    char thesis[64];
    std::snprintf(thesis, sizeof thesis, "%5.0f %5.0f %5.1f %5.1f", t.calculatedZ, t.errorZ, t.errorX,
                  t.errorY);
    EXPECT_NE(line.find(thesis), std::string::npos) << line;
    ++gridRows;
  }
  EXPECT_EQ(gridRows, 3);
}

void checkCsvFilesReadBackToTheReport(const TrackingReport& r) {
  const fs::path dir = fs::path(TOOLSIGHT_BINARY_DIR) / "test_report_csv";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_TRUE(writeTrackingCsv(r, dir).ok());
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"pixel_scale.csv", "tracking_poses.csv", "tracking_summary.csv"}));

  const auto summary = readLines(dir / "tracking_summary.csv");
  std::size_t rows = 0;
  for (const SetReport& s : r.sets) rows += s.rows.size();
  ASSERT_EQ(summary.size(), rows + 1);
  EXPECT_EQ(split(summary[0]).size(), 16u);
  std::size_t line = 1;
  for (const SetReport& s : r.sets) {
    for (const DepthRow& row : s.rows) {
      const auto f = split(summary[line++]);
      ASSERT_EQ(f.size(), 16u) << summary[line - 1];
      EXPECT_EQ(f[0], poseSetName(s.set));
      EXPECT_EQ(std::stoi(f[1]), row.depth);
      EXPECT_EQ(std::stoi(f[2]), row.n);
      EXPECT_EQ(std::stoi(f[3]), row.lost);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(std::stod(f[4 + static_cast<std::size_t>(a)]), row.mean[a], 1e-6);
        EXPECT_NEAR(std::stod(f[7 + static_cast<std::size_t>(a)]), row.rms[a], 1e-6);
      }
      EXPECT_EQ(f[14], "0.5");
      EXPECT_EQ(f[15], "0.25");
    }
  }
  const auto poses = readLines(dir / "tracking_poses.csv");
  std::size_t count = 0;
  for (const SetReport& s : r.sets) count += s.poses.size();
  ASSERT_EQ(poses.size(), count + 1);
  const auto first = split(poses[1]);
  ASSERT_EQ(first.size(), 20u);
  const PoseResult& p0 = r.sets[0].poses[0];
  EXPECT_NEAR(std::stod(first[7]), p0.truth.positionMm.z(), 1e-6);
  if (p0.tracked) {
    EXPECT_NEAR(std::stod(first[19]), p0.error().z(), 1e-6);
  }
  const auto scale = readLines(dir / "pixel_scale.csv");
  ASSERT_EQ(scale.size(), r.pixelScale.size() + 1);
  EXPECT_NEAR(std::stod(split(scale[1])[4]), 500.0 / 30.0, 1e-6);
}

// The quick report is computed once and every check runs on it. It checks
// the report's plumbing, not its accuracy: one render per pose (the accuracy
// tests, SimTracking, render with the protocol's 4 rotated-grid passes).
TEST_F(Report, QuickReport) {
  ProtocolOptions o;
  o.quick = true;
  o.subpixelPasses = 1;
  auto got = runTrackingReport(ctx(), o);
  ASSERT_TRUE(got.ok()) << got.message();
  const TrackingReport& r = *got;
  {
    SCOPED_TRACE("every set and depth");
    checkQuickReportHasEverySetAndDepth(r);
  }
  {
    SCOPED_TRACE("rows are the statistics of the poses");
    checkRowsAreTheStatisticsOfThePoses(r);
  }
  {
    SCOPED_TRACE("pixel scale is breadth over diameter");
    checkPixelScaleIsBreadthOverDiameter(r);
  }
  {
    SCOPED_TRACE("an estimate is the tracker's on that pose");
    checkAnEstimateIsTheTrackersOnThatPose(ctx(), r);
  }
  {
    SCOPED_TRACE("a pose tracked alone is the run's pose");
    checkAPoseTrackedAloneIsTheRunsPose(ctx(), r);
  }
  {
    SCOPED_TRACE("text beside the thesis and targets");
    checkTextHasEveryTableBesideTheThesisAndTargets(r);
  }
  {
    SCOPED_TRACE("CSV files read back");
    checkCsvFilesReadBackToTheReport(r);
  }
}

}  // namespace
}  // namespace ts::report
