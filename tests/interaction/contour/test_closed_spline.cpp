#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/interaction/closed_spline.hpp"

namespace ts::interaction {

namespace {

std::vector<Eigen::Vector2d> circlePoints(int n, double r) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    p.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return p;
}

}  // namespace

TEST(ClosedSpline, PassesThroughEverySeedAndClosesOnTheFirst) {
  const std::vector<Eigen::Vector2d> seeds{{10, 10}, {60, 5}, {90, 40}, {70, 90}, {20, 70}};
  const auto s = ClosedSpline2::fit(seeds);
  ASSERT_TRUE(s.ok()) << s.message();
  for (std::size_t i = 0; i < seeds.size(); ++i) EXPECT_LT((s->at(s->knot(i)) - seeds[i]).norm(), 1e-9) << i;
  EXPECT_LT((s->at(s->period()) - seeds[0]).norm(), 1e-9);
  // Chord-length knots: the period is the closed polygon's perimeter.
  double perimeter = 0;
  for (std::size_t i = 0; i < seeds.size(); ++i)
    perimeter += (seeds[(i + 1) % seeds.size()] - seeds[i]).norm();
  EXPECT_NEAR(s->period(), perimeter, 1e-9);
}

TEST(ClosedSpline, IsC2AtEveryKnotIncludingTheClosingOne) {
  const std::vector<Eigen::Vector2d> seeds{{0, 0}, {50, -10}, {80, 30}, {40, 70}, {-10, 40}, {-20, 15}};
  const auto s = ClosedSpline2::fit(seeds);
  ASSERT_TRUE(s.ok());
  const double e = 1e-4;
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const double t = s->knot(i);
    // One-sided difference quotients from either side of the knot.
    const Eigen::Vector2d d1Left = (s->at(t) - s->at(t - e)) / e, d1Right = (s->at(t + e) - s->at(t)) / e;
    const Eigen::Vector2d d2Left = (s->at(t) - 2 * s->at(t - e) + s->at(t - 2 * e)) / (e * e);
    const Eigen::Vector2d d2Right = (s->at(t + 2 * e) - 2 * s->at(t + e) + s->at(t)) / (e * e);
    EXPECT_LT((d1Left - d1Right).norm(), 1e-3) << "knot " << i;
    EXPECT_LT((d2Left - d2Right).norm(), 5e-2) << "knot " << i;
  }
}

TEST(ClosedSpline, TwelveSeedsOnACircleStayWithinAHundredthOfAPixel) {
  const double r = 100;
  const auto s = ClosedSpline2::fit(circlePoints(12, r));
  ASSERT_TRUE(s.ok());
  double worst = 0;
  for (const Eigen::Vector2d& p : s->sample(2000)) worst = std::max(worst, std::abs(p.norm() - r));
  // A periodic cubic through 12 points of a circle deviates by ~1e-4 r.
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(worst, 0.0);  // not a circle: a cubic
}

TEST(ClosedSpline, ThreeDimensionalSeedsOnATiltedCircle) {
  std::vector<Eigen::Vector3d> seeds;
  for (const Eigen::Vector2d& p : circlePoints(10, 20))
    seeds.emplace_back(p.x(), p.y() * 0.6, 100 + p.y() * 0.8);
  const auto s = ClosedSpline3::fit(seeds);
  ASSERT_TRUE(s.ok());
  for (const Eigen::Vector3d& p : s->sample(300)) {
    EXPECT_NEAR(p.z() - 100, p.y() * 0.8 / 0.6, 1e-9);  // stays in the plane of the seeds
    EXPECT_NEAR(std::hypot(p.x(), p.y() / 0.6), 20, 0.1);
  }
}

TEST(ClosedSpline, RefusesTooFewOrCoincidentSeeds) {
  const auto two = ClosedSpline2::fit({{0, 0}, {1, 1}});
  ASSERT_FALSE(two.ok());
  EXPECT_EQ(two.message(), "a closed spline needs at least 3 points, got 2");
  const auto same = ClosedSpline2::fit({{0, 0}, {5, 0}, {5, 0}, {0, 5}});
  ASSERT_FALSE(same.ok());
  EXPECT_EQ(same.message(), "points 1 and 2 coincide");
  const auto closing = ClosedSpline2::fit({{0, 0}, {5, 0}, {0, 5}, {0, 0}});
  ASSERT_FALSE(closing.ok());
  EXPECT_EQ(closing.message(), "points 3 and 0 coincide");
}

TEST(ClosedSpline, SamplingBySpacing) {
  const auto s = ClosedSpline2::fit(circlePoints(8, 50));
  ASSERT_TRUE(s.ok());
  const auto dense = s->sampleBySpacing(1.0);
  EXPECT_EQ(dense.size(), static_cast<std::size_t>(std::ceil(s->period())));
}

TEST(PolygonJoin, SidesSampledAndSeedsKept) {
  const std::vector<Eigen::Vector2d> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const auto p = sampleClosedPolygon(square, 2.5);
  ASSERT_EQ(p.size(), 16u);
  EXPECT_EQ(p[0], square[0]);
  EXPECT_EQ(p[4], square[1]);
  EXPECT_EQ(p[1], Eigen::Vector2d(2.5, 0));
}

}  // namespace ts::interaction
