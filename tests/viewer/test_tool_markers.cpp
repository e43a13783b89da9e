// The tool markers as numbers (no GPU): what drawToolMarkers puts into the
// overlay for trusted, untrusted and lost states, with the viewer's default
// style and with the style of `track --overlay` (shaft line, confidence,
// untrusted states in the doubt colour).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/viewer/surgeon_overlay.hpp"

namespace {

using ts::vision::ToolState;
using ts::vision::TrackFlag;

ToolState trustedGrasper() {
  ToolState s;
  s.tool = "grasper";
  s.visible = s.measured = true;
  s.confidence = 0.934;
  s.pixel = {300, 200};
  s.breadthPx = 40;
  s.positionMm = {-2.0, -4.0, 60.0};
  s.axis = Eigen::Vector3d(-1, -0.6, -0.5).normalized();
  return s;
}

ToolState predictedScissors() {
  ToolState s;
  s.tool = "scissors";
  s.visible = true;  // coasting on the prediction
  s.flags = ts::vision::flagBit(TrackFlag::Predicted);
  s.pixel = {400, 300};
  s.breadthPx = 30;
  s.positionMm = {10.0, 8.0, 75.0};
  s.axis = Eigen::Vector3d(1, 0.6, -0.5).normalized();
  return s;
}

ToolState lostOne() {
  ToolState s;
  s.tool = "hook";
  s.flags = ts::vision::flagBit(TrackFlag::Occluded);
  return s;
}

bool sameColour(const glm::vec4& a, const glm::vec4& b) { return glm::all(glm::equal(a, b)); }

TEST(ToolMarkers, SurgeonViewShowsTrustedToolsOnlyWithNameAndDepth) {
  ts::gfx::Overlay o;
  ts::viewer::drawToolMarkers(o, {trustedGrasper(), predictedScissors(), lostOne()});
  ASSERT_EQ(o.texts().size(), 1u);
  EXPECT_EQ(o.texts()[0].text, "grasper 60.0 mm");
  EXPECT_TRUE(sameColour(o.texts()[0].color, ts::viewer::kToolMarkerColour));
  // Only the ring: every vertex within the ring's radius (24 px = 0.6 × 40) plus its stroke and AA ramp.
  ASSERT_FALSE(o.vertices().empty());
  for (const auto& v : o.vertices())
    EXPECT_LT(std::hypot(v.position.x - 300.0, v.position.y - 200.0), 24.0 + 3.0);
}

TEST(ToolMarkers, TrackOverlayAddsShaftConfidenceAndTheUntrustedInTheDoubtColour) {
  const ts::camera::CameraModel camera;  // fx = fy = 500, centre (319.5, 239.5), no distortion
  ts::viewer::ToolMarkerStyle style;
  style.shaftCamera = &camera;
  style.confidence = true;
  style.untrusted = true;
  style.shaftLengthMm = 20;
  ts::gfx::Overlay o;
  const ToolState g = trustedGrasper();
  ts::viewer::drawToolMarkers(o, {g, predictedScissors(), lostOne()}, style);
  ASSERT_EQ(o.texts().size(), 2u);
  EXPECT_EQ(o.texts()[0].text, "grasper 60.0 mm c 0.93");
  EXPECT_TRUE(sameColour(o.texts()[0].color, ts::viewer::kToolMarkerColour));
  EXPECT_EQ(o.texts()[1].text, "scissors 75.0 mm c 0.00 predicted");
  EXPECT_TRUE(sameColour(o.texts()[1].color, ts::viewer::kToolDoubtColour));

  // The grasper's shaft: its far end, 20 mm along the axis and projected by hand (pinhole), is
  // covered by a green vertex of the line's stroke (2 px wide).
  const Eigen::Vector3d end = g.positionMm + 20.0 * g.axis;
  const double eu = 500 * end.x() / end.z() + 319.5, ev = 500 * end.y() / end.z() + 239.5;
  double nearest = 1e9;
  for (const auto& v : o.vertices())
    if (sameColour(v.color, ts::viewer::kToolMarkerColour))
      nearest = std::min(nearest, std::hypot(v.position.x - eu, v.position.y - ev));
  EXPECT_LT(nearest, 3.0) << "shaft end (" << eu << ", " << ev << ")";
  const bool anyDoubt = std::any_of(o.vertices().begin(), o.vertices().end(), [](const auto& v) {
    return sameColour(v.color, ts::viewer::kToolDoubtColour);
  });
  EXPECT_TRUE(anyDoubt) << "the predicted scissors' ring and shaft";
}

}  // namespace
