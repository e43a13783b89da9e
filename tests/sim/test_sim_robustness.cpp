// Tracking robustness on simulated endoscope frames (issue 3 §4): two tools of
// different colours crossing, a single-frame specular flash on a marker, one
// marker partly hidden by the other tool, a marker leaving and re-entering the
// FOV (300 tissue frames without tools: test_sim_tissue). Seeded and deterministic; each
// scenario is one short motion script rendered by the engine simulator and fed
// frame by frame to one ToolTracker.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/sim/simulator.hpp"
#include "app/vision/blob_detector.hpp"
#include "app/vision/marker_measurement.hpp"
#include "app/vision/tool_tracker.hpp"
#include "robustness_scripts.hpp"
#include "vulkan_fixture.hpp"

namespace ts::sim {
namespace {

struct Tracked {
  std::vector<SimFrame> frames;  // images dropped after tracking (truth kept)
  std::vector<std::vector<tv::ToolState>> states;
};

// Renders every frame of `s` and tracks it with one tracker for both tools.
Tracked render(gfx::Context& ctx, const MotionScript& s, std::vector<cv::Mat>* keep = nullptr) {
  Tracked run;
  auto sim = Simulator::create(ctx, s, specs(), camera640());
  EXPECT_TRUE(sim.ok()) << (sim.ok() ? "" : sim.message());
  if (!sim.ok()) return run;
  tv::ToolTracker tracker((*sim)->camera(), specs());
  for (int i = 0; i < (*sim)->frameCount(); ++i) {
    auto f = (*sim)->frame(i);
    EXPECT_TRUE(f.ok());
    if (!f.ok()) return run;
    run.states.push_back(tracker.process(f->image, f->index, f->timeMs));
    if (keep) keep->push_back(f->image);
    f->image.release();
    run.frames.push_back(std::move(*f));
  }
  return run;
}

const ToolTruth& truthOf(const SimFrame& f, const std::string& tool) {
  for (const ToolTruth& t : f.truth)
    if (t.tool == tool) return t;
  static const ToolTruth none;
  ADD_FAILURE() << "no truth for " << tool;
  return none;
}

const tv::ToolState& stateOf(const std::vector<tv::ToolState>& states, const std::string& tool) {
  for (const tv::ToolState& s : states)
    if (s.tool == tool) return s;
  static const tv::ToolState none;
  ADD_FAILURE() << "no state for " << tool;
  return none;
}

class SimRobustness : public ts::testing::VulkanTest {};

// Two tools of different colours pass each other (blue at 60 mm, green at 70 mm):
// every visible estimate stays with its own tool.
TEST_F(SimRobustness, TwoToolsCrossWithoutIdentitySwap) {
  MotionScript s = script(0.6, 31);  // 18 frames
  s.tools.push_back(
      track("grasper", {key(0, {-14, 4, 60}, {-1, 0.6, -0.5}), key(0.6, {14, 4, 60}, {-1, 0.6, -0.5})}));
  s.tools.push_back(
      track("scissors", {key(0, {14, -4, 70}, {1, -0.7, -0.5}), key(0.6, {-14, -4, 70}, {1, -0.7, -0.5})}));
  const Tracked run = render(ctx(), s);
  ASSERT_EQ(run.frames.size(), 18u);
  int both = 0;
  double worst = 0;
  for (std::size_t f = 0; f < run.frames.size(); ++f) {
    for (const char* name : {"grasper", "scissors"}) {
      const std::string other = std::string(name) == "grasper" ? "scissors" : "grasper";
      const tv::ToolState& st = stateOf(run.states[f], name);
      if (!st.visible) continue;
      const double own = (st.positionMm - truthOf(run.frames[f], name).positionMm).norm();
      const double cross = (st.positionMm - truthOf(run.frames[f], other).positionMm).norm();
      worst = std::max(worst, own);
      EXPECT_LT(own, cross) << "frame " << f << ": " << name << " took the other tool's place";
      EXPECT_LT(own, 2.0) << "frame " << f << " " << name;
    }
    if (stateOf(run.states[f], "grasper").visible && stateOf(run.states[f], "scissors").visible) ++both;
  }
  std::printf("crossing: both visible in %d of %zu frames, worst 3D error %.3f mm\n", both, run.frames.size(),
              worst);
  EXPECT_EQ(both, 18);  // every frame: a strong, tight acquisition is visible at once
}

// The blue tool's shaft (at 50 mm) sweeps across the green marker (at 75 mm):
// partly hidden, then wholly, then free again. The green estimate never jumps
// and never takes the blue tool's place; it is tracked again once free. The
// sweep ends before the blue marker reaches the green shaft (see the next test).
TEST_F(SimRobustness, PartialOcclusionByTheOtherTool) {
  MotionScript s = script(1.0, 32);  // 30 frames
  const Eigen::Vector3d green{0, 0, 75};
  s.tools.push_back(track("scissors", {key(0, green, {1, -0.7, -0.5})}));
  // Blue tip to the right of the green marker, its shaft running left across it; swept upwards.
  s.tools.push_back(
      track("grasper", {key(0, {14, 14, 50}, {-1, 0, -0.3}), key(0.7, {14, -6.0, 50}, {-1, 0, -0.3})}));
  const Tracked run = render(ctx(), s);
  ASSERT_EQ(run.frames.size(), 30u);
  int hiddenFrames = 0, visibleAfter = 0;
  double worst = 0, worstBlue = 0;
  for (std::size_t f = 0; f < run.frames.size(); ++f) {
    const tv::ToolState& g = stateOf(run.states[f], "scissors");
    const tv::ToolState& b = stateOf(run.states[f], "grasper");
    const Eigen::Vector3d gTruth = truthOf(run.frames[f], "scissors").positionMm;
    const Eigen::Vector3d bTruth = truthOf(run.frames[f], "grasper").positionMm;
    if (!g.measured) ++hiddenFrames;
    if (g.visible) {
      const double e = (g.positionMm - gTruth).norm();
      worst = std::max(worst, e);
      EXPECT_LT(e, 1.0) << "frame " << f << ": the partly hidden marker moved the estimate";
      EXPECT_LT(e, (g.positionMm - bTruth).norm()) << "frame " << f << ": identity swap";
    }
    if (b.visible) {
      worstBlue = std::max(worstBlue, (b.positionMm - bTruth).norm());
      EXPECT_LT((b.positionMm - bTruth).norm(), 1.0) << "frame " << f;
    }
    if (f + 5 >= run.frames.size() && g.visible) ++visibleAfter;
  }
  std::printf("occlusion: green unmeasured in %d of %zu frames, worst visible error %.3f mm (blue %.3f mm)\n",
              hiddenFrames, run.frames.size(), worst, worstBlue);
  EXPECT_GE(hiddenFrames, 3) << "the shaft must really hide the marker for this test to mean anything";
  EXPECT_EQ(visibleAfter, 5) << "tracked again once free";
}

// A blue marker lying in front of the green tool's grey shaft, moving across
// it. From the blob, the two shafts' grey directions merge into one run of
// 60-65 deg (13 of the 72 directions within 0.1 of the best; one shaft gives
// 7-8), and the grey test's first best was the green shaft's: the breadth came
// out ~20 % small, z 1.6-15.5 mm off in frames 4-6, the gate then refused the
// good measurement and the track was lost in frames 7-8. A run wider than 40 deg
// is now resolved by the silhouette scan (the direction whose silhouette keeps
// the blob's breadth): every frame within 0.6 mm.
TEST_F(SimRobustness, MarkerInFrontOfTheOtherToolsShaft) {
  MotionScript s = script(0.3, 32);  // 9 frames
  s.tools.push_back(track("scissors", {key(0, {0, 0, 75}, {1, -0.7, -0.5})}));
  s.tools.push_back(
      track("grasper", {key(0, {14, -7, 50}, {-1, 0, -0.3}), key(0.3, {14, -12.0, 50}, {-1, 0, -0.3})}));
  const Tracked run = render(ctx(), s);
  ASSERT_EQ(run.frames.size(), 9u);
  double worst = 0, worstGreen = 0;
  for (std::size_t f = 0; f < run.frames.size(); ++f) {
    const tv::ToolState& b = stateOf(run.states[f], "grasper");
    const tv::ToolState& g = stateOf(run.states[f], "scissors");
    if (f >= 1) {
      EXPECT_TRUE(b.visible) << "frame " << f;
      EXPECT_TRUE(g.visible) << "frame " << f;
    }
    if (b.visible) {
      const double e = (b.positionMm - truthOf(run.frames[f], "grasper").positionMm).norm();
      worst = std::max(worst, e);
      EXPECT_LT(e, 1.0) << "frame " << f;
    }
    if (g.visible) {
      const double e = (g.positionMm - truthOf(run.frames[f], "scissors").positionMm).norm();
      worstGreen = std::max(worstGreen, e);
      EXPECT_LT(e, 1.0) << "frame " << f;
    }
  }
  std::printf("marker in front of the other shaft: worst error blue %.3f mm, green %.3f mm\n", worst,
              worstGreen);
}

// Single frames with a saturated glare on the marker (a specular flash): on the
// shaft's axis (frame 4) and on one silhouette edge (frame 8). The raw
// measurement of each such frame is 2 mm off; the tracker's estimate does not move.
TEST_F(SimRobustness, SpecularFlashDoesNotMoveTheEstimate) {
  constexpr int kFlashes[2] = {4, 8};
  MotionScript s = script(12.0 / 30.0, 33);  // 12 frames, static tool
  s.tools.push_back(track("grasper", {key(0, {3, 1, 65}, {-1, -0.6, -0.5})}));
  for (const int frame : kFlashes) {
    Flash flash;
    flash.tool = "grasper";
    flash.frame = frame;
    flash.radiusBreadths = 0.1;
    // Off centre: 0.6 breadths. At 0.5 the measurement's weak-support fallback
    // (a re-measure from other start directions) now recovers the raw
    // measurement (0.10 mm off, 17 mm before), so that flash no longer tests
    // the glare rule; at 0.6 it is still 29 mm off.
    flash.offsetBreadths = frame == kFlashes[0] ? 0.0 : 0.6;
    flash.peak = 600;  // clips: a specular reflection saturates the sensor
    s.flashes.push_back(flash);
  }
  std::vector<cv::Mat> images;
  const Tracked run = render(ctx(), s, &images);
  ASSERT_EQ(run.frames.size(), 12u);
  tv::ColourClassifier cls(specs());
  camera::CameraModel withFov = camera640();
  withFov.fov = camera::FovCircle{319.5, 239.5, 0.48 * 480};
  tv::BlobDetector det(cls, *withFov.fov);
  for (const int frame : kFlashes) {
    const std::size_t f = static_cast<std::size_t>(frame);
    // The flash is there: clipped pixels at the marker in that frame, none in the one before.
    const ToolTruth& t = truthOf(run.frames[f], "grasper");
    const cv::Rect around(static_cast<int>(t.pixel.x() - t.breadthPx),
                          static_cast<int>(t.pixel.y() - t.breadthPx), static_cast<int>(2 * t.breadthPx),
                          static_cast<int>(2 * t.breadthPx));
    cv::Mat white;
    cv::inRange(images[f](around), cv::Scalar(250, 250, 250), cv::Scalar(255, 255, 255), white);
    EXPECT_GT(cv::countNonZero(white), 5) << "frame " << frame;
    cv::inRange(images[f - 1](around), cv::Scalar(230, 230, 230), cv::Scalar(255, 255, 255), white);
    EXPECT_EQ(cv::countNonZero(white), 0) << "frame " << frame - 1;
    // Raw, per-frame measurement of the flash frame (no filter, no glare test): wrong.
    std::vector<tv::Blob> blobs;
    det.detect(images[f], cv::Rect(0, 0, 640, 480), 1, blobs);
    double rawError = 1e9;
    for (const tv::Blob& b : blobs) {
      const tv::MarkerMeasurement m = tv::measureMarker(images[f], b, specs()[0], withFov);
      if (m.ok) rawError = std::min(rawError, (m.positionMm - t.positionMm).norm());
    }
    // The tracker's estimate.
    const Eigen::Vector3d before = run.states[f - 1][0].positionMm, during = run.states[f][0].positionMm;
    std::printf("flash at frame %d: raw measurement %.3f mm off, estimate moved %.3f mm\n", frame, rawError,
                (during - before).norm());
    EXPECT_GT(rawError, 1.0) << "frame " << frame << ": the flash must make the raw measurement wrong";
    EXPECT_LT(rawError, 1e8) << "frame " << frame
                             << ": ... but still a measurement, for the tracker to refuse";
    EXPECT_TRUE(run.states[f][0].visible) << "frame " << frame;
    EXPECT_LT((during - before).norm(), 0.5) << "frame " << frame << ": the flash moved the estimate";
    EXPECT_LT((run.states[f + 1][0].positionMm - before).norm(), 0.5) << "frame " << frame + 1;
  }
  for (std::size_t f = 1; f < run.states.size(); ++f) EXPECT_TRUE(run.states[f][0].visible) << "frame " << f;
}

// The largest distance of the strip's outline from the FOV centre, px
// (both rims of the strip, 72 points each, projected with the camera).
double stripOutlineRadius(const ToolTruth& t, const camera::CameraModel& cam, const tv::ToolSpec& spec,
                          const camera::FovCircle& fov) {
  const Eigen::Vector3d a = t.axis, u = a.unitOrthogonal(), v = a.cross(u);
  double worst = 0;
  for (const double side : {-0.5, 0.5}) {
    for (int k = 0; k < 72; ++k) {
      const double phi = 2 * 3.14159265358979323846 * k / 72;
      const Eigen::Vector3d p = t.positionMm + side * spec.markerWidthMm * a +
                                0.5 * spec.diameterMm * (std::cos(phi) * u + std::sin(phi) * v);
      const Eigen::Vector2d px = cam.project(p);
      worst = std::max(worst, std::hypot(px.x() - fov.cx, px.y() - fov.cy));
    }
  }
  return worst;
}

// The marker leaves through the right edge of the FOV and comes back. "In" means
// the whole strip is inside the FOV circle (2 px clear of its edge: the blob
// detector treats its outer 1.5 px as the edge), "leaving" the first frame it is
// not: lost at most 1 frame after leaving, visible again at most 2 frames after
// re-entering, and never visible while out.
TEST_F(SimRobustness, LostWhenLeavingTheFovReacquiredWhenBack) {
  MotionScript s = script(1.2, 34);  // 36 frames: out over 0.6 s, back over 0.6 s
  const Eigen::Vector3d dir{-1, -0.6, -0.5};
  s.tools.push_back(
      track("grasper", {key(0, {10, 2, 60}, dir), key(0.6, {42, 2, 60}, dir), key(1.2, {10, 2, 60}, dir)}));
  const Tracked run = render(ctx(), s);
  ASSERT_EQ(run.frames.size(), 36u);
  const camera::CameraModel cam = camera640();
  const camera::FovCircle fov{319.5, 239.5, 0.48 * 480};
  int leave = -1, back = -1, lostAt = -1, visibleAt = -1;
  bool wasIn = true;
  for (std::size_t f = 0; f < run.frames.size(); ++f) {
    const int i = static_cast<int>(f);
    const ToolTruth& t = truthOf(run.frames[f], "grasper");
    const double r = stripOutlineRadius(t, cam, specs()[0], fov);
    const bool in = r <= fov.radius - 2.0, out = r > fov.radius;
    const bool visible = stateOf(run.states[f], "grasper").visible;
    if (wasIn && out && leave < 0) leave = i;
    if (leave >= 0 && back < 0 && in && i > leave) back = i;
    wasIn = in;
    if (leave >= 0 && lostAt < 0 && !visible) lostAt = i;
    if (back >= 0 && visibleAt < 0 && visible) visibleAt = i;
    if (leave >= 0 && i >= leave + 1 && (back < 0 || i < back)) {
      EXPECT_FALSE(visible) << "frame " << f << " (out)";
    }
    if (!t.visible) {
      EXPECT_FALSE(visible) << "frame " << f << ": the tip is outside the FOV";
    }
    if (back >= 0 && i >= back + 2) {
      EXPECT_TRUE(visible) << "frame " << f << " (back in)";
    }
    EXPECT_FALSE(stateOf(run.states[f], "scissors").visible);
  }
  std::printf("leave/re-enter: leaves at frame %d, lost at %d; back at %d, visible at %d\n", leave, lostAt,
              back, visibleAt);
  ASSERT_GE(leave, 1);
  ASSERT_GT(back, leave + 2);
  EXPECT_TRUE(stateOf(run.states[static_cast<std::size_t>(leave - 1)], "grasper").visible)
      << "tracked before leaving";
  EXPECT_GE(lostAt, 0);
  EXPECT_LE(lostAt, leave + 1);
  EXPECT_GE(visibleAt, back);
  EXPECT_LE(visibleAt, back + 2);
}

}  // namespace
}  // namespace ts::sim
