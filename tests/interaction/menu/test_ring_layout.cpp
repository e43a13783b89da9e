#include <gtest/gtest.h>

#include "app/interaction/ring_layout.hpp"
#include "menu_fixture.hpp"

namespace ts::interaction {
namespace {

using test::at;
using test::kFov;

TEST(FovCircle, InscribedInTheImageWithoutCalibration) {
  const FovCircle c = FovCircle::inscribed(640, 480);
  EXPECT_DOUBLE_EQ(c.centre.x(), 319.5);
  EXPECT_DOUBLE_EQ(c.centre.y(), 239.5);
  EXPECT_DOUBLE_EQ(c.radius, 240.0);
}

TEST(Polar, ImageConventionYDown) {
  EXPECT_NEAR(toPolar(kFov, {320, 40}).deg, 270.0, 1e-9);   // straight up: -90 = 270
  EXPECT_NEAR(toPolar(kFov, {520, 240}).deg, 0.0, 1e-9);    // right
  EXPECT_NEAR(toPolar(kFov, {320, 440}).deg, 90.0, 1e-9);   // down
  EXPECT_NEAR(toPolar(kFov, {120, 240}).deg, 180.0, 1e-9);  // left
  EXPECT_NEAR(toPolar(kFov, {320, 40}).r, 200.0, 1e-9);
}

TEST(SectorLayout, FourSectorsAtTwelveThreeSixNine) {
  const SectorLayout lay(4, -90, 176, 192);
  EXPECT_DOUBLE_EQ(lay.startDeg(0), -135.0);
  EXPECT_DOUBLE_EQ(lay.endDeg(0), -45.0);
  EXPECT_DOUBLE_EQ(lay.startDeg(1), -45.0);
  EXPECT_DOUBLE_EQ(lay.endDeg(3), 225.0);
  EXPECT_EQ(lay.locate(toPolar(kFov, {320, 56}), std::nullopt, 2, 2), 0u);   // up, r 184
  EXPECT_EQ(lay.locate(toPolar(kFov, {504, 240}), std::nullopt, 2, 2), 1u);  // right
  EXPECT_EQ(lay.locate(toPolar(kFov, {320, 424}), std::nullopt, 2, 2), 2u);  // down
  EXPECT_EQ(lay.locate(toPolar(kFov, {136, 240}), std::nullopt, 2, 2), 3u);  // left
  EXPECT_EQ(lay.locate(toPolar(kFov, {320, 240 - 170}), std::nullopt, 2, 2),
            std::nullopt);  // inside the band
  EXPECT_EQ(lay.locate(toPolar(kFov, {320, 240 - 195}), std::nullopt, 2, 2), std::nullopt);  // outside it
}

TEST(SectorLayout, HysteresisKeepsTheCurrentSectorTwoDegreesAndTwoPixelsPastItsBorder) {
  const SectorLayout lay(4, -90, 176, 192);
  // CT spans -45..45; X-Ray 45..135.
  EXPECT_EQ(lay.locate(toPolar(kFov, at(46.9, 184)), 1u, 2, 2), 1u);
  EXPECT_EQ(lay.locate(toPolar(kFov, at(47.1, 184)), 1u, 2, 2), 2u);
  EXPECT_EQ(lay.locate(toPolar(kFov, at(46.9, 184)), std::nullopt, 2, 2), 2u);
  EXPECT_EQ(lay.locate(toPolar(kFov, at(0, 174.1)), 1u, 2, 2), 1u);
  EXPECT_EQ(lay.locate(toPolar(kFov, at(0, 173.9)), 1u, 2, 2), std::nullopt);
  EXPECT_EQ(lay.locate(toPolar(kFov, at(0, 174.1)), std::nullopt, 2, 2), std::nullopt);
  EXPECT_EQ(lay.locate(toPolar(kFov, at(0, 193.9)), 1u, 2, 2), 1u);
  // Across the 0/360 seam: MRI (-135..-45) keeps a tip at -46 + 360 = 314 deg... and at -44.
  EXPECT_EQ(lay.locate(toPolar(kFov, at(-44, 184)), 0u, 2, 2), 0u);
}

TEST(SectorLayout, LabelAtTheSectorsMidAngle) {
  const SectorLayout lay(4, -90, 176, 192);
  const Eigen::Vector2d p = lay.pointAt(kFov, 1, 184);  // CT: right of the centre
  EXPECT_NEAR(p.x(), 504.0, 1e-9);
  EXPECT_NEAR(p.y(), 240.0, 1e-9);
}

}  // namespace
}  // namespace ts::interaction
