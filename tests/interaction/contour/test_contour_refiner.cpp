// The viewer's contour refinement (issue 12 §2 in `toolsight view`): the seed
// contour closed by the hold, refined by the snake on its frame, the one
// contour_closed event carrying the refined area; and the shared refinement
// path's 3D lift onto the seeds' plane. Expected values from the disc drawn
// (π r², and r² scaled by (depth / f)² on the plane), not from the code.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "app/interaction/contour_refiner.hpp"
#include "app/interaction/snake_refinement.hpp"

namespace ts::interaction {
namespace {

constexpr double kFramePeriodS = 1.0 / 30.0;
const PinholeProjection kCamera{500, 500, 320, 240};
constexpr double kDepthMm = 100;  // the seeds lie in the plane z = 100 mm, facing the camera
constexpr double kDiscRadiusPx = 60;
const cv::Size kImage(640, 480);

// A bright disc (anti-aliased edge, slightly blurred) on a darker background, centred at (320, 240).
cv::Mat discFrame() {
  cv::Mat img(kImage, CV_8UC3, cv::Scalar(70, 70, 70));
  constexpr int kShift = 4;  // sub-pixel centre and radius (1/16 px)
  cv::circle(img, cv::Point(320 << kShift, 240 << kShift), static_cast<int>(kDiscRadiusPx * (1 << kShift)),
             cv::Scalar(170, 170, 170), cv::FILLED, cv::LINE_AA, kShift);
  cv::GaussianBlur(img, img, cv::Size(0, 0), 0.8);
  return img;
}

Eigen::Vector3d onPlane(const Eigen::Vector2d& px) {
  return {(px.x() - kCamera.cx) / kCamera.fx * kDepthMm, (px.y() - kCamera.cy) / kCamera.fy * kDepthMm,
          kDepthMm};
}

// Six clicks on a circle of `radiusPx` round the disc's centre, then button 1 held until the contour closes.
struct ClosedContour {
  SeedContour contour;
  Event closing;
  double t = 0;

  explicit ClosedContour(double radiusPx) {
    for (int i = 0; i < 6; ++i) {
      const double a = 2 * std::numbers::pi * i / 6;
      const Eigen::Vector2d tip =
          Eigen::Vector2d(320, 240) + radiusPx * Eigen::Vector2d(std::cos(a), std::sin(a));
      for (int k = 0; k < 4; ++k) step(tip, true);
      step(tip, false);
    }
    for (int k = 0; k < 40 && !contour.closed(); ++k) step({320, 300}, true);
  }
  void step(const Eigen::Vector2d& tip, bool b1) {
    FrameInput in;
    in.tS = t;
    in.tools.push_back(ToolSample{"grasper", "grasper", true, tip, onPlane(tip), {0, 0}});
    in.buttons.button1 = b1;
    for (Event& e : contour.update(in))
      if (e.type == "contour_closed") closing = e;
    t += kFramePeriodS;
  }
};

ContourRefineParams snake() { return {}; }
ContourRefineParams none() {
  ContourRefineParams p;
  p.method = ContourRefineMethod::None;
  return p;
}

}  // namespace

TEST(SnakeRefinement, LiftPutsEachPixelOnTheSeedsPlaneAlongItsRay) {
  // A tilted plane through (0, 0, 100) with normal (0, sin 30°, −cos 30°): z = 100 + y·tan 30°.
  const double tan30 = std::tan(std::numbers::pi / 6);
  const Polyline3 plane{{-20, -20, 100 - 20 * tan30},
                        {20, -20, 100 - 20 * tan30},
                        {20, 20, 100 + 20 * tan30},
                        {-20, 20, 100 + 20 * tan30}};
  const Polyline2 px{{320, 240}, {420, 240}, {320, 340}};
  const auto lifted = liftToPlane(px, plane, kCamera);
  ASSERT_TRUE(lifted.has_value());
  ASSERT_EQ(lifted->size(), 3u);
  EXPECT_NEAR(((*lifted)[0] - Eigen::Vector3d(0, 0, 100)).norm(), 0, 1e-9);
  EXPECT_NEAR(((*lifted)[1] - Eigen::Vector3d(20, 0, 100)).norm(), 0, 1e-9);  // on the untilted line y = 0
  // v = 340: y = 0.2 z and z = 100 + y tan 30° → z = 100 / (1 − 0.2 tan 30°).
  const double z = 100 / (1 - 0.2 * tan30);
  EXPECT_NEAR(((*lifted)[2] - Eigen::Vector3d(0, 0.2 * z, z)).norm(), 0, 1e-9);
  EXPECT_FALSE(liftToPlane(px, plane, PinholeProjection{}).has_value());  // no camera
  EXPECT_FALSE(liftToPlane(px, Polyline3(plane.begin(), plane.begin() + 2), kCamera).has_value());
}

TEST(ContourRefiner, WithoutRefinementTheSeedContourIsFinalAtOnce) {
  ClosedContour c(63);
  ASSERT_TRUE(c.contour.closed());
  ContourRefiner r(none(), kCamera, kImage);
  r.start(c.contour, c.closing, discFrame());
  EXPECT_FALSE(r.pending());
  const EventList events = r.poll(c.t, false);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "contour_closed");
  EXPECT_EQ(events[0].fields["curve"], "spline");
  EXPECT_EQ(events[0].fields["area_px"], c.closing.fields["area_px"]);
  EXPECT_FALSE(events[0].fields.contains("initial_area_px"));
  EXPECT_TRUE(r.poll(c.t + kFramePeriodS, false).empty());  // once
  EXPECT_EQ(r.current()->curve, "spline");
}

TEST(ContourRefiner, SnakeFindsTheDiscAndTheEventCarriesItsArea) {
  // Seeds 2 px outside the disc's edge (the tracker's placement error is about 1.5 px); the anchors hold
  // the snake a little outward of the edge, within the 1.5 % area error.
  ClosedContour c(62);
  ASSERT_TRUE(c.contour.closed());
  ContourRefiner r(snake(), kCamera, kImage);
  r.start(c.contour, c.closing, discFrame());
  EXPECT_EQ(r.current()->curve, "spline");  // shown until the snake ends
  const double closedT = c.closing.t;
  const EventList events = r.poll(closedT, true);  // lock-step: waited for on the closing frame
  ASSERT_EQ(events.size(), 1u);
  const nlohmann::ordered_json& f = events[0].fields;
  EXPECT_EQ(events[0].type, "contour_closed");
  EXPECT_EQ(f["curve"], "snake");
  EXPECT_EQ(f["seeds"], 6);
  // The disc as drawn: its pixels brighter than half way between background and disc.
  cv::Mat grey;
  cv::cvtColor(discFrame(), grey, cv::COLOR_BGR2GRAY);
  const double discPx = cv::countNonZero(grey > 120);  // ≈ π·60.5²: OpenCV's filled circle reaches 0.5 px out
  EXPECT_NEAR(f["area_px"].get<double>(), discPx, 0.015 * discPx);
  // The spline through the seeds 1.5 px outside the drawn edge: 2·1.5/60.5 ≈ 5 % more, less the little a
  // hexagon's spline falls inside its circle.
  EXPECT_GT(f["initial_area_px"].get<double>(), 1.03 * discPx);
  // On the plane z = 100 mm 1 px is 100 / 500 = 0.2 mm: 1 px² is 0.04 mm².
  const double discMm2 = discPx * std::pow(kDepthMm / kCamera.fx, 2);
  EXPECT_NEAR(f["area_mm2"].get<double>(), discMm2, 0.015 * discMm2);
  EXPECT_GT(f["iterations"].get<int>(), 0);
  EXPECT_DOUBLE_EQ(f["closed_t"].get<double>(), std::round(closedT * 1000) / 1000);
  EXPECT_EQ(r.current()->curve, "snake");
  EXPECT_EQ(r.current()->mm.size(), r.current()->px.size());
  EXPECT_NEAR(r.current()->mm.front().z(), kDepthMm, 1e-6);
}

TEST(ContourRefiner, ALiveViewerShowsTheSplineUntilTheSnakeArrives) {
  ClosedContour c(64);
  ContourRefiner r(snake(), kCamera, kImage);
  r.start(c.contour, c.closing, discFrame());
  // Polled without waiting frame after frame: nothing is written before the result, then it is, once.
  double t = c.t;
  EventList events;
  int frames = 0;
  // Each "frame" sleeps 1 ms of real time: the job (about 10 ms) ends within the bound on any machine.
  for (; frames < 20'000 && events.empty(); ++frames, t += kFramePeriodS) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (r.pending()) {
      EXPECT_EQ(r.current()->curve, "spline");
    }
    events = r.poll(t, false);
  }
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].fields["curve"], "snake");
  EXPECT_NEAR(events[0].t, t - kFramePeriodS, 1e-12);  // written on the frame it arrived
  EXPECT_FALSE(r.pending());
  EXPECT_TRUE(r.poll(t, false).empty());
}

TEST(ContourRefiner, AFailedSnakeKeepsTheSplineAndSaysWhy) {
  ClosedContour c(64);
  ContourRefiner r(snake(), kCamera, kImage);
  r.start(c.contour, c.closing, cv::Mat());  // no frame to refine on
  const EventList events = r.poll(c.t, true);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].type, "warning");
  EXPECT_EQ(events[0].fields["source"], "contour");
  EXPECT_NE(events[0].fields["message"].get<std::string>().find("snake: "), std::string::npos);
  EXPECT_EQ(events[1].type, "contour_closed");
  EXPECT_EQ(events[1].fields["curve"], "spline");
  EXPECT_EQ(r.current()->curve, "spline");
}

TEST(ContourRefiner, ResetDropsTheContourAndAJobInFlight) {
  ClosedContour c(64);
  ContourRefiner r(snake(), kCamera, kImage);
  r.start(c.contour, c.closing, discFrame());
  r.reset();
  EXPECT_FALSE(r.pending());
  EXPECT_FALSE(r.current().has_value());
  EXPECT_TRUE(r.poll(c.t, true).empty());
}

TEST(SnakeRefinement, InstrumentMaskCoversEachTrustedShaftFromItsTip) {
  FrameInput in;
  // Tip at (320, 200), 100 mm deep, shaft going straight up: 3.2 mm wide is 3.2 · 500 / 100 = 16 px.
  in.tools.push_back(ToolSample{"grasper", "grasper", true, {320, 200}, {0, -8, 100}, {0, -1}});
  in.tools.push_back(ToolSample{"scissors", "scissors", false, {100, 100}, {0, 0, 100}, {1, 0}});
  const cv::Mat m = instrumentMask(in, kImage, kCamera, 3.2);
  ASSERT_EQ(m.size(), kImage);
  EXPECT_EQ(m.at<unsigned char>(100, 320), 255);  // on the shaft
  EXPECT_EQ(m.at<unsigned char>(0, 320), 255);    // to the image's edge
  EXPECT_EQ(m.at<unsigned char>(100, 326), 255);  // within 8 px of its axis
  EXPECT_EQ(m.at<unsigned char>(100, 330), 0);    // beyond
  EXPECT_EQ(m.at<unsigned char>(205, 320), 255);  // the round end covers the tip
  EXPECT_EQ(m.at<unsigned char>(215, 320), 0);    // not further
  EXPECT_EQ(m.at<unsigned char>(100, 150), 0);    // an untrusted tool is not masked
  EXPECT_EQ(cv::countNonZero(instrumentMask(in, kImage, kCamera, 0)), 0);
}

// A dark instrument over the disc, its tip 20 px inside the edge: its end is a strong edge that the snake
// follows into the disc; with the shaft masked the snake bridges it on its internal forces and anchors.
TEST(ContourRefiner, TheInstrumentsShaftPullsNoSnake) {
  ClosedContour c(62);
  cv::Mat frame = discFrame();
  cv::Mat grey;
  cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
  const double discPx = cv::countNonZero(grey > 120);
  cv::line(frame, cv::Point(320, 200), cv::Point(320, 0), cv::Scalar(25, 25, 25), 16);
  FrameInput tool;
  tool.tools.push_back(ToolSample{"grasper", "grasper", true, {320, 200}, {0, -8, 100}, {0, -1}});
  auto areaWith = [&](double diameterMm) {
    ContourRefineParams p;
    p.instrumentDiameterMm = diameterMm;
    ContourRefiner r(p, kCamera, kImage);
    r.start(c.contour, c.closing, frame, tool);
    const EventList e = r.poll(c.t, true);
    return e.back().fields["area_px"].get<double>();
  };
  const double unmasked = areaWith(0), masked = areaWith(3.2);
  EXPECT_NEAR(masked, discPx, 0.015 * discPx);
  EXPECT_LT(std::abs(masked - discPx), std::abs(unmasked - discPx));
  std::printf("disc %.0f px: snake %.0f px with the shaft masked, %.0f px without\n", discPx, masked,
              unmasked);
}

TEST(ContourRefiner, MethodNames) {
  EXPECT_EQ(contourRefineFromName("snake"), ContourRefineMethod::Snake);
  EXPECT_EQ(contourRefineFromName("none"), ContourRefineMethod::None);
  EXPECT_FALSE(contourRefineFromName("gvf").has_value());
  EXPECT_EQ(contourRefineName(ContourRefineMethod::Snake), "snake");
}

}  // namespace ts::interaction
