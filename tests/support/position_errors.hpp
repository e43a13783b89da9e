#pragma once
// Error statistics of measured positions against the truth, per axis (mm):
// the mean, the RMS and the median |z| that the accuracy tests print and
// assert, per depth bin or over a whole run.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ts::testing {

class PositionErrors {
 public:
  void add(const Eigen::Vector3d& error) {
    sum_ += error;
    sumSq_ += error.cwiseProduct(error);
    absZ_.push_back(std::abs(error.z()));
  }
  [[nodiscard]] int count() const { return static_cast<int>(absZ_.size()); }
  // Zero when nothing was added.
  [[nodiscard]] Eigen::Vector3d mean() const {
    return count() ? Eigen::Vector3d(sum_ / count()) : Eigen::Vector3d::Zero();
  }
  [[nodiscard]] Eigen::Vector3d rms() const {
    return count() ? Eigen::Vector3d((sumSq_ / count()).cwiseSqrt()) : Eigen::Vector3d::Zero();
  }
  [[nodiscard]] double medianAbsZ() const {
    if (absZ_.empty()) return 0;
    std::vector<double> v = absZ_;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  }

 private:
  Eigen::Vector3d sum_ = Eigen::Vector3d::Zero(), sumSq_ = Eigen::Vector3d::Zero();
  std::vector<double> absZ_;
};

}  // namespace ts::testing
