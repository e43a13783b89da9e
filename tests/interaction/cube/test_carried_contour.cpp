// The viewer's contour carried by the cube (fig. 5.4; key A): attach, carry,
// detach where the cube left it, the events' areas and centroids, and the
// label. Expected values worked out by hand from the square and the motions.
#include <gtest/gtest.h>

#include "app/interaction/carried_contour.hpp"
#include "cube_driver.hpp"
#include "cube_test_numbers.hpp"

namespace ts::interaction {
namespace {

using testing::kCamera;

// A 20 mm square (400 mm²) in the plane z = 100 around the initial cube's centre; its image is
// 160 px a side round (320, 240).
MeasuredContour square() {
  MeasuredContour m;
  m.curve = "snake";
  m.mm = {{10, -10, 100}, {10, 10, 100}, {-10, 10, 100}, {-10, -10, 100}};
  m.px = {{400, 160}, {400, 320}, {240, 320}, {240, 160}};
  m.areaPx = 25600;
  m.areaMm2 = 400;
  return m;
}

std::vector<double> array3(const nlohmann::ordered_json& a) { return {a[0], a[1], a[2]}; }

}  // namespace

TEST(CarriedContour, AttachWithoutAContourIsAWarning) {
  CarriedContour c(kCamera);
  const EventList e = c.toggle(VirtualCube(), 1.0);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(
      e[0].toJsonLine(),
      R"({"t":1.0,"type":"warning","source":"contour","message":"nothing to attach: no closed contour"})");
  EXPECT_FALSE(c.attached());
  EXPECT_FALSE(c.outline(VirtualCube()).has_value());
}

TEST(CarriedContour, MeasuredContourIsDrawnWithItsPixelCount) {
  CarriedContour c(kCamera);
  c.setContour(square());
  const auto o = c.outline(VirtualCube());
  ASSERT_TRUE(o.has_value());
  EXPECT_EQ(o->px, square().px);
  EXPECT_EQ(o->label, "25600 px  400.0 mm\u00b2");
  EXPECT_NEAR((o->labelPx - Eigen::Vector2d(320, 240)).norm(), 0, 1e-12);
}

TEST(CarriedContour, TheCubeCarriesItAndLetsItGoWhereItTookIt) {
  testing::CubeDriver d(kCamera);  // cube at (0, 0, 100), side 100
  CarriedContour c(kCamera);
  c.setContour(square());
  const EventList attached = c.toggle(d.grab.cube(), 2.0);
  ASSERT_EQ(attached.size(), 1u);
  EXPECT_EQ(attached[0].toJsonLine(),
            R"({"t":2.0,"type":"contour_attached","points":4,"area_mm2":400.0,"centroid_mm":[0.0,0.0,100.0],)"
            R"("cube_centre_mm":[0.0,0.0,100.0],"cube_side_mm":100.0})");
  // The centre dragged by (10, −5, +20): the square goes with it.
  d.drag({0, 0, 100}, {10, -5, 120});
  const Polyline3 moved = c.curveMm(d.grab.cube());
  ASSERT_EQ(moved.size(), 4u);
  EXPECT_NEAR((moved[0] - Eigen::Vector3d(20, -15, 120)).norm(), 0, 1e-9);
  // Drawn as its projection: corner (20, −15, 120) at u = 320 + 800·20/120, v = 240 − 800·15/120.
  const auto o = c.outline(d.grab.cube());
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR((o->px[0] - Eigen::Vector2d(320 + 800.0 * 20 / 120, 240 - 800.0 * 15 / 120)).norm(), 0, 1e-9);
  EXPECT_EQ(o->label, "400.0 mm\u00b2");  // carried: no pixel count
  const EventList detached = c.toggle(d.grab.cube(), 3.0);
  ASSERT_EQ(detached.size(), 1u);
  EXPECT_EQ(detached[0].type, "contour_detached");
  EXPECT_EQ(detached[0].fields["reason"], "key");
  EXPECT_EQ(array3(detached[0].fields["centroid_mm"]), (std::vector<double>{10, -5, 120}));
  EXPECT_DOUBLE_EQ(detached[0].fields["area_mm2"].get<double>(), 400.0);
  // Let go, it stays there while the cube moves on.
  d.drag({10, -5, 120}, {0, 0, 100});
  EXPECT_NEAR((c.curveMm(d.grab.cube())[0] - Eigen::Vector3d(20, -15, 120)).norm(), 0, 1e-9);
  EXPECT_NEAR((c.outline(d.grab.cube())->px[0] - o->px[0]).norm(), 0, 1e-9);
}

TEST(CarriedContour, AResizeScalesTheCarriedArea) {
  // The cube resized to 150 mm about its centre (a′ = a·1.5): the square's area grows by 1.5².
  CarriedContour c(kCamera);
  c.setContour(square());
  (void)c.toggle(VirtualCube(), 0);
  VirtualCube bigger;
  bigger.setSideMm(150);
  const EventList detached = c.toggle(bigger, 1);
  EXPECT_DOUBLE_EQ(detached[0].fields["area_mm2"].get<double>(), 900.0);
}

TEST(CarriedContour, ReplacingTheCubeKeepsTheContourInPlace) {
  CarriedContour c(kCamera);
  c.setContour(square());
  (void)c.toggle(VirtualCube(), 0);
  const VirtualCube flat =
      VirtualCube::boxOfExtent({0, 0, 100}, Eigen::Quaterniond::Identity(), {100, 60, 40});
  c.rebase(VirtualCube(), flat);
  EXPECT_NEAR((c.curveMm(flat)[1] - Eigen::Vector3d(10, 10, 100)).norm(), 0, 1e-9);
}

TEST(CarriedContour, ClearDetachesWithReasonReset) {
  CarriedContour c(kCamera);
  c.setContour(square());
  (void)c.toggle(VirtualCube(), 0);
  const EventList e = c.clear(VirtualCube(), 1);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].fields["reason"], "reset");
  EXPECT_FALSE(c.hasContour());
  EXPECT_TRUE(c.clear(VirtualCube(), 2).empty());
}

}  // namespace ts::interaction
