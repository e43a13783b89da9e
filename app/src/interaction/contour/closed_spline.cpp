#include "app/interaction/closed_spline.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <string>

namespace ts::interaction {

template <int Dim>
Result<ClosedSpline<Dim>> ClosedSpline<Dim>::fit(const std::vector<Point>& points, double minChord) {
  const std::size_t n = points.size();
  if (n < 3) return makeError("a closed spline needs at least 3 points, got " + std::to_string(n));
  std::vector<double> h(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    h[i] = (points[j] - points[i]).norm();
    if (!(h[i] > minChord))
      return makeError("points " + std::to_string(i) + " and " + std::to_string(j) + " coincide");
  }
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(3 * n);
  Eigen::MatrixXd rhs(static_cast<Eigen::Index>(n), Dim);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n, next = (i + 1) % n;
    const auto r = static_cast<int>(i);
    entries.emplace_back(r, static_cast<int>(prev), h[prev]);
    entries.emplace_back(r, r, 2.0 * (h[prev] + h[i]));
    entries.emplace_back(r, static_cast<int>(next), h[i]);
    rhs.row(r) =
        (6.0 * ((points[next] - points[i]) / h[i] - (points[i] - points[prev]) / h[prev])).transpose();
  }
  Eigen::SparseMatrix<double> system(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(system);
  if (ldlt.info() != Eigen::Success) return makeError("the spline system could not be factorised");
  const Eigen::MatrixXd m = ldlt.solve(rhs);

  ClosedSpline s;
  s.points_ = points;
  s.second_.resize(n);
  s.knots_.resize(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    s.second_[i] = m.row(static_cast<Eigen::Index>(i)).transpose();
    s.knots_[i + 1] = s.knots_[i] + h[i];
  }
  return s;
}

template <int Dim>
typename ClosedSpline<Dim>::Point ClosedSpline<Dim>::at(double t) const {
  const double total = period();
  t = std::fmod(t, total);
  if (t < 0) t += total;
  const std::size_t n = points_.size();
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(it - knots_.begin()) - 1, n - 1);
  const std::size_t j = (i + 1) % n;
  const double h = knots_[i + 1] - knots_[i];
  const double a = (knots_[i + 1] - t) / h, b = (t - knots_[i]) / h;
  // Standard second-derivative form of the cubic on [t_i, t_i+1].
  return a * points_[i] + b * points_[j] +
         ((a * a * a - a) * second_[i] + (b * b * b - b) * second_[j]) * (h * h / 6.0);
}

template <int Dim>
std::vector<typename ClosedSpline<Dim>::Point> ClosedSpline<Dim>::sample(std::size_t n) const {
  std::vector<Point> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(at(period() * static_cast<double>(k) / static_cast<double>(n)));
  return out;
}

template <int Dim>
std::vector<typename ClosedSpline<Dim>::Point> ClosedSpline<Dim>::sampleBySpacing(double spacing) const {
  const auto n = static_cast<std::size_t>(std::max(3.0, std::ceil(period() / std::max(spacing, 1e-6))));
  return sample(n);
}

template <int Dim>
std::vector<Eigen::Matrix<double, Dim, 1>> sampleClosedPolygon(
    const std::vector<Eigen::Matrix<double, Dim, 1>>& points, double spacing) {
  std::vector<Eigen::Matrix<double, Dim, 1>> out;
  const std::size_t n = points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = points[i];
    const auto& b = points[(i + 1) % n];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / std::max(spacing, 1e-6))));
    for (int k = 0; k < steps; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  return out;
}

template class ClosedSpline<2>;
template class ClosedSpline<3>;
template std::vector<Eigen::Vector2d> sampleClosedPolygon<2>(const std::vector<Eigen::Vector2d>&, double);
template std::vector<Eigen::Vector3d> sampleClosedPolygon<3>(const std::vector<Eigen::Vector3d>&, double);

}  // namespace ts::interaction
