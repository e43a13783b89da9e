#pragma once
// A closed (periodic) interpolating cubic spline through seed points, the
// curve the thesis draws through the seeds (§3.2.2.1–3.2.2.2, fig. 3.3.a).
// Periodic C²: the pieces S_i of eq. S_i(t) = a_i t³ + b_i t² + c_i t + d_i
// match the seeds at both ends and have continuous first and second
// derivatives everywhere, including across the closing seed n-1 → 0.
// Parameterised by chord length (t_{i+1} - t_i = |P_{i+1} - P_i|), so unevenly
// spaced seeds do not overshoot. The second derivatives M_i solve the cyclic
// tridiagonal system
//   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//     = 6 ((P_{i+1} - P_i) / h_i - (P_i - P_{i-1}) / h_{i-1}),   indices mod n,
// which is symmetric positive definite (strictly diagonally dominant); Eigen's
// sparse LDLᵀ solves it for all coordinates at once.
#include <Eigen/Core>
#include <vector>

#include "core/result.hpp"

namespace ts::interaction {

template <int Dim>
class ClosedSpline {
 public:
  using Point = Eigen::Matrix<double, Dim, 1>;

  // Needs ≥ 3 points and no two cyclically consecutive points closer than
  // minChord (the first and last count as consecutive); the message names the
  // offending indices (0-based) as "points i and j".
  static Result<ClosedSpline> fit(const std::vector<Point>& points, double minChord = 1e-9);

  [[nodiscard]] double period() const { return knots_.back(); }  // total chord length
  [[nodiscard]] std::size_t size() const { return points_.size(); }
  // Parameter of point i: the chord length from point 0 to point i.
  [[nodiscard]] double knot(std::size_t i) const { return knots_[i]; }
  // The curve at parameter t (taken modulo the period).
  [[nodiscard]] Point at(double t) const;
  // n samples evenly spaced in parameter, starting at point 0; the curve is
  // closed, so the last sample is not a repeat of the first.
  [[nodiscard]] std::vector<Point> sample(std::size_t n) const;
  // Samples at most spacing apart in parameter (≈ arc length for chord length).
  [[nodiscard]] std::vector<Point> sampleBySpacing(double spacing) const;

 private:
  std::vector<Point> points_;
  std::vector<Point> second_;  // M_i, the curve's second derivative at point i
  std::vector<double> knots_;  // n + 1 values, knots_[n] = period
};

using ClosedSpline2 = ClosedSpline<2>;
using ClosedSpline3 = ClosedSpline<3>;

// The straight-line join of fig. 3.3.b, sampled at most spacing apart along
// each side (the seeds themselves included), for comparison with the spline.
template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> sampleClosedPolygon(
    const std::vector<Eigen::Matrix<double, Dim, 1>>& points, double spacing);

}  // namespace ts::interaction
