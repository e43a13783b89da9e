// observedOutlineFraction (app/vision/tool_occlusion.hpp): how much of a shaft's outline another
// tool's shaft hides, as numbers on the default camera (fx = 500 px at 640x480, no distortion).
#include <gtest/gtest.h>

#include "app/vision/tool_occlusion.hpp"

namespace ts::vision {
namespace {

ToolState shaftAt(const Eigen::Vector3d& positionMm, const Eigen::Vector3d& axis) {
  ToolState s;
  s.positionMm = positionMm;
  s.axis = axis;
  return s;
}

class OutlineTest : public ::testing::Test {
 protected:
  const camera::CameraModel camera = camera::defaultCamera(640, 480);
  const ToolSpec spec{};                   // 5 mm shaft, 2 mm strip
  const ShaftExtent own{0, 20, 2};         // 20 mm behind the strip: in the frame at 60 mm
  const ShaftExtent other{12, 150, 2};     // the tracker's occluder extent
  const Eigen::Vector3d marker{0, 0, 60};  // image (319.5, 239.5), outline 20.8 px either side
  const Eigen::Vector3d along{1, 0, 0};    // the shaft runs to the right, towards its entry
  double fraction(const ToolState& o, double marginPx = 0) const {
    return observedOutlineFraction(marker, along, spec, own, o, spec, other, marginPx, camera);
  }
};

TEST_F(OutlineTest, AloneTheWholeOutlineIsObserved) {
  EXPECT_DOUBLE_EQ(fraction(ToolState{}), 1.0);  // no other tool state (no axis)
}

TEST_F(OutlineTest, AToolLyingAlongItInFrontHidesItAllAlong) {
  // In front at 50 mm, centred 2.08 mm below: its image (radius 25 px) is centred on the lower outline.
  EXPECT_DOUBLE_EQ(fraction(shaftAt({0, 2.08, 50}, along)), 0.0);
}

TEST_F(OutlineTest, TheSameToolBehindHidesNothing) {
  // Behind at 80 mm, centred on the lower outline's ray: adjacent in the image, but it hides no edge.
  EXPECT_DOUBLE_EQ(fraction(shaftAt({0, 2.08 * 80 / 50, 80}, along)), 1.0);
}

TEST_F(OutlineTest, ACrossingToolHidesOnlyWhereItCrosses) {
  // In front at 50 mm across the shaft 10 mm behind the strip: its image is 50 px wide, the shaft's
  // 20 mm are 167 px long at 60 mm; at 2 mm steps about 6 of the 11 steps on either side are clear.
  const double f = fraction(shaftAt({10 * 50.0 / 60, 0, 50}, {0, 1, 0}));
  EXPECT_GT(f, 0.5);
  EXPECT_LT(f, 0.9);
  // A margin around the other tool's image hides more.
  EXPECT_LT(fraction(shaftAt({10 * 50.0 / 60, 0, 50}, {0, 1, 0}), 10), f);
}

TEST_F(OutlineTest, AnOutlineOutsideTheFrameIsNotObserved) {
  const ShaftExtent longShaft{0, 60, 2};  // 60 mm at 60 mm depth: past the right border (u > 639)
  const double f =
      observedOutlineFraction(marker, along, spec, longShaft, ToolState{}, spec, other, 0, camera);
  EXPECT_GT(f, 0.5);
  EXPECT_LT(f, 1.0);
}

}  // namespace
}  // namespace ts::vision
