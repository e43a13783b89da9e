#include <gtest/gtest.h>

#include "app/interaction/seed_contour.hpp"

namespace ts::interaction {

namespace {

constexpr double kFrameS = 1.0 / 30.0;

struct Driver {
  SeedContour contour;
  double t = 0;
  std::int64_t frame = 0;
  std::vector<std::string> log;

  FrameInput input(Eigen::Vector2d tip, bool b1, bool b2, bool trusted = true) {
    FrameInput in;
    in.tS = t;
    in.frameIndex = frame;
    in.tools.push_back(ToolSample{
        "grasper", "grasper", trusted, tip, Eigen::Vector3d(tip.x() / 10, tip.y() / 10, 80), {0, 0}});
    in.buttons.button1 = b1;
    in.buttons.button2 = b2;
    return in;
  }
  void step(Eigen::Vector2d tip, bool b1, bool b2 = false, bool trusted = true) {
    for (const Event& e : contour.update(input(tip, b1, b2, trusted))) log.push_back(e.toJsonLine());
    t += kFrameS;
    ++frame;
  }
  // A 0.2 s click at tip.
  void click(Eigen::Vector2d tip) {
    for (int i = 0; i < 6; ++i) step(tip, true);
    step(tip, false);
  }
};

const std::vector<Eigen::Vector2d> kSquare{{100, 100}, {300, 100}, {300, 300}, {100, 300}};

}  // namespace

TEST(SeedContour, ClickAddsTheTipWherethePressBegan) {
  Driver d;
  d.step({100, 100}, true);
  EXPECT_TRUE(d.contour.drawing().provisionalSeedPx.has_value());
  EXPECT_TRUE(d.contour.seeds().empty());
  d.step({104, 100}, true);  // the tool moves while the button is down
  d.step({108, 100}, false);
  ASSERT_EQ(d.contour.seeds().size(), 1u);
  EXPECT_EQ(d.contour.seeds()[0].px, Eigen::Vector2d(100, 100));
  ASSERT_EQ(d.log.size(), 1u);
  EXPECT_EQ(d.log[0],
            R"({"t":0.067,"type":"seed_added","seeds":1,"u":100.0,"v":100.0,"x":10.0,"y":10.0,"z":80.0})");
}

TEST(SeedContour, UntrustedToolPlacesNoSeedAndButtonTwoRemovesTheLast) {
  Driver d;
  d.step({50, 50}, true, false, false);
  d.step({50, 50}, false);
  EXPECT_TRUE(d.contour.seeds().empty());
  d.click({100, 100});
  d.click({200, 100});
  d.step({200, 100}, false, true);
  d.step({200, 100}, false, true);  // held: one removal only
  ASSERT_EQ(d.contour.seeds().size(), 1u);
  EXPECT_EQ(d.log.back(), R"({"t":0.533,"type":"seed_removed","seeds":1})");
}

TEST(SeedContour, HoldingButtonOneForASecondClosesWithoutAStraySeed) {
  Driver d;
  for (const auto& p : kSquare) d.click(p);
  ASSERT_EQ(d.contour.seeds().size(), 4u);
  const double pressT = d.t;
  int frames = 0;
  while (!d.contour.closed() && frames < 60) d.step({200, 200}, true), ++frames;
  ASSERT_TRUE(d.contour.closed());
  EXPECT_NEAR(d.t - kFrameS - pressT, 1.0, kFrameS);
  d.step({200, 200}, false);
  EXPECT_EQ(d.contour.seeds().size(), 4u);
  const std::string closedLine = d.log.back();
  EXPECT_NE(closedLine.find(R"("type":"contour_closed","seeds":4,"join":"spline")"), std::string::npos)
      << closedLine;
  EXPECT_NE(closedLine.find(R"("trigger":"hold")"), std::string::npos);
  // A spline through a square's corners bulges outwards, between the square
  // and the circle through its corners (radius 100·√2).
  EXPECT_GT(d.contour.areaPx(), 40000);
  EXPECT_LT(d.contour.areaPx(), 3.1416 * 20000);
  const ContourDrawing draw = d.contour.drawing();
  EXPECT_FALSE(draw.contourPx.empty());
  EXPECT_EQ(draw.curveMm.size(), draw.contourPx.size());
  EXPECT_NEAR(draw.labelPx.x(), 200, 1.0);
  EXPECT_NEAR(draw.labelPx.y(), 200, 1.0);
  EXPECT_FALSE(draw.label.empty());
  // Closed: further clicks do nothing until reset.
  d.click({400, 400});
  EXPECT_EQ(d.contour.seeds().size(), 4u);
  d.contour.reset();
  EXPECT_FALSE(d.contour.closed());
  EXPECT_TRUE(d.contour.seeds().empty());
}

TEST(SeedContour, HoldWithTooFewSeedsIsAnOrdinarySeed) {
  Driver d;
  d.click(kSquare[0]);
  d.click(kSquare[1]);
  for (int i = 0; i < 45; ++i) d.step(kSquare[2], true);
  d.step(kSquare[2], false);
  EXPECT_FALSE(d.contour.closed());
  EXPECT_EQ(d.contour.seeds().size(), 3u);
}

TEST(SeedContour, PolygonJoinAreaInPixelsAndMillimetres) {
  SeedContourParams p;
  p.join = ContourJoin::Polygon;
  Driver d;
  d.contour = SeedContour(p);
  for (const auto& q : kSquare) d.click(q);
  const EventList e = d.contour.close(d.t);
  ASSERT_EQ(e.size(), 1u);
  // Corners at pixel centres: the half-open rule counts x and y = 100..299 → 200 × 200.
  EXPECT_EQ(d.contour.areaPx(), 40000);
  // Tips at px / 10 mm (z constant): a 20 mm square.
  EXPECT_NEAR(d.contour.areaMm2(), 400.0, 1e-9);
  EXPECT_EQ(
      e[0].toJsonLine(),
      R"({"t":0.933,"type":"contour_closed","seeds":4,"join":"polygon","area_px":40000.0,"area_mm2":400.0,"trigger":"menu"})");
}

TEST(SeedContour, LostLinkReadsAsRelease) {
  Driver d;
  d.step({100, 100}, true);
  FrameInput in = d.input({100, 100}, true, false);
  in.buttons.linkOk = false;
  d.contour.update(in);
  EXPECT_EQ(d.contour.seeds().size(), 1u);
}

}  // namespace ts::interaction
