// markerVisibleFraction against poses whose answer is known by construction.
#include <gtest/gtest.h>

#include "app/sim/marker_visibility.hpp"
#include "app/sim/simulator.hpp"
#include "robustness_scripts.hpp"

namespace ts::sim {
namespace {

Keyframe pose(Eigen::Vector3d tip, Eigen::Vector3d entry, double jawDeg = 0) {
  Keyframe k;
  k.tip = tip;
  k.entry = entry;
  k.jawDeg = jawDeg;
  return k;
}

const camera::CameraModel kCamera = camera::defaultCamera(640, 480);

TEST(MarkerVisibility, AloneAndInViewTheWholeStripIsSeen) {
  // The shaft comes towards the lens: the jaws lie beyond the strip, behind it.
  const std::vector<Keyframe> poses{pose({0, 0, 70}, {-80, -50, 0}, 40)};
  EXPECT_DOUBLE_EQ(markerVisibleFraction(kCamera, {specs()[0]}, poses, 0, true), 1.0);
}

TEST(MarkerVisibility, AShaftRightInFrontHidesIt) {
  // The scissors' shaft at 40 mm crosses the line of sight to the grasper's strip at 80 mm;
  // it is 5 mm thick there against the strip's 2.5 mm (at half the depth): all hidden.
  const std::vector<Keyframe> poses{pose({0, 0, 80}, {-80, -50, 0}), pose({-20, 0, 40}, {80, 0, 40})};
  EXPECT_DOUBLE_EQ(markerVisibleFraction(kCamera, specs(), poses, 0, false), 0.0);
  EXPECT_DOUBLE_EQ(markerVisibleFraction(kCamera, specs(), poses, 1, false), 1.0);
}

TEST(MarkerVisibility, AShaftCoveringHalfTheStripsImageHidesHalfOfIt) {
  // The strip's shaft lies across the view at 80 mm (image band y in +-15.6 px around the
  // centre); a parallel shaft at 40 mm, 2.5 mm lower, has its upper silhouette at image y = 0:
  // it hides the lower half of the band (symmetric in image area).
  const std::vector<Keyframe> poses{pose({0, 0, 80}, {-120, 0, 80}), pose({-20, 2.5, 40}, {80, 2.5, 40})};
  const double f = markerVisibleFraction(kCamera, specs(), poses, 0, false);
  EXPECT_GT(f, 0.4);
  EXPECT_LT(f, 0.6);
}

TEST(MarkerVisibility, OutsideTheFovNothingIsSeen) {
  const std::vector<Keyframe> poses{pose({200, 0, 70}, {260, -50, 0})};
  EXPECT_DOUBLE_EQ(markerVisibleFraction(kCamera, {specs()[0]}, poses, 0, true), 0.0);
}

}  // namespace
}  // namespace ts::sim
