#include "app/report/simulated_operator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ts::report {

double drawLatency(double medianS, double logSigma, std::mt19937& rng) {
  std::lognormal_distribution<double> d(std::log(medianS), logSigma);
  return d(rng);
}

double fittsDurationS(double distance, double width, const OperatorParams& p) {
  return p.fittsAS + p.fittsBSPerBit * std::log2(std::max(0.0, distance) / width + 1.0);
}

double minimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
}

Eigen::Vector3d Reach::at(double sinceOnsetS) const {
  if (durationS <= 0) return sinceOnsetS < 0 ? from : to;
  return from + minimumJerk(sinceOnsetS / durationS) * (to - from);
}

Tremor::Tremor(const OperatorParams& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> hz(p.tremorLowHz, p.tremorHighHz), phase(0, 2 * std::numbers::pi);
  const int n = std::max(1, p.tremorComponents);
  for (auto& axis : axes_)
    for (int i = 0; i < n; ++i) axis.push_back({hz(rng), phase(rng)});
  // n sinusoids of amplitude A have a variance of n·A²/2.
  amplitude_ = p.tremorRmsMm * std::sqrt(2.0 / n);
}

Eigen::Vector3d Tremor::at(double tS) const {
  Eigen::Vector3d v(0, 0, 0);
  for (int a = 0; a < 3; ++a)
    for (const Component& c : axes_[static_cast<std::size_t>(a)])
      v[a] += amplitude_ * std::sin(2 * std::numbers::pi * c.hz * tS + c.phase);
  return v;
}

std::vector<sim::Keyframe> reachKeyframes(const Reach& reach, double onsetS, const Eigen::Vector3d& entry,
                                          double jawDeg, const Tremor& tremor, double startS, double lengthS,
                                          double stepS) {
  std::vector<sim::Keyframe> out;
  const int n = std::max(1, static_cast<int>(std::ceil(lengthS / stepS)));
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    sim::Keyframe k;
    k.t = startS + i * stepS;
    k.tip = reach.at(i * stepS - onsetS) + tremor.at(k.t);
    k.entry = entry;
    k.jawDeg = jawDeg;
    out.push_back(k);
  }
  return out;
}

}  // namespace ts::report
