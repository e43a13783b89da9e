#include "app/report/ordinary_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace ts::report {

namespace {

Wander drawWander(const Eigen::Vector3d& centre, const OrdinaryMotionParams& p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  Wander w;
  w.centre = centre;
  w.amplitude *= p.amplitudeScale;
  w.jawHz = p.minJawHz + (p.maxJawHz - p.minJawHz) * u(rng);
  w.jawPhase = 2 * std::numbers::pi * u(rng);
  for (std::size_t k = 0; k < 2; ++k)
    for (int a = 0; a < 3; ++a) {
      w.hz[k][a] = p.minHz + (p.maxHz - p.minHz) * u(rng);
      w.phase[k][a] = 2 * std::numbers::pi * u(rng);
    }
  return w;
}

sim::Keyframe wanderAt(const Wander& w, const Eigen::Vector3d& entry, double maxJawDeg, double t) {
  sim::Keyframe k;
  k.t = t;
  for (int a = 0; a < 3; ++a) {
    double s = 0;
    for (std::size_t c = 0; c < 2; ++c)
      s += 0.5 * std::sin(2 * std::numbers::pi * w.hz[c][a] * t + w.phase[c][a]);
    k.tip[a] = w.centre[a] + w.amplitude[a] * s;
  }
  k.entry = entry;
  k.jawDeg = maxJawDeg * std::max(0.0, std::sin(2 * std::numbers::pi * w.jawHz * t + w.jawPhase));
  return k;
}

}  // namespace

OrdinaryMotion OrdinaryMotion::draw(std::uint32_t seed, const OrdinaryMotionParams& params) {
  std::mt19937 rng(seed);
  OrdinaryMotion m;
  m.params = params;
  m.grasper = drawWander(params.grasperCentre, params, rng);
  m.scissors = drawWander(params.scissorsCentre, params, rng);
  return m;
}

sim::Keyframe OrdinaryMotion::grasperAt(double tS) const {
  return wanderAt(grasper, params.grasperEntry, params.maxJawDeg, tS);
}

sim::Keyframe OrdinaryMotion::scissorsAt(double tS) const {
  return wanderAt(scissors, params.scissorsEntry, params.maxJawDeg, tS);
}

}  // namespace ts::report
