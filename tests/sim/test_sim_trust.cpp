// A tracked pose is either right or reported lost (issue 14 §1): a two-tool
// script where the scissors' shaft sweeps across the grasper's marker. Every
// tool-frame reported trusted must be within 3 mm in z and 1 mm in x, y of the
// truth; untrusted states are not scored, but the tools must still be tracked
// most of the time (no passing by reporting everything lost).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/sim/simulator.hpp"
#include "app/vision/tool_tracker.hpp"
#include "robustness_scripts.hpp"
#include "vulkan_fixture.hpp"

namespace ts::sim {
namespace {

// The "Seen" script: 3 s at 30 fps, 640x480, breathing 2 mm, jaws and tissue on.
MotionScript seenScript() {
  MotionScript s;
  s.source = "trust-seen";
  s.durationS = 3;
  s.fps = 30;
  s.scene.breathingMm = 2;
  auto kf = [](double t, Eigen::Vector3d tip, Eigen::Vector3d entry, double jaw) {
    Keyframe k;
    k.t = t;
    k.tip = tip;
    k.entry = entry;
    k.jawDeg = jaw;
    return k;
  };
  const Eigen::Vector3d gEntry{-80, -50, 0}, sEntry{90, 60, 0};
  s.tools.push_back(track("grasper", {kf(0, {-15, -10, 40}, gEntry, 0), kf(1.5, {5, 5, 70}, gEntry, 40),
                                      kf(3, {15, 10, 95}, gEntry, 0)}));
  s.tools.push_back(track("scissors", {kf(0, {20, 15, 80}, sEntry, 10), kf(3, {-10, 0, 50}, sEntry, 10)}));
  return s;
}

constexpr double kMostlySeen = 0.7;  // the "marker >= 70 % visible"

class SimTrust : public ts::testing::VulkanTest {};

TEST_F(SimTrust, ShaftSweepingAcrossTheMarkerNeverGivesAWrongTrustedPose) {
  const MotionScript s = seenScript();
  auto sim = Simulator::create(ctx(), s, specs(), camera::defaultCamera(640, 480));
  ASSERT_TRUE(sim.ok()) << sim.message();
  tv::ToolTracker tracker((*sim)->camera(), specs());
  int trusted = 0, wrong = 0, truthVisible = 0, mostlySeen = 0, mostlySeenTrusted = 0;
  for (int i = 0; i < (*sim)->frameCount(); ++i) {
    auto f = (*sim)->frame(i);
    ASSERT_TRUE(f.ok()) << f.message();
    const std::vector<tv::ToolState>& states = tracker.process(f->image, f->index, f->timeMs);
    for (const tv::ToolState& st : states) {
      const ToolTruth* truth = nullptr;
      for (const ToolTruth& t : f->truth)
        if (t.tool == st.tool) truth = &t;
      ASSERT_NE(truth, nullptr);
      truthVisible += truth->visible ? 1 : 0;
      const bool mostly = truth->visible && truth->visibleFraction >= kMostlySeen;
      mostlySeen += mostly ? 1 : 0;
      mostlySeenTrusted += mostly && st.trusted() ? 1 : 0;
      const Eigen::Vector3d e = st.positionMm - truth->positionMm;
      if (!st.trusted()) continue;
      ++trusted;
      const bool bad = std::abs(e.z()) > 3.0 || std::abs(e.x()) > 1.0 || std::abs(e.y()) > 1.0;
      wrong += bad ? 1 : 0;
      EXPECT_FALSE(bad) << "frame " << i << " " << st.tool << ": trusted but off by (" << e.x() << ", "
                        << e.y() << ", " << e.z() << ") mm";
    }
  }
  std::printf(
      "seen case: %d trusted tool-frames of %d with the tip in view, %d off by > 3 mm z / 1 mm x, y; "
      "%d of %d with >= 70 %% of the marker visible trusted\n",
      trusted, truthVisible, wrong, mostlySeenTrusted, mostlySeen);
  EXPECT_EQ(wrong, 0);
  // The grasper's marker is hidden or cut by the scissors' shaft in frames 43-76; the rest is tracked.
  EXPECT_GE(trusted, 125);  // measured: 136 of 180
}

// A whole marker held still at 320x240 with tools of twice the diameter (the viewer goldens'
// session, tests/viewer/test_viewer_goldens.cpp, where the grasper holds the cube): the strip's
// solve is every other frame a re-solve on the strip's edges alone, weakly supported but right.
// A live track whose measurements agree with its prediction is not doubted: once trusted, trusted
// on every frame.
TEST_F(SimTrust, StillWholeMarkerOnWeaklySupportedFramesStaysTrusted) {
  auto s = parseMotionScript(
      "duration_s = 0.5\nfps = 30\nwidth = 320\nheight = 240\n[scene]\nsupersample = 2\n"
      "[[tool]]\nname = \"grasper\"\nkeyframes = [\n"
      "  { t = 0, tip = [8, -5, 75], entry = [-80, -50, 0], jaw_deg = 0, switch = [false, false] },\n]\n",
      "still-320");
  ASSERT_TRUE(s.ok()) << s.message();
  std::vector<tv::ToolSpec> tools = specs();
  for (tv::ToolSpec& t : tools) {
    t.diameterMm = 10;
    t.markerWidthMm = 4;
  }
  auto sim = Simulator::create(ctx(), *s, tools, camera::defaultCamera(320, 240));
  ASSERT_TRUE(sim.ok()) << sim.message();
  tv::ToolTracker tracker((*sim)->camera(), tools);
  int firstTrusted = -1;
  for (int i = 0; i < (*sim)->frameCount(); ++i) {
    auto f = (*sim)->frame(i);
    ASSERT_TRUE(f.ok()) << f.message();
    const tv::ToolState& st = tracker.process(f->image, f->index, f->timeMs)[0];
    if (firstTrusted < 0 && st.trusted()) firstTrusted = i;
    if (firstTrusted >= 0) {
      EXPECT_TRUE(st.trusted()) << "frame " << i << ": flags " << tv::flagNames(st.flags);
    }
  }
  EXPECT_GE(firstTrusted, 1);  // visible after two accepted frames
  EXPECT_LE(firstTrusted, 3);  // an acquisition on weakly supported frames earns its trust
}

// The built-in demo session (examples/demo, tools/demo) while the grasper drags the cube by its
// centre (t = 15.8-16.8 s): the shaft runs along the liver's border beside the strip, and on
// frame 496 (16.53 s) the edge pass on one side follows that border, so the first solve fails.
// A failed measurement is re-measured from the other start directions
// (MarkerMeasureParams::weakSupport): the whole marker is measured and trusted on every frame
// once acquired, so the grab is not released in the middle of the manipulation.
TEST_F(SimTrust, DemoCubeDragAlongTheLiverBorderIsMeasuredEveryFrame) {
  const std::filesystem::path demo = std::filesystem::path(TOOLSIGHT_SOURCE_DIR) / "examples" / "demo";
  auto s = loadMotionScript(demo / "session.toml");
  ASSERT_TRUE(s.ok()) << s.message();
  auto tools = tv::loadToolSpecs(demo / "tools.toml");
  ASSERT_TRUE(tools.ok()) << tools.message();
  auto sim = Simulator::create(ctx(), *s, *tools, camera::defaultCamera(s->width, s->height));
  ASSERT_TRUE(sim.ok()) << sim.message();
  tv::ToolTracker tracker((*sim)->camera(), *tools);
  constexpr int kFirst = 490, kTrustedFrom = 493, kLast = 500;
  for (int i = kFirst; i <= kLast; ++i) {
    auto f = (*sim)->frame(i);
    ASSERT_TRUE(f.ok()) << f.message();
    const tv::ToolState& st = tracker.process(f->image, f->index, f->timeMs)[0];
    ASSERT_EQ(st.tool, "grasper");
    ASSERT_EQ(f->truth[0].tool, "grasper");
    if (i < kTrustedFrom) continue;
    EXPECT_TRUE(st.trusted()) << "frame " << i << ": flags " << tv::flagNames(st.flags);
    const Eigen::Vector3d e = st.positionMm - f->truth[0].positionMm;
    EXPECT_LT(std::abs(e.z()), 3.0) << "frame " << i;
    EXPECT_LT(std::hypot(e.x(), e.y()), 1.0) << "frame " << i;
  }
}

}  // namespace
}  // namespace ts::sim
